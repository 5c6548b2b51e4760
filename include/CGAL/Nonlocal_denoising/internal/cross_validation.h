// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// Telling, without ground truth, whether an iteration made the surface better: leave-out
// cross-validation on a random share of the noisy points, which the filter processes passively.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_CROSS_VALIDATION_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_CROSS_VALIDATION_H

#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>
#include <limits>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// The verdict on one iteration from the paired change of the held-out residuals.
enum class Verdict { better, unclear, worse };

/// Compares the squared residuals after an iteration (`after`) with those before (`before`),
/// pairwise over the held-out points found in both: better (or worse) when the mean change is
/// beyond `constants::confidence` standard errors of it, else unclear.
inline Verdict compare(const std::vector<double>& before, const std::vector<double>& after)
{
  double sum = 0, sum2 = 0;
  std::size_t m = 0;
  for(std::size_t r = 0; r < before.size() && r < after.size(); ++r)
    if(before[r] == before[r] && after[r] == after[r])
    {
      const double x = before[r] - after[r];
      sum += x;
      sum2 += x * x;
      ++m;
    }
  if(m < 2) return Verdict::unclear;
  const double mean = sum / double(m);
  const double var = (std::max)(0., (sum2 - double(m) * mean * mean) / double(m - 1));
  const double se = std::sqrt(var / double(m));
  if(mean > constants::confidence * se) return Verdict::better;
  if(mean < -constants::confidence * se) return Verdict::worse;
  return Verdict::unclear;
}

/// The mean of the finite values of `v` (NaN if none).
inline double finite_mean(const std::vector<double>& v)
{
  double s = 0;
  std::size_t m = 0;
  for(double x : v)
    if(x == x) { s += x; ++m; }
  return m > 0 ? s / double(m) : std::numeric_limits<double>::quiet_NaN();
}

/// A step along the filter's moves and what the held-out points say of it.
struct Step
{
  double length = 1;      // times the filter's own move (1: the paper's update)
  double score = 0;       // mean squared held-out residual after it
  bool significant = true; // the residuals fell by more than constants::confidence standard errors
};

/// The held-out points and their pools of candidate surface points.
///
/// A held-out point h is nobody's neighbor and is not moved by the iterations, so the surface
/// the filter makes of the other points does not depend on its noise. Its residual against that
/// surface, d_h = <y_h - p_j, n_j> with p_j the same-side surface point nearest to it along the
/// surface, then has the expected square σ² + e², e the surface's error there: the state of
/// least mean d² is the state of least error (as for the bandwidth of a kernel smoother). The
/// surface point is chosen by distance in the tangent plane (the normal component of y_h, its
/// noise, never enters the choice: a choice by 3D distance would favor the points displaced to
/// y_h's side and make an unsmoothed surface look good), among the `pool` points nearest y_h in
/// the input, whose normal points to the side of the nearest one's (the other side of a thin
/// part, whose normals are opposite, is not the surface y_h was sampled from).
class Cross_validation
{
  std::vector<Index> m_points; // the held-out points
  Neighbor_graph m_pools;      // row r: the training points nearest to m_points[r] in the input
  std::vector<Vec3> m_input;   // their (noisy) input positions

  double m_window = std::numeric_limits<double>::infinity();

public:
  /// Chooses one finite point in `stride` (in_subsample(), by input position) when the cloud has
  /// enough finite points for `constants::min_held_out` of them; marks them in `cloud.held_out`.
  bool select(Cloud& cloud)
  {
    const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
    cloud.held_out.assign(cloud.size(), 0);
    m_points.clear();
    if(n_finite < constants::held_out_stride * constants::min_held_out) return false;
    const std::size_t stride =
      (std::max)(constants::held_out_stride, (n_finite + constants::max_held_out - 1) / constants::max_held_out);
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.finite[i] && in_subsample(cloud.input_position(i), stride))
      {
        cloud.held_out[i] = 1;
        m_points.push_back(Index(i));
      }
    return !m_points.empty();
  }

  /// The window on the offset of a surface point from y_h along the normal: `constants::outlier_sigmas`
  /// times the spread of the residuals on the input, a held-out point's own surface lying within
  /// its noise of it, the other side of a thin part or a nearby fold beyond. The spread is the
  /// smaller of two estimates, each of which errs only upwards: √2 σ (a held-out point and a
  /// surface point not yet denoised each carry noise σ; σ measured by jets, which thin parts
  /// inflate) and the robust deviation of the residuals, read off the lower quartile of
  /// |d_h - median| (0.3186 deviations for a Gaussian, so that it holds when up to three
  /// quarters of them come from the other side of thin parts).
  template <typename ConcurrencyTag>
  void calibrate(const Cloud& cloud, double sigma)
  {
    m_window = std::numeric_limits<double>::infinity();
    static const char* mode = std::getenv("NLD_CV_WINDOW");
    const std::string m = mode ? mode : "min";
    double r = 0;
    if(m != "sigma")
    {
      std::vector<double> a = signed_residuals<ConcurrencyTag>(cloud);
      a.erase(std::remove_if(a.begin(), a.end(), [](double x) { return !(x == x); }), a.end());
      if(a.size() >= 4)
      {
        std::nth_element(a.begin(), a.begin() + a.size() / 2, a.end());
        const double median = a[a.size() / 2];
        for(double& x : a) x = std::abs(x - median);
        std::nth_element(a.begin(), a.begin() + a.size() / 4, a.end());
        r = a[a.size() / 4] / 0.3186;
      }
    }
    const double s = m == "q25" ? 0. : std::sqrt(2.) * sigma;
    const double w = r > 0 && s > 0 ? (std::min)(r, s) : (std::max)(r, s);
    if(w > 0) m_window = constants::outlier_sigmas * w;
  }

  bool empty() const { return m_points.empty(); }
  std::size_t size() const { return m_points.size(); }
  const std::vector<Index>& points() const { return m_points; }

  /// The pools, among `training` (the finite points that are not held out), at the input positions.
  template <typename ConcurrencyTag>
  void build_pools(const Cloud& cloud, const std::vector<char>& training)
  {
    m_input.clear();
    for(Index h : m_points) m_input.push_back(cloud.pos[h]);
    m_pools.build_for<ConcurrencyTag>(cloud.pos, training, m_points, constants::held_out_pool, nullptr, true);
  }

  /// The surface point for held-out point r: the processed pool point on the side of the nearest
  /// processed one, nearest to y_h in that one's tangent plane; -1 if none.
  std::ptrdiff_t surface_point(const Cloud& cloud, std::size_t r) const
  {
    const Index* pool = m_pools.row(r);
    const std::size_t c = m_pools.count(r);
    const Vec3& y = m_input[r];
    std::size_t first = c;
    for(std::size_t j = 0; j < c; ++j)
      if(cloud.processed[pool[j]]) { first = j; break; }
    if(first == c) return -1;
    const Vec3& n0 = cloud.normal[pool[first]];
    std::ptrdiff_t best = -1;
    double best_t2 = std::numeric_limits<double>::infinity();
    for(std::size_t j = first; j < c; ++j)
    {
      const Index q = pool[j];
      if(!cloud.processed[q] || !(cloud.normal[q].dot(n0) > 0)) continue;
      const Vec3 d = cloud.pos[q] - y;
      const double o = d.dot(n0);
      if(!(std::abs(o) <= m_window)) continue;
      const double t2 = d.squaredNorm() - o * o;
      if(t2 < best_t2) { best_t2 = t2; best = std::ptrdiff_t(q); }
    }
    return best;
  }

  /// The residuals d_h of the held-out points against the current surface (NaN where no
  /// surface point was found).
  template <typename ConcurrencyTag>
  std::vector<double> signed_residuals(const Cloud& cloud) const
  {
    std::vector<double> d(m_points.size(), std::numeric_limits<double>::quiet_NaN());
    for_each_index<ConcurrencyTag>(m_points.size(), [&](std::size_t r) {
      const std::ptrdiff_t j = surface_point(cloud, r);
      if(j >= 0) d[r] = (m_input[r] - cloud.pos[std::size_t(j)]).dot(cloud.normal[std::size_t(j)]);
    });
    return d;
  }

  /// The squared residuals d_h² (NaN where no surface point was found).
  template <typename ConcurrencyTag>
  std::vector<double> residuals(const Cloud& cloud) const
  {
    std::vector<double> d = signed_residuals<ConcurrencyTag>(cloud);
    for(double& x : d) x *= x;
    return d;
  }

  /// The step of least held-out residual along the proposed moves `cloud.move` (along the
  /// normals, the points not yet moved): after a step ω, the residual of h against its surface
  /// point j is a_h - ω b_h, a_h = <y_h - p_j, n_j>, b_h = move_j, and the mean square is least at
  /// ω = Σ a b / Σ b² (within [0, constants::max_step]). Since the noise of y_h is independent
  /// of the moves, E[a_h b_h] = -E[e_j b_j], e_j the error of p_j: this ω is also the step of least
  /// expected error.
  template <typename ConcurrencyTag>
  Step best_step(const Cloud& cloud) const
  {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> a(m_points.size(), nan), b(m_points.size(), nan);
    for_each_index<ConcurrencyTag>(m_points.size(), [&](std::size_t r) {
      const std::ptrdiff_t j = surface_point(cloud, r);
      if(j < 0) return;
      a[r] = (m_input[r] - cloud.pos[std::size_t(j)]).dot(cloud.normal[std::size_t(j)]);
      b[r] = cloud.move[std::size_t(j)];
    });
    double ab = 0, bb = 0;
    for(std::size_t r = 0; r < a.size(); ++r)
      if(a[r] == a[r]) { ab += a[r] * b[r]; bb += b[r] * b[r]; }
    Step step;
    step.length = bb > 0 ? (std::min)(constants::max_step, (std::max)(0., ab / bb)) : 0.;
    std::vector<double> before(a.size(), nan), after(a.size(), nan);
    for(std::size_t r = 0; r < a.size(); ++r)
      if(a[r] == a[r])
      {
        const double e = a[r] - step.length * b[r];
        before[r] = a[r] * a[r];
        after[r] = e * e;
      }
    step.score = finite_mean(after);
    step.significant = compare(before, after) == Verdict::better;
    return step;
  }

  /// The held-out points, processed passively at the end: each moves along the normal of its
  /// surface point onto that point's tangent plane, and takes its normal, curvature and cluster.
  void project(Cloud& cloud, std::vector<Index>& cluster) const
  {
    for(std::size_t r = 0; r < m_points.size(); ++r)
    {
      const Index h = m_points[r];
      const std::ptrdiff_t j = surface_point(cloud, r);
      if(j < 0) continue; // no surface near it: it stays, reported skipped
      const std::size_t q = std::size_t(j);
      const Vec3& n = cloud.normal[q];
      const Vec3 p = m_input[r] - (m_input[r] - cloud.pos[q]).dot(n) * n;
      if(!p.allFinite()) continue;
      cloud.pos[h] = p;
      cloud.normal[h] = n;
      cloud.H[h] = cloud.H[q];
      cloud.delta[h] = cloud.delta[q];
      cloud.processed[h] = 1;
      if(!cluster.empty()) cluster[h] = cluster[q];
    }
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_CROSS_VALIDATION_H
