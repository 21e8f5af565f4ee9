add_executable(wear_runover main.cc)
deal_ii_setup_target(wear_runover)
target_link_libraries(wear_runover surfin)
set_target_properties(wear_runover PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
