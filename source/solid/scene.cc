#include <surfin/solid/scene.h>

namespace surfin
{
  namespace solid
  {
    base::ComponentRegistry<Scene> &
    scene_registry()
    {
      static base::ComponentRegistry<Scene> registry;
      return registry;
    }


    void
    declare_scene_parameters(dealii::ParameterHandler &prm)
    {
      const auto &registry = scene_registry();
      prm.enter_subsection("scene");
      registry.declare_choice(
        prm,
        "type",
        "The scene.",
        "the scene library of applications/asperity_shearing/scenes");
      prm.leave_subsection();
      registry.declare_parameters(prm);
    }


    std::unique_ptr<Scene>
    create_scene(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("scene");
      auto scene = scene_registry().create(prm.get("type"));
      prm.leave_subsection();
      scene->parse_parameters(prm);
      return scene;
    }
  } // namespace solid
} // namespace surfin
