# Writes OUT, a C++ file defining coopnav::live::operator_page() as the text of IN.
file(READ ${IN} page)
string(FIND "${page}" ")coopnav_page\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${IN} holds the raw string's delimiter")
endif()
file(WRITE ${OUT} "// Generated from ${IN} by embed_page.cmake; do not edit.\n#include <string_view>\nnamespace coopnav::live {\nstd::string_view operator_page() noexcept {\n  static constexpr std::string_view kPage = R\"coopnav_page(${page})coopnav_page\";\n  return kPage;\n}\n}  // namespace coopnav::live\n")
