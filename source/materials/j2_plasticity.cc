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

      /**
       * Solve A X = B in place (B becomes X) by Gaussian elimination with
       * partial pivoting; a (numerically) singular A is a failed return
       * map, not an abort. Fixed sizes on the stack: the return map runs
       * at every plastic quadrature point in every Newton iteration.
       */
      template <std::size_t n, std::size_t n_rhs>
      void
      solve_in_place(std::array<std::array<double, n>, n>     &A,
                     std::array<std::array<double, n_rhs>, n> &B)
      {
        for (unsigned int c = 0; c < n; ++c)
          {
            unsigned int pivot = c;
            for (unsigned int r = c + 1; r < n; ++r)
              if (std::abs(A[r][c]) > std::abs(A[pivot][c]))
                pivot = r;
            if (!(std::abs(A[pivot][c]) > 1e-300))
              throw ReturnMappingFailure(
                "the Jacobian of the J2 return map is singular");
            std::swap(A[c], A[pivot]);
            std::swap(B[c], B[pivot]);
            for (unsigned int r = c + 1; r < n; ++r)
              {
                const double factor = A[r][c] / A[c][c];
                for (unsigned int j = c; j < n; ++j)
                  A[r][j] -= factor * A[c][j];
                for (unsigned int j = 0; j < n_rhs; ++j)
                  B[r][j] -= factor * B[c][j];
              }
          }
        for (unsigned int c = n; c-- > 0;)
          for (unsigned int j = 0; j < n_rhs; ++j)
            {
              double value = B[c][j];
              for (unsigned int k = c + 1; k < n; ++k)
                value -= A[c][k] * B[k][j];
              B[c][j] = value / A[c][c];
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


    J2Plasticity::StressCoefficients
    J2Plasticity::stress_coefficients(const double J_e, const double I_1) const
    {
      StressCoefficients k;
      if (energy_type == ElasticEnergy::neo_hooke)
        {
          // (4.62): M = mu C_e + (lambda (J_e^2 - 1) / 2 - mu) I.
          k.a   = mu;
          k.b   = 0.5 * lambda * (J_e * J_e - 1.0) - mu;
          k.b_J = lambda * J_e;
          return k;
        }
      // (3.24): M = c C_e + (K (J_e - 1) J_e - c I_1 / 3) I, c = mu
      // J_e^{-2/3}.
      k.a   = mu / std::cbrt(J_e * J_e);
      k.a_J = -2.0 / 3.0 * k.a / J_e;
      k.b   = kappa * (J_e - 1.0) * J_e - k.a * I_1 / 3.0;
      k.b_J = kappa * (2.0 * J_e - 1.0) - k.a_J * I_1 / 3.0;
      k.b_I = -k.a / 3.0;
      return k;
    }


    void
    J2Plasticity::principal_mandel_stress(
      const std::array<double, 3>          &eps,
      std::array<double, 3>                &tau,
      std::array<std::array<double, 3>, 3> *dtau_deps) const
    {
      // C_e = diag(exp(2 eps_a)): J_e = exp(sum eps_a), dJ_e/d eps_b = J_e,
      // dC_e,a/d eps_b = 2 C_e,a delta_ab.
      std::array<double, 3> C;
      double                I_1 = 0.0;
      for (unsigned int a = 0; a < 3; ++a)
        {
          C[a] = std::exp(2.0 * eps[a]);
          I_1 += C[a];
        }
      const double J_e = std::exp(eps[0] + eps[1] + eps[2]);
      const auto   k   = stress_coefficients(J_e, I_1);
      for (unsigned int a = 0; a < 3; ++a)
        tau[a] = k.a * C[a] + k.b;
      if (dtau_deps)
        for (unsigned int b = 0; b < 3; ++b)
          {
            const double da = k.a_J * J_e + 2.0 * k.a_I * C[b];
            const double db = k.b_J * J_e + 2.0 * k.b_I * C[b];
            for (unsigned int a = 0; a < 3; ++a)
              (*dtau_deps)[a][b] =
                da * C[a] + db + (a == b ? 2.0 * k.a * C[b] : 0.0);
          }
    }


    J2Plasticity::StressCoefficients
    J2Plasticity::stress_coefficients(const Tensor2 &F_e) const
    {
      return stress_coefficients(determinant(F_e), scalar_product(F_e, F_e));
    }


    void
    J2Plasticity::elastic_response(const Tensor2            &F,
                                   const Tensor2            &G,
                                   const Tensor2            &F_e,
                                   const StressCoefficients &k,
                                   Tensor2                  &P,
                                   Tensor<4, 3>             *A) const
    {
      // With M = a C_e + b I and F_e^{-T} C_e = F_e, (4.63) is
      //   P = F_e^{-T} M G^T = a X + b Y,  X = F C_p^{-1}, Y = F^{-T},
      // (G = F_p^{-1}, C_p^{-1} = G G^T), and at fixed F_p
      //   dJ_e/dF = J_e Y, dI_1/dF = 2 X, dX_iJ/dF_mk = delta_im C_p^-1_kJ,
      //   dY_iJ/dF_mk = -Y_ik Y_mJ.
      const double J_e = determinant(F_e);
      if (!(J_e > 0.0))
        throw std::domain_error("det F_e <= 0");
      const Tensor2 C_p_inv = G * transpose(G);
      const Tensor2 X       = F * C_p_inv;
      const Tensor2 Y       = transpose(invert(F));
      P                     = k.a * X + k.b * Y;
      if (!A)
        return;
      const Tensor2 dA = (k.a_J * J_e) * Y + (2.0 * k.a_I) * X;
      const Tensor2 dB = (k.b_J * J_e) * Y + (2.0 * k.b_I) * X;
      for (unsigned int i = 0; i < 3; ++i)
        for (unsigned int J = 0; J < 3; ++J)
          for (unsigned int m = 0; m < 3; ++m)
            for (unsigned int n = 0; n < 3; ++n)
              (*A)[i][J][m][n] = X[i][J] * dA[m][n] + Y[i][J] * dB[m][n] +
                                 (i == m ? k.a * C_p_inv[n][J] : 0.0) -
                                 k.b * Y[i][n] * Y[m][J];
    }


    Tensor2
    J2Plasticity::piola_stress(const Tensor2      &F,
                               const PlasticState &state) const
    {
      const Tensor2 G   = invert(state.F_p);
      const Tensor2 F_e = F * G;
      Tensor2       P;
      elastic_response(F, G, F_e, stress_coefficients(F_e), P, nullptr);
      return P;
    }


    double
    J2Plasticity::yield_function(const Tensor2            &F_e,
                                 const StressCoefficients &k,
                                 const double              eps_p) const
    {
      // dev M = a dev C_e.
      return sqrt_3_2 * k.a * deviator(transpose(F_e) * F_e).norm() -
             hardening_law.yield_stress(eps_p);
    }


    double
    J2Plasticity::yield_function(const Tensor2      &F,
                                 const PlasticState &state) const
    {
      const Tensor2 F_e = F * invert(state.F_p);
      return yield_function(F_e, stress_coefficients(F_e), state.eps_p);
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

      using Jacobian = std::array<std::array<double, 4>, 4>;
      // Residual, and if @p jacobian is not null dR/dx.
      PrincipalReturn result;
      const auto      evaluate = [&](const std::array<double, 4> &y,
                                Jacobian                    *jacobian) {
        std::array<double, 3>                tau;
        std::array<std::array<double, 3>, 3> dtau;
        principal_mandel_stress({{y[0], y[1], y[2]}},
                                tau,
                                jacobian ? &dtau : nullptr);
        const double          mean_tau = (tau[0] + tau[1] + tau[2]) / 3.0;
        std::array<double, 3> s;
        double                s_norm = 0.0;
        for (unsigned int a = 0; a < 3; ++a)
          {
            s[a] = tau[a] - mean_tau;
            s_norm += s[a] * s[a];
          }
        s_norm = std::sqrt(s_norm);
        for (unsigned int a = 0; a < 3; ++a)
          result.direction[a] = s[a] / s_norm;
        const double          eps_p = eps_p_old + y[3];
        std::array<double, 4> R;
        for (unsigned int a = 0; a < 3; ++a)
          R[a] = y[a] - eps_trial[a] + sqrt_3_2 * y[3] * result.direction[a];
        R[3] = (sqrt_3_2 * s_norm - hardening_law.yield_stress(eps_p)) / mu;
        if (jacobian)
          {
            for (unsigned int b = 0; b < 3; ++b)
              {
                const double mean_dtau =
                  (dtau[0][b] + dtau[1][b] + dtau[2][b]) / 3.0;
                std::array<double, 3> ds;
                double                n_ds = 0.0;
                for (unsigned int c = 0; c < 3; ++c)
                  {
                    ds[c] = dtau[c][b] - mean_dtau;
                    n_ds += result.direction[c] * ds[c];
                  }
                for (unsigned int a = 0; a < 3; ++a)
                  (*jacobian)[a][b] = (a == b ? 1.0 : 0.0) +
                                      sqrt_3_2 * y[3] *
                                        (ds[a] - result.direction[a] * n_ds) /
                                        s_norm;
                (*jacobian)[3][b] = sqrt_3_2 * n_ds / mu;
              }
            for (unsigned int a = 0; a < 3; ++a)
              (*jacobian)[a][3] = sqrt_3_2 * result.direction[a];
            (*jacobian)[3][3] = -hardening_law.hardening_slope(eps_p) / mu;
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
      Jacobian jacobian;
      auto [R, norm] = evaluate(x, &jacobian);
      // The solution and, from the Jacobian at it, d eps / d eps_trial
      // (dR/d eps_trial = -I in the first three rows).
      const auto converged = [&]() {
        result.delta_eps = x[3];
        for (unsigned int a = 0; a < 3; ++a)
          result.strain[a] = x[a];
        std::array<std::array<double, 3>, 4> d_x{};
        for (unsigned int b = 0; b < 3; ++b)
          d_x[b][b] = 1.0;
        solve_in_place(jacobian, d_x);
        for (unsigned int a = 0; a < 3; ++a)
          for (unsigned int b = 0; b < 3; ++b)
            result.strain_derivative[a][b] = d_x[a][b];
        return result;
      };
      for (unsigned int iteration = 0; iteration < 30; ++iteration)
        {
          if (!std::isfinite(norm))
            break;
          if (norm <= tolerance)
            return converged();
          std::array<std::array<double, 1>, 4> correction;
          for (unsigned int i = 0; i < 4; ++i)
            correction[i][0] = -R[i];
          Jacobian factorised = jacobian;
          solve_in_place(factorised, correction);
          // Each trial is evaluated with its Jacobian: the exponentials of
          // the stress cost far more than the Jacobian, and the trial is
          // nearly always taken.
          const double previous_norm = norm;
          double       step          = 1.0;
          for (unsigned int halving = 0; halving < 20; ++halving, step *= 0.5)
            {
              std::array<double, 4> y = x;
              for (unsigned int i = 0; i < 4; ++i)
                y[i] += step * correction[i][0];
              Jacobian   trial_jacobian;
              const auto trial_evaluation = evaluate(y, &trial_jacobian);
              if (trial_evaluation.second < previous_norm || halving == 19)
                {
                  x                 = y;
                  std::tie(R, norm) = trial_evaluation;
                  jacobian          = trial_jacobian;
                  break;
                }
            }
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
      const Tensor2 G_n       = invert(old.F_p);
      const Tensor2 F_e_trial = F * G_n;

      // Below this the trial state counts as elastic: the round-off of a
      // converged plastic state (|Phi| about 1e-13 mu) must not start a
      // vanishing plastic step. The elastic step keeps F_p and eps_p.
      // The trial state's coefficients serve the yield check and, if the
      // step is elastic, the stress.
      const StressCoefficients k_trial = stress_coefficients(F_e_trial);
      const double trial = yield_function(F_e_trial, k_trial, old.eps_p);
      if (trial <= 1e-10 * std::max(hardening_law.yield_stress(old.eps_p), mu))
        {
          updated = old;
          elastic_response(F, G_n, F_e_trial, k_trial, P, A);
          return false;
        }

      // The return map in the principal axes of the trial C_e. The elastic
      // energy is isotropic, so the solution of {F_p = exp(sqrt(3/2) Delta
      // eps_p N) . F_p,n, Phi = 0} has N coaxial with C_e,trial = F_p,n^{-T}
      // C F_p,n^{-1}: with eps = ln U_e the principal elastic logarithmic
      // strains, eps = eps_trial - sqrt(3/2) Delta eps_p n(eps), det F_e
      // stays that of the trial state, and four scalar unknowns remain
      // (Simo 1992, CMAME 99, exponential return in principal stretches).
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
        {
          updated = old;
          elastic_response(F, G_n, F_e_trial, k_trial, P, A);
          return false;
        }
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
      std::array<double, 3>  lambda_trial;
      std::array<Tensor1, 3> n;
      for (unsigned int a = 0; a < 3; ++a)
        {
          lambda_trial[a] = principal[a].first;
          n[a] = F_e_trial * principal[a].second / std::sqrt(lambda_trial[a]);
        }
      // tau_a are the principal Mandel stresses at eps; H_ab = d tau_a /
      // d eps_b.
      std::array<double, 3>                tau;
      std::array<std::array<double, 3>, 3> H;
      principal_mandel_stress(principal_return.strain, tau, &H);
      Tensor2 D;
      for (unsigned int a = 0; a < 3; ++a)
        for (unsigned int b = 0; b < 3; ++b)
          for (unsigned int c = 0; c < 3; ++c)
            D[a][b] += H[a][c] * principal_return.strain_derivative[c][b];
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
      const Tensor2 F_inv = invert(F);
      P                   = tau_tensor * transpose(F_inv);
      // Along dF = e_k (x) e_L: db = dF C_p,n^-1 F^T + its transpose, so
      // that n_a.db.n_b = n_a,k w_L.n_b + w_L.n_a n_b,k with w_L the row L
      // of W = C_p,n^-1 F^T; d(tau F^-T) = dtau F^-T - P dF^T F^-T, with
      // (n_a (x) n_b) F^-T = n_a (x) F^-1 n_b.
      const Tensor2          W = G_n * transpose(G_n) * transpose(F);
      std::array<Tensor1, 3> m;
      Tensor2                w_n; // w_n[L][b] = w_L . n_b
      for (unsigned int b = 0; b < 3; ++b)
        {
          m[b] = F_inv * n[b];
          for (unsigned int L = 0; L < 3; ++L)
            w_n[L][b] = W[L] * n[b];
        }
      for (unsigned int k = 0; k < 3; ++k)
        for (unsigned int L = 0; L < 3; ++L)
          {
            Tensor2 db_n; // (n_a . db . n_b)
            for (unsigned int a = 0; a < 3; ++a)
              for (unsigned int b = 0; b < 3; ++b)
                db_n[a][b] = n[a][k] * w_n[L][b] + w_n[L][a] * n[b][k];
            // dtau = sum_ab psi_ab n_a (x) n_b.
            Tensor2 psi;
            for (unsigned int a = 0; a < 3; ++a)
              for (unsigned int b = 0; b < 3; ++b)
                if (a == b)
                  for (unsigned int c = 0; c < 3; ++c)
                    psi[a][a] += D[a][c] * db_n[c][c] / (2.0 * lambda_trial[c]);
                else
                  psi[a][b] = theta[a][b] * db_n[a][b];
            Tensor2 dP;
            for (unsigned int a = 0; a < 3; ++a)
              for (unsigned int b = 0; b < 3; ++b)
                dP += psi[a][b] * outer_product(n[a], m[b]);
            for (unsigned int i = 0; i < 3; ++i)
              for (unsigned int J = 0; J < 3; ++J)
                (*A)[i][J][k][L] = dP[i][J] - P[i][L] * F_inv[J][k];
          }
      return true;
    }
  } // namespace materials
} // namespace surfin
