# coopnav_estimation: odometry motion model and EKF-SLAM on floor lines (thesis §3).
# Sources in src/ are picked up automatically; public headers in include/coopnav/estimation/.
file(GLOB coopnav_estimation_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(coopnav_estimation STATIC ${coopnav_estimation_SOURCES})
target_include_directories(coopnav_estimation PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(coopnav_estimation PUBLIC coopnav_common PRIVATE coopnav_warnings)
# EIGEN_RUNTIME_NO_MALLOC (debug builds) is defined for every target by the top-level
# CMakeLists.txt (option COOPNAV_EIGEN_NO_MALLOC_CHECK), not here.
coopnav_register_host_module(coopnav_estimation)
