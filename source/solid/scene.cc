#include <surfin/solid/scene.h>

namespace surfin
{
  namespace solid
  {
    void
    declare_scene_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("scene");
      prm.declare_entry("type",
                        "rectangle block",
                        dealii::Patterns::Selection(
                          "rectangle block|Cook's membrane|contact blocks|"
                          "cylinder on block|asperity pair"),
                        "rectangle block: the rubber blocks of 4.1.3 "
                        "(subsections 'geometry', 'boundary conditions'); "
                        "Cook's membrane: section 4.5.1 (subsection "
                        "\"Cook's membrane\"); contact blocks: two "
                        "stacked blocks in contact (subsection \"contact "
                        "blocks\"); cylinder on block: a half cylinder "
                        "pressed onto a block (subsection \"cylinder on "
                        "block\"); asperity pair: two periodic surfaces "
                        "with one asperity each, sheared off against each "
                        "other (subsection \"asperity pair\").");
      prm.leave_subsection();
      RectangleBlock::declare_parameters(prm);
      CooksMembrane::declare_parameters(prm);
      ContactBlocks::declare_parameters(prm);
      CylinderOnBlock::declare_parameters(prm);
      AsperityPair::declare_parameters(prm);
    }


    std::unique_ptr<Scene>
    create_scene(dealii::ParameterHandler &prm)
    {
      std::unique_ptr<Scene> scene;
      prm.enter_subsection("scene");
      if (prm.get("type") == "Cook's membrane")
        scene = std::make_unique<CooksMembrane>();
      else if (prm.get("type") == "contact blocks")
        scene = std::make_unique<ContactBlocks>();
      else if (prm.get("type") == "cylinder on block")
        scene = std::make_unique<CylinderOnBlock>();
      else if (prm.get("type") == "asperity pair")
        scene = std::make_unique<AsperityPair>();
      else
        scene = std::make_unique<RectangleBlock>();
      prm.leave_subsection();
      scene->parse_parameters(prm);
      return scene;
    }
  } // namespace solid
} // namespace surfin
