# surfin: SURFace INteractions, deal.II applications for wear, material separation and deposition.
cmake_minimum_required(VERSION 3.13.4)

find_package(deal.II 9.4 REQUIRED HINTS ${DEAL_II_DIR} $ENV{DEAL_II_DIR})
if(NOT DEAL_II_WITH_CGAL)
  message(FATAL_ERROR "surfin needs deal.II configured with CGAL (the 2d remeshing layer uses it).")
endif()
deal_ii_initialize_cached_variables()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

project(surfin CXX)

find_package(CGAL REQUIRED)

# The library: the modules under source/ are compiled into one shared library.
# A developer working on a few modules can build just those (and their tests),
# e.g. -DSURFIN_MODULES="base;remeshing"; the applications need all of them.
set(SURFIN_ALL_MODULES base materials thermal remeshing transfer contact solid wear deposition)
set(SURFIN_MODULES "" CACHE STRING "Library modules to build (empty: all)")
if("${SURFIN_MODULES}" STREQUAL "")
  set(SURFIN_MODULES ${SURFIN_ALL_MODULES})
endif()
set(SURFIN_SOURCES)
foreach(_module ${SURFIN_MODULES})
  file(GLOB _module_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/source/${_module}/*.cc)
  list(APPEND SURFIN_SOURCES ${_module_sources})
endforeach()
add_library(surfin SHARED ${SURFIN_SOURCES})
target_include_directories(surfin PUBLIC ${CMAKE_SOURCE_DIR}/include)
deal_ii_setup_target(surfin)
target_link_libraries(surfin CGAL::CGAL)
# KLU (SuiteSparse, which deal.II's UMFPACK comes with) for RefactoringLU.
find_path(KLU_INCLUDE_DIR klu.h PATH_SUFFIXES suitesparse REQUIRED)
find_library(KLU_LIBRARY klu REQUIRED)
target_include_directories(surfin PRIVATE ${KLU_INCLUDE_DIR})
target_link_libraries(surfin ${KLU_LIBRARY})

# The scenes of the PFEM applications live in their application folders; the
# tests of the solver modules run them too, so they are built with their
# module.
if("solid" IN_LIST SURFIN_MODULES)
  add_subdirectory(applications/asperity_shearing/scenes)
endif()
if("deposition" IN_LIST SURFIN_MODULES)
  add_subdirectory(applications/ded_deposition/scenes)
endif()
if("${SURFIN_MODULES}" STREQUAL "${SURFIN_ALL_MODULES}")
  add_subdirectory(applications)
endif()

enable_testing()
add_subdirectory(tests)
