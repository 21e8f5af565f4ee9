// The contact elements in ParaView's format: a contact run writes
// contact-NNNNN.vtu (the contact triangles in the current placement, with
// pressure, gaps, status and base body) at every output step and lists them
// in contact.pvd. Checked on the contact patch test (TRI3, PFEM; 21 contact
// elements at the end): each VTU holds one triangle per element of the
// contact-elements CSV of the same step, and the series lists every output
// step with its time.
#include "../file_tools.h"
#include "solid_test_tools.h"

#include <algorithm>
#include <regex>

int
main()
{
  const std::string folder = "results_vtu";
  test_tools::run_scene("contact_patch_test",
                        {"discretisation/element=TRI3",
                         "discretisation/method=PFEM",
                         "output/directory=" + folder,
                         "output/vtu every=1"});

  const std::string series = test_tools::file_content(folder + "/contact.pvd");
  const std::regex  record("timestep=\"([^\"]+)\"[^>]*file=\"([^\"]+)\"");
  for (auto it = std::sregex_iterator(series.begin(), series.end(), record);
       it != std::sregex_iterator();
       ++it)
    {
      const std::string file = (*it)[2];
      const std::string vtu  = test_tools::file_content(folder + "/" + file);
      std::smatch       counts;
      std::regex_search(vtu,
                        counts,
                        std::regex("NumberOfPoints=\"(\\d+)\" "
                                   "NumberOfCells=\"(\\d+)\""));
      const std::string csv = test_tools::file_content(
        folder + "/contact-elements-" +
        file.substr(std::string("contact-").size(), 5) + ".csv");
      const long rows = std::count(csv.begin(), csv.end(), '\n') - 1;
      std::cout << "t = " << (*it)[1] << ": " << file << ", " << counts[2]
                << " triangles (" << counts[1]
                << " patch vertices), contact elements in the CSV " << rows
                << "; fields pressure, normal_gap, tangential_gap, status, "
                   "base_body present: "
                << (vtu.find("Name=\"pressure\"") != std::string::npos &&
                        vtu.find("Name=\"normal_gap\"") != std::string::npos &&
                        vtu.find("Name=\"tangential_gap\"") !=
                          std::string::npos &&
                        vtu.find("Name=\"status\"") != std::string::npos &&
                        vtu.find("Name=\"base_body\"") != std::string::npos
                      ? "yes"
                      : "no")
                << std::endl;
    }
}
