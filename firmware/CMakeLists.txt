# Board firmware: portable cores, HAL interfaces and ports.
coopnav_add_present_subdirectories(hal core ports)
