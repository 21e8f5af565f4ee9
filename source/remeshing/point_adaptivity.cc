#include <deal.II/base/exceptions.h>
#include <deal.II/base/patterns.h>
#include <deal.II/base/types.h>
#include <deal.II/base/utilities.h>

#include <surfin/base/input_error.h>
#include <surfin/remeshing/point_adaptivity.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

namespace surfin
{
  namespace remeshing
  {
    namespace
    {
      constexpr unsigned int invalid = dealii::numbers::invalid_unsigned_int;

      // Key of the directed edge a -> b.
      std::uint64_t
      edge_key(const unsigned int a, const unsigned int b)
      {
        return (static_cast<std::uint64_t>(a) << 32) | b;
      }


      // The shortest decimal text that reads back as @p value.
      std::string
      to_text(const double value)
      {
        if (std::isinf(value))
          return value > 0 ? "inf" : "-inf";
        std::string text;
        for (int precision = 6; precision <= 17; ++precision)
          {
            std::ostringstream out;
            out << std::setprecision(precision) << value;
            text = out.str();
            if (std::strtod(text.c_str(), nullptr) == value)
              break;
          }
        return text;
      }


      std::string
      to_text(const std::vector<double> &values)
      {
        std::string text;
        for (std::size_t i = 0; i < values.size(); ++i)
          text += (i > 0 ? ", " : "") + to_text(values[i]);
        return text;
      }


      // A list of doubles that has passed Patterns::List(Patterns::Double()).
      std::vector<double>
      get_double_list(dealii::ParameterHandler &prm, const std::string &name)
      {
        return dealii::Utilities::string_to_double(
          dealii::Utilities::split_string_list(prm.get(name)));
      }


    } // namespace


    std::array<double, 2>
    get_range(dealii::ParameterHandler &prm, const std::string &name)
    {
      const std::vector<std::string> parts =
        dealii::Utilities::split_string_list(prm.get(name));
      require_parameter(parts.size() == 2,
                        name,
                        "= " + prm.get(name) +
                          ": must be two bounds 'min, max'");
      std::array<double, 2> range;
      for (unsigned int i = 0; i < 2; ++i)
        {
          const char *begin = parts[i].c_str();
          char       *end   = nullptr;
          range[i]          = std::strtod(begin, &end);
          require_parameter(end != begin && *end == '\0' &&
                              !std::isnan(range[i]),
                            name,
                            "= " + prm.get(name) + ": '" + parts[i] +
                              "' is not a number (use inf or -inf for "
                              "no bound)");
        }
      require_parameter(range[0] < range[1],
                        name,
                        "= " + prm.get(name) +
                          ": the region is empty (min must be < max)");
      return range;
    }


    void
    PointAdaptivityParameters::declare_parameters(dealii::ParameterHandler &prm)
    {
      using namespace dealii;
      const PointAdaptivityParameters defaults;

      prm.declare_entry(
        "enable",
        defaults.enable ? "true" : "false",
        Patterns::Bool(),
        "Point insertion and removal of thesis Algorithm 1 (sections 2.4.3 "
        "and 4.3.1) before each remesh.");
      prm.declare_entry(
        "l_seed",
        to_text(defaults.l_seed),
        Patterns::Double(),
        "Global seed size l_seed > 0 of the initial point cloud (for a graded "
        "cloud an approximate average over the adapted region); all "
        "thresholds below are relative to it.");
      prm.declare_entry(
        "insertion radius",
        defaults.insertion_radius_mode == InsertionRadius::constant
          ? "constant"
          : "plastic strain",
        Patterns::Selection("constant|plastic strain"),
        "A point is inserted for a triangle whose circumradius exceeds "
        "r_c^max. 'constant': r_c^max = a l_seed / sqrt(3), (2.61). 'plastic "
        "strain': r_c^max = alpha_ins(eps_p) l_seed, (4.48), with the mean "
        "nodal equivalent plastic strain of the triangle's corners.");
      prm.declare_entry("insertion factor a",
                        to_text(defaults.insertion_factor),
                        Patterns::Double(),
                        "Factor a > 0 of r_c^max = a l_seed / sqrt(3), (2.61) "
                        "(only with 'insertion radius = constant').");
      prm.declare_entry(
        "removal factor b",
        to_text(defaults.removal_factor),
        Patterns::Double(),
        "Factor b > 0 of the minimum edge length l_ed^min = b l_seed, (2.62): "
        "shorter edges are collapsed or lose their interior point.");
      prm.declare_entry(
        "termination factor c",
        to_text(defaults.termination_factor),
        Patterns::Double(),
        "Factor c > 0 of r_c^min = c l_seed / sqrt(3), (2.63): a short edge "
        "is only removed if all triangles adjacent to it have a larger "
        "circumradius. (The text of section 2.4.3 gives c = 0.7, line 1 of "
        "Algorithm 1 c = 0.4.)");
      prm.declare_entry(
        "boundary insertion length factor",
        to_text(defaults.boundary_insertion_length_factor),
        Patterns::Double(),
        "A boundary edge is only split if it is longer than this factor "
        "(>= 1) times l_ed^min: 1 as in Algorithm 1, 2 as footnote 3 of "
        "section 2.4.3 recommends so that the halves are not removed in the "
        "next step.");
      prm.declare_entry(
        "alpha_ins plastic strains",
        to_text(defaults.alpha_ins_plastic_strains),
        Patterns::List(Patterns::Double()),
        "Breakpoints (strictly increasing equivalent plastic strains) of the "
        "piecewise linear alpha_ins(eps_p) of (4.48), thesis Fig. 4.16; "
        "alpha_ins is constant before the first and after the last one. "
        "eps_p is the von Mises equivalent plastic strain of the J2 "
        "plasticity (the thesis' hardening variable k of (4.54) is "
        "sqrt(3/2) eps_p).");
      prm.declare_entry(
        "alpha_ins values",
        to_text(defaults.alpha_ins_values),
        Patterns::List(Patterns::Double()),
        "Values alpha_ins > 0 at the breakpoints, as many as there are "
        "breakpoints. 2/sqrt(3) = 1.1547 gives the threshold of (2.61) with "
        "a = 2.");
      prm.declare_entry("region x range",
                        to_text(defaults.x_range[0]) + ", " +
                          to_text(defaults.x_range[1]),
                        Patterns::List(Patterns::Anything(), 2, 2),
                        "Bounds 'min, max' (min < max; inf or -inf for no "
                        "bound) in x of the region in which points are "
                        "inserted, moved or removed.");
      prm.declare_entry("region y range",
                        to_text(defaults.y_range[0]) + ", " +
                          to_text(defaults.y_range[1]),
                        Patterns::List(Patterns::Anything(), 2, 2),
                        "Bounds 'min, max' in y of that region, e.g. '3, "
                        "inf' for y >= 3.");
      prm.declare_entry("groups",
                        "",
                        Patterns::List(Patterns::Integer(0)),
                        "The point groups (bodies) that are adapted; empty: "
                        "all.");
    }


    void
    PointAdaptivityParameters::parse_parameters(dealii::ParameterHandler &prm)
    {
      enable                = prm.get_bool("enable");
      l_seed                = get_positive_double(prm, "l_seed");
      insertion_radius_mode = prm.get("insertion radius") == "plastic strain"
                                ? InsertionRadius::plastic_strain
                                : InsertionRadius::constant;
      insertion_factor      = get_positive_double(prm, "insertion factor a");
      removal_factor        = get_positive_double(prm, "removal factor b");
      termination_factor    = get_positive_double(prm, "termination factor c");

      boundary_insertion_length_factor =
        prm.get_double("boundary insertion length factor");
      require_parameter(boundary_insertion_length_factor >= 1.,
                        "boundary insertion length factor",
                        "= " + prm.get("boundary insertion length factor") +
                          ": must be >= 1 (else an edge could be split and "
                          "collapsed at once)");

      alpha_ins_plastic_strains =
        get_double_list(prm, "alpha_ins plastic strains");
      alpha_ins_values = get_double_list(prm, "alpha_ins values");
      require_parameter(!alpha_ins_plastic_strains.empty(),
                        "alpha_ins plastic strains",
                        "is empty: alpha_ins needs at least one breakpoint");
      require_parameter(alpha_ins_values.size() ==
                          alpha_ins_plastic_strains.size(),
                        "alpha_ins values",
                        "= " + prm.get("alpha_ins values") + ": has " +
                          std::to_string(alpha_ins_values.size()) +
                          " entries, but 'alpha_ins plastic strains' has " +
                          std::to_string(alpha_ins_plastic_strains.size()));
      for (std::size_t i = 1; i < alpha_ins_plastic_strains.size(); ++i)
        require_parameter(alpha_ins_plastic_strains[i] >
                            alpha_ins_plastic_strains[i - 1],
                          "alpha_ins plastic strains",
                          "= " + prm.get("alpha_ins plastic strains") +
                            ": must be strictly increasing");
      for (const double value : alpha_ins_values)
        require_parameter(value > 0.,
                          "alpha_ins values",
                          "= " + prm.get("alpha_ins values") +
                            ": all values must be > 0");

      x_range = get_range(prm, "region x range");
      y_range = get_range(prm, "region y range");

      groups.clear();
      for (const int group : dealii::Utilities::string_to_int(
             dealii::Utilities::split_string_list(prm.get("groups"))))
        groups.push_back(group);
    }


    double
    PointAdaptivityParameters::alpha_ins(const double plastic_strain) const
    {
      const auto &eps   = alpha_ins_plastic_strains;
      const auto &alpha = alpha_ins_values;
      Assert(!eps.empty() && eps.size() == alpha.size(),
             dealii::ExcMessage("alpha_ins needs as many values as "
                                "breakpoints, at least one."));
      if (plastic_strain <= eps.front())
        return alpha.front();
      if (plastic_strain >= eps.back())
        return alpha.back();
      // eps[i-1] < plastic_strain < eps[i].
      const std::size_t i =
        std::upper_bound(eps.begin(), eps.end(), plastic_strain) - eps.begin();
      const double s = (plastic_strain - eps[i - 1]) / (eps[i] - eps[i - 1]);
      return (1. - s) * alpha[i - 1] + s * alpha[i];
    }


    double
    PointAdaptivityParameters::insertion_radius(
      const double plastic_strain) const
    {
      if (insertion_radius_mode == InsertionRadius::plastic_strain)
        return alpha_ins(plastic_strain) * l_seed;
      return insertion_factor * l_seed / std::sqrt(3.);
    }


    double
    PointAdaptivityParameters::removal_length() const
    {
      return removal_factor * l_seed;
    }


    double
    PointAdaptivityParameters::termination_radius() const
    {
      return termination_factor * l_seed / std::sqrt(3.);
    }


    bool
    PointAdaptivityParameters::in_region(const Point2 &x) const
    {
      return x[0] >= x_range[0] && x[0] <= x_range[1] && x[1] >= y_range[0] &&
             x[1] <= y_range[1];
    }


    bool
    PointAdaptivityParameters::adapts_group(const unsigned int group) const
    {
      return groups.empty() ||
             std::find(groups.begin(), groups.end(), group) != groups.end();
    }


    PointAdaptivityResult
    adapt_points(PointCloud                      &cloud,
                 const Mesh                      &mesh,
                 const std::vector<double>       &nodal_plastic_strain,
                 const PointAdaptivityParameters &parameters,
                 const std::vector<std::array<unsigned int, 2>> &periodic_pairs)
    {
      const unsigned int n_old = cloud.size();
      const auto        &X     = cloud.X;
      const auto        &tags  = cloud.boundary_tags;

      PointAdaptivityResult result;
      result.n_points_before = n_old;

      for (const auto &cell : mesh.cells)
        for (const unsigned int v : cell)
          AssertThrow(v < n_old, dealii::ExcIndexRange(v, 0, n_old));
      // Without the boundary every point would count as interior.
      AssertThrow(mesh.cells.empty() ||
                    (!mesh.loop_starts.empty() &&
                     mesh.loop_starts.back() == mesh.boundary_edges.size()),
                  dealii::ExcMessage("The boundary of the mesh is not "
                                     "extracted (see extract_boundary())."));

      // Nothing to do: the identity map.
      if (!parameters.enable)
        {
          result.n_points_after = n_old;
          result.new_index.resize(n_old);
          result.parents.resize(n_old);
          for (unsigned int i = 0; i < n_old; ++i)
            {
              result.new_index[i]         = i;
              result.parents[i].n_parents = 1;
              result.parents[i].parent[0] = i;
              result.parents[i].weight[0] = 1.;
            }
          result.boundary_edges = mesh.boundary_edges;
          result.loop_starts    = mesh.loop_starts;
          return result;
        }

      const bool use_plastic_strain =
        parameters.insertion_radius_mode ==
        PointAdaptivityParameters::InsertionRadius::plastic_strain;
      if (use_plastic_strain)
        {
          AssertThrow(nodal_plastic_strain.size() == n_old,
                      dealii::ExcDimensionMismatch(nodal_plastic_strain.size(),
                                                   n_old));
        }
      AssertThrow(parameters.boundary_insertion_length_factor >= 1.,
                  dealii::ExcMessage("The boundary insertion length factor "
                                     "must be >= 1."));

      const double r_max_constant = parameters.insertion_radius();
      const double l_min          = parameters.removal_length();
      const double r_min          = parameters.termination_radius();

      // ---- Boundary information of the old mesh.
      std::unordered_set<std::uint64_t> is_boundary_edge;
      is_boundary_edge.reserve(2 * mesh.boundary_edges.size());
      std::vector<unsigned int> n_boundary_edges(n_old, 0);
      // Tags of the incoming and outgoing boundary edge of a point (those
      // its end points share); only meaningful with two boundary edges.
      std::vector<std::uint8_t> tags_in(n_old, 0), tags_out(n_old, 0);
      for (const auto &edge : mesh.boundary_edges)
        {
          is_boundary_edge.insert(edge_key(edge[0], edge[1]));
          ++n_boundary_edges[edge[0]];
          ++n_boundary_edges[edge[1]];
          const std::uint8_t shared = tags[edge[0]] & tags[edge[1]];
          tags_out[edge[0]]         = shared;
          tags_in[edge[1]]          = shared;
        }
      const auto is_boundary_point = [&](const unsigned int p) {
        return n_boundary_edges[p] > 0;
      };
      // The periodic image of a point of a side edge.
      std::unordered_map<unsigned int, unsigned int> image;
      for (const auto &[left, right] : periodic_pairs)
        {
          image[left]  = right;
          image[right] = left;
        }
      // Protected points are never removed (see the header).
      const auto is_protected = [&](const unsigned int p) {
        if (image.count(p))
          return true;
        if (!is_boundary_point(p))
          return tags[p] != 0;
        return !(n_boundary_edges[p] == 2 && tags_in[p] == tags[p] &&
                 tags_out[p] == tags[p]);
      };

      // The loop of each boundary edge and the number of edges per loop.
      std::unordered_map<std::uint64_t, unsigned int> loop_of_edge;
      std::vector<unsigned int>                       loop_size;
      for (unsigned int k = 0; k + 1 < mesh.loop_starts.size(); ++k)
        {
          loop_size.push_back(mesh.loop_starts[k + 1] - mesh.loop_starts[k]);
          for (unsigned int e = mesh.loop_starts[k];
               e < mesh.loop_starts[k + 1];
               ++e)
            loop_of_edge[edge_key(mesh.boundary_edges[e][0],
                                  mesh.boundary_edges[e][1])] = k;
        }

      // New points, in the order of creation, with their tags and nodal
      // force.
      std::vector<PointParents> inserted;
      std::vector<std::uint8_t> inserted_tags;
      std::vector<Vector2>      inserted_force;
      // Boundary edge a -> b that was split -> index in @p inserted.
      std::unordered_map<std::uint64_t, unsigned int> split_point;

      const auto add_point = [&](const PointOrigin                origin,
                                 const std::vector<unsigned int> &from,
                                 const std::uint8_t               new_tags,
                                 const Vector2                   &force) {
        PointParents parents;
        parents.origin    = origin;
        parents.n_parents = from.size();
        for (unsigned int k = 0; k < from.size(); ++k)
          {
            parents.parent[k] = from[k];
            parents.weight[k] = 1. / from.size();
          }
        inserted.push_back(parents);
        inserted_tags.push_back(new_tags);
        inserted_force.push_back(force);
        return static_cast<unsigned int>(inserted.size() - 1);
      };

      // ---- Point insertion (2.61), Algorithm 1 lines 2-12, with the checks
      // of 4.3.1.
      for (const auto &cell : mesh.cells)
        {
          const double r = circumradius(X[cell[0]], X[cell[1]], X[cell[2]]);
          const double r_max =
            use_plastic_strain
              ? parameters.insertion_radius((nodal_plastic_strain[cell[0]] +
                                             nodal_plastic_strain[cell[1]] +
                                             nodal_plastic_strain[cell[2]]) /
                                            3.)
              : r_max_constant;
          if (!(r > r_max))
            continue;

          // Corners of groups that are not adapted: not our business.
          if (!parameters.adapts_group(cloud.group[cell[0]]) ||
              !parameters.adapts_group(cloud.group[cell[1]]) ||
              !parameters.adapts_group(cloud.group[cell[2]]))
            continue;

          // The longest boundary edge of the cell (the first one of equal
          // length), by its position k: edge cell[k] -> cell[k+1].
          unsigned int longest = invalid;
          double       length  = 0.;
          for (unsigned int k = 0; k < 3; ++k)
            {
              const unsigned int a = cell[k], b = cell[(k + 1) % 3];
              if (is_boundary_edge.count(edge_key(a, b)) &&
                  X[a].distance(X[b]) > length)
                {
                  longest = k;
                  length  = X[a].distance(X[b]);
                }
            }
          const Point2 centroid(
            (X[cell[0]][0] + X[cell[1]][0] + X[cell[2]][0]) / 3.,
            (X[cell[0]][1] + X[cell[1]][1] + X[cell[2]][1]) / 3.);

          if (longest != invalid)
            {
              const unsigned int a = cell[longest], b = cell[(longest + 1) % 3];
              if (!parameters.in_region(0.5 * (X[a] + X[b])))
                continue;
              if (cloud.group[a] != cloud.group[b])
                {
                  ++result.n_insertions_skipped_groups;
                  continue;
                }
              // Algorithm 1 lines 8-9: the removal criterion has priority.
              if (!(length >
                    parameters.boundary_insertion_length_factor * l_min))
                {
                  ++result.n_insertions_skipped_short_edge;
                  continue;
                }
              const auto image_a = image.find(a), image_b = image.find(b);
              if (image_a != image.end() && image_b != image.end())
                {
                  // A periodic side edge: split its image too. The image
                  // runs the other way round its body's boundary.
                  const unsigned int a_image = image_a->second,
                                     b_image = image_b->second;
                  if (!is_boundary_edge.count(edge_key(b_image, a_image)) ||
                      split_point.count(edge_key(a, b)) ||
                      split_point.count(edge_key(b_image, a_image)))
                    {
                      ++result.n_insertions_skipped_periodic;
                      continue;
                    }
                  split_point[edge_key(b_image, a_image)] =
                    add_point(PointOrigin::boundary_edge_midpoint,
                              {b_image, a_image},
                              tags[a_image] & tags[b_image],
                              Vector2());
                  ++result.n_inserted_on_boundary;
                }
              split_point[edge_key(a, b)] =
                add_point(PointOrigin::boundary_edge_midpoint,
                          {a, b},
                          tags[a] & tags[b],
                          Vector2());
              ++result.n_inserted_on_boundary;
            }
          else
            {
              if (!parameters.in_region(centroid))
                continue;
              if (cloud.group[cell[0]] != cloud.group[cell[1]] ||
                  cloud.group[cell[0]] != cloud.group[cell[2]])
                {
                  ++result.n_insertions_skipped_groups;
                  continue;
                }
              const unsigned int n_boundary_points =
                is_boundary_point(cell[0]) + is_boundary_point(cell[1]) +
                is_boundary_point(cell[2]);
              // At most one boundary point: Algorithm 1 line 5. Two boundary
              // points without a boundary edge: a triangle between holes or
              // cracks, centre too (4.3.1). Three: skipped (4.3.1).
              if (n_boundary_points == 3)
                {
                  ++result.n_insertions_skipped_no_boundary_edge;
                  continue;
                }
              add_point(PointOrigin::cell_centre,
                        {cell[0], cell[1], cell[2]},
                        0,
                        Vector2());
              ++result.n_inserted_in_cells;
            }
        }

      // ---- Point removal (2.62) with the termination criterion (2.63),
      // Algorithm 1 lines 13-22, with the checks of 4.3.1.

      // Every edge shorter than l_min once (a < b) with the cells that share
      // it; only these can be removed.
      struct Edge
      {
        unsigned int                a, b;
        std::array<unsigned int, 2> cells;
        unsigned int                n_cells;
        double                      length;
      };
      std::vector<Edge> edges;
      {
        std::vector<std::tuple<unsigned int, unsigned int, unsigned int>>
          half_edges;
        for (unsigned int c = 0; c < mesh.cells.size(); ++c)
          for (unsigned int k = 0; k < 3; ++k)
            {
              const unsigned int a = mesh.cells[c][k],
                                 b = mesh.cells[c][(k + 1) % 3];
              if (X[a].distance(X[b]) < l_min)
                half_edges.emplace_back(std::min(a, b), std::max(a, b), c);
            }
        std::sort(half_edges.begin(), half_edges.end());
        for (const auto &[a, b, c] : half_edges)
          if (!edges.empty() && edges.back().a == a && edges.back().b == b)
            {
              AssertThrow(edges.back().n_cells < 2,
                          dealii::ExcMessage(
                            "The edge " + std::to_string(a) + " - " +
                            std::to_string(b) +
                            " belongs to more than two cells."));
              edges.back().cells[edges.back().n_cells++] = c;
            }
          else
            edges.push_back({a, b, {{c, 0}}, 1, X[a].distance(X[b])});
      }
      // Shortest first, ties by the point indices: deterministic.
      std::sort(edges.begin(), edges.end(), [](const Edge &e, const Edge &f) {
        return std::tie(e.length, e.a, e.b) < std::tie(f.length, f.a, f.b);
      });

      // Points that took part in a removal (each takes part in one at most),
      // the removed ones, and for collapsed points the index of their
      // midpoint in @p inserted.
      std::vector<bool>         used(n_old, false), removed(n_old, false);
      std::vector<unsigned int> replaced_by(n_old, invalid);
      std::vector<Vector2>      force_added(n_old);

      for (const Edge &edge : edges)
        {
          if (!(edge.length < l_min))
            break;
          const unsigned int a = edge.a, b = edge.b;
          if (!parameters.in_region(X[a]) || !parameters.in_region(X[b]) ||
              !parameters.adapts_group(cloud.group[a]) ||
              !parameters.adapts_group(cloud.group[b]))
            continue;
          if (cloud.group[a] != cloud.group[b])
            {
              ++result.n_removals_skipped_groups;
              continue;
            }

          // (2.63): every adjacent triangle must be larger than r_c^min.
          bool terminate = false;
          for (unsigned int k = 0; k < edge.n_cells; ++k)
            {
              const auto &cell = mesh.cells[edge.cells[k]];
              if (!(circumradius(X[cell[0]], X[cell[1]], X[cell[2]]) > r_min))
                terminate = true;
            }
          if (terminate)
            {
              ++result.n_removals_skipped_termination;
              continue;
            }

          const bool a_on_boundary = is_boundary_point(a),
                     b_on_boundary = is_boundary_point(b);
          if (a_on_boundary != b_on_boundary)
            {
              // Remove the inside point; the boundary point stays.
              const unsigned int inside   = a_on_boundary ? b : a;
              const unsigned int boundary = a_on_boundary ? a : b;
              if (is_protected(inside))
                ++result.n_removals_skipped_protected;
              else if (used[inside] || used[boundary])
                ++result.n_removals_skipped_conflict;
              else
                {
                  used[inside] = used[boundary] = true;
                  removed[inside]               = true;
                  force_added[boundary] += cloud.reference_nodal_force[inside];
                  ++result.n_inside_points_removed;
                }
              continue;
            }

          // Collapse to the midpoint. Between two boundary points only a
          // boundary edge of a simple part of the boundary (4.3.1).
          unsigned int loop = invalid;
          if (a_on_boundary)
            {
              const bool forward  = is_boundary_edge.count(edge_key(a, b)),
                         backward = is_boundary_edge.count(edge_key(b, a));
              if (!(forward || backward) || n_boundary_edges[a] != 2 ||
                  n_boundary_edges[b] != 2)
                {
                  ++result.n_removals_skipped_hole_check;
                  continue;
                }
              loop = loop_of_edge.at(forward ? edge_key(a, b) : edge_key(b, a));
            }
          if (is_protected(a) || is_protected(b))
            ++result.n_removals_skipped_protected;
          else if (used[a] || used[b] ||
                   (loop != invalid && loop_size[loop] <= 3) ||
                   split_point.count(edge_key(a, b)) ||
                   split_point.count(edge_key(b, a)))
            ++result.n_removals_skipped_conflict;
          else
            {
              used[a] = used[b] = true;
              removed[a] = removed[b] = true;
              if (loop != invalid)
                --loop_size[loop];
              const unsigned int midpoint =
                add_point(PointOrigin::collapse_midpoint,
                          {a, b},
                          tags[a] & tags[b],
                          cloud.reference_nodal_force[a] +
                            cloud.reference_nodal_force[b]);
              replaced_by[a] = replaced_by[b] = midpoint;
              ++result.n_edges_collapsed;
            }
        }

      // ---- Update mesh and data arrays (Algorithm 1, line 23): the kept
      // points in their order, then the new ones.
      result.new_index.assign(n_old, invalid);
      unsigned int n_kept = 0;
      for (unsigned int i = 0; i < n_old; ++i)
        if (!removed[i])
          {
            result.new_index[i] = n_kept++;
            PointParents parents;
            parents.n_parents = 1;
            parents.parent[0] = i;
            parents.weight[0] = 1.;
            result.parents.push_back(parents);
          }
      result.parents.insert(result.parents.end(),
                            inserted.begin(),
                            inserted.end());
      const unsigned int n_new = result.parents.size();
      result.n_points_after    = n_new;

      PointCloud adapted;
      adapted.resize(n_new);
      for (unsigned int i = 0; i < n_new; ++i)
        {
          const PointParents &p = result.parents[i];
          if (i < n_kept)
            {
              const unsigned int old = p.parent[0];
              adapted.X[i]           = cloud.X[old];
              adapted.u[i]           = cloud.u[old];
              adapted.velocity[i]    = cloud.velocity[old];
              adapted.stress_rate[i] = cloud.stress_rate[old];
              adapted.d_avg[i]       = cloud.d_avg[old];
              adapted.phi[i]         = cloud.phi[old];
              adapted.temperature[i] = cloud.temperature[old];
              adapted.reference_nodal_force[i] =
                cloud.reference_nodal_force[old] + force_added[old];
              adapted.boundary_tags[i] = cloud.boundary_tags[old];
              adapted.group[i]         = cloud.group[old];
              continue;
            }
          Point2                        x;
          Vector2                       u, velocity;
          dealii::SymmetricTensor<2, 2> stress_rate;
          double                        d_avg = 0., phi = 0., temperature = 0.;
          for (unsigned int k = 0; k < p.n_parents; ++k)
            {
              const unsigned int old = p.parent[k];
              const double       w   = p.weight[k];
              x += w * cloud.X[old];
              u += w * cloud.u[old];
              velocity += w * cloud.velocity[old];
              stress_rate += w * cloud.stress_rate[old];
              d_avg += w * cloud.d_avg[old];
              phi += w * cloud.phi[old];
              temperature += w * cloud.temperature[old];
            }
          adapted.X[i]                     = x;
          adapted.u[i]                     = u;
          adapted.velocity[i]              = velocity;
          adapted.stress_rate[i]           = stress_rate;
          adapted.d_avg[i]                 = d_avg;
          adapted.phi[i]                   = phi;
          adapted.temperature[i]           = temperature;
          adapted.reference_nodal_force[i] = inserted_force[i - n_kept];
          adapted.boundary_tags[i]         = inserted_tags[i - n_kept];
          adapted.group[i]                 = cloud.group[p.parent[0]];
        }

      // ---- The boundary loops in the new numbering (4.3.1, "transfer of
      // boundary information"): split edges split, collapsed edges dropped
      // and their ends replaced by the midpoint.
      const auto new_point = [&](const unsigned int old) {
        if (!removed[old])
          return result.new_index[old];
        Assert(replaced_by[old] != invalid, dealii::ExcInternalError());
        return n_kept + replaced_by[old];
      };
      for (unsigned int k = 0; k + 1 < mesh.loop_starts.size(); ++k)
        {
          const std::size_t start = result.boundary_edges.size();
          for (unsigned int e = mesh.loop_starts[k];
               e < mesh.loop_starts[k + 1];
               ++e)
            {
              const unsigned int a     = mesh.boundary_edges[e][0],
                                 b     = mesh.boundary_edges[e][1];
              const unsigned int new_a = new_point(a), new_b = new_point(b);
              const auto         split = split_point.find(edge_key(a, b));
              if (split != split_point.end())
                {
                  const unsigned int m = n_kept + split->second;
                  result.boundary_edges.push_back({{new_a, m}});
                  result.boundary_edges.push_back({{m, new_b}});
                }
              else if (new_a != new_b)
                result.boundary_edges.push_back({{new_a, new_b}});
            }
          if (result.boundary_edges.size() > start)
            result.loop_starts.push_back(start);
        }
      result.loop_starts.push_back(result.boundary_edges.size());

      cloud = std::move(adapted);
      return result;
    }


    std::vector<double>
    interpolate_to_adapted_points(const PointAdaptivityResult &result,
                                  const std::vector<double>   &old_values)
    {
      AssertDimension(old_values.size(), result.n_points_before);
      std::vector<double> values(result.parents.size(), 0.);
      for (std::size_t i = 0; i < result.parents.size(); ++i)
        {
          const PointParents &p = result.parents[i];
          if (p.origin == PointOrigin::kept)
            values[i] = old_values[p.parent[0]];
          else
            for (unsigned int k = 0; k < p.n_parents; ++k)
              values[i] += p.weight[k] * old_values[p.parent[k]];
        }
      return values;
    }


    std::vector<double>
    volume_weighted_nodal_average(const std::vector<Point2> &X,
                                  const Mesh                &mesh,
                                  const std::vector<double> &cell_values)
    {
      AssertDimension(cell_values.size(), mesh.cells.size());
      std::vector<double> sum(X.size(), 0.), area(X.size(), 0.);
      for (std::size_t c = 0; c < mesh.cells.size(); ++c)
        {
          const auto   &cell = mesh.cells[c];
          const Point2 &a = X[cell[0]], &b = X[cell[1]], &d = X[cell[2]];
          const double  cell_area =
            0.5 * std::abs((b[0] - a[0]) * (d[1] - a[1]) -
                           (b[1] - a[1]) * (d[0] - a[0]));
          for (const unsigned int v : cell)
            {
              AssertIndexRange(v, X.size());
              sum[v] += cell_area * cell_values[c];
              area[v] += cell_area;
            }
        }
      for (std::size_t i = 0; i < X.size(); ++i)
        if (area[i] > 0.)
          sum[i] /= area[i];
      return sum;
    }
  } // namespace remeshing
} // namespace surfin
