# The dictionary fuzzer (README.md): a developer runs it for minutes or hours; ctest runs
# a short fixed-seed run of it.
add_executable(dictionaryFuzzer dictionaryFuzzer.cpp)
target_link_libraries(dictionaryFuzzer PRIVATE pfemFoam)
target_compile_definitions(dictionaryFuzzer PRIVATE PFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME fuzz.dictionaries
         COMMAND dictionaryFuzzer --seed 12 --inputs 1000 --timeout 10
                 --findings ${CMAKE_CURRENT_BINARY_DIR}/fuzzFindings)
set_tests_properties(fuzz.dictionaries PROPERTIES LABELS fuzz TIMEOUT 120)
