# Each benchmarks/<name>/ with a CMakeLists.txt is one benchmark (a program that prints a
# table; see its README.md). Benchmarks are never run by ctest.
file(GLOB children LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
