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
      using Tensor1 = Tensor<1, 3>;
      using Tensor2 = Tensor<2, 3>;

      const double sqrt_3_2 = std::sqrt(1.5);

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
    J2Plasticity::elastic_stress_and_tangent(const Tensor2 &F,
                                             const Tensor2 &F_p,
                                             Tensor2       &P,
                                             Tensor<4, 3>  &A) const
    {
      // P = F_e^{-T} M F_p^{-T} (4.63) and its derivative along dF at fixed
      // F_p.
      const Tensor2 G         = invert(F_p);
      const Tensor2 F_e       = F * G;
      const Tensor2 F_e_inv_T = transpose(invert(F_e));
      const Tensor2 C_e       = transpose(F_e) * F_e;
      const Tensor2 M         = mandel_stress(C_e);
      P                       = F_e_inv_T * M * transpose(G);
      for (unsigned int kL = 0; kL < 9; ++kL)
        {
          const Tensor2 dF_e = unit(kL) * G;
          const Tensor2 dC_e = transpose(dF_e) * F_e + transpose(F_e) * dF_e;
          const Tensor2 dM   = mandel_stress_derivative(C_e, dC_e);
          const Tensor2 dF_e_inv_T = -F_e_inv_T * transpose(dF_e) * F_e_inv_T;
          const Tensor2 dP =
            dF_e_inv_T * M * transpose(G) + F_e_inv_T * dM * transpose(G);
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


    J2Plasticity::PrincipalReturn
    J2Plasticity::principal_return_map(const std::array<double, 3> &eps_trial,
                                       const double eps_p_old) const
    {
      // Unknowns x = (eps_1, eps_2, eps_3, Delta eps_p), residuals
      //   R_a = eps_a - eps_trial,a + sqrt(3/2) Delta eps_p n_a(eps),
      //   R_4 = (sqrt(3/2) |s(eps)| - sigma_y(eps_p,n + Delta eps_p)) / mu,
      // s the principal deviatoric Mandel stresses, n = s / |s|. The start
      // is the Hencky solution: the trial deviator scaled back onto the
      // yield surface, which for elastic strains of metals (sigma_y / mu
      // of 1e-3) is within a few per cent of the solution, however large
      // the trial strain.
      const double mean_trial =
        (eps_trial[0] + eps_trial[1] + eps_trial[2]) / 3.0;
      std::array<double, 3> dev_trial;
      double                dev_trial_norm = 0.0;
      for (unsigned int a = 0; a < 3; ++a)
        {
          dev_trial[a] = eps_trial[a] - mean_trial;
          dev_trial_norm += dev_trial[a] * dev_trial[a];
        }
      dev_trial_norm = std::sqrt(dev_trial_norm);
      const double yield_strain =
        std::min(dev_trial_norm,
                 hardening_law.yield_stress(eps_p_old) / (sqrt_3_2 * 2.0 * mu));
      std::array<double, 4> x;
      for (unsigned int a = 0; a < 3; ++a)
        x[a] = mean_trial + dev_trial[a] * yield_strain / dev_trial_norm;
      x[3] = (dev_trial_norm - yield_strain) / sqrt_3_2;

      // Residual, and if @p jacobian is not null dR/dx.
      PrincipalReturn result;
      const auto      evaluate = [&](const std::array<double, 4> &y,
                                dealii::FullMatrix<double>  *jacobian) {
        Tensor2 C_e;
        for (unsigned int a = 0; a < 3; ++a)
          C_e[a][a] = std::exp(2.0 * y[a]);
        const Tensor2 s      = deviator(mandel_stress(C_e));
        double        s_norm = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          s_norm += s[a][a] * s[a][a];
        s_norm = std::sqrt(s_norm);
        for (unsigned int a = 0; a < 3; ++a)
          result.direction[a] = s[a][a] / s_norm;
        const double          eps_p = eps_p_old + y[3];
        std::array<double, 4> R;
        for (unsigned int a = 0; a < 3; ++a)
          R[a] = y[a] - eps_trial[a] + sqrt_3_2 * y[3] * result.direction[a];
        R[3] = (sqrt_3_2 * s_norm - hardening_law.yield_stress(eps_p)) / mu;
        if (jacobian)
          for (unsigned int b = 0; b < 3; ++b)
            {
              Tensor2 dC_e;
              dC_e[b][b]       = 2.0 * C_e[b][b];
              const Tensor2 ds = deviator(mandel_stress_derivative(C_e, dC_e));
              double        n_ds = 0.0;
              for (unsigned int c = 0; c < 3; ++c)
                n_ds += result.direction[c] * ds[c][c];
              for (unsigned int a = 0; a < 3; ++a)
                (*jacobian)(a, b) = (a == b ? 1.0 : 0.0) +
                                    sqrt_3_2 * y[3] *
                                      (ds[a][a] - result.direction[a] * n_ds) /
                                      s_norm;
              (*jacobian)(3, b) = sqrt_3_2 * n_ds / mu;
            }
        if (jacobian)
          {
            for (unsigned int a = 0; a < 3; ++a)
              (*jacobian)(a, 3) = sqrt_3_2 * result.direction[a];
            (*jacobian)(3, 3) = -hardening_law.hardening_slope(eps_p) / mu;
          }
        double norm = 0.0;
        for (const double r : R)
          norm += r * r;
        return std::make_pair(R, std::sqrt(norm));
      };

      // Newton with a backtracking line search on |R|; the residual is
      // converged at the round-off of eps_trial.
      const double tolerance =
        1e-14 * std::max(1.0, std::abs(mean_trial) + dev_trial_norm);
      dealii::FullMatrix<double> jacobian(4, 4), correction(4, 1);
      auto [R, norm] = evaluate(x, &jacobian);
      // The solution and, from the Jacobian at it, d eps / d eps_trial
      // (dR/d eps_trial = -I in the first three rows).
      const auto converged = [&]() {
        result.delta_eps = x[3];
        for (unsigned int a = 0; a < 3; ++a)
          result.strain[a] = x[a];
        dealii::FullMatrix<double> d_x(4, 3);
        for (unsigned int b = 0; b < 3; ++b)
          d_x(b, b) = 1.0;
        solve_in_place(jacobian, d_x);
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            result.strain_derivative[a][b] = d_x(a, b);
        return result;
      };
      for (unsigned int iteration = 0; iteration < 30; ++iteration)
        {
          if (!std::isfinite(norm))
            break;
          if (norm <= tolerance)
            return converged();
          for (unsigned int i = 0; i < 4; ++i)
            correction(i, 0) = -R[i];
          solve_in_place(jacobian, correction);
          double step = 1.0;
          for (unsigned int halving = 0; halving < 20; ++halving, step *= 0.5)
            {
              std::array<double, 4> y = x;
              for (unsigned int i = 0; i < 4; ++i)
                y[i] += step * correction(i, 0);
              const auto trial_evaluation = evaluate(y, nullptr);
              if (trial_evaluation.second < norm || halving == 19)
                {
                  x = y;
                  break;
                }
            }
          const double previous_norm = norm;
          std::tie(R, norm)          = evaluate(x, &jacobian);
          // The residual stagnates at its round-off floor.
          if (iteration > 2 && norm < 1e4 * tolerance &&
              norm > 0.5 * previous_norm)
            return converged();
        }
      throw ReturnMappingFailure(
        "the return map of the J2 plasticity did not converge");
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
          elastic_stress_and_tangent(F, old.F_p, P, *A);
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

      // The return map in the principal axes of the trial C_e. The elastic
      // energy is isotropic, so the solution of {F_p = exp(sqrt(3/2) Delta
      // eps_p N) . F_p,n, Phi = 0} has N coaxial with C_e,trial = F_p,n^{-T}
      // C F_p,n^{-1}: with eps = ln U_e the principal elastic logarithmic
      // strains, eps = eps_trial - sqrt(3/2) Delta eps_p n(eps), det F_e
      // stays that of the trial state, and four scalar unknowns remain
      // (Simo 1992, CMAME 99, exponential return in principal stretches).
      const Tensor2 F_e_trial = F * invert(old.F_p);
      if (!(determinant(F_e_trial) > 0.0))
        throw std::domain_error("det F_e <= 0");
      const auto principal =
        dealii::eigenvectors(dealii::symmetrize(transpose(F_e_trial) *
                                                F_e_trial),
                             dealii::SymmetricTensorEigenvectorMethod::jacobi);
      std::array<double, 3> eps_trial;
      for (unsigned int a = 0; a < 3; ++a)
        eps_trial[a] = 0.5 * std::log(principal[a].first);
      const PrincipalReturn principal_return =
        principal_return_map(eps_trial, old.eps_p);
      const double delta_eps = principal_return.delta_eps;
      // A trial state just above the yield limit can converge to a
      // vanishing (round-off) plastic step: that step is elastic.
      if (!(delta_eps > 0.0))
        return elastic_step();
      Tensor2 plastic_stretch;
      for (unsigned int a = 0; a < 3; ++a)
        plastic_stretch +=
          std::exp(sqrt_3_2 * delta_eps * principal_return.direction[a]) *
          outer_product(principal[a].second, principal[a].second);
      const Tensor2 F_p = plastic_stretch * old.F_p;

      updated.F_p   = F_p;
      updated.eps_p = old.eps_p + delta_eps;
      if (!A)
        {
          P = piola_stress(F, updated);
          return true;
        }

      // (4.65) in spectral form (Simo 1992; de Souza Neto, Peric & Owen
      // 2008, appendix A): the Kirchhoff stress tau = P F^T = sum_a tau_a
      // n_a (x) n_a is an isotropic function of b_trial = F C_p,n^{-1} F^T,
      // whose eigenvalues lambda_a are those of C_e,trial and whose
      // eigenvectors are n_a = F_e,trial N_a / sqrt(lambda_a). With D_ab =
      // d tau_a / d eps_trial,b = (d tau / d eps)(d eps / d eps_trial),
      //   d tau = sum_ab D_ab (n_b.db.n_b) / (2 lambda_b) n_a (x) n_a
      //         + sum_{a != b} theta_ab (n_a.db.n_b) n_a (x) n_b,
      // theta_ab = (tau_a - tau_b) / (lambda_a - lambda_b), and its limit
      // (D_aa - D_ab) / (2 lambda_a) for (nearly) equal eigenvalues.
      std::array<double, 3>  lambda_trial, tau;
      std::array<Tensor1, 3> n;
      Tensor2                C_e;
      for (unsigned int a = 0; a < 3; ++a)
        {
          lambda_trial[a] = principal[a].first;
          n[a] = F_e_trial * principal[a].second / std::sqrt(lambda_trial[a]);
          C_e[a][a] = std::exp(2.0 * principal_return.strain[a]);
        }
      // tau_a are the principal Mandel stresses at eps; H_ab = d tau_a /
      // d eps_b.
      const Tensor2 M = mandel_stress(C_e);
      Tensor2       H, D;
      for (unsigned int b = 0; b < 3; ++b)
        {
          Tensor2 dC_e;
          dC_e[b][b]       = 2.0 * C_e[b][b];
          const Tensor2 dM = mandel_stress_derivative(C_e, dC_e);
          for (unsigned int a = 0; a < 3; ++a)
            H[a][b] = dM[a][a];
        }
      for (unsigned int a = 0; a < 3; ++a)
        {
          tau[a] = M[a][a];
          for (unsigned int b = 0; b < 3; ++b)
            for (unsigned int c = 0; c < 3; ++c)
              D[a][b] += H[a][c] * principal_return.strain_derivative[c][b];
        }
      Tensor2 theta;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          if (a != b)
            {
              const double gap = lambda_trial[a] - lambda_trial[b];
              theta[a][b] = std::abs(gap) > 1e-7 * std::max(lambda_trial[a],
                                                            lambda_trial[b])
                              ? (tau[a] - tau[b]) / gap
                              : (D[a][a] - D[a][b]) / (2.0 * lambda_trial[a]);
            }

      Tensor2 tau_tensor;
      for (unsigned int a = 0; a < 3; ++a)
        tau_tensor += tau[a] * outer_product(n[a], n[a]);
      const Tensor2 F_inv_T = transpose(invert(F));
      P                     = tau_tensor * F_inv_T;
      const Tensor2 G_n     = invert(old.F_p);
      const Tensor2 C_p_inv = G_n * transpose(G_n);
      for (unsigned int kL = 0; kL < 9; ++kL)
        {
          const Tensor2 dF        = unit(kL);
          const Tensor2 dF_C_p_FT = dF * C_p_inv * transpose(F);
          const Tensor2 db        = dF_C_p_FT + transpose(dF_C_p_FT);
          Tensor2       db_n; // (n_a . db . n_b)
          for (unsigned int a = 0; a < 3; ++a)
            for (unsigned int b = 0; b < 3; ++b)
              db_n[a][b] = n[a] * db * n[b];
          Tensor2 dtau;
          for (unsigned int a = 0; a < 3; ++a)
            {
              double d_tau_a = 0.0;
              for (unsigned int b = 0; b < 3; ++b)
                d_tau_a += D[a][b] * db_n[b][b] / (2.0 * lambda_trial[b]);
              dtau += d_tau_a * outer_product(n[a], n[a]);
              for (unsigned int b = 0; b < 3; ++b)
                if (b != a)
                  dtau += theta[a][b] * db_n[a][b] * outer_product(n[a], n[b]);
            }
          const Tensor2 dP =
            dtau * F_inv_T - tau_tensor * F_inv_T * transpose(dF) * F_inv_T;
          for (unsigned int i = 0; i < 3; ++i)
            for (unsigned int J = 0; J < 3; ++J)
              (*A)[i][J][kL / 3][kL % 3] = dP[i][J];
        }
      return true;
    }
  } // namespace materials
} // namespace surfin
