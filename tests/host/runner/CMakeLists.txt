# Each *.cmake fragment here registers one group of tests.
file(GLOB COOPNAV_TEST_FRAGMENTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
foreach(fragment IN LISTS COOPNAV_TEST_FRAGMENTS)
  include(${fragment})
endforeach()
