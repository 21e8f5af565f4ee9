#include <deal.II/differentiation/ad/sacado_math.h>
#include <deal.II/differentiation/ad/sacado_number_types.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <surfin/base/input_error.h>
#include <surfin/materials/j2_plasticity.h>

#include <Sacado.hpp>

#include <array>

// deal.II 9.4 knows the Sacado types DFad and Expr as tensor entries but not
// the statically sized SFad used here (no heap allocation per number).
namespace dealii
{
  template <int n>
  struct EnableIfScalar<Sacado::Fad::SFad<double, n>>
  {
    using type = Sacado::Fad::SFad<double, n>;
  };
  namespace internal
  {
    template <int n>
    struct ProductTypeImpl<Sacado::Fad::SFad<double, n>, double>
    {
      using type = Sacado::Fad::SFad<double, n>;
    };
    template <int n>
    struct ProductTypeImpl<double, Sacado::Fad::SFad<double, n>>
    {
      using type = Sacado::Fad::SFad<double, n>;
    };
    template <int n>
    struct ProductTypeImpl<Sacado::Fad::SFad<double, n>,
                           Sacado::Fad::SFad<double, n>>
    {
      using type = Sacado::Fad::SFad<double, n>;
    };
  } // namespace internal
} // namespace dealii

namespace surfin
{
  namespace materials
  {
    using dealii::Tensor;

    namespace
    {
      const double sqrt_3_2 = std::sqrt(1.5);

      /// Unknowns of the return map: the nine components of F_p and Delta
      /// eps_p.
      constexpr unsigned int n_local = 10;

      template <typename Number>
      double
      value_of(const Number &x)
      {
        return Sacado::ScalarValue<Number>::eval(x);
      }

      /**
       * exp(A) by scaling and squaring: the Taylor series of B = A / 2^m with
       * ||B|| <= 1/2, summed until a term is below 1e-17 ||B|| (so that the
       * derivative is converged as well as the value; the linear term is
       * always included), then squared m times. Plastic increments of a step
       * are small, so that usually m = 0 and a few terms suffice. Only
       * arithmetic, so it carries Sacado derivatives exactly.
       */
      template <typename Number>
      Tensor<2, 3, Number>
      tensor_exponential(const Tensor<2, 3, Number> &A)
      {
        const double norm = std::sqrt(value_of(scalar_product(A, A)));
        unsigned int m    = 0;
        while (norm / std::ldexp(1.0, m) > 0.5)
          ++m;
        const double               scaled_norm = norm / std::ldexp(1.0, m);
        const Tensor<2, 3, Number> B           = A / std::ldexp(1.0, m);
        Tensor<2, 3, Number>       E(
          Tensor<2, 3>(dealii::unit_symmetric_tensor<3>()));
        E += B;
        Tensor<2, 3, Number> term = B;
        for (unsigned int k = 2; k <= 30; ++k)
          {
            term = (term * B) / double(k);
            E += term;
            if (std::sqrt(value_of(scalar_product(term, term))) <=
                1e-17 * scaled_norm)
              break;
          }
        for (unsigned int s = 0; s < m; ++s)
          E = E * E;
        return E;
      }

      /**
       * Solve A X = B in place (B becomes X) by Gaussian elimination with
       * partial pivoting; a (numerically) singular A is a failed return
       * map, not an abort.
       */
      void
      solve_in_place(dealii::FullMatrix<double> &A,
                     dealii::FullMatrix<double> &B)
      {
        const unsigned int n = A.m();
        for (unsigned int c = 0; c < n; ++c)
          {
            unsigned int pivot = c;
            for (unsigned int r = c + 1; r < n; ++r)
              if (std::abs(A(r, c)) > std::abs(A(pivot, c)))
                pivot = r;
            if (!(std::abs(A(pivot, c)) > 1e-300))
              throw ReturnMappingFailure(
                "the Jacobian of the J2 return map is singular");
            if (pivot != c)
              {
                for (unsigned int j = 0; j < n; ++j)
                  std::swap(A(c, j), A(pivot, j));
                for (unsigned int j = 0; j < B.n(); ++j)
                  std::swap(B(c, j), B(pivot, j));
              }
            for (unsigned int r = c + 1; r < n; ++r)
              {
                const double factor = A(r, c) / A(c, c);
                for (unsigned int j = c; j < n; ++j)
                  A(r, j) -= factor * A(c, j);
                for (unsigned int j = 0; j < B.n(); ++j)
                  B(r, j) -= factor * B(c, j);
              }
          }
        for (unsigned int c = n; c-- > 0;)
          for (unsigned int j = 0; j < B.n(); ++j)
            {
              double value = B(c, j);
              for (unsigned int k = c + 1; k < n; ++k)
                value -= A(c, k) * B(k, j);
              B(c, j) = value / A(c, c);
            }
      }

      template <typename Number>
      Tensor<2, 3, Number>
      deviator(const Tensor<2, 3, Number> &T)
      {
        Tensor<2, 3, Number> dev  = T;
        const Number         mean = trace(T) / 3.0;
        for (unsigned int i = 0; i < 3; ++i)
          dev[i][i] -= mean;
        return dev;
      }

      /// Value and derivative of an AD stress: P and A_iJkL = dP_iJ/dF_kL.
      void
      extract(const Tensor<2, 3, Sacado::Fad::SFad<double, 9>> &P_ad,
              Tensor<2, 3>                                     &P,
              Tensor<4, 3>                                     &A)
      {
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int J = 0; J < 3; ++J)
            {
              P[i][J] = P_ad[i][J].val();
              for (unsigned int k = 0; k < 3; ++k)
                for (unsigned int L = 0; L < 3; ++L)
                  A[i][J][k][L] = P_ad[i][J].dx(3 * k + L);
            }
      }
    } // namespace


    double
    HardeningLaw::hardening_slope(const double eps_p) const
    {
      using AD = Sacado::Fad::SFad<double, 1>;
      AD e(1, 0, eps_p);
      return yield_stress(e).dx(0);
    }


    void
    HardeningLaw::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.declare_entry(
        "law",
        "linear",
        dealii::Patterns::Selection("linear|Swift|saturation"),
        "Yield stress sigma_y(eps_p) against the von Mises equivalent plastic "
        "strain: linear (4.64) s0 + H eps_p; Swift (3.23) K_s (eps_0 + "
        "eps_p)^n; saturation s0 + (s_inf - s0)(1 - exp(-delta eps_p)) + H "
        "eps_p. sigma_y is a uniaxial (von Mises) stress; the thesis' Q0 and "
        "H_lin of (4.54), (4.64) give s0 = sqrt(3/2) Q0 and H = 3/2 H_lin.");
      prm.declare_entry("initial yield stress",
                        "1",
                        dealii::Patterns::Double(),
                        "s0 of the linear and saturation laws (MPa). > 0.");
      prm.declare_entry("hardening modulus",
                        "0",
                        dealii::Patterns::Double(),
                        "Linear hardening modulus H of the linear and "
                        "saturation laws (MPa). >= 0 (no softening).");
      prm.declare_entry("saturation yield stress",
                        "1",
                        dealii::Patterns::Double(),
                        "s_inf of the saturation law (MPa). >= s0.");
      prm.declare_entry("saturation rate",
                        "0",
                        dealii::Patterns::Double(),
                        "delta of the saturation law. >= 0.");
      prm.declare_entry("Swift coefficient",
                        "1",
                        dealii::Patterns::Double(),
                        "K_s of the Swift law (3.23) (MPa). > 0.");
      prm.declare_entry("Swift strain offset",
                        "0.01",
                        dealii::Patterns::Double(),
                        "eps_0 of the Swift law (3.23). > 0, so that the "
                        "initial yield stress K_s eps_0^n is > 0.");
      prm.declare_entry("Swift exponent",
                        "0.2",
                        dealii::Patterns::Double(),
                        "n of the Swift law (3.23). >= 0.");
    }


    void
    HardeningLaw::parse_parameters(dealii::ParameterHandler &prm)
    {
      const std::string law = prm.get("law");
      type                  = law == "Swift"        ? Type::swift
                              : law == "saturation" ? Type::saturation_linear
                                                    : Type::linear;
      initial_yield_stress  = prm.get_double("initial yield stress");
      hardening_modulus     = prm.get_double("hardening modulus");
      saturation_stress     = prm.get_double("saturation yield stress");
      saturation_rate       = prm.get_double("saturation rate");
      swift_coefficient     = prm.get_double("Swift coefficient");
      swift_strain_offset   = prm.get_double("Swift strain offset");
      swift_exponent        = prm.get_double("Swift exponent");
      if (type == Type::swift)
        {
          require_parameter(swift_coefficient > 0,
                            "Swift coefficient",
                            "must be > 0 (it scales the yield stress)");
          require_parameter(swift_strain_offset > 0,
                            "Swift strain offset",
                            "must be > 0, else the initial yield stress "
                            "K_s eps_0^n is zero");
          require_parameter(swift_exponent >= 0,
                            "Swift exponent",
                            "must be >= 0 (no softening)");
          return;
        }
      require_parameter(initial_yield_stress > 0,
                        "initial yield stress",
                        "must be > 0");
      require_parameter(hardening_modulus >= 0,
                        "hardening modulus",
                        "must be >= 0 (softening is not supported)");
      if (type == Type::saturation_linear)
        {
          require_parameter(saturation_stress > 0,
                            "saturation yield stress",
                            "must be > 0");
          require_parameter(saturation_rate >= 0,
                            "saturation rate",
                            "must be >= 0");
          require_parameter(saturation_stress >= initial_yield_stress,
                            "saturation yield stress",
                            "must be >= the initial yield stress (softening "
                            "is not supported)");
        }
    }


    ElasticEnergy
    elastic_energy_from_name(const std::string &name)
    {
      if (name == "(4.61)")
        return ElasticEnergy::neo_hooke;
      if (name == "(3.24)")
        return ElasticEnergy::abaqus_neo_hooke;
      throw std::invalid_argument("unknown elastic energy " + name);
    }


    J2Plasticity::J2Plasticity(const ElasticEnergy energy,
                               const double        bulk_modulus,
                               const double        shear_modulus,
                               const HardeningLaw &hardening)
        : energy_type(energy)
        , kappa(bulk_modulus)
        , lambda(bulk_modulus - 2.0 * shear_modulus / 3.0)
        , mu(shear_modulus)
        , hardening_law(hardening)
    {
    }


    template <typename Number>
    Tensor<2, 3, Number>
    J2Plasticity::piola_stress_of(const Tensor<2, 3, Number> &F,
                                  const Tensor<2, 3, Number> &F_p) const
    {
      const Tensor<2, 3, Number> F_p_inv = invert(F_p);
      const Tensor<2, 3, Number> F_e     = F * F_p_inv;
      if (!(value_of(determinant(F_e)) > 0.0))
        throw std::domain_error("det F_e <= 0");
      const Tensor<2, 3, Number> M = mandel_stress(transpose(F_e) * F_e);
      return transpose(invert(F_e)) * M * transpose(F_p_inv);
    }


    template <typename Number>
    void
    J2Plasticity::local_residual(const Tensor<2, 3, Number> &F,
                                 const Number               *x,
                                 const PlasticState         &old,
                                 Number                     *residual) const
    {
      using std::sqrt;
      Tensor<2, 3, Number> F_p;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          F_p[i][j] = x[3 * i + j];
      const Number &delta_eps = x[9];

      const Tensor<2, 3, Number> F_e = F * invert(F_p);
      if (!(value_of(determinant(F_e)) > 0.0))
        throw std::domain_error("det F_e <= 0");
      const Tensor<2, 3, Number> dev_M =
        deviator(mandel_stress(transpose(F_e) * F_e));
      const Number norm = sqrt(scalar_product(dev_M, dev_M));

      const Tensor<2, 3, Number> update =
        tensor_exponential(
          Tensor<2, 3, Number>(Number(sqrt_3_2 * delta_eps / norm) * dev_M)) *
        Tensor<2, 3, Number>(old.F_p);
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int j = 0; j < 3; ++j)
          residual[3 * i + j] = F_p[i][j] - update[i][j];
      residual[9] = (sqrt_3_2 * norm - hardening_law.yield_stress(
                                         Number(old.eps_p + delta_eps))) /
                    mu;
    }


    double
    J2Plasticity::yield_function(const Tensor<2, 3> &F,
                                 const PlasticState &state) const
    {
      const Tensor<2, 3> F_e   = F * invert(state.F_p);
      const Tensor<2, 3> dev_M = deviator(mandel_stress(transpose(F_e) * F_e));
      return sqrt_3_2 * dev_M.norm() - hardening_law.yield_stress(state.eps_p);
    }


    Tensor<2, 3>
    J2Plasticity::piola_stress(const Tensor<2, 3> &F,
                               const PlasticState &state) const
    {
      return piola_stress_of(F, state.F_p);
    }


    bool
    J2Plasticity::update(const Tensor<2, 3> &F,
                         const PlasticState &old,
                         PlasticState       &updated,
                         Tensor<2, 3>       &P,
                         Tensor<4, 3>       *A) const
    {
      using AD9 = Sacado::Fad::SFad<double, 9>;

      // The elastic step: F_p and eps_p stay, P and its derivative at
      // fixed F_p.
      const auto elastic_step = [&]() {
        updated = old;
        if (!A)
          {
            P = piola_stress_of(F, old.F_p);
            return false;
          }
        Tensor<2, 3, AD9> F_ad, F_p_ad;
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int L = 0; L < 3; ++L)
            {
              F_ad[k][L]   = AD9(9, 3 * k + L, F[k][L]);
              F_p_ad[k][L] = old.F_p[k][L];
            }
        extract(piola_stress_of(F_ad, F_p_ad), P, *A);
        return false;
      };

      // Below this the trial state counts as elastic: the round-off of a
      // converged plastic state (|Phi| about 1e-13 mu) must not start a
      // vanishing plastic step.
      const double trial = yield_function(F, old);
      if (trial <= 1e-10 * std::max(hardening_law.yield_stress(old.eps_p), mu))
        return elastic_step();

      // Start from the radial return estimate with the trial direction.
      using AD10 = Sacado::Fad::SFad<double, n_local>;
      std::array<double, n_local> x;
      {
        const Tensor<2, 3> F_e = F * invert(old.F_p);
        const Tensor<2, 3> dev_M =
          deviator(mandel_stress(transpose(F_e) * F_e));
        const double delta_eps =
          trial / (3.0 * mu + hardening_law.hardening_slope(old.eps_p));
        const Tensor<2, 3> F_p =
          tensor_exponential(
            Tensor<2, 3>((sqrt_3_2 * delta_eps / dev_M.norm()) * dev_M)) *
          old.F_p;
        for (unsigned int i = 0; i < 9; ++i)
          x[i] = F_p[i / 3][i % 3];
        x[9] = delta_eps;
      }

      // Newton; R_F carries the round-off of |F_p,n|, so the tolerance is
      // relative to it, and a residual that stops falling at its
      // round-off floor counts as converged.
      const double               scale = std::max(1.0, old.F_p.norm());
      const Tensor<2, 3, AD10>   F_10(F);
      dealii::FullMatrix<double> jacobian(n_local, n_local);
      dealii::FullMatrix<double> correction(n_local, 1);
      std::array<AD10, n_local>  x_ad, residual;
      bool                       converged     = false;
      double                     previous_norm = 0;
      for (unsigned int iteration = 0; iteration < 25; ++iteration)
        {
          for (unsigned int i = 0; i < n_local; ++i)
            x_ad[i] = AD10(n_local, i, x[i]);
          local_residual(F_10, x_ad.data(), old, residual.data());
          double norm = 0;
          for (unsigned int i = 0; i < n_local; ++i)
            {
              correction(i, 0) = -residual[i].val();
              norm += correction(i, 0) * correction(i, 0);
              for (unsigned int j = 0; j < n_local; ++j)
                jacobian(i, j) = residual[i].dx(j);
            }
          norm = std::sqrt(norm);
          if (!std::isfinite(norm))
            break;
          if (norm < 1e-13 * scale || (iteration > 2 && norm < 1e-9 * scale &&
                                       norm > 0.5 * previous_norm))
            {
              converged = true;
              break;
            }
          previous_norm                      = norm;
          dealii::FullMatrix<double> factors = jacobian;
          solve_in_place(factors, correction);
          for (unsigned int i = 0; i < n_local; ++i)
            x[i] += correction(i, 0);
        }
      if (!converged)
        throw ReturnMappingFailure(
          "the return map of the J2 plasticity did not converge");
      // A trial state just above the yield limit can converge to a
      // vanishing (round-off) plastic step: that step is elastic.
      if (!(x[9] > 0.0))
        return elastic_step();

      for (unsigned int i = 0; i < 9; ++i)
        updated.F_p[i / 3][i % 3] = x[i];
      updated.eps_p = old.eps_p + x[9];

      if (!A)
        {
          P = piola_stress_of(F, updated.F_p);
          return true;
        }

      // dF_p/dF from the converged local problem, dR/dx dx = -dR/dF dF:
      // dR/dx is the Jacobian of the last iteration, evaluated at the
      // converged unknowns; dR/dF is differentiated here.
      Tensor<2, 3, AD9>        F_9;
      std::array<AD9, n_local> x_9, residual_9;
      for (unsigned int i = 0; i < n_local; ++i)
        x_9[i] = x[i];
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int L = 0; L < 3; ++L)
          F_9[k][L] = AD9(9, 3 * k + L, F[k][L]);
      local_residual(F_9, x_9.data(), old, residual_9.data());
      dealii::FullMatrix<double> dx_dF(n_local, 9);
      for (unsigned int i = 0; i < n_local; ++i)
        for (unsigned int j = 0; j < 9; ++j)
          dx_dF(i, j) = -residual_9[i].dx(j);
      solve_in_place(jacobian, dx_dF);

      // (4.65): P(F, F_p(F)) differentiated along F with F_p linearised.
      Tensor<2, 3, AD9> F_ad, F_p_ad;
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int L = 0; L < 3; ++L)
          {
            F_ad[k][L]   = AD9(9, 3 * k + L, F[k][L]);
            F_p_ad[k][L] = AD9(updated.F_p[k][L]);
            for (unsigned int j = 0; j < 9; ++j)
              F_p_ad[k][L].fastAccessDx(j) = dx_dF(3 * k + L, j);
          }
      extract(piola_stress_of(F_ad, F_p_ad), P, *A);
      return true;
    }
  } // namespace materials
} // namespace surfin
