# Sparse direct solvers on damBreak-sized PFEM step systems, and the cost of a whole step.
add_executable(linearSolverBenchmark linearSolverBenchmark.cpp)
target_link_libraries(linearSolverBenchmark PRIVATE pfemFoam pfemTestSupport SuiteSparse::SuiteSparse)
set_target_properties(linearSolverBenchmark PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                      ${PROJECT_BINARY_DIR}/benchmarks)
