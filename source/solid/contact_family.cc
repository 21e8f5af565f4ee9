#include <surfin/base/input_error.h>
#include <surfin/solid/contact_family.h>

#include <algorithm>

namespace surfin
{
  namespace solid
  {
    namespace
    {
      // Switching tolerance of the indicators over the base length: far
      // below the gaps of a contact (about alpha_stab L p / E), far above
      // round-off.
      constexpr double switching_tolerance = 1e-8;
    } // namespace


    void
    ContactParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      prm.enter_subsection("contact");
      prm.declare_entry("enable",
                        "false",
                        dealii::Patterns::Bool(),
                        "Contact between the bodies of the scene by the "
                        "contact domain method (section 4.2).");
      prm.declare_entry("alpha stab",
                        "0.01",
                        dealii::Patterns::Double(0),
                        "alpha_stab of the interior penalty tau = alpha_stab "
                        "L / E_min (4.41): the regularisation of the "
                        "stabilised Lagrange multipliers; small values "
                        "enforce the gap more strictly.");
      prm.declare_entry("friction coefficient",
                        "0",
                        dealii::Patterns::Double(0),
                        "Coulomb coefficient mu of stick (4.40) and slip "
                        "(2.52); 0: frictionless.");
      prm.declare_entry("freeze active set after",
                        "4",
                        dealii::Patterns::Integer(1),
                        "Newton iterations after which the active set "
                        "stays as it is for the rest of the step, so that "
                        "an element at the edge of the contact zone cannot "
                        "switch forever (with 10, the whole roller of "
                        "hertz_cylinder.prm and frictional loads cycled "
                        "until the time step collapsed).");
      prm.declare_entry(
        "active set releases",
        "2",
        dealii::Patterns::Integer(0),
        "A step whose Newton iteration converged on a frozen active set "
        "that its converged state contradicts (an active element in "
        "tension, an open one that penetrates, stick beyond the slip limit "
        "or slip inside it) releases the set and iterates on, this many "
        "times; after that such a step fails and is retried with a smaller "
        "dt. 0 accepts the contradicted set (up to -135 MPa of tension at "
        "the contact edge in the asperity scene, against 175 MPa of "
        "pressure).");
      prm.declare_entry(
        "active set prediction",
        "gaps and tractions",
        dealii::Patterns::Selection("gaps and tractions|gaps|none"),
        "The statuses of each step's first Newton iteration. gaps and "
        "tractions: from the effective gaps extrapolated over the step "
        "(4.47), their values at the start of the step on the new contact "
        "mesh plus their change over the last step, from the points' motion "
        "and the stress rate they carry (the thesis); gaps: the same "
        "without the change of the tractions; none: from the effective "
        "gaps at the start of the step, so that a contact that closes or "
        "opens during the step is found only by the Newton iterations. "
        "Measured in doc/pfem_solid.md: where a gap closes in rigid motion "
        "the prediction is exact (no status corrected, against all "
        "interface elements without it); on the whole asperity scene it "
        "corrects 14 % fewer statuses (gaps alone 28 %) but does not make "
        "the run cheaper.");
      prm.enter_subsection("contact mesh");
      remeshing::ContactMeshParameters::declare_parameters(prm);
      prm.leave_subsection();
      prm.leave_subsection();
    }


    void
    ContactParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      in_subsection(prm, "contact", [&]() {
        enable                  = prm.get_bool("enable");
        alpha_stab              = prm.get_double("alpha stab");
        friction_coefficient    = prm.get_double("friction coefficient");
        freeze_active_set_after = prm.get_integer("freeze active set after");
        active_set_releases     = prm.get_integer("active set releases");
        const std::string prediction = prm.get("active set prediction");
        predict_gaps                 = prediction != "none";
        predict_tractions            = prediction == "gaps and tractions";
        require_parameter(alpha_stab > 0.0,
                          "alpha stab",
                          "must be positive (tau = alpha_stab L / E_min)");
        in_subsection(prm, "contact mesh", [&]() {
          mesh.parse_parameters(prm);
        });
      });
    }


    ContactFamily::ContactFamily(const ContactParameters &parameters,
                                 const double             E_min)
        : parameters(parameters)
        , E_min(E_min)
    {
    }


    bool
    ContactFamily::rebuild(const std::vector<remeshing::Point2> &X_n,
                           const remeshing::Mesh                &bulk,
                           const std::vector<unsigned int>      &body)
    {
      const auto previous = coupling_triangles();
      X                   = X_n;
      try
        {
          mesh =
            remeshing::generate_contact_mesh(X, bulk, body, parameters.mesh);
        }
      catch (const remeshing::ContactMeshFailure &failure)
        {
          throw StepFailure(failure.what());
        }
      base_cells.clear();
      elements.clear();
      std::vector<remeshing::ContactCell> kept;
      self_contact.clear();
      for (const auto &cell : mesh.cells)
        {
          const auto &corners = bulk.cells[cell.base_cell];
          // An opposite node that is a corner of the base cell gives no
          // contact (the filters leave none, but a folded boundary could).
          if (std::count(corners.begin(), corners.end(), cell.nodes[2]) > 0)
            continue;
          kept.push_back(cell);
          self_contact.push_back(body[cell.nodes[0]] == body[cell.nodes[2]]);
          base_cells.push_back(corners);
          elements.emplace_back(
            std::array<dealii::Point<2>, 3>{
              {X[cell.nodes[0]], X[cell.nodes[1]], X[cell.nodes[2]]}},
            parameters.alpha_stab,
            E_min);
        }
      mesh.cells = std::move(kept);
      statuses.assign(elements.size(), contact::ContactStatus::inactive);
      slip_directions.assign(elements.size(), 1.0);
      last_quantities.assign(elements.size(), contact::ContactQuantities());
      initial_statuses.assign(elements.size(),
                              contact::ContactStatus::inactive);
      start_step();
      return coupling_triangles() != previous;
    }


    std::vector<std::array<unsigned int, 3>>
    ContactFamily::coupling_triangles() const
    {
      std::vector<std::array<unsigned int, 3>> triangles;
      for (unsigned int k = 0; k < mesh.cells.size(); ++k)
        {
          const auto &[a, b, c]      = mesh.cells[k].nodes;
          const auto        &corners = base_cells[k];
          const unsigned int e = corners[0] != a && corners[0] != b ? corners[0]
                                 : corners[1] != a && corners[1] != b
                                   ? corners[1]
                                   : corners[2];
          triangles.push_back({{a, b, c}});
          triangles.push_back({{a, c, e}});
        }
      return triangles;
    }


    void
    ContactFamily::start_step()
    {
      frozen    = false;
      changed   = false;
      predicted = false;
      first_assembly.assign(elements.size(), true);
    }


    void
    ContactFamily::predict_statuses(
      const CellKernel                                 &kernel_of,
      const CellHistory                                &history_of,
      const PointValues                                &start,
      const PointVelocity                              &velocity,
      const std::vector<dealii::SymmetricTensor<2, 2>> &stress_rate,
      const double                                      dt)
    {
      if (!parameters.predict_gaps)
        return;
      const bool tractions = parameters.predict_tractions;
      for (unsigned int k = 0; k < elements.size(); ++k)
        {
          const unsigned int base    = mesh.cells[k].base_cell;
          const auto        &corners = base_cells[k];
          const auto         sigma   = base_cell_stress(
            kernel_of(base), history_of(base), X, corners, start);
          dealii::SymmetricTensor<2, 2> stress_change;
          if (tractions)
            for (const unsigned int p : corners)
              stress_change += (dt / 3.0) * stress_rate[p];

          const auto                         &nodes = mesh.cells[k].nodes;
          std::array<dealii::Tensor<1, 2>, 3> du, du_before;
          for (unsigned int i = 0; i < 3; ++i)
            {
              double phi;
              start(nodes[i], du[i], phi);
              du_before[i] = du[i] - dt * velocity(nodes[i]);
            }
          const auto now = elements[k].evaluate(du, sigma);
          const auto before =
            elements[k].evaluate(du_before, sigma - stress_change);
          contact::ContactQuantities prediction = now;
          prediction.effective_normal_gap =
            2.0 * now.effective_normal_gap - before.effective_normal_gap;
          prediction.effective_tangential_gap =
            2.0 * now.effective_tangential_gap -
            before.effective_tangential_gap;
          statuses[k] = contact::ContactDomainElement::indicated_status(
            prediction,
            parameters.friction_coefficient,
            statuses[k],
            switching_tolerance * elements[k].base_length());
          slip_directions[k] =
            prediction.effective_tangential_gap < 0.0 ? -1.0 : 1.0;
        }
      predicted = true;
    }


    bool
    ContactFamily::active_set_changed()
    {
      const bool result = changed;
      changed           = false;
      return result;
    }


    unsigned int
    ContactFamily::n_active() const
    {
      return std::count_if(statuses.begin(),
                           statuses.end(),
                           [](const contact::ContactStatus status) {
                             return status != contact::ContactStatus::inactive;
                           });
    }


    ContactStatistics
    ContactFamily::statistics() const
    {
      ContactStatistics result;
      result.n_elements = elements.size();
      bool first        = true;
      for (unsigned int k = 0; k < elements.size(); ++k)
        if (statuses[k] != initial_statuses[k])
          ++result.n_corrected;
      for (unsigned int k = 0; k < elements.size(); ++k)
        if (statuses[k] != contact::ContactStatus::inactive)
          {
            const double pressure = -last_quantities[k].normal_multiplier;
            ++result.n_active;
            if (self_contact[k])
              ++result.n_active_self_contact;
            result.min_pressure =
              first ? pressure : std::min(result.min_pressure, pressure);
            result.max_pressure =
              first ? pressure : std::max(result.max_pressure, pressure);
            first = false;
          }
      return result;
    }


    unsigned int
    ContactFamily::n_contradicted_statuses() const
    {
      // Contradictions within 1 % of the largest effective normal gap of
      // the active elements (2 tau times their largest pressure) are
      // accepted: they are the contact edge's own round-off-sized switching.
      double largest = 0.0;
      for (unsigned int k = 0; k < elements.size(); ++k)
        if (statuses[k] != contact::ContactStatus::inactive)
          largest = std::max(largest,
                             std::abs(last_quantities[k].effective_normal_gap));
      unsigned int n = 0;
      for (unsigned int k = 0; k < elements.size(); ++k)
        if (contact::ContactDomainElement::indicated_status(
              last_quantities[k],
              parameters.friction_coefficient,
              statuses[k],
              std::max(switching_tolerance * elements[k].base_length(),
                       0.01 * largest)) != statuses[k])
          ++n;
      return n;
    }


    void
    ContactFamily::assemble(const unsigned int           k,
                            const ElementKernel         &kernel,
                            const QuadratureHistory     &history,
                            const PointValues           &values,
                            const unsigned int           n_components,
                            std::array<unsigned int, 4> &points,
                            dealii::Vector<double>      &residual,
                            dealii::FullMatrix<double>  *tangent)
    {
      const auto &nodes   = mesh.cells[k].nodes;
      const auto &corners = base_cells[k];
      points[0]           = nodes[0];
      points[1]           = nodes[1];
      points[2]           = nodes[2];
      for (const unsigned int p : corners)
        if (p != nodes[0] && p != nodes[1])
          points[3] = p;

      std::array<dealii::Tensor<1, 2>, 4> du;
      std::array<double, 4>               phi;
      for (unsigned int i = 0; i < 4; ++i)
        values(points[i], du[i], phi[i]);

      // The base cell's stress, and where its corners are among the
      // element's points (to chain its derivatives).
      CornerStressDerivatives d_sigma;
      const auto              sigma = base_cell_stress(
        kernel, history, X, corners, values, tangent ? &d_sigma : nullptr);
      std::array<unsigned int, 3> corner_point;
      for (unsigned int v = 0; v < 3; ++v)
        corner_point[v] =
          std::find(points.begin(), points.end(), corners[v]) - points.begin();

      const std::array<dealii::Tensor<1, 2>, 3> du_abc = {
        {du[0], du[1], du[2]}};
      const auto &element = elements[k];
      last_quantities[k]  = element.evaluate(du_abc, sigma);
      const bool first    = first_assembly[k];
      first_assembly[k]   = false;
      if (!frozen && !(first && predicted))
        {
          const auto status = contact::ContactDomainElement::indicated_status(
            last_quantities[k],
            parameters.friction_coefficient,
            statuses[k],
            switching_tolerance * element.base_length());
          const double direction =
            last_quantities[k].tangential_multiplier < 0.0 ? -1.0 : 1.0;
          changed = changed || status != statuses[k] ||
                    (status == contact::ContactStatus::slip &&
                     direction != slip_directions[k]);
          statuses[k]        = status;
          slip_directions[k] = direction;
        }
      if (first)
        initial_statuses[k] = statuses[k];

      std::array<double, 6>      r;
      dealii::FullMatrix<double> K_u, K_sigma;
      element.assemble(du_abc,
                       sigma,
                       statuses[k],
                       parameters.friction_coefficient,
                       r,
                       K_u,
                       K_sigma,
                       slip_directions[k]);
      const unsigned int n = 4 * n_components;
      residual.reinit(n);
      for (unsigned int i = 0; i < 6; ++i)
        residual[(i / 2) * n_components + i % 2] = r[i];
      if (!tangent)
        return;
      tangent->reinit(n, n);
      for (unsigned int i = 0; i < 6; ++i)
        {
          const unsigned int row = (i / 2) * n_components + i % 2;
          for (unsigned int j = 0; j < 6; ++j)
            (*tangent)(row, (j / 2) * n_components + j % 2) += K_u(i, j);
          // Through the bulk stress to the base cell's unknowns.
          for (unsigned int v = 0; v < 3; ++v)
            for (unsigned int c = 0; c < n_components; ++c)
              {
                const auto &ds = d_sigma[v][c];
                (*tangent)(row, corner_point[v] * n_components + c) +=
                  K_sigma(i, 0) * ds[0][0] + K_sigma(i, 1) * ds[1][1] +
                  K_sigma(i, 2) * ds[0][1];
              }
        }
    }


    dealii::SymmetricTensor<2, 2>
    base_cell_stress(const ElementKernel                  &kernel,
                     const QuadratureHistory              &history,
                     const std::vector<remeshing::Point2> &X,
                     const std::array<unsigned int, 3>    &corners,
                     const ContactFamily::PointValues     &values,
                     CornerStressDerivatives              *d_sigma)
    {
      std::array<dealii::Point<2>, 3>     X_corners;
      std::array<dealii::Tensor<1, 2>, 3> du;
      std::array<double, 3>               phi;
      for (unsigned int v = 0; v < 3; ++v)
        {
          X_corners[v] = X[corners[v]];
          values(corners[v], du[v], phi[v]);
        }
      dealii::SymmetricTensor<2, 2> sigma;
      kernel.centre_stress(X_corners, history, du, phi, sigma, d_sigma);
      return sigma;
    }
  } // namespace solid
} // namespace surfin
