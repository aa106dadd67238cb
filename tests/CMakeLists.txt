include(GoogleTest)
# Each tests/<kind>/test_<Name>.cpp is one GoogleTest executable. Tests that run the
# applications find them through PFEM_BIN_DIR and copy cases from PFEM_SOURCE_DIR.
foreach(kind unit verification validation)
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${kind}/test_*.cpp)
  foreach(src ${sources})
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE pfemFoam pfemTestSupport GTest::gtest_main GTest::gmock)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_definitions(${name} PRIVATE
      PFEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PFEM_BIN_DIR="${PROJECT_BINARY_DIR}/bin")
    gtest_discover_tests(${name} TEST_PREFIX "${kind}." DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS ${kind})
  endforeach()
endforeach()
# Tests written as scripts (ParaView smoke test, application bad-input runs).
file(GLOB scriptTests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/scripts/*.sh)
foreach(script ${scriptTests})
  get_filename_component(name ${script} NAME_WE)
  add_test(NAME script.${name} COMMAND bash ${script})
  set_tests_properties(script.${name} PROPERTIES LABELS script ENVIRONMENT
    "PFEM_SOURCE_DIR=${PROJECT_SOURCE_DIR};PFEM_BIN_DIR=${PROJECT_BINARY_DIR}/bin;PFEM_BUILD_DIR=${PROJECT_BINARY_DIR}")
endforeach()
# A short fixed-seed run of the dictionary fuzzer.
add_subdirectory(fuzz)
