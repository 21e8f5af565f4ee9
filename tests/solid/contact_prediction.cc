// The active-set prediction (4.47): two blocks of the contact patch test
// (non-matching 10 x 10 and 11 x 11 meshes, E = 2e6, nu = 0) start 0.015
// apart, and the top edge moves down by 0.115 (the patch test's 0.1 once the
// gap is closed) at a constant rate, in steps of 0.1 at first. Until the
// blocks touch, the upper one moves rigidly; the gap closes within the
// second step (t = 0.13). The extrapolated effective gaps are then exact:
// at the start of that step every interface element is open by 0.0035 and
// closes by the step's 0.0115, so the prediction sets them all active, and
// afterwards the uniform pressure rises linearly with the stress rate the
// points carry. So with the prediction the Newton iterations correct no
// status at all; without it they correct every interface element once, in
// the closing step. Both converge to the same state: the prediction
// changes where the iterations start, not the solution (top reaction equal
// to 1e-8, relative). Checked in FEM and PFEM mode for TRI3 and P1P1.
#include "solid_test_tools.h"

#include <iomanip>

int
main()
{
  const std::vector<std::pair<std::string, std::string>> runs = {
    {"TRI3", "FEM"}, {"TRI3", "PFEM"}, {"P1P1", "FEM"}, {"P1P1", "PFEM"}};
  const std::vector<std::string> predictions = {"gaps and tractions",
                                                "gaps",
                                                "none"};
  for (const auto &[element, method] : runs)
    {
      std::vector<surfin::solid::RunSummary> summaries;
      for (const auto &prediction : predictions)
        summaries.push_back(
          test_tools::run_scene("contact_patch_test",
                                {"discretisation/element=" + element,
                                 "discretisation/method=" + method,
                                 "contact blocks/initial gap=0.015",
                                 "contact blocks/top displacement=-0.115",
                                 "time/initial time step=0.1",
                                 "time/output interval=0.5",
                                 "contact/active set prediction=" + prediction,
                                 "output/directory=results",
                                 "output/vtu every=0"}));
      std::cout << element << " " << method << ":" << std::endl;
      const double reference = summaries.back().final_reaction_force;
      for (unsigned int i = 0; i < predictions.size(); ++i)
        {
          const auto &summary = summaries[i];
          std::cout << "  prediction " << predictions[i] << ": completed "
                    << (summary.completed ? "yes" : "no") << ", "
                    << summary.n_steps << " steps, "
                    << summary.n_newton_iterations
                    << " Newton iterations, statuses corrected by Newton "
                    << summary.n_contact_corrections << " (active at the end "
                    << summary.contact.n_active << ")";
          if (i + 1 < predictions.size())
            std::cout << ", reaction equal to 1e-8: "
                      << (std::abs(summary.final_reaction_force / reference -
                                   1.0) < 1e-8
                            ? "yes"
                            : "no");
          std::cout << std::endl;
        }
    }
}
