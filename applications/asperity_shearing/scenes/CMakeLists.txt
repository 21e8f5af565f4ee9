# The scenes of asperity_shearing, one file each; each registers itself by name
# (scene/type). An object library, so that the registrations of every scene
# reach each program that links it: the application and the tests.
file(GLOB _scene_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
add_library(asperity_shearing_scenes OBJECT ${_scene_sources})
deal_ii_setup_target(asperity_shearing_scenes)
target_link_libraries(asperity_shearing_scenes surfin)
