#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_scene.h>

namespace surfin
{
  namespace deposition
  {
    base::ComponentRegistry<DepositionScene> &
    scene_registry()
    {
      static base::ComponentRegistry<DepositionScene> registry;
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
        "the scene library of applications/ded_deposition/scenes");
      registry.declare_parameters(prm);
      prm.leave_subsection();
    }


    std::unique_ptr<DepositionScene>
    create_scene(dealii::ParameterHandler &prm)
    {
      std::unique_ptr<DepositionScene> scene;
      in_subsection(prm, "scene", [&]() {
        scene = scene_registry().create(prm.get("type"));
      });
      scene->parse_parameters(prm);
      return scene;
    }
  } // namespace deposition
} // namespace surfin
