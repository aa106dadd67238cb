cmake_minimum_required(VERSION 3.25)
project(pfemFoam VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CGAL_DO_NOT_WARN_ABOUT_CMAKE_BUILD_TYPE TRUE)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${CCACHE_PROGRAM})
endif()

add_compile_options(-Wall -Wextra)

# A sanitizer build for the fuzzer (tests/fuzz/README.md), e.g. -DPFEM_SANITIZE=address,undefined.
# Undefined behaviour stops the program, so that the fuzzer sees it as a crash.
set(PFEM_SANITIZE "" CACHE STRING "Sanitizers to build with (-fsanitize=...), e.g. address,undefined")
if(PFEM_SANITIZE)
  add_compile_options(-fsanitize=${PFEM_SANITIZE} -fno-sanitize-recover=all -fno-omit-frame-pointer)
  # g++ 12 with -fsanitize=address warns falsely inside libstdc++'s <regex> (std::function
  # "may be used uninitialized").
  add_compile_options(-Wno-maybe-uninitialized)
  add_link_options(-fsanitize=${PFEM_SANITIZE})
endif()
# g++ 12 at -O3 reports false -Wrestrict warnings inside libstdc++'s std::string
# (GCC bug 105329); they point at no code of ours.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_LESS 13)
  add_compile_options(-Wno-restrict)
endif()

# Our own switch: some packages' CMake configs set BUILD_TESTING off behind our back.
option(PFEM_BUILD_TESTS "Build the test suite" ON)
if(PFEM_BUILD_TESTS)
  enable_testing()
endif()

# Debian 12 packages, through their imported targets (see etc/installDependencies).
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(CGAL 5.5 REQUIRED)
find_package(SUNDIALS 6.4 REQUIRED CONFIG COMPONENTS kinsol nvecserial)
find_package(VTK 9.1 REQUIRED CONFIG COMPONENTS CommonCore CommonDataModel IOXML)
find_package(Boost 1.74 REQUIRED COMPONENTS program_options)
find_package(GTest REQUIRED CONFIG)
find_package(Threads REQUIRED)  # io/TimeFolderWriter writes on a second thread

# SuiteSparse 5.12 on Debian 12 ships no CMake config and no .pc file.
find_path(SUITESPARSE_INCLUDE_DIR umfpack.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(UMFPACK_LIB umfpack REQUIRED)
find_library(KLU_LIB klu REQUIRED)
find_library(BTF_LIB btf REQUIRED)
find_library(AMD_LIB amd REQUIRED)
find_library(COLAMD_LIB colamd REQUIRED)
find_library(CHOLMOD_LIB cholmod REQUIRED)
find_library(SUITESPARSECONFIG_LIB suitesparseconfig REQUIRED)
add_library(SuiteSparse::SuiteSparse INTERFACE IMPORTED)
target_include_directories(SuiteSparse::SuiteSparse INTERFACE ${SUITESPARSE_INCLUDE_DIR})
target_link_libraries(SuiteSparse::SuiteSparse INTERFACE
  ${UMFPACK_LIB} ${KLU_LIB} ${BTF_LIB} ${CHOLMOD_LIB} ${AMD_LIB} ${COLAMD_LIB} ${SUITESPARSECONFIG_LIB})

# Sequential MUMPS 5.5 (libmumps-seq-dev: no MPI at run time; libmpiseq_seq stands in for it)
# ships no CMake config and no .pc file either. The seq libraries, not libdmumps (the MPI
# build of libmumps-dev, which shares the headers).
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(DMUMPS_SEQ_LIB dmumps_seq REQUIRED)
find_library(MUMPS_COMMON_SEQ_LIB mumps_common_seq REQUIRED)
find_library(PORD_SEQ_LIB pord_seq REQUIRED)
find_library(MPISEQ_SEQ_LIB mpiseq_seq REQUIRED)
add_library(MUMPS::dmumps_seq INTERFACE IMPORTED)
target_include_directories(MUMPS::dmumps_seq INTERFACE ${MUMPS_INCLUDE_DIR})
target_link_libraries(MUMPS::dmumps_seq INTERFACE
  ${DMUMPS_SEQ_LIB} ${MUMPS_COMMON_SEQ_LIB} ${PORD_SEQ_LIB} ${MPISEQ_SEQ_LIB})

add_subdirectory(src)
add_subdirectory(applications)
option(PFEM_BUILD_BENCHMARKS "Build the benchmark helpers" ON)
if(PFEM_BUILD_TESTS OR PFEM_BUILD_BENCHMARKS)
  add_subdirectory(tests/support)  # the fixtures both use (tests/support/CMakeLists.txt)
endif()

if(PFEM_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(PFEM_BUILD_BENCHMARKS AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/CMakeLists.txt)
  add_subdirectory(benchmarks)
endif()
