# The scenes of ded_deposition, one file each; each registers itself by name
# (scene/type). An object library, so that the registrations of every scene
# reach each program that links it: the application and the tests.
file(GLOB _scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(ded_deposition_scenes OBJECT ${_scene_sources})
deal_ii_setup_target(ded_deposition_scenes)
target_link_libraries(ded_deposition_scenes surfin)
