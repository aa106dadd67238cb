# Fixtures the tests and the benchmarks share: built beside the library, not into it.
add_library(pfemTestSupport STATIC LatticeTank.cpp)
target_link_libraries(pfemTestSupport PUBLIC pfemFoam)
target_include_directories(pfemTestSupport PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
