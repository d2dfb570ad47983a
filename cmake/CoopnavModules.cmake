# add_subdirectory() for each listed child folder that has a CMakeLists.txt,
# so a module can be added without editing its parent's list.
function(coopnav_add_present_subdirectories)
  foreach(dir IN LISTS ARGN)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/CMakeLists.txt)
      add_subdirectory(${dir})
    endif()
  endforeach()
endfunction()

# Every host module library registers itself here so the coopnav executable
# can link whatever modules exist.
function(coopnav_register_host_module target)
  set_property(GLOBAL APPEND PROPERTY COOPNAV_HOST_MODULES ${target})
endfunction()
