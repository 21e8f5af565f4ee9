// The fracture-sensitive alpha of section 4.3.3: the scale of alpha
// against the averaged equivalent plastic strain (1 up to the onset 1.5,
// linear to the minimum factor at the failure strain), and its effect on
// the shape detection: a strip of 40 x 4 squares (each split in two right
// triangles) with a band of eps_p = 4 across its middle stays one body
// without separation and splits into two with it, the band's triangles
// removed; strain below the onset changes nothing. Bad parameters give an
// InputError naming the parameter.
#include <deal.II/base/parameter_handler.h>

#include <surfin/base/input_error.h>
#include <surfin/remeshing/alpha_shape_mesher.h>
#include <surfin/remeshing/material_separation.h>

#include <cmath>
#include <iostream>

using namespace surfin::remeshing;

int
main()
{
  MaterialSeparationParameters separation;
  separation.enable = true;
  std::cout << "alpha factor at eps_p = 0, 1.5, 2.25, 3, 5:";
  for (const double eps : {0.0, 1.5, 2.25, 3.0, 5.0})
    std::cout << ' ' << separation.alpha_factor(eps);
  std::cout << std::endl;

  // Points of the strip [0, 4] x [0, 0.4], spacing 0.1; eps_p per point.
  std::vector<Point2> X;
  std::vector<double> strain;
  for (unsigned int j = 0; j <= 4; ++j)
    for (unsigned int i = 0; i <= 40; ++i)
      {
        X.emplace_back(0.1 * i, 0.1 * j);
        strain.push_back(std::abs(0.1 * i - 2.0) < 0.15 ? 4.0 : 0.0);
      }
  AlphaShapeParameters alpha;
  alpha.alpha       = 1.2;
  alpha.length_mode = CharacteristicLength::constant;
  alpha.l_char      = 0.1;

  const auto mesh_with = [&](const MaterialSeparationParameters &s,
                             const double                        scale) {
    return generate_alpha_shape_mesh(
      X,
      {},
      alpha,
      {},
      MeshRegion::convex_hull,
      [&](const std::array<unsigned int, 3> &cell) {
        return s.alpha_factor(
          scale * (strain[cell[0]] + strain[cell[1]] + strain[cell[2]]) / 3.0);
      });
  };
  MaterialSeparationParameters off = separation;
  off.enable                       = false;
  for (const auto &[name, s, scale] :
       {std::tuple<const char *, MaterialSeparationParameters, double>{
          "without separation", off, 1.0},
        {"with separation, band eps_p = 4", separation, 1.0},
        {"with separation, band eps_p = 1.2 (below the onset)",
         separation,
         0.3}})
    {
      const Mesh mesh = mesh_with(s, scale);
      // Outer loops run counter-clockwise (positive area), holes clockwise.
      unsigned int bodies = 0;
      for (unsigned int k = 0; k + 1 < mesh.loop_starts.size(); ++k)
        {
          double area = 0.0;
          for (unsigned int e = mesh.loop_starts[k];
               e < mesh.loop_starts[k + 1];
               ++e)
            {
              const auto &a = X[mesh.boundary_edges[e][0]],
                         &b = X[mesh.boundary_edges[e][1]];
              area += 0.5 * (a[0] * b[1] - b[0] * a[1]);
            }
          bodies += area > 0.0;
        }
      std::cout << name << ": " << mesh.cells.size() << " triangles, "
                << mesh.loop_starts.size() - 1 << " boundary loops, " << bodies
                << (bodies == 1 ? " body" : " bodies") << std::endl;
    }

  for (const auto &[name, value] :
       {std::pair<std::string, std::string>{"failure strain", "1"},
        {"minimum factor", "0"}})
    {
      dealii::ParameterHandler prm;
      MaterialSeparationParameters::declare_parameters(prm);
      prm.set(name, value);
      try
        {
          MaterialSeparationParameters p;
          p.parse_parameters(prm);
          std::cout << name << " = " << value << " accepted (wrong)"
                    << std::endl;
        }
      catch (const surfin::InputError &error)
        {
          std::cout << error.what() << std::endl;
        }
    }
}
