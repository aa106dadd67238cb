# One core library, libpfemFoam, built from one object library per area so that the
# heavy headers (CGAL in mesh/, VTK in io/, KINSOL and SuiteSparse in solve/) and their
# compile flags (CGAL's -frounding-math) stay inside the translation units that need them.
function(pfem_area name)
  cmake_parse_arguments(ARG "" "" "PRIVATE_LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/*.cpp)
  if(NOT sources)
    return()
  endif()
  add_library(pfem_${name} OBJECT ${sources})
  target_include_directories(pfem_${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(pfem_${name} PUBLIC Eigen3::Eigen PRIVATE ${ARG_PRIVATE_LIBS})
  set_target_properties(pfem_${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_link_libraries(pfemFoam PRIVATE pfem_${name})
  target_sources(pfemFoam PRIVATE $<TARGET_OBJECTS:pfem_${name}>)
endfunction()

add_library(pfemFoam STATIC)
target_include_directories(pfemFoam PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(pfemFoam PUBLIC Eigen3::Eigen Threads::Threads)
target_compile_definitions(pfemFoam PUBLIC PFEM_VERSION="${PROJECT_VERSION}")

pfem_area(core)
pfem_area(io PRIVATE_LIBS VTK::CommonCore VTK::CommonDataModel VTK::IOXML Boost::program_options)
target_compile_definitions(pfem_io PRIVATE PFEM_VERSION="${PROJECT_VERSION}")  # Arguments.cpp
pfem_area(geometry)
pfem_area(mesh PRIVATE_LIBS CGAL::CGAL)
pfem_area(materials)
pfem_area(fem)
pfem_area(solve PRIVATE_LIBS SUNDIALS::kinsol SUNDIALS::nvecserial SuiteSparse::SuiteSparse
          MUMPS::dmumps_seq)
pfem_area(post)
