# Every folder under applications/solvers and applications/utilities with a CMakeLists.txt is one executable.
file(GLOB app_dirs LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/solvers/* ${CMAKE_CURRENT_SOURCE_DIR}/utilities/*)
foreach(dir IN LISTS app_dirs)
  if(EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
