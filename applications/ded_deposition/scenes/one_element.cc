#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_scene.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace deposition
  {
    /**
     * The one-element example of figure 5.2 (thesis 5.1.4): one TRI3
     * element of baseplate material (the part starts solid), corners
     * (0, 0), (width, 0), (0, height); the bottom edge slides on the ground
     * (u_y = 0), the left edge on a symmetry line (u_x = 0), so that the
     * molten element can spread under gravity. A constant volumetric heat
     * source acts until the heating end time; the hypotenuse loses heat by
     * convection and radiation. Figure 5.2a is not in the text; its size,
     * the initial temperature and the shape of the source curve are
     * reconstructed (doc/ded_deposition.md).
     */
    class OneElementScene : public DepositionScene
    {
    public:
      /// Declares subsection "one element".
      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm) override;

      void
      create_points(remeshing::PointCloud &cloud) const override;
      FieldCondition
      condition(const std::uint8_t tags) const override;
      materials::PartState
      part(const remeshing::ElementGroup group) const override;
      bool
      loses_heat(const std::uint8_t tags_a,
                 const std::uint8_t tags_b) const override;
      double
      external_heat_source(const double start, const double end) const override;
      bool
      has_connection_zone() const override
      {
        return false;
      }

    private:
      double width               = 1.0;
      double height              = 1.0;
      double initial_temperature = 1150.0;
      double heat_source         = 50.0;
      double heating_end_time    = 100.0;
    };


    namespace
    {
      /// Tags of the one-element scene's points.
      enum OneElementTag : std::uint8_t
      {
        ground = 1u << 1
      };
    } // namespace


    void
    OneElementScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("one element");
      prm.declare_entry("width",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Length of the element's bottom edge (mm), on the "
                        "ground.");
      prm.declare_entry("height",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Length of the element's left edge (mm), on the "
                        "symmetry line.");
      prm.declare_entry("initial temperature",
                        "1150",
                        dealii::Patterns::Double(),
                        "Initial temperature of the element (C); with the "
                        "default source the element peaks near 2000 C = "
                        "theta_mlt / 0.7, as in figure 5.2.");
      prm.declare_entry("heat source",
                        "50",
                        dealii::Patterns::Double(0.0),
                        "The volumetric heat source r_ext (W/mm^3) while "
                        "heating (figure 5.2: max(r_ext) = 50 W/mm^3).");
      prm.declare_entry("heating end time",
                        "100",
                        dealii::Patterns::Double(0.0),
                        "The source acts on 0 <= t < this time (ms); "
                        "figure 5.2 heats until t = 100 ms.");
      prm.leave_subsection();
    }


    void
    OneElementScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "scene/one element", [&]() {
        width               = get_positive_double(prm, "width");
        height              = get_positive_double(prm, "height");
        initial_temperature = prm.get_double("initial temperature");
        heat_source         = prm.get_double("heat source");
        heating_end_time    = prm.get_double("heating end time");
      });
    }


    void
    OneElementScene::create_points(remeshing::PointCloud &cloud) const
    {
      cloud.add_point({0.0, 0.0}, ground | symmetry);
      cloud.add_point({width, 0.0}, ground);
      cloud.add_point({0.0, height}, symmetry);
      // Baseplate material (and its heat loss coefficients).
      cloud.group.assign(cloud.size(), remeshing::plate_group);
      cloud.temperature.assign(cloud.size(), initial_temperature);
    }


    FieldCondition
    OneElementScene::condition(const std::uint8_t tags) const
    {
      FieldCondition condition;
      condition.fixed[0] = tags & symmetry;
      condition.fixed[1] = tags & ground;
      return condition;
    }


    materials::PartState
    OneElementScene::part(const remeshing::ElementGroup) const
    {
      return {materials::PartState::InitialPhase::solid, initial_temperature};
    }


    bool
    OneElementScene::loses_heat(const std::uint8_t tags_a,
                                const std::uint8_t tags_b) const
    {
      // The hypotenuse: not both ends on the ground or on the symmetry line.
      return !(tags_a & tags_b & (ground | symmetry));
    }


    double
    OneElementScene::external_heat_source(const double start,
                                          const double end) const
    {
      const double heated = std::clamp(heating_end_time, start, end) - start;
      return heat_source * heated / (end - start);
    }


    namespace
    {
      const SceneRegistration<OneElementScene>
        registration("one element",
                     "the one-element example of figure 5.2 (subsection "
                     "\"scene/one element\").");
    } // namespace
  }   // namespace deposition
} // namespace surfin
