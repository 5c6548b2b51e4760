// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Measuring the noise without ground truth: jets at two scales on a sample of the points.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_NOISE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_NOISE_H

#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/jet_fitting.h>
#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>
#include <CGAL/Nonlocal_denoising/internal/sheets.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// The sample of sampled_relative_noise(): about 4096 finite points at a fixed stride of the
/// input order.
inline std::vector<Index> noise_sample(const Cloud& cloud, const std::vector<char>& core = std::vector<char>())
{
  std::vector<Index> sample;
  auto in = [&](std::size_t i) { return cloud.finite[i] && (core.empty() || core[cloud.input_position(i)]); };
  std::size_t n_finite = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i) n_finite += in(i) ? 1 : 0;
  const std::size_t stride = (std::max)(std::size_t(1), n_finite / constants::noise_sample_points);
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(in(i) && cloud.input_position(i) % stride == 0) sample.push_back(Index(i));
  return sample;
}

/// σ̂ of the noise (input length units) and ρ = σ̂ / r.
struct Noise_estimate
{
  double sigma = 0, rho = 0;
  double spacing = 0; // mean distance of a sample point to its nearest distinct neighbor in its row
  double bending = 0; // median |H| r of the k-neighbor jets: H their mean curvature, r their radius
};

/// ρ from the k-neighborhoods `row(s)` (nearest first; a pointer and a count) of the
/// points `sample`: see sampled_relative_noise().
template <typename ConcurrencyTag, typename Rows>
Noise_estimate relative_noise(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k, const Rows& row)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<double> r(sample.size(), nan), var(sample.size(), nan), nearest(sample.size(), nan), bend(sample.size(), nan);
  for_each_index<ConcurrencyTag>(sample.size(), [&](std::size_t s) {
    const Vec3& p = cloud.pos[sample[s]];
    std::pair<const Index*, std::size_t> nb = row(s);
    for(std::size_t j = 0; j < nb.second; ++j)
    {
      const double d = (cloud.pos[nb.first[j]] - p).norm();
      if(d > 0) { nearest[s] = d; break; }
    }
    std::size_t c = (std::min)(k, nb.second);
    Vec3 axis;
    if(c / 2 < 8 || !covariance_normal(p, cloud.pos, nb.first, c, axis)) return;
    // Across a thin part, the k nearest on the point's own sheet (the other sheet is no noise).
    thread_local std::vector<Index> own;
    own.assign(nb.first, nb.first + nb.second);
    const std::size_t kept = same_sheet(p, cloud.pos, own.data(), own.size(), axis);
    nb.first = own.data();
    c = (std::min)(k, kept);
    if(kept < own.size() && !covariance_normal(p, cloud.pos, nb.first, c, axis)) return;
    const std::size_t c2 = c / 2;
    if(c2 < 8) return;
    const Jet jet = fit_jet(p, cloud.pos, nb.first, c, axis);
    if(jet.valid) bend[s] = std::abs(jet.mean_curvature) * jet.radius;
    const Jet half = fit_jet(p, cloud.pos, nb.first, c2, axis); // rows are nearest first
    if(!jet.valid || !half.valid || !(jet.radius > 0)) return;
    r[s] = jet.radius;
    // The residual is an RMS over the m = count + 1 fitted points.
    const double a1 = double(c + 1 - 6) / double(c + 1), a2 = double(c2 + 1 - 6) / double(c2 + 1);
    const double q = std::pow(half.radius / jet.radius, 6);
    if(a2 - q * a1 > 0.1) var[s] = (half.residual * half.residual - q * jet.residual * jet.residual) / (a2 - q * a1);
  });
  auto drop_nan = [](std::vector<double>& v) {
    v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !(x == x); }), v.end());
  };
  drop_nan(r);
  drop_nan(var);
  drop_nan(nearest);
  drop_nan(bend);
  if(r.empty() || var.empty()) return Noise_estimate();
  std::nth_element(bend.begin(), bend.begin() + bend.size() / 2, bend.end());
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  std::nth_element(var.begin(), var.begin() + var.size() / 2, var.end());
  const double sigma2 = (std::max)(0., var[var.size() / 2]);
  const double radius = r[r.size() / 2];
  Noise_estimate e;
  e.sigma = std::sqrt(sigma2);
  for(double d : nearest) e.spacing += d / double(nearest.size());
  e.rho = radius > 0 ? std::sqrt(sigma2 * double(k + 1 - 6) / double(k + 1)) / radius : 0.;
  e.bending = bend[bend.size() / 2]; // not empty: r holds a valid jet's radius
  return e;
}

/// σ̂ of the noise, relative to the neighborhood: ρ = σ̂_k / r, with σ̂_k the noise part of the
/// RMS residual of quadratic jets fitted to k neighbors and r the median radius of these
/// neighborhoods. The residual of a jet mixes noise and the shape the jet cannot follow
/// (thin parts, fine features), which the two scales k and k/2 tell apart: over m points
/// the expected squared residual is a_m σ² + C r_m⁶, with a_m = (m-6)/m the share of the noise
/// a 6-coefficient fit leaves and C r_m⁶ the cubic misfit, so one point's two fits give
/// σ² = (res_{k/2}² - q res_k²) / (a_{k/2} - q a_k), q = (r_{k/2} / r_k)⁶. σ̂² is the median of
/// that over the points `sample` (noise_sample()), before the neighbor graph is built; the
/// jets' axis is the covariance normal.
template <typename ConcurrencyTag>
Noise_estimate sampled_relative_noise(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k)
{
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  if(n_finite <= k) return Noise_estimate();
  Neighbor_graph rows;
  // Rows as long as the graph's longest, for the split of thin parts (same_sheet()).
  rows.build_for<ConcurrencyTag>(cloud.pos, cloud.finite, sample, (std::max)(k, constants::k_max), nullptr);
  return relative_noise<ConcurrencyTag>(cloud, sample, k, [&](std::size_t s) {
    return std::make_pair(rows.row(s), rows.count(s));
  });
}

/// ρ at the current positions, on the rows of the neighbor graph (built at the input
/// positions: after small moves, still the nearest points, nearly in order).
template <typename ConcurrencyTag>
Noise_estimate graph_relative_noise(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k)
{
  return relative_noise<ConcurrencyTag>(cloud, sample, k, [&](std::size_t s) {
    return std::make_pair(cloud.graph.row(sample[s]), cloud.graph.count(sample[s]));
  });
}

/// σ̂ at the scale of the noise sample: the same two-scale jet residual as
/// sampled_relative_noise(), on `k` neighbors among the points of `sample` (noise_sample())
/// alone. Its neighborhoods span a fixed share of the cloud whatever the density, so a noise
/// that fills the 24-neighborhoods of a dense cloud (where ρ saturates) is still measured
/// against the shape; coarse neighborhoods take thin parts and fine features for noise.
template <typename ConcurrencyTag>
Noise_estimate coarse_relative_noise(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k)
{
  if(sample.size() <= k) return Noise_estimate();
  Cloud coarse;
  std::vector<Index> all(sample.size());
  for(std::size_t s = 0; s < sample.size(); ++s)
  {
    coarse.pos.push_back(cloud.pos[sample[s]]);
    all[s] = Index(s);
  }
  coarse.finite.assign(sample.size(), 1);
  return sampled_relative_noise<ConcurrencyTag>(coarse, all, k);
}

/// The coarse σ̂ of a cloud (coarse_relative_noise()) from a uniform sample of it, on about
/// constants::noise_sample_points of its points, as the call on the whole cloud measures it on
/// its noise sample: for a part of the cloud (`coarse_noise_deviation`), whose own sample spans
/// too little of the cloud for that scale. Scaled as the call scales its points.
template <typename ConcurrencyTag>
double sampled_coarse_sigma(const std::vector<Vec3>& sample)
{
  Cloud cloud;
  cloud.pos = sample;
  cloud.finite.resize(sample.size());
  for(std::size_t i = 0; i < sample.size(); ++i) cloud.finite[i] = sample[i].allFinite() ? 1 : 0;
  const int e = normalizing_exponent(cloud.pos, cloud.finite);
  for(std::size_t i = 0; i < sample.size(); ++i)
    if(cloud.finite[i]) cloud.pos[i] = cloud.pos[i].unaryExpr([e](double c) { return std::ldexp(c, -e); });
  return std::ldexp(
    coarse_relative_noise<ConcurrencyTag>(cloud, noise_sample(cloud), constants::coarse_noise_neighbors).sigma, e);
}

/// ρ* = ρ σ̂ / σ̂₂₄ = √a σ̂ / r: the noise σ̂ (estimated_sigma()) against the radius r of the
/// 24-neighborhoods, without the saturation of ρ (0 where either was not measured).
inline double unsaturated_relative_noise(const Noise_estimate& fine, double sigma)
{
  if(!(fine.rho > 0) || !(fine.sigma > 0) || !(sigma > 0)) return 0;
  return fine.rho * sigma / fine.sigma;
}

/// The share of the noise's σ that the 24-neighbor estimate (sampled_relative_noise() with
/// k = 24) measures on a plane, at its relative noise ρ: it falls as the noise fills the
/// neighborhoods (the covariance axis and the jets follow the noise). Measured on a noisy unit
/// square, 10K points (benchmark/run_saturation.sh).
inline double fine_noise_share(double rho)
{
  static const double table[][2] = {{0.042, 0.930}, {0.082, 0.925}, {0.117, 0.895}, {0.132, 0.873}, {0.146, 0.855},
                                    {0.156, 0.817}, {0.167, 0.797}, {0.183, 0.742}, {0.201, 0.673}, {0.216, 0.575}};
  const std::size_t n = sizeof(table) / sizeof(table[0]);
  if(!(rho > table[0][0])) return table[0][1];
  for(std::size_t i = 1; i < n; ++i)
    if(rho <= table[i][0])
      return table[i - 1][1] + (table[i][1] - table[i - 1][1]) * (rho - table[i - 1][0]) / (table[i][0] - table[i - 1][0]);
  return table[n - 1][1];
}

/// The median over the processed points of |H| r, the mean curvature times the radius of the
/// jet neighborhood (Report::bending; 0 without processed points).
inline double median_bending(const Cloud& cloud)
{
  std::vector<double> bend;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i]) bend.push_back(std::abs(cloud.H[i]) * cloud.radius[i]);
  if(bend.empty()) return 0;
  std::nth_element(bend.begin(), bend.begin() + bend.size() / 2, bend.end());
  return bend[bend.size() / 2];
}

/// σ̂ for the stopping rule when the caller gives no σ. Once the 24-neighbor estimate has
/// saturated (ρ >= constants::resolved_rho), coarse_relative_noise(). Below, the two are
/// compared: the fine one measures the noise less the share it loses (fine_noise_share()),
/// the coarse one all of it, plus the thin parts and fine features that fill its larger
/// neighborhoods. When the coarse σ̂ is within constants::consistent times the fine one divided
/// by its share, it is used; else the fine one, less the saturation of its share: times
/// fine_noise_share(0) / fine_noise_share(ρ) (at low ρ the share is the median's own bias, which
/// the shape's misfit offsets on curved surfaces; from there on the ball about a noisy point
/// cuts the noise's tails). (If the coarse scale measured nothing, the fine one.)
/// `given_coarse` > 0: the coarse σ̂ measured by the caller on a sample of the whole cloud of
/// which these points are a part (`coarse_noise_deviation`), in place of the sample's.
template <typename ConcurrencyTag>
double estimated_sigma(const Cloud& cloud, const std::vector<Index>& sample, const Noise_estimate& fine,
                       double given_coarse = 0)
{
  const double coarse = given_coarse > 0 ? given_coarse
                        : coarse_relative_noise<ConcurrencyTag>(cloud, sample, constants::coarse_noise_neighbors).sigma;
  if(!(coarse > 0)) return fine.sigma;
  if(fine.rho >= constants::resolved_rho) return coarse;
  const double share = fine_noise_share(fine.rho);
  return coarse <= constants::consistent * fine.sigma / share ? coarse : fine.sigma * fine_noise_share(0) / share;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_NOISE_H
