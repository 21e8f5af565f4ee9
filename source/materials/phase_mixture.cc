#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/base/input_error.h>
#include <surfin/materials/phase_mixture.h>

#include <Sacado.hpp>

#include <array>
#include <cmath>
#include <stdexcept>

namespace surfin
{
  namespace materials
  {
    namespace
    {
      // Small 3x3 algebra on any number type: deal.II's tensors multiply
      // only Sacado's dynamic Fad numbers, the law uses the static ones.
      template <typename Number>
      using Matrix = std::array<std::array<Number, 3>, 3>;

      template <typename Number>
      Matrix<Number>
      zero_matrix()
      {
        Matrix<Number> A;
        for (auto &row : A)
          for (auto &a : row)
            a = 0.0;
        return A;
      }

      template <typename Number>
      Number
      determinant(const Matrix<Number> &A)
      {
        return A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) -
               A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
               A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
      }

      template <typename Number>
      Matrix<Number>
      inverse(const Matrix<Number> &A)
      {
        const Number   det = determinant(A);
        Matrix<Number> B;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            {
              // Cofactor of A_ji over det A.
              const unsigned int r0 = (j + 1) % 3, r1 = (j + 2) % 3;
              const unsigned int c0 = (i + 1) % 3, c1 = (i + 2) % 3;
              B[i][j] = (A[r0][c0] * A[r1][c1] - A[r0][c1] * A[r1][c0]) / det;
            }
        return B;
      }

      /// A^T B.
      template <typename Number>
      Matrix<Number>
      transpose_times(const Matrix<Number> &A, const Matrix<Number> &B)
      {
        Matrix<Number> C = zero_matrix<Number>();
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            for (unsigned int k = 0; k < 3; ++k)
              C[i][j] += A[k][i] * B[k][j];
        return C;
      }

      template <typename Number>
      Matrix<Number>
      times(const Matrix<Number> &A, const Matrix<Number> &B)
      {
        Matrix<Number> C = zero_matrix<Number>();
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            for (unsigned int k = 0; k < 3; ++k)
              C[i][j] += A[i][k] * B[k][j];
        return C;
      }

      template <typename Number>
      Number
      contract(const Matrix<Number> &A, const Matrix<Number> &B)
      {
        Number s = 0.0;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            s += A[i][j] * B[i][j];
        return s;
      }

      // The unknowns of the viscous local problem: the six components of
      // the symmetric C_v and mu = dt Lambda_v.
      constexpr unsigned int n_local = 7;
      constexpr unsigned int pair[6][2] =
        {{0, 0}, {1, 1}, {2, 2}, {0, 1}, {0, 2}, {1, 2}};

      template <typename Number>
      Matrix<Number>
      symmetric_from(const std::array<Number, n_local> &x)
      {
        Matrix<Number> C;
        for (unsigned int k = 0; k < 6; ++k)
          {
            C[pair[k][0]][pair[k][1]] = x[k];
            C[pair[k][1]][pair[k][0]] = x[k];
          }
        return C;
      }

      /**
       * The implicit Euler residual (5.28)-(5.30) of the viscous flow,
       * written out for the energy (5.18):
       *   C_v - C_v,n - a [C_iso - 1/3 (C_iso : C_v^-1) C_v]
       *     - mu det(C_v) C_v^-1 = 0,    det(C_v) - 1 = 0,
       * with a = dt G_mel / (2 eta_v) (C_v . M_v^dev,t of (5.27) is
       * G/2 [C_iso - 1/3 (C_iso : C_v^-1) C_v]) and mu = dt Lambda_v.
       */
      template <typename Number>
      std::array<Number, n_local>
      viscous_residual(const Matrix<Number>                &C_iso,
                       const std::array<Number, n_local>   &x,
                       const dealii::SymmetricTensor<2, 3> &C_v_old,
                       const double                         a)
      {
        const Matrix<Number>        C_v     = symmetric_from(x);
        const Matrix<Number>        C_v_inv = inverse(C_v);
        const Number                det     = determinant(C_v);
        const Number                trace   = contract(C_iso, C_v_inv);
        std::array<Number, n_local> r;
        for (unsigned int k = 0; k < 6; ++k)
          {
            const unsigned int i = pair[k][0], j = pair[k][1];
            r[k] = C_v[i][j] - C_v_old[i][j] -
                   a * (C_iso[i][j] - trace / 3.0 * C_v[i][j]) -
                   x[6] * det * C_v_inv[i][j];
          }
        r[6] = det - 1.0;
        return r;
      }

      /// P of one phase, (5.20): G J^-2/3 [F C_v^-1 - 1/3 (C : C_v^-1)
      /// F^-T] + K/2 (J_e^2 - 1) F^-T.
      template <typename Number>
      Matrix<Number>
      phase_stress(const Matrix<Number> &F,
                   const Matrix<Number> &F_inv,
                   const Matrix<Number> &C,
                   const Number         &J,
                   const Matrix<Number> &C_v_inv,
                   const Number         &G,
                   const Number         &K,
                   const Number         &J_e)
      {
        using std::pow;
        const Number         iso   = G * pow(J, -2.0 / 3.0);
        const Number         trace = contract(C, C_v_inv);
        const Matrix<Number> FC    = times(F, C_v_inv);
        Matrix<Number>       P;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            P[i][j] = iso * (FC[i][j] - trace / 3.0 * F_inv[j][i]) +
                      0.5 * K * (J_e * J_e - 1.0) * F_inv[j][i];
        return P;
      }

      /// psi^mec of one phase, (5.18) and (5.31).
      template <typename Number>
      Number
      phase_energy(const Matrix<Number> &C_iso,
                   const Matrix<Number> &C_v_inv,
                   const Number         &G,
                   const Number         &K,
                   const Number         &J_e)
      {
        using std::log;
        return 0.5 * G * (contract(C_iso, C_v_inv) - 3.0) +
               0.25 * K * ((J_e * J_e - 1.0) - 2.0 * log(J_e));
      }

      /// rho_0 of @p part: that of the phase it starts in.
      double
      part_density(const PhaseMixtureParameters &p, const PartState &part)
      {
        return part.initial_phase == PartState::InitialPhase::solid
                 ? p.solid.density
                 : p.melt.density;
      }

      /// The volume ratios at which the phases are free of volumetric
      /// stress, line 13: transformation stretch (5.15) in the phase the
      /// part does not start in, thermal expansion (5.17) of the solid from
      /// the part's reference temperature.
      template <typename Number>
      struct StressFreeVolumes
      {
        Number solid;
        double melt;
      };

      template <typename Number>
      StressFreeVolumes<Number>
      stress_free_volumes(const PhaseMixtureParameters &p,
                          const Number                 &theta,
                          const PartState              &part)
      {
        using std::exp;
        const bool starts_solid =
          part.initial_phase == PartState::InitialPhase::solid;
        const double theta_ref_sol = starts_solid
                                       ? part.initial_temperature
                                       : p.melt_temperature - p.melt_range;
        return {exp(p.solid.thermal_expansion * (theta - theta_ref_sol)) *
                  (starts_solid ? 1.0 : 1.0 / p.transformation_stretch),
                starts_solid ? p.transformation_stretch : 1.0};
      }

      /// E_sol(theta) of (5.51) in differentiated numbers, held at its value
      /// at the melt temperature above it (PhaseMixture::solid_young_modulus).
      template <typename Number>
      Number
      solid_young_modulus_of(const PhaseMixtureParameters &p,
                             const Number                 &theta)
      {
        const auto &solid = p.solid;
        return theta.val() < p.melt_temperature
                 ? Number(solid.young_modulus +
                          solid.young_modulus_slope *
                            (theta - solid.young_modulus_reference_temperature))
                 : Number(solid.young_modulus +
                          solid.young_modulus_slope *
                            (p.melt_temperature -
                             solid.young_modulus_reference_temperature));
      }

      /// The temperature-only part of the law: melt fraction (5.10) and its
      /// rate, the part's density and volume fractions (Algorithm 3, lines
      /// 4-11 and 27), heat capacity (5.42 without chi), conductivity
      /// (5.44), and the caloric part of the heat source D - theta dD/dtheta
      /// of (5.37)-(5.38): with the energies (5.33)-(5.34) it is
      /// rho_0 [-(c_mel - c_sol) theta_abs - L_sol / rho_sol] d zeta / dt.
      /// With the difference quotient the bracket is taken at theta_n, so
      /// that c_0(theta) (theta - theta_n) - r dt is exactly the change of
      /// the internal energy PhaseMixture::internal_energy() over the step
      /// (the discrete energy balance holds to round-off).
      template <typename Number>
      struct CaloricPart
      {
        Number zeta_mel, zeta_rate, xi_sol, xi_mel, heat_capacity,
          heat_conductivity, heat_source;
        double density;
      };

      template <typename Number>
      CaloricPart<Number>
      caloric_part(const PhaseMixtureParameters &p,
                   const Number                 &theta,
                   const double                  old_temperature,
                   const double                  time_step,
                   const PartState              &part)
      {
        using std::tanh;
        const auto  &melt  = p.melt;
        const auto  &solid = p.solid;
        const double range = p.melt_range;
        // Number, not auto: Sacado's expression templates must not outlive
        // the temporaries they refer to.
        const auto zeta = [&](const Number &t) -> Number {
          return 0.5 * (tanh(2.0 / range * (t - p.melt_temperature)) + 1.0);
        };
        CaloricPart<Number> c;
        c.zeta_mel = zeta(theta);
        if (p.transformation_rate ==
            PhaseMixtureParameters::TransformationRate::tangent)
          {
            const Number t = tanh(2.0 / range * (theta - p.melt_temperature));
            c.zeta_rate =
              (1.0 - t * t) / range * (theta - old_temperature) / time_step;
          }
        else
          c.zeta_rate =
            (c.zeta_mel - zeta(Number(old_temperature))) / time_step;
        c.density = part_density(p, part);
        c.xi_mel  = c.zeta_mel * c.density / melt.density;
        c.xi_sol  = (1.0 - c.zeta_mel) * c.density / solid.density;
        c.heat_capacity =
          c.xi_sol * solid.density * solid.specific_heat_capacity +
          c.xi_mel * melt.density * melt.specific_heat_capacity;
        c.heat_conductivity = c.xi_sol * solid.heat_conductivity +
                              c.xi_mel * melt.heat_conductivity;
        const Number energy_temperature =
          p.transformation_rate ==
              PhaseMixtureParameters::TransformationRate::tangent
            ? theta
            : Number(old_temperature);
        c.heat_source =
          c.density *
          (-(melt.specific_heat_capacity - solid.specific_heat_capacity) *
             (energy_temperature - p.absolute_zero) -
           solid.specific_latent_heat) *
          c.zeta_rate;
        return c;
      }

      /// The values and theta-derivatives (derivative direction
      /// @p theta_direction) of @p c, with the heat source @p heat_source.
      template <typename Number>
      CaloricResponse
      caloric_values(const CaloricPart<Number> &c,
                     const Number              &heat_source,
                     const unsigned int         theta_direction)
      {
        CaloricResponse r;
        r.melt_fraction            = c.zeta_mel.val();
        r.heat_capacity            = c.heat_capacity.val();
        r.heat_capacity_derivative = c.heat_capacity.dx(theta_direction);
        r.heat_conductivity        = c.heat_conductivity.val();
        r.heat_conductivity_derivative =
          c.heat_conductivity.dx(theta_direction);
        r.heat_source            = heat_source.val();
        r.heat_source_derivative = heat_source.dx(theta_direction);
        return r;
      }
    } // namespace


    void
    PhaseMixtureParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry("melt temperature",
                        "1400",
                        dealii::Patterns::Double(),
                        "theta^mlt of the melt fraction (5.10) (C).");
      prm.declare_entry("melt range",
                        "50",
                        dealii::Patterns::Double(),
                        "Temperature range factor Delta theta of (5.10) (K): "
                        "the melt fraction rises from 0.12 to 0.88 between "
                        "theta^mlt -/+ Delta theta / 2.");
      prm.declare_entry("transformation stretch",
                        "1.058",
                        dealii::Patterns::Double(),
                        "Volume ratio of melt and solid at the liquidus and "
                        "solidus temperatures, rho_0sld / rho_0lqd of (5.15) "
                        "(Table 5.2). Melting solid expands by it, "
                        "solidifying melt shrinks by its inverse.");
      prm.declare_entry("absolute zero",
                        "-273.15",
                        dealii::Patterns::Double(),
                        "Absolute zero in the temperature unit of the run: "
                        "the caloric energies (5.33)-(5.34) and radiation "
                        "take the absolute temperature.");
      prm.declare_entry(
        "transformation rate",
        "difference quotient",
        dealii::Patterns::Selection("difference quotient|tangent"),
        "Time discretisation of the melt rate in the latent-heat source: "
        "'tangent' is Algorithm 3, line 10 (d zeta / d theta (theta - "
        "theta_n) / dt), which loses latent heat where a step jumps across "
        "the melt range; 'difference quotient' (zeta(theta) - "
        "zeta(theta_n)) / dt releases it exactly, with the phases' energy "
        "difference at theta_n, so that every step changes the internal "
        "energy by exactly the heat put in.");
      prm.enter_subsection("melt");
      {
        prm.declare_entry("density",
                          "6.8e-3",
                          dealii::Patterns::Double(),
                          "rho_0mel (g/mm^3).");
        prm.declare_entry("Young's modulus",
                          "2e3",
                          dealii::Patterns::Double(),
                          "E_mel (MPa), assumed in the thesis.");
        prm.declare_entry("Poisson ratio",
                          "0.26",
                          dealii::Patterns::Double(),
                          "nu_mel.");
        prm.declare_entry("viscosity",
                          "800e-6",
                          dealii::Patterns::Double(),
                          "eta_v of (5.25) (MPa ms); the thesis raised the "
                          "estimate by a factor 100. With M_v of (5.27) the "
                          "flow (5.26) relaxes the melt's shear stress with "
                          "the time 2 eta_v / G_mel.");
        prm.declare_entry("specific heat capacity",
                          "830",
                          dealii::Patterns::Double(),
                          "c_0mel / rho_0mel (mJ/(g K)).");
        prm.declare_entry("heat conductivity",
                          "30.5e-3",
                          dealii::Patterns::Double(),
                          "k_0mel (W/(mm K)).");
      }
      prm.leave_subsection();
      prm.enter_subsection("solid");
      {
        prm.declare_entry("density",
                          "7.8e-3",
                          dealii::Patterns::Double(),
                          "rho_0sol (g/mm^3).");
        prm.declare_entry("Young's modulus",
                          "195e3",
                          dealii::Patterns::Double(),
                          "E_0 of E_sol(theta) = E_0 + slope (theta - "
                          "theta_E), (5.51) (MPa).");
        prm.declare_entry("Young's modulus slope",
                          "-81.66",
                          dealii::Patterns::Double(),
                          "Slope of E_sol(theta) (MPa/K); held at its "
                          "value at the melt temperature above it.");
        prm.declare_entry("Young's modulus reference temperature",
                          "24",
                          dealii::Patterns::Double(),
                          "theta_E of E_sol(theta) (C).");
        prm.declare_entry("Poisson ratio",
                          "0.26",
                          dealii::Patterns::Double(),
                          "nu_sol.");
        prm.declare_entry("thermal expansion",
                          "1.4e-5",
                          dealii::Patterns::Double(),
                          "alpha_sol^thm of (5.17) (1/K); the melt has "
                          "none (Algorithm 3, line 13).");
        prm.declare_entry("specific heat capacity",
                          "750",
                          dealii::Patterns::Double(),
                          "c_0sol / rho_0sol (mJ/(g K)).");
        prm.declare_entry("specific latent heat",
                          "260e3",
                          dealii::Patterns::Double(),
                          "L_sol / rho_0sol of (5.34) (mJ/g).");
        prm.declare_entry("heat conductivity",
                          "23.4e-3",
                          dealii::Patterns::Double(),
                          "k_0sol (W/(mm K)).");
      }
      prm.leave_subsection();
    }


    void
    PhaseMixtureParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      melt_temperature = prm.get_double("melt temperature");
      melt_range       = get_positive_double(prm, "melt range");
      absolute_zero    = prm.get_double("absolute zero");
      transformation_stretch =
        get_positive_double(prm, "transformation stretch");
      transformation_rate      = prm.get("transformation rate") == "tangent"
                                   ? TransformationRate::tangent
                                   : TransformationRate::difference_quotient;
      const auto poisson_ratio = [&](const std::string &name) {
        const double nu = prm.get_double(name);
        require_parameter(nu > -1.0 && nu < 0.5,
                          name,
                          "must lie in (-1, 0.5) (is " + prm.get(name) + ")");
        return nu;
      };
      in_subsection(prm, "melt", [&]() {
        melt.density       = get_positive_double(prm, "density");
        melt.young_modulus = get_positive_double(prm, "Young's modulus");
        melt.poisson_ratio = poisson_ratio("Poisson ratio");
        melt.viscosity     = get_positive_double(prm, "viscosity");
        melt.specific_heat_capacity =
          get_positive_double(prm, "specific heat capacity");
        melt.heat_conductivity = get_positive_double(prm, "heat conductivity");
      });
      in_subsection(prm, "solid", [&]() {
        solid.density             = get_positive_double(prm, "density");
        solid.young_modulus       = get_positive_double(prm, "Young's modulus");
        solid.young_modulus_slope = prm.get_double("Young's modulus slope");
        solid.young_modulus_reference_temperature =
          prm.get_double("Young's modulus reference temperature");
        solid.poisson_ratio     = poisson_ratio("Poisson ratio");
        solid.thermal_expansion = prm.get_double("thermal expansion");
        solid.specific_heat_capacity =
          get_positive_double(prm, "specific heat capacity");
        solid.specific_latent_heat = prm.get_double("specific latent heat");
        solid.heat_conductivity = get_positive_double(prm, "heat conductivity");
        require_parameter(
          solid.young_modulus +
              solid.young_modulus_slope *
                (melt_temperature - solid.young_modulus_reference_temperature) >
            0.0,
          "Young's modulus slope",
          "makes E_sol(theta) non-positive below the melt temperature");
      });
    }


    PhaseMixture::PhaseMixture(const PhaseMixtureParameters &parameters)
        : coefficients(parameters)
    {
    }


    double
    PhaseMixture::melt_fraction(const double theta) const
    {
      return 0.5 * (std::tanh(2.0 / coefficients.melt_range *
                              (theta - coefficients.melt_temperature)) +
                    1.0);
    }


    double
    PhaseMixture::solid_young_modulus(const double theta) const
    {
      const auto &s = coefficients.solid;
      return s.young_modulus +
             s.young_modulus_slope *
               (std::min(theta, coefficients.melt_temperature) -
                s.young_modulus_reference_temperature);
    }


    StressFreeVolume
    PhaseMixture::stress_free_volume(const double     theta_in,
                                     const PartState &part) const
    {
      using AD = Sacado::Fad::SFad<double, 1>;
      using std::sqrt;
      const AD              theta(1, 0, theta_in);
      const CaloricPart<AD> c =
        caloric_part(coefficients, theta, theta_in, 1.0, part);
      // The volumetric Kirchhoff stress of the mixture at F = J^(1/3) I and
      // C_v = I is sum_i xi_i K_i / 2 ((J / J_i)^2 - 1), zero at this J.
      const AD w_sol = c.xi_sol * solid_young_modulus_of(coefficients, theta) /
                       (3.0 - 6.0 * coefficients.solid.poisson_ratio);
      const AD w_mel = c.xi_mel * coefficients.melt.young_modulus /
                       (3.0 - 6.0 * coefficients.melt.poisson_ratio);
      const StressFreeVolumes<AD> J =
        stress_free_volumes(coefficients, theta, part);
      const AD ratio = sqrt((w_sol + w_mel) / (w_sol / (J.solid * J.solid) +
                                               w_mel / (J.melt * J.melt)));
      return {ratio.val(), ratio.dx(0)};
    }


    double
    PhaseMixture::density(const PartState &part) const
    {
      return part_density(coefficients, part);
    }


    double
    PhaseMixture::internal_energy(const double     theta,
                                  const PartState &part) const
    {
      const auto  &melt  = coefficients.melt;
      const auto  &solid = coefficients.solid;
      const double zeta  = melt_fraction(theta);
      return density(part) * ((zeta * melt.specific_heat_capacity +
                               (1.0 - zeta) * solid.specific_heat_capacity) *
                                (theta - coefficients.absolute_zero) +
                              zeta * solid.specific_latent_heat);
    }


    CaloricResponse
    PhaseMixture::caloric_response(const double     theta_in,
                                   const double     old_temperature,
                                   const double     time_step,
                                   const PartState &part) const
    {
      using AD = Sacado::Fad::SFad<double, 1>;
      const AD              theta(1, 0, theta_in);
      const CaloricPart<AD> c =
        caloric_part(coefficients, theta, old_temperature, time_step, part);
      return caloric_values(c, c.heat_source, 0);
    }


    PhaseMixtureResponse
    PhaseMixture::evaluate(
      const dealii::Tensor<2, 3>          &F_in,
      const double                         theta_in,
      const double                         old_temperature,
      const dealii::SymmetricTensor<2, 3> &old_viscous_deformation,
      const double                         time_step,
      const PartState                     &part) const
    {
      // Derivative directions: the nine components of F (3 i + j), then
      // theta.
      using AD      = Sacado::Fad::SFad<double, 10>;
      using LocalAD = Sacado::Fad::SFad<double, n_local>;
      using std::exp;
      using std::log;
      using std::pow;
      using std::tanh;

      const auto &melt  = coefficients.melt;
      const auto &solid = coefficients.solid;

      Matrix<AD> F;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          F[i][j] = AD(10, 3 * i + j, F_in[i][j]);
      const AD theta(10, 9, theta_in);

      const AD         J     = determinant(F);
      const Matrix<AD> F_inv = inverse(F);
      const Matrix<AD> C     = transpose_times(F, F);
      Matrix<AD>       C_iso = C;
      const AD         scale = pow(J, -2.0 / 3.0);
      for (auto &row : C_iso)
        for (auto &c : row)
          c *= scale;

      // Phase evolution, part-related parameters, heat capacity,
      // conductivity and the caloric heat source.
      const CaloricPart<AD> caloric =
        caloric_part(coefficients, theta, old_temperature, time_step, part);
      const AD    &zeta_mel  = caloric.zeta_mel;
      const AD    &zeta_rate = caloric.zeta_rate;
      const double rho_0     = caloric.density;

      // Volumetric deformation, line 13.
      const StressFreeVolumes<AD> J_free =
        stress_free_volumes(coefficients, theta, part);
      const AD J_e_sol = J / J_free.solid;
      const AD J_e_mel = J / J_free.melt;

      // Viscous evolution in the melt, lines 14-22: Newton in doubles, then
      // one Newton step in AD numbers from the converged state, which
      // carries dC_v/d(F) = -(dr/dC_v)^-1 dr/dF.
      std::array<double, n_local> x;
      for (unsigned int k = 0; k < 6; ++k)
        x[k] = old_viscous_deformation[pair[k][0]][pair[k][1]];
      x[6]               = 0.0;
      Matrix<AD> C_v_mel = symmetric_from(
        std::array<AD, n_local>{{x[0], x[1], x[2], x[3], x[4], x[5], x[6]}});
      const double a = time_step * melt.young_modulus /
                       (2.0 * (1.0 + melt.poisson_ratio)) /
                       (2.0 * melt.viscosity);
      if (zeta_mel.val() > 0.0 || zeta_rate.val() != 0.0)
        {
          Matrix<LocalAD> C_iso_local;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int j = 0; j < 3; ++j)
              C_iso_local[i][j] = C_iso[i][j].val();
          // Start from (C_v,n + a C_iso) / (1 + a) scaled to det 1: the
          // solution where C_v,n = C_iso, and the relaxed state C_iso of
          // the steps much longer than the relaxation time (a >> 1), where
          // Newton from C_v,n may not converge.
          {
            Matrix<double> guess;
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int j = 0; j < 3; ++j)
                guess[i][j] =
                  (old_viscous_deformation[i][j] + a * C_iso[i][j].val()) /
                  (1.0 + a);
            const double unimodular = std::cbrt(1.0 / determinant(guess));
            for (unsigned int k = 0; k < 6; ++k)
              x[k] = unimodular * guess[pair[k][0]][pair[k][1]];
          }
          dealii::FullMatrix<double> jacobian(n_local, n_local);
          bool                       converged = false;
          for (unsigned int iteration = 0; iteration < 30; ++iteration)
            {
              std::array<LocalAD, n_local> xl;
              for (unsigned int k = 0; k < n_local; ++k)
                xl[k] = LocalAD(n_local, k, x[k]);
              const auto r =
                viscous_residual(C_iso_local, xl, old_viscous_deformation, a);
              double norm = 0.0;
              for (unsigned int k = 0; k < n_local; ++k)
                {
                  norm += r[k].val() * r[k].val();
                  for (unsigned int l = 0; l < n_local; ++l)
                    jacobian(k, l) = r[k].dx(l);
                }
              jacobian.gauss_jordan();
              if (std::sqrt(norm) <= 1e-13 * (1.0 + a))
                {
                  converged = true;
                  break;
                }
              for (unsigned int k = 0; k < n_local; ++k)
                for (unsigned int l = 0; l < n_local; ++l)
                  x[k] -= jacobian(k, l) * r[l].val();
            }
          if (!converged)
            throw std::runtime_error(
              "phase mixture: the viscous local Newton iteration of the "
              "melt did not converge");
          // jacobian now holds the inverse at the converged state.
          std::array<AD, n_local> x_ad;
          for (unsigned int k = 0; k < n_local; ++k)
            x_ad[k] = x[k];
          const auto r =
            viscous_residual(C_iso, x_ad, old_viscous_deformation, a);
          for (unsigned int k = 0; k < n_local; ++k)
            {
              AD update = 0.0;
              for (unsigned int l = 0; l < n_local; ++l)
                update -= jacobian(k, l) * r[l];
              x_ad[k] = AD(x[k]);
              for (unsigned int d = 0; d < 10; ++d)
                x_ad[k].fastAccessDx(d) = update.dx(d);
            }
          C_v_mel = symmetric_from(x_ad);
        }
      const Matrix<AD> C_v_mel_inv = inverse(C_v_mel);
      Matrix<AD>       C_v_old;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          C_v_old[i][j] = old_viscous_deformation[i][j];
      const Matrix<AD> C_v_old_inv = inverse(C_v_old);

      // Moduli: G = E / (2 + 2 nu), K = E / (3 - 6 nu).
      const double G_mel =
        melt.young_modulus / (2.0 + 2.0 * melt.poisson_ratio);
      const double K_mel =
        melt.young_modulus / (3.0 - 6.0 * melt.poisson_ratio);
      const AD E_sol = solid_young_modulus_of(coefficients, theta);
      const AD G_sol = E_sol / (2.0 + 2.0 * solid.poisson_ratio);
      const AD K_sol = E_sol / (3.0 - 6.0 * solid.poisson_ratio);

      // Stresses of the phases (lines 23-26) and homogenisation (27-30).
      const Matrix<AD> P_mel = phase_stress(
        F, F_inv, C, J, C_v_mel_inv, AD(G_mel), AD(K_mel), J_e_mel);
      const Matrix<AD> P_sol =
        phase_stress(F, F_inv, C, J, C_v_old_inv, G_sol, K_sol, J_e_sol);
      const AD &xi_mel = caloric.xi_mel;
      const AD &xi_sol = caloric.xi_sol;

      // The mechanical part of the heat source D - theta dD/dtheta of
      // (5.37)-(5.38): psi/rho - theta_abs dpsi/dtheta / rho with (5.39).
      const AD theta_abs = theta - coefficients.absolute_zero;
      const AD psi_sol =
        phase_energy(C_iso, C_v_old_inv, G_sol, K_sol, J_e_sol);
      const AD psi_mel =
        phase_energy(C_iso, C_v_mel_inv, AD(G_mel), AD(K_mel), J_e_mel);
      const AD mechanical =
        (psi_sol + theta_abs * 0.5 * K_sol * solid.thermal_expansion *
                     (J_e_sol * J_e_sol - 1.0)) /
          solid.density -
        psi_mel / melt.density;
      const AD r_mec = caloric.heat_source + rho_0 * mechanical * zeta_rate;

      PhaseMixtureResponse response;
      response.thermal               = caloric_values(caloric, r_mec, 9);
      response.solid_volume_fraction = xi_sol.val();
      response.melt_volume_fraction  = xi_mel.val();
      response.density               = rho_0;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          {
            const AD P = xi_sol * P_sol[i][j] + xi_mel * P_mel[i][j];
            response.piola_stress[i][j]                        = P.val();
            response.piola_stress_temperature_derivative[i][j] = P.dx(9);
            for (unsigned int k = 0; k < 3; ++k)
              for (unsigned int l = 0; l < 3; ++l)
                response.piola_stress_derivative[i][j][k][l] = P.dx(3 * k + l);
            response.heat_source_deformation_derivative[i][j] =
              r_mec.dx(3 * i + j);
          }
      for (unsigned int k = 0; k < 6; ++k)
        response.viscous_deformation[pair[k][0]][pair[k][1]] =
          C_v_mel[pair[k][0]][pair[k][1]].val();
      return response;
    }
  } // namespace materials
} // namespace surfin
