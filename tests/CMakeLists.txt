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
# runs as root).
execute_process(COMMAND id -u OUTPUT_VARIABLE _user_id
                OUTPUT_STRIP_TRAILING_WHITESPACE)
if(_user_id STREQUAL "0")
  list(APPEND DEAL_II_MPIEXEC_PREFLAGS --allow-run-as-root)
endif()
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
