"""coopnav DBC -> C++ codec generator (Python standard library only)."""
