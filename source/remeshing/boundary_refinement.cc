#include <surfin/remeshing/boundary_refinement.h>

#include <algorithm>
#include <cmath>

namespace surfin
{
  namespace remeshing
  {
    std::vector<Vector2>
    boundary_vertex_normals(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &boundary_edges)
    {
      std::vector<Vector2>      normals(X.size());
      std::vector<unsigned int> n_edges(X.size(), 0);
      for (const auto &edge : boundary_edges)
        {
          const Vector2 t      = X[edge[1]] - X[edge[0]];
          const double  length = t.norm();
          if (!(length > 0.0))
            continue;
          // The body lies on the left of a -> b: outward is (t_y, -t_x).
          const Vector2 n({t[1] / length, -t[0] / length});
          for (const unsigned int p : edge)
            {
              normals[p] += n;
              ++n_edges[p];
            }
        }
      for (unsigned int p = 0; p < X.size(); ++p)
        {
          const double length = normals[p].norm();
          normals[p] =
            n_edges[p] == 2 && length > 0.0 ? normals[p] / length : Vector2();
        }
      return normals;
    }


    bool
    lies_outside_previous_boundary(const std::vector<Point2>         &X,
                                   const std::array<unsigned int, 3> &cell,
                                   const std::vector<Vector2>        &normals)
    {
      for (const unsigned int p : cell)
        if (normals[p].norm_square() == 0.0)
          return false;
      const Point2 centre((X[cell[0]][0] + X[cell[1]][0] + X[cell[2]][0]) / 3.0,
                          (X[cell[0]][1] + X[cell[1]][1] + X[cell[2]][1]) /
                            3.0);
      const auto   angle = [](const Vector2 &u, const Vector2 &v) {
        const double cosine = (u * v) / (u.norm() * v.norm());
        return std::acos(std::clamp(cosine, -1.0, 1.0));
      };
      for (unsigned int k = 0; k < 3; ++k)
        {
          const Vector2 &n = normals[cell[k]];
          // Criterion 1.
          if ((X[cell[k]] - centre) * n < 0.0)
            return true;
          // Criterion 2.
          const Vector2 a      = X[cell[(k + 1) % 3]] - X[cell[k]];
          const Vector2 b      = X[cell[(k + 2) % 3]] - X[cell[k]];
          const double  phi_ab = angle(a, b);
          if (angle(n, a) < phi_ab && angle(n, b) < phi_ab)
            return true;
        }
      return false;
    }


    unsigned int
    remove_cells_outside_previous_boundary(
      const std::vector<Point2>                      &X,
      const std::vector<std::array<unsigned int, 2>> &previous_boundary,
      Mesh                                           &mesh)
    {
      const std::vector<Vector2> normals =
        boundary_vertex_normals(X, previous_boundary);
      const auto end =
        std::remove_if(mesh.cells.begin(),
                       mesh.cells.end(),
                       [&](const std::array<unsigned int, 3> &cell) {
                         return lies_outside_previous_boundary(X,
                                                               cell,
                                                               normals);
                       });
      const unsigned int n_removed = mesh.cells.end() - end;
      if (n_removed > 0)
        {
          // Erasing keeps the canonical order of the rest.
          mesh.cells.erase(end, mesh.cells.end());
          extract_boundary(mesh);
        }
      return n_removed;
    }
  } // namespace remeshing
} // namespace surfin
