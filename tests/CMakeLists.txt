# Tests in deal.II's harness: every <name>.output with a <name>.cc (unit test) or <name>.prm
# (application test) is picked up. Outputs are compared with numdiff.
set(TEST_LIBRARIES surfin)
set(TEST_TIME_LIMIT 600)
foreach(_module ${SURFIN_MODULES})
  add_subdirectory(${_module})
endforeach()
if(TARGET asperity_shearing)
  add_subdirectory(applications/asperity_shearing)
endif()
if(TARGET wear_runover)
  add_subdirectory(applications/wear_runover)
endif()
