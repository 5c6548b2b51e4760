// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Between the user's range, property maps and named parameters, and the internal Cloud.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_INTERFACE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_INTERFACE_H

#include <CGAL/Nonlocal_denoising/Report.h>
#include <CGAL/Nonlocal_denoising/parameters.h>
#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/neighborhoods.h>
#include <CGAL/Nonlocal_denoising/internal/normals.h>
#include <CGAL/Nonlocal_denoising/internal/settings.h>

#include <CGAL/boost/graph/named_params_helper.h>
#include <CGAL/Named_function_parameters.h>
#include <CGAL/property_map.h>
#include <CGAL/iterator.h>

#include <utility>

#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace CGAL {

template <typename Point, typename Vector>
class Point_set_3;

namespace Nonlocal_denoising {
namespace internal {

template <typename T>
double number_of(const T& v) { return double(v); }

inline std::size_t checked_count(double v, const char* name, double lo, double hi, const char* who)
{
  if(!(v >= lo && v <= hi) || v != std::floor(v))
    throw std::invalid_argument(std::string(who) + ": " + name + " must be an integer in ["
                                + std::to_string(long(lo)) + ", " + std::to_string(long(hi)) + "], got "
                                + std::to_string(v));
  return std::size_t(v);
}

inline void read_choices(const CGAL::internal_np::Param_not_found&, Settings&, const char*) {}

/// `choices_of(report)`: the data's choices of the call that returned `report`.
inline void read_choices(const Report& r, Settings& s, const char* who)
{
  if(!r.completed || r.number_of_neighbors < 6 || r.similarity_bandwidth.size() < r.number_of_iterations)
    throw std::invalid_argument(std::string(who) + ": choices_of needs the Report of a completed call");
  // A step of 2 or more makes the iterations diverge (see constants::saturated_step).
  if(!(r.step > 0 && r.step < 2))
    throw std::invalid_argument(std::string(who) + ": choices_of needs a Report whose step is in (0, 2)");
  Fixed_choices& f = s.fixed;
  f.given = true;
  f.k = r.number_of_neighbors;
  f.groups = (std::max)(1u, r.neighbor_groups);
  f.iterations = r.number_of_iterations;
  f.step = r.step;
  f.spacing = r.average_spacing;
  f.cell = r.grid_cell_size;
  f.sigma = r.noise_standard_deviation;
  f.thin_parts = r.thin_parts;
  f.h = r.similarity_bandwidth;
}

template <typename Items>
void read_choice_points(const CGAL::internal_np::Param_not_found&, const Items&, Settings&) {}

/// `choice_points_map`: which points are measured for the data's choices.
template <typename Map, typename Items>
void read_choice_points(const Map& map, const Items& items, Settings& s)
{
  s.core.assign(items.size(), 0);
  for(std::size_t i = 0; i < items.size(); ++i) s.core[i] = get(map, *items[i]) ? 1 : 0;
}

/// Reads and checks every setting of the package from a named-parameter pack; an error
/// message starts with `who`, the public function that was called.
template <typename NP>
Settings read_settings(const NP& np, const char* who = "nonlocal_denoise_point_set")
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  namespace own = CGAL::Nonlocal_denoising::internal_np;
  Settings s;
  s.paper = choose_parameter(get_parameter(np, own::paper_faithful), false);
  s.normals_are_oriented = choose_parameter(get_parameter(np, own::normals_are_oriented), false);
  s.iterations = unsigned(checked_count(
    number_of(choose_parameter(get_parameter(np, CGAL::internal_np::number_of_iterations), 3)),
    "number_of_iterations", 0, 1000, who));
  // Not given: from the measured noise (the paper-faithful setting keeps 3).
  s.iterations_from_noise =
    !s.paper && std::is_same<typename std::decay<decltype(get_parameter(np, CGAL::internal_np::number_of_iterations))>::type,
                             CGAL::internal_np::Param_not_found>::value;
  s.k = checked_count(number_of(choose_parameter(get_parameter(np, own::number_of_neighbors), 0)),
                      "number_of_neighbors", 0, 1024, who);
  s.k_ms = checked_count(number_of(choose_parameter(get_parameter(np, own::mean_shift_neighbors), 20)),
                         "mean_shift_neighbors", 1, 1024, who);
  s.ms_max_iterations = checked_count(
    number_of(choose_parameter(get_parameter(np, own::mean_shift_max_iterations), 50)),
    "mean_shift_max_iterations", 1, 100000, who);
  s.k_nl = checked_count(number_of(choose_parameter(get_parameter(np, own::nonlocal_neighbors), s.paper ? 0 : 48)),
                         "nonlocal_neighbors", 0, 1024, who);
  // The whole cluster (k_nl = 0) needs the clusters.
  s.clusters = choose_parameter(get_parameter(np, own::nonlocal_clusters), s.paper) || s.k_nl == 0;
  s.M = int(checked_count(number_of(choose_parameter(get_parameter(np, own::grid_size), 9)), "grid_size", 3, 63, who));
  s.cell = number_of(choose_parameter(get_parameter(np, own::grid_cell_size), 0.));
  s.a = number_of(choose_parameter(get_parameter(np, own::grid_kernel_width), 0.));
  s.rotations = int(checked_count(number_of(choose_parameter(get_parameter(np, own::grid_rotations), s.paper ? 1 : 2)),
                                  "grid_rotations", 1, 4, who));
  s.h = number_of(choose_parameter(get_parameter(np, own::similarity_bandwidth), 0.));
  s.sigma = number_of(choose_parameter(get_parameter(np, own::noise_standard_deviation), 0.));
  s.coarse_sigma = number_of(choose_parameter(get_parameter(np, own::coarse_noise_deviation), 0.));
  read_choices(get_parameter(np, own::choices_of), s, who);
  s.check(who);
  return s;
}

/// Settings of a stand-alone stage function: k = 0 (from the noise) means the default 24 there.
template <typename NP>
Settings read_stage_settings(const NP& np, const char* who)
{
  Settings s = read_settings(np, who);
  if(s.k == 0) s.k = constants::k_min;
  return s;
}

template <typename Key, typename Value>
void put_if_given(const CGAL::internal_np::Param_not_found&, const Key&, const Value&) {}
template <typename Map, typename Key, typename Value>
void put_if_given(const Map& map, const Key& key, const Value& value) { put(map, key, value); }

/// CGAL::Point_set_3, whose own point and normal maps are CGAL's defaults for it.
template <typename T>
struct Is_point_set_3 : std::false_type {};
template <typename Point, typename Vector>
struct Is_point_set_3<CGAL::Point_set_3<Point, Vector>> : std::true_type {};

/// The user's range seen through its maps; copies in and out of a Cloud.
template <typename PointRange, typename NP>
struct Access
{
  typedef Point_set_processing_3_np_helper<PointRange, NP> NP_helper;
  typedef typename NP_helper::Point_map Point_map;
  typedef typename NP_helper::Normal_map Normal_map;
  typedef typename NP_helper::Geom_traits Kernel;
  typedef typename Kernel::Point_3 Point_3;
  typedef typename Kernel::Vector_3 Vector_3;
  typedef decltype(std::declval<PointRange&>().begin()) iterator;

  std::vector<iterator> items;
  Point_map point_map;
  Normal_map normal_map;

  Access(PointRange& points, const NP& np)
    : point_map(NP_helper::get_point_map(points, np)), normal_map(initial_normal_map(points, np)),
      m_has_normals(normals_in(points))
  {
    for(iterator it = points.begin(); it != points.end(); ++it) items.push_back(it);
  }

  /// A `normal_map` in the pack. CGAL 5.5's NP_helper::has_normal_map() takes no argument,
  /// 6.x's the range and the pack: this reads the same in both.
  static constexpr bool normal_map_given()
  {
    return !CGAL::parameters::is_default_parameter<NP, CGAL::internal_np::normal_t>::value;
  }
  /// Whether the range may have normals at all: a `normal_map` is given, or the range is a
  /// `Point_set_3` (CGAL's default normal map of a Point_set_3 is its normal property).
  static constexpr bool may_have_normals() { return normal_map_given() || Is_point_set_3<PointRange>::value; }
  /// Whether normals are read and written: a `normal_map` is given, or the range is a
  /// `Point_set_3` with a normal map.
  bool has_normals() const { return m_has_normals; }

  static bool normals_in(const PointRange& points)
  {
    if constexpr(Is_point_set_3<PointRange>::value) return normal_map_given() || points.has_normal_map();
    else
    {
      (void)points;
      return normal_map_given();
    }
  }

  static Normal_map initial_normal_map(PointRange& points, const NP& np)
  {
    // Not asked for on a Point_set_3 without normals: CGAL 6's Point_set_3::normal_map() would add them.
    if constexpr(Is_point_set_3<PointRange>::value && !normal_map_given())
      if(!points.has_normal_map()) return Normal_map();
    return NP_helper::get_normal_map(points, np);
  }

  /// Positions, and normals when `with_normals`; non-finite data is flagged, not copied.
  void load(Cloud& cloud, bool with_normals) const
  {
    cloud.resize(items.size());
    for(std::size_t i = 0; i < items.size(); ++i)
    {
      const Point_3& p = get(point_map, *items[i]);
      const Vec3 v(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
      cloud.finite[i] = v.allFinite() ? 1 : 0;
      cloud.pos[i] = cloud.finite[i] ? v : Vec3::Zero();
      if(with_normals) load_normal(cloud, i);
    }
  }

  void load_normal(Cloud& cloud, std::size_t i) const
  {
    if constexpr(may_have_normals())
    {
      if(!m_has_normals)
      {
        cloud.normal[i] = Vec3::Zero();
        return;
      }
      const Vector_3& n = get(normal_map, *items[i]);
      const Vec3 v(CGAL::to_double(n.x()), CGAL::to_double(n.y()), CGAL::to_double(n.z()));
      const double len = v.norm();
      // A zero or non-finite normal stays zero: its point is data but is not processed.
      cloud.normal[i] = len > 0 && std::isfinite(len) ? Vec3(v / len) : Vec3(Vec3::Zero());
    }
    else
    {
      (void)cloud;
      (void)i;
    }
  }

  void store_point(std::size_t i, const Vec3& p) const
  {
    put(point_map, *items[i], Point_3(p.x(), p.y(), p.z()));
  }

  void store_normal(std::size_t i, const Vec3& n) const
  {
    if constexpr(may_have_normals())
    {
      if(m_has_normals) put(normal_map, *items[i], Vector_3(n.x(), n.y(), n.z()));
    }
    else { (void)i; (void)n; }
  }

private:
  bool m_has_normals;
};

/// Copy of the user's callback, empty if none.
template <typename NP>
std::function<bool(double)> user_callback(const NP& np)
{
  using CGAL::parameters::choose_parameter;
  using CGAL::parameters::get_parameter;
  return choose_parameter(get_parameter(np, CGAL::internal_np::callback), std::function<bool(double)>());
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// For the stand-alone stage functions: loads positions and the (oriented) normals the
/// stage needs, checks the size and builds the neighbor graph.
template <typename ConcurrencyTag, typename Access>
void prepare_stage(const Access& access, Cloud& cloud, std::size_t K, std::size_t k_needed, const char* who)
{
  static_assert(Access::may_have_normals(), "this function needs a normal_map with oriented normals");
  if(!access.has_normals())
    throw std::invalid_argument(std::string(who) + ": needs oriented normals (the Point_set_3 has no normal map)");
  access.load(cloud, true);
  cloud.processed = cloud.finite;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.normal[i].squaredNorm() == 0) cloud.processed[i] = 0;
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  if(n_finite > 0 && n_finite < k_needed + 1)
    throw std::invalid_argument(std::string(who) + ": " + std::to_string(n_finite)
                                + " points with finite coordinates, at least " + std::to_string(k_needed + 1)
                                + " needed");
  build_neighborhoods<ConcurrencyTag>(cloud, (std::min)(K, n_finite > 0 ? n_finite - 1 : 0), 1u, 0., nullptr);
}

/// Mean curvatures from the user's map if given, else by jet fitting.
template <typename ConcurrencyTag, typename Access, typename NP>
void curvatures_for_stage(const Access& access, Cloud& cloud, const NP& np, std::size_t k)
{
  using CGAL::parameters::get_parameter;
  auto given = get_parameter(np, CGAL::Nonlocal_denoising::internal_np::mean_curvature_map);
  // Principal directions come from the fit in any case (the grids' default frame).
  fit_jets<ConcurrencyTag>(cloud, k, false, nullptr);
  if constexpr(!std::is_same<decltype(given), CGAL::internal_np::Param_not_found>::value)
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.finite[i]) cloud.H[i] = CGAL::to_double(get(given, *access.items[i]));
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
