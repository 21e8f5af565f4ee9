# Tests in deal.II's harness: every <name>.output with a <name>.cc (unit test) or <name>.prm
# (application test) is picked up. Outputs are compared with numdiff.
set(TEST_LIBRARIES surfin)
# The applications' scenes, which the solver tests run by name.
foreach(_scenes asperity_shearing_scenes ded_deposition_scenes)
  if(TARGET ${_scenes})
    list(APPEND TEST_LIBRARIES ${_scenes})
  endif()
endforeach()
set(TEST_TIME_LIMIT 600)
# The .mpirun=N tests: Open MPI starts processes as root only when told (CI
# runs as root), and more processes than cores (three on a 2-core machine)
# only when told too.
execute_process(COMMAND id -u OUTPUT_VARIABLE _user_id
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_user_id STREQUAL "0")
  list(APPEND DEAL_II_MPIEXEC_PREFLAGS --allow-run-as-root)
endif()
list(APPEND DEAL_II_MPIEXEC_PREFLAGS --oversubscribe)
# Every unit test of a directory parses the same deal.II and surfin headers,
# which is most of its compile time (8 of 11 s for a solver test), and ctest
# compiles each test program as part of running it. The directory's common
# headers are therefore precompiled once, with the library (so that no two
# tests running in parallel build them), and every test target reuses them.
function(surfin_pickup_tests)
  deal_ii_pickup_tests()
  if(NOT ARGN)
    return()
  endif()
  get_filename_component(_category ${CMAKE_CURRENT_SOURCE_DIR} NAME)
  set(_headers_target ${_category}.precompiled_headers)
  set(_source ${CMAKE_CURRENT_BINARY_DIR}/precompiled_headers.cc)
  # Written only when its content changes, so that make does not compile it
  # again after every cmake run.
  file(CONFIGURE OUTPUT ${_source} CONTENT "")
  add_library(${_headers_target} OBJECT ${_source})
  deal_ii_setup_target(${_headers_target} RELEASE)
  target_link_libraries(${_headers_target} ${TEST_LIBRARIES})
  # The same definitions as deal_ii_pickup_tests gives each test target, so
  # that the compiler accepts the precompiled headers.
  set_property(TARGET ${_headers_target} APPEND PROPERTY COMPILE_DEFINITIONS
    SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    TESTING_ENVIRONMENT=${TESTING_ENVIRONMENT})
  target_precompile_headers(${_headers_target} PRIVATE ${ARGN})
  get_property(_targets DIRECTORY PROPERTY BUILDSYSTEM_TARGETS)
  foreach(_target ${_targets})
    if(_target MATCHES "^${_category}\\..*\\.release$")
      target_precompile_headers(${_target} REUSE_FROM ${_headers_target})
      # The harness' empty guard file would only spend time loading them.
      get_target_property(_short_name ${_target} OUTPUT_NAME)
      set_source_files_properties(
        ${CMAKE_CURRENT_BINARY_DIR}/${_short_name}/interrupt_guard.cc
        PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
    endif()
  endforeach()
endfunction()

foreach(_module ${SURFIN_MODULES})
  add_subdirectory(${_module})
endforeach()
if(TARGET asperity_shearing)
  add_subdirectory(applications/asperity_shearing)
endif()
if(TARGET wear_runover)
  add_subdirectory(applications/wear_runover)
endif()
if(TARGET ded_deposition)
  add_subdirectory(applications/ded_deposition)
endif()
