#include <surfin/base/input_error.h>
#include <surfin/deposition/deposition_scene.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace deposition
  {
    /**
     * A viscous gravity current (Huppert 1982): a rectangle of isothermal
     * melt, [0, half width] x [0, height] with the symmetry line x = 0,
     * spreads under gravity over a rigid floor with no slip. The floor is
     * two rows of fixed points (plate group) under the whole run-out; the
     * melt's lowest row of points is one seed above it, so that the
     * connection zone (stream material) fills the bottom layer of the
     * rectangle from the start. Nothing loses heat and floor and melt start
     * at the same temperature, above the melt range: the temperature cannot
     * matter. An independent check of the deposition solver's flow (the
     * front x_N(t) = 1.411 (g q^3 t / (3 nu))^(1/5) of the similarity
     * solution).
     */
    class GravityCurrentScene : public DepositionScene
    {
    public:
      /// Declares subsection "gravity current".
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
      loses_heat(const std::uint8_t, const std::uint8_t) const override
      {
        return false;
      }
      double
      external_heat_source(const double, const double) const override
      {
        return 0.0;
      }
      bool
      has_connection_zone() const override
      {
        return true;
      }

    private:
      double half_width   = 1.0;
      double height       = 0.5;
      double seed         = 0.05;
      double floor_length = 4.0;
      double temperature  = 1800.0;
    };


    namespace
    {
      /// Tag of the gravity current's floor points.
      constexpr std::uint8_t floor_tag = 1u << 1;

      /// The number of seeds in @p length; an InputError naming
      /// @p parameter unless it is a whole number.
      unsigned int
      whole_seeds(const double length, const double seed, const char *name)
      {
        const double n = length / seed;
        require_parameter(std::abs(n - std::round(n)) < 1e-9 * n && n >= 1.0,
                          name,
                          "= " + dealii::Patterns::Tools::to_string(length) +
                            " must be a whole multiple of the seed " +
                            dealii::Patterns::Tools::to_string(seed));
        return static_cast<unsigned int>(std::round(n));
      }
    } // namespace


    void
    GravityCurrentScene::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("gravity current");
      prm.declare_entry("half width",
                        "1.0",
                        dealii::Patterns::Double(),
                        "Initial half width of the melt rectangle (mm), "
                        "right of the symmetry line; a multiple of the seed.");
      prm.declare_entry("height",
                        "0.5",
                        dealii::Patterns::Double(),
                        "Initial height of the melt rectangle (mm), "
                        "including the connection layer; a multiple of the "
                        "seed.");
      prm.declare_entry("seed",
                        "0.05",
                        dealii::Patterns::Double(),
                        "Point spacing of melt and floor (mm); also set "
                        "'remeshing/connection zone/gap height' to it.");
      prm.declare_entry("floor length",
                        "4.0",
                        dealii::Patterns::Double(),
                        "Length of the rigid floor (mm), beyond the front's "
                        "run-out; a multiple of the seed.");
      prm.declare_entry("temperature",
                        "1800",
                        dealii::Patterns::Double(),
                        "Temperature of melt and floor (C), above the melt "
                        "range, so that the melt fraction is 1.");
      prm.leave_subsection();
    }


    void
    GravityCurrentScene::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "scene/gravity current", [&]() {
        seed                   = get_positive_double(prm, "seed");
        half_width             = get_positive_double(prm, "half width");
        height                 = get_positive_double(prm, "height");
        floor_length           = get_positive_double(prm, "floor length");
        temperature            = prm.get_double("temperature");
        const unsigned int n_x = whole_seeds(half_width, seed, "half width");
        require_parameter(whole_seeds(height, seed, "height") >= 2,
                          "height",
                          "must be at least two seeds");
        require_parameter(whole_seeds(floor_length, seed, "floor length") > n_x,
                          "floor length",
                          "must exceed the half width");
      });
    }


    void
    GravityCurrentScene::create_points(remeshing::PointCloud &cloud) const
    {
      const unsigned int n_floor = whole_seeds(floor_length, seed, "");
      const unsigned int n_x     = whole_seeds(half_width, seed, "");
      const unsigned int n_y     = whole_seeds(height, seed, "");
      for (const double y : {-seed, 0.0})
        for (unsigned int i = 0; i <= n_floor; ++i)
          cloud.add_point({i * seed, y}, floor_tag | (i == 0 ? symmetry : 0));
      cloud.group.assign(cloud.size(), remeshing::plate_group);
      for (unsigned int j = 1; j <= n_y; ++j)
        for (unsigned int i = 0; i <= n_x; ++i)
          {
            cloud.add_point({i * seed, j * seed}, i == 0 ? symmetry : 0);
            cloud.group.back() = remeshing::stream_group;
          }
      cloud.temperature.assign(cloud.size(), temperature);
    }


    FieldCondition
    GravityCurrentScene::condition(const std::uint8_t tags) const
    {
      FieldCondition condition;
      if (tags & floor_tag)
        {
          condition.fixed       = {{true, true, true}};
          condition.temperature = temperature;
        }
      condition.fixed[0] = condition.fixed[0] || (tags & symmetry);
      return condition;
    }


    materials::PartState
    GravityCurrentScene::part(const remeshing::ElementGroup) const
    {
      // The floor is fixed: its material does not matter; melt like the
      // rest, so that nothing transforms.
      return {materials::PartState::InitialPhase::melt, temperature};
    }


    namespace
    {
      const SceneRegistration<GravityCurrentScene>
        registration("gravity current",
                     "a viscous gravity current on a rigid floor, a check of "
                     "the flow against Huppert's similarity solution "
                     "(subsection \"scene/gravity current\").");
    } // namespace
  }   // namespace deposition
} // namespace surfin
