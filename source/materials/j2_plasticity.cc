#include <deal.II/lac/full_matrix.h>

#include <surfin/base/input_error.h>
#include <surfin/materials/j2_plasticity.h>

#include <array>
#include <memory>
#include <vector>

namespace surfin
{
  namespace materials
  {
    using dealii::Tensor;

    namespace
    {
      using Tensor2 = Tensor<2, 3>;

      const double sqrt_3_2 = std::sqrt(1.5);

      /// Unknowns of the return map: the nine components of F_p (row-major)
      /// and Delta eps_p.
      constexpr unsigned int n_local = 10;

      Tensor2
      identity()
      {
        return Tensor2(dealii::unit_symmetric_tensor<3>());
      }

      Tensor2
      deviator(const Tensor2 &T)
      {
        return T - (trace(T) / 3.0) * identity();
      }

      /// The unit tensor e_k (x) e_L of component 3 k + L.
      Tensor2
      unit(const unsigned int component)
      {
        Tensor2 E;
        E[component / 3][component % 3] = 1.0;
        return E;
      }

      /**
       * exp(A) by scaling and squaring, with what its derivative needs: the
       * Taylor series of B = A / 2^m with ||B|| <= 1/2, summed until a term
       * is below 1e-17 ||B|| (so that the derivative, whose terms are one
       * order lower, is converged as well; the linear term is always
       * included), then squared m times. Plastic increments of a step are
       * small, so that usually m = 0 and a few terms suffice.
       */
      class Exponential
      {
      public:
        explicit Exponential(const Tensor2 &A)
        {
          const double norm = A.norm();
          while (norm / std::ldexp(1.0, m) > 0.5)
            ++m;
          B                        = A / std::ldexp(1.0, m);
          const double scaled_norm = B.norm();
          terms.push_back(identity());
          terms.push_back(B);
          Tensor2 sum = identity() + B;
          for (unsigned int k = 2; k <= 30; ++k)
            {
              terms.push_back(terms.back() * B / double(k));
              sum += terms.back();
              if (terms.back().norm() <= 1e-17 * scaled_norm)
                break;
            }
          squares.push_back(sum);
          for (unsigned int s = 0; s < m; ++s)
            squares.push_back(squares.back() * squares.back());
        }

        const Tensor2 &
        value() const
        {
          return squares.back();
        }

        /// The Frechet derivative of exp at A along dA: the derivative of
        /// each term, T_k = T_{k-1} B / k, and of each squaring.
        Tensor2
        derivative(const Tensor2 &dA) const
        {
          const Tensor2 dB = dA / std::ldexp(1.0, m);
          Tensor2       d_term, d_sum;
          for (unsigned int k = 1; k < terms.size(); ++k)
            {
              d_term = (d_term * B + terms[k - 1] * dB) / double(k);
              d_sum += d_term;
            }
          for (unsigned int s = 0; s < m; ++s)
            d_sum = d_sum * squares[s] + squares[s] * d_sum;
          return d_sum;
        }

      private:
        unsigned int         m = 0;
        Tensor2              B;
        std::vector<Tensor2> terms;
        std::vector<Tensor2> squares;
      };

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
    } // namespace


    double
    HardeningLaw::yield_stress(const double eps_p) const
    {
      switch (type)
        {
          case Type::swift:
            return swift_coefficient *
                   std::pow(swift_strain_offset + eps_p, swift_exponent);
          case Type::saturation_linear:
            return initial_yield_stress +
                   (saturation_stress - initial_yield_stress) *
                     (1.0 - std::exp(-saturation_rate * eps_p)) +
                   hardening_modulus * eps_p;
          default:
            return initial_yield_stress + hardening_modulus * eps_p;
        }
    }


    double
    HardeningLaw::hardening_slope(const double eps_p) const
    {
      switch (type)
        {
          case Type::swift:
            return swift_coefficient * swift_exponent *
                   std::pow(swift_strain_offset + eps_p, swift_exponent - 1.0);
          case Type::saturation_linear:
            return (saturation_stress - initial_yield_stress) *
                     saturation_rate * std::exp(-saturation_rate * eps_p) +
                   hardening_modulus;
          default:
            return hardening_modulus;
        }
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


    Tensor2
    J2Plasticity::mandel_stress_derivative(const Tensor2 &C_e,
                                           const Tensor2 &dC_e) const
    {
      // d det C = det C tr(C^{-1} dC).
      const double det_C          = determinant(C_e);
      const double trace_inv_dC_e = trace(invert(C_e) * dC_e);
      if (energy_type == ElasticEnergy::neo_hooke)
        // (4.62): M = mu C_e + (lambda (J_e^2 - 1) / 2 - mu) I.
        return mu * dC_e + (0.5 * lambda * det_C * trace_inv_dC_e) * identity();
      // (3.24): M = c C_e + (K (J_e - 1) J_e - c tr C_e / 3) I,
      // c = mu J_e^{-2/3}.
      const double J_e  = std::sqrt(det_C);
      const double dJ_e = 0.5 * J_e * trace_inv_dC_e;
      const double c    = mu / std::cbrt(J_e * J_e);
      const double dc   = -2.0 / 3.0 * c * dJ_e / J_e;
      return dc * C_e + c * dC_e +
             (kappa * (2.0 * J_e - 1.0) * dJ_e - dc * trace(C_e) / 3.0 -
              c * trace(dC_e) / 3.0) *
               identity();
    }


    /**
     * The return map at one point (F, F_p, Delta eps_p): the intermediate
     * quantities of the residual R = {F_p - exp(sqrt(3/2) Delta eps_p N) .
     * F_p,n, (sqrt(3/2) ||dev M|| - sigma_y) / mu} and its analytical
     * directional derivative, obtained by differentiating each step (F_e =
     * F F_p^{-1}, C_e, the Mandel stress, its deviator and direction N, the
     * exponential).
     */
    class J2Plasticity::LocalProblem
    {
    public:
      LocalProblem(const J2Plasticity &law,
                   const Tensor2      &F,
                   const PlasticState &old,
                   const Tensor2      &F_p,
                   const double        delta_eps)
          : law(law)
          , old(old)
          , F(F)
          , F_p(F_p)
          , delta_eps(delta_eps)
          , G(invert(F_p))
          , F_e(F * G)
          , C_e(transpose(F_e) * F_e)
          , D(deviator(law.mandel_stress(C_e)))
          , norm(D.norm())
          , N(D / norm)
          , exponential(sqrt_3_2 * delta_eps * N)
      {
        if (!(determinant(F_e) > 0.0))
          throw std::domain_error("det F_e <= 0");
      }

      /// The ten residuals (R_F row-major, then the scaled yield function).
      std::array<double, n_local>
      residual() const
      {
        std::array<double, n_local> R;
        const Tensor2               R_F = F_p - exponential.value() * old.F_p;
        for (unsigned int i = 0; i < 9; ++i)
          R[i] = R_F[i / 3][i % 3];
        R[9] = (sqrt_3_2 * norm -
                law.hardening_law.yield_stress(old.eps_p + delta_eps)) /
               law.mu;
        return R;
      }

      /// dR along (dF, dF_p, d Delta eps_p).
      std::array<double, n_local>
      derivative(const Tensor2 &dF,
                 const Tensor2 &dF_p,
                 const double   d_delta_eps) const
      {
        const Tensor2 dG    = -G * dF_p * G;
        const Tensor2 dF_e  = dF * G + F * dG;
        const Tensor2 dC_e  = transpose(dF_e) * F_e + transpose(F_e) * dF_e;
        const Tensor2 dD    = deviator(law.mandel_stress_derivative(C_e, dC_e));
        const double  dnorm = scalar_product(D, dD) / norm;
        const Tensor2 dN    = (dD - dnorm * N) / norm;
        const Tensor2 dA    = sqrt_3_2 * (d_delta_eps * N + delta_eps * dN);
        const Tensor2 dR_F  = dF_p - exponential.derivative(dA) * old.F_p;
        std::array<double, n_local> dR;
        for (unsigned int i = 0; i < 9; ++i)
          dR[i] = dR_F[i / 3][i % 3];
        dR[9] = (sqrt_3_2 * dnorm -
                 law.hardening_law.hardening_slope(old.eps_p + delta_eps) *
                   d_delta_eps) /
                law.mu;
        return dR;
      }

    private:
      const J2Plasticity &law;
      const PlasticState &old;
      const Tensor2       F, F_p;
      const double        delta_eps;
      const Tensor2       G, F_e, C_e, D;
      const double        norm;
      const Tensor2       N;
      const Exponential   exponential;
    };


    Tensor2
    J2Plasticity::piola_stress(const Tensor2      &F,
                               const PlasticState &state) const
    {
      const Tensor2 F_p_inv = invert(state.F_p);
      const Tensor2 F_e     = F * F_p_inv;
      if (!(determinant(F_e) > 0.0))
        throw std::domain_error("det F_e <= 0");
      return transpose(invert(F_e)) * mandel_stress(transpose(F_e) * F_e) *
             transpose(F_p_inv);
    }


    void
    J2Plasticity::stress_and_tangent(const Tensor2                &F,
                                     const Tensor2                &F_p,
                                     const std::array<Tensor2, 9> &dF_p_dF,
                                     Tensor2                      &P,
                                     Tensor<4, 3>                 &A) const
    {
      // P = F_e^{-T} M F_p^{-T} (4.63) and its derivative along dF, with F_p
      // varying as dF_p = dF_p/dF : dF (zero in an elastic step).
      const Tensor2 G         = invert(F_p);
      const Tensor2 F_e       = F * G;
      const Tensor2 F_e_inv_T = transpose(invert(F_e));
      const Tensor2 C_e       = transpose(F_e) * F_e;
      const Tensor2 M         = mandel_stress(C_e);
      P                       = F_e_inv_T * M * transpose(G);
      for (unsigned int kL = 0; kL < 9; ++kL)
        {
          const Tensor2 dF   = unit(kL);
          const Tensor2 dG   = -G * dF_p_dF[kL] * G;
          const Tensor2 dF_e = dF * G + F * dG;
          const Tensor2 dC_e = transpose(dF_e) * F_e + transpose(F_e) * dF_e;
          const Tensor2 dM   = mandel_stress_derivative(C_e, dC_e);
          const Tensor2 dF_e_inv_T = -F_e_inv_T * transpose(dF_e) * F_e_inv_T;
          const Tensor2 dP         = dF_e_inv_T * M * transpose(G) +
                             F_e_inv_T * dM * transpose(G) +
                             F_e_inv_T * M * transpose(dG);
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              A[i][J][kL / 3][kL % 3] = dP[i][J];
        }
    }


    double
    J2Plasticity::yield_function(const Tensor2      &F,
                                 const PlasticState &state) const
    {
      const Tensor2 F_e = F * invert(state.F_p);
      return sqrt_3_2 * deviator(mandel_stress(transpose(F_e) * F_e)).norm() -
             hardening_law.yield_stress(state.eps_p);
    }


    bool
    J2Plasticity::update(const Tensor2      &F,
                         const PlasticState &old,
                         PlasticState       &updated,
                         Tensor2            &P,
                         Tensor<4, 3>       *A) const
    {
      // The elastic step: F_p and eps_p stay, P and its derivative at fixed
      // F_p.
      const auto elastic_step = [&]() {
        updated = old;
        if (A)
          stress_and_tangent(F, old.F_p, {}, P, *A);
        else
          P = piola_stress(F, old);
        return false;
      };

      // Below this the trial state counts as elastic: the round-off of a
      // converged plastic state (|Phi| about 1e-13 mu) must not start a
      // vanishing plastic step.
      const double trial = yield_function(F, old);
      if (trial <= 1e-10 * std::max(hardening_law.yield_stress(old.eps_p), mu))
        return elastic_step();

      // Start from the radial return estimate with the trial direction.
      Tensor2 F_p;
      double  delta_eps =
        trial / (3.0 * mu + hardening_law.hardening_slope(old.eps_p));
      {
        const Tensor2 F_e   = F * invert(old.F_p);
        const Tensor2 dev_M = deviator(mandel_stress(transpose(F_e) * F_e));
        F_p = Exponential(sqrt_3_2 * delta_eps / dev_M.norm() * dev_M).value() *
              old.F_p;
      }

      // Newton with the analytical Jacobian. R_F carries the round-off of
      // |F_p,n|, so the tolerance is relative to it, and a residual that
      // stops falling at its round-off floor counts as converged.
      const double scale = std::max(1.0, old.F_p.norm());
      // dR/dx: the derivatives along the ten unknowns.
      const auto local_jacobian = [](const LocalProblem &problem) {
        dealii::FullMatrix<double> jacobian(n_local, n_local);
        for (unsigned int j = 0; j < n_local; ++j)
          {
            const auto dR = j < 9
                              ? problem.derivative(Tensor2(), unit(j), 0.0)
                              : problem.derivative(Tensor2(), Tensor2(), 1.0);
            for (unsigned int i = 0; i < n_local; ++i)
              jacobian(i, j) = dR[i];
          }
        return jacobian;
      };
      std::unique_ptr<LocalProblem> problem;
      dealii::FullMatrix<double>    correction(n_local, 1);
      bool                          converged     = false;
      double                        previous_norm = 0;
      for (unsigned int iteration = 0; iteration < 25; ++iteration)
        {
          problem =
            std::make_unique<LocalProblem>(*this, F, old, F_p, delta_eps);
          const auto R    = problem->residual();
          double     norm = 0;
          for (unsigned int i = 0; i < n_local; ++i)
            {
              correction(i, 0) = -R[i];
              norm += R[i] * R[i];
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
          previous_norm                       = norm;
          dealii::FullMatrix<double> jacobian = local_jacobian(*problem);
          solve_in_place(jacobian, correction);
          for (unsigned int i = 0; i < 9; ++i)
            F_p[i / 3][i % 3] += correction(i, 0);
          delta_eps += correction(9, 0);
        }
      if (!converged)
        throw ReturnMappingFailure(
          "the return map of the J2 plasticity did not converge");
      // A trial state just above the yield limit can converge to a
      // vanishing (round-off) plastic step: that step is elastic.
      if (!(delta_eps > 0.0))
        return elastic_step();

      updated.F_p   = F_p;
      updated.eps_p = old.eps_p + delta_eps;
      if (!A)
        {
          P = piola_stress(F, updated);
          return true;
        }

      // (4.65): dF_p/dF from the converged local problem, dR/dx dx = -dR/dF
      // dF, both derivatives at the converged unknowns.
      dealii::FullMatrix<double> jacobian = local_jacobian(*problem);
      dealii::FullMatrix<double> dx_dF(n_local, 9);
      for (unsigned int kL = 0; kL < 9; ++kL)
        {
          const auto dR = problem->derivative(unit(kL), Tensor2(), 0.0);
          for (unsigned int i = 0; i < n_local; ++i)
            dx_dF(i, kL) = -dR[i];
        }
      solve_in_place(jacobian, dx_dF);
      std::array<Tensor2, 9> dF_p_dF;
      for (unsigned int kL = 0; kL < 9; ++kL)
        for (unsigned int i = 0; i < 9; ++i)
          dF_p_dF[kL][i / 3][i % 3] = dx_dF(i, kL);
      stress_and_tangent(F, F_p, dF_p_dF, P, *A);
      return true;
    }
  } // namespace materials
} // namespace surfin
