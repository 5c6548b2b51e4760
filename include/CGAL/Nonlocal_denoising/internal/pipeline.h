// The stages of non-local denoising on an internal copy of the points.
// Public functions copy the user's data in, call these stages, and put results back.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_PIPELINE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_PIPELINE_H

#include <CGAL/Nonlocal_denoising/Report.h>
#include <CGAL/Nonlocal_denoising/internal/grids.h>
#include <CGAL/Nonlocal_denoising/internal/intensity.h>
#include <CGAL/Nonlocal_denoising/internal/jet_fitting.h>
#include <CGAL/Nonlocal_denoising/internal/mean_shift.h>
#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// How δ'_i is formed from the intensities of the similar points.
enum class Update_rule
{
  paper,    ///< δ'_i = Σ_j Φ_ij δ_j / Σ_j Φ_ij, j in C(p_i), i included
  residual  ///< δ'_i = δ_i - Σ_j Φ_ij δ_j / Σ_j Φ_ij, j in C(p_i), j != i: the non-local mean of δ is the
            ///< part of δ that the shape explains (the filter's shrinkage); the rest is the point's noise
};

struct Settings
{
  unsigned int iterations = 3;
  bool iterations_from_noise = false; // number_of_iterations not given: the discrepancy rule below
  std::size_t k = 0;         // neighbors of the jet fits and of the trilateral filter; 0 = from the noise
  static constexpr std::size_t k_min = 24, k_max = 96;
  std::size_t mst_points = 32768; // most points given to mst_orient_normals (0: all); see cgal_normals()
  double sigma = 0;          // the noise's standard deviation if the caller knows it (0: not known)
  // Without number_of_iterations: iterate until the points have moved from the input by
  // `discrepancy` sigma on average (Morozov's discrepancy principle: a Gaussian's mean |x| is
  // 0.80 sigma), or until an iteration adds less than `plateau` sigma to it (a plateau below
  // the target: 0.73 sigma on a regularly sampled sphere), at most
  // `discrepancy_max_iterations` times; sigma is the caller's, else estimated_sigma().
  // Replayed on the iteration ablation (18 shapes x 4 levels, 10K points, 1 to 12 iterations
  // each; benchmark/results/iterations), mean p2m x 1e-4 at 1% / 2% / 3% / 0.3|E|:
  // with the true sigma, 0.70: 0.202 / 0.665 / 1.604 / 0.040; 0.75: 0.198 / 0.652 / 1.561 /
  // 0.041; 0.80: 0.202 / 0.655 / 1.563 / 0.049; the best count per case: 0.188 / 0.626 /
  // 1.543 / 0.038 (the ablation predates the normals on k neighbors, see cgal_normals()).
  static constexpr double discrepancy = 0.75, plateau = 0.02;
  // estimated_sigma(): once ρ >= resolved_rho (at 1% noise on 10K points ρ is 0.10-0.18; it
  // saturates near 0.23) the coarse σ̂, with jets fitted to `coarse_noise_neighbors`
  // neighbors among the ~4096 points of the noise sample; below, the coarse σ̂ if it is within
  // `consistent` times the 24-neighbor one corrected for its saturation, else the 24-neighbor
  // one. On the 18 shapes of the iteration ablation (benchmark/results/iterations_normals_k,
  // 10K points) that ratio was 0.94 to 1.13 where ρ < resolved_rho, but 1.33 on chair and
  // 1.91 on casting at 1% noise, whose thin parts fill the coarse neighborhoods. Replayed, mean
  // p2m x 1e-4 at 1% / 2% / 3% / 0.3|E|: 0.203 / 0.636 / 1.290 / 0.047 against 0.206 / 0.664 /
  // 1.290 / 0.047 with the 24-neighbor σ̂ alone below resolved_rho (the consistency factor
  // 1.1 to 1.3 gave the same; 1.4 and above took chair's coarse σ̂: 0.211 at 1%).
  // Light noise: with ρ at 0.3|E| noise (0.045-0.063 on 18 shapes) the rule with σ̂ iterates
  // too often where the shape has detail at the scale of the neighborhoods (10K points: 0.052
  // against 0.047 for one iteration), and one iteration is too few where it has not (50K
  // points: 0.0071 against 0.0046 for three). Below light_rho and without σ given, the count
  // comes from the median over the points of |H| r (light_iterations(): the mean curvature
  // times the radius of the jet neighborhood, how far the surface bends within a
  // neighborhood): one iteration above light_bent, two down to light_flat, three below.
  // Measured (NLD_CONFIGS="it=1;it=2;it=3;it=4;it=6", 0.3|E|, the 18 shapes at 10K points and
  // 8 at 50K; benchmark/results/light): at 10K the best count was 1 on the five
  // shapes with |H| r of 0.257-0.606, 2 on the three with 0.205-0.224, 2 to 6 on the ten below
  // 0.19 (3 on six); at 50K |H| r was 0.069-0.142 but on chair (0.304, best count 2, here 1),
  // the best counts 2 to 6. Mean p2m x 1e-4, at 10K: one iteration 0.0468, the rule with σ̂
  // 0.0520, with the true σ 0.0411, this 0.0389 (the best count per shape 0.0383); at 50K:
  // 0.0072 / 0.0046 / 0.0047 / 0.0046 (0.0045); on the 10 other shapes at 50K, run after the
  // thresholds were set: 0.0080 / 0.0043 / 0.0044 / 0.0044 (0.0041). The thresholds are not
  // sharp: 0.15 for light_flat gives 0.0387 at 10K, 0.28 for light_bent 0.0399 (50K the same).
  // (benchmark/results/light/replay.py replays them.)
  static constexpr double resolved_rho = 0.19, light_rho = 0.09, consistent = 1.2;
  static constexpr double light_bent = 0.24, light_flat = 0.19;
  static constexpr std::size_t coarse_noise_neighbors = 64;
  // neighbor_groups(): round((ρ* / dense_rho)²) interleaved groups, ρ* = ρ σ̂ / σ̂₂₄ (so groups
  // from ρ* = 0.43 on, above the 0.40 that no case of the 10K benchmark exceeded), where
  // ρ₄₈ >= saturated_growth ρ₂₄; at most 2 where the surface bends within neighborhoods of 4 K
  // points more than their noise does (the median |H| r of their jets above thin_bending times
  // their ρ: thin parts). At 50K points (the 8 shapes of the full preset's first 50K rival rows;
  // benchmark/results/groups, counts forced to 2, 3, 4, 6), mean p2m x 1e-4 at 2% / 3%: no groups
  // 0.685 / 2.772; dense_rho 0.45 without the cap (the rule before) 0.575 / 1.437; this 0.524 /
  // 1.225 (best rival 0.597 / 1.206; one count for all: 2 at 2% 0.510, 3 at 3% 1.250; the best
  // count per shape 0.495 / 1.176). On the 10 other shapes, replayed: 0.380 / 1.185 before, 0.357
  // / 0.924, best count 0.283 / 0.888. ρ* alone picks the wrong shapes: thin parts inflate σ̂,
  // and the thin casting and chair, with the highest ρ*, wanted the fewest groups (2 to 3), the
  // smooth duck, coverrear and eight, with the lowest, 2 to 6; the ratio |H| r / ρ on 4 K
  // neighbors was 1.70 to 1.94 on casting and chair, at most 1.64 on the other cases with groups
  // (horse, camel at 3%). Only casting and chair get the cap (without it: 0.754 / 1.296; chair at
  // 3% gets 2.250 with it, about 2.31 with the 5 groups it would get, 2.037 with 3). With the
  // stopping rule below: 0.526 / 1.161.
  static constexpr double dense_rho = 0.35, saturated_growth = 1.07, thin_bending = 1.67;
  static constexpr unsigned int discrepancy_max_iterations = 10;
  // With groups the discrepancy rule stops at `grouped_discrepancy` σ, at a plateau below
  // `grouped_plateau` σ, at most `grouped_max_iterations` times: a point's neighbors then lie
  // farther and the points converge for more iterations. Traced at 50K points (p2m after each of
  // 20 iterations, benchmark/results/stopping), the rule above had stopped 2 to 10 iterations
  // before the best count on 18 of 18 shapes at 3%: mean p2m x 1e-4 at 2% / 3%, on the 8
  // shapes of the first 50K rival rows 0.529 / 1.226 with it, 0.527 / 1.153 with this (the best count
  // per shape 0.500 / 1.135); on the 10 others 0.375 / 0.917, 0.374 / 0.865 (0.334 / 0.843).
  // A plateau of 0.01 σ: 0.540 / 1.147 (chair and casting at 2% iterate too long); 0.75 σ
  // with this plateau: 0.530 / 1.188; τ 0.90 as 0.85 on the 8 shapes, 0.860 on the 10 others
  // (0.85: the lowest of a flat range). Measured in the pipeline (8 shapes): 0.524 / 1.225
  // before, 0.526 / 1.161 with this (σ given 0.523 / 1.206 -> 0.533 / 1.171); chair at 3% 2.015
  // in 15 iterations. No case without groups changed with it (10K, 1%, 0.3|E|); the rule below
  // then extended it to dense clouds without groups.
  static constexpr double grouped_discrepancy = 0.85, grouped_plateau = 0.015;
  static constexpr unsigned int grouped_max_iterations = 20;
  // The grouped_* settings also where ρ* asks for groups (groups_by_noise(ρ*) >= 2, from
  // ρ* = √1.5 dense_rho = 0.4287 on) but they were not made (saturated_growth not met, or
  // fewer than 16 K points: this case unmeasured; not with a given number_of_neighbors): the
  // neighborhoods are as small against the noise. Traced at 50K points and 2% noise
  // (benchmark/results/stopping), the 9 shapes without groups had their best counts at 16 to
  // 20 iterations, and the rule above stopped them at 8 to 10; 8 of them have ρ* >= 0.4287
  // (0.44 to 0.53; star 0.41). Measured (benchmark/results/slow_stop), mean p2m x 1e-4 on the
  // 9: 0.369 -> 0.354 (σ given 0.365 -> 0.355), at 9 to 11 iterations: the plateau stops them
  // (their moves level off at 0.66 to 0.76 σ̂), a third of the way to the best counts (0.337
  // on the 8, replayed). A plateau of 0.0075 σ̂ replays at 0.352 there, but at 0.01 the grouped
  // cases at 2% lose (0.512 -> 0.522): not taken. At 1% ρ* passes 0.4287 on camel (0.43) and
  // on casting and chair (0.69, 0.68: thin parts inflate σ̂; untraced at 1%): casting 0.308 ->
  // 0.301, chair 0.186 -> 0.184, camel 0.098 as before; σ given 0.300 -> 0.302, 0.184 ->
  // 0.185, 0.098 -> 0.096. At 10K ρ* is at most 0.40 (18 shapes x 1% / 2% / 3%: every row as
  // before).
  std::size_t k_ms = 20;     // mean-shift bandwidth neighbors (k of the paper's Table 1)
  std::size_t k_nl = 48;     // candidates of the non-local sum; 0 = the whole cluster (paper)
  std::size_t ms_max_iterations = 50;
  int M = 9;                 // grid size
  double cell = 0;           // grid cell, 0 = from the data
  double a = 0;              // G_a width in cells, 0 = (M-1)/4
  int rotations = 2;         // in-plane rotations compared
  double h = 0;              // similarity bandwidth, 0 = from the data
  bool normals_are_oriented = false;
  bool paper = false;

  Update_rule rule() const { return paper ? Update_rule::paper : Update_rule::residual; }
  Curvature_units units() const { return paper ? Curvature_units::input_length : Curvature_units::neighborhood_radius; }

  void check() const
  {
    auto fail = [](const std::string& what) { throw std::invalid_argument("nonlocal_denoise_point_set: " + what); };
    if(k != 0 && k < 6) fail("number_of_neighbors must be 0 (from the data) or at least 6 (a quadratic jet has 6 coefficients)");
    if(k_ms < 1) fail("mean_shift_neighbors must be at least 1");
    if(ms_max_iterations < 1) fail("mean_shift_max_iterations must be at least 1");
    if(M < 3 || M % 2 == 0 || M > 63) fail("grid_size must be odd, between 3 and 63");
    if(!(cell >= 0) || !std::isfinite(cell)) fail("grid_cell_size must be finite and >= 0 (0: from the data)");
    if(!(a >= 0) || !std::isfinite(a)) fail("grid_kernel_width must be finite and >= 0 (0: (grid_size-1)/4)");
    if(rotations != 1 && rotations != 2 && rotations != 4) fail("grid_rotations must be 1, 2 or 4");
    if(!(h >= 0) || !std::isfinite(h)) fail("similarity_bandwidth must be finite and >= 0 (0: from the data)");
    if(iterations > 1000) fail("number_of_iterations must be at most 1000");
    if(!(sigma >= 0) || !std::isfinite(sigma)) fail("noise_standard_deviation must be finite and >= 0 (0: not known)");
  }
};

/// The internal copy of the points and everything derived from them.
struct Cloud
{
  std::vector<Vec3> pos, normal, tangent;
  std::vector<double> H, radius, residual, delta;
  std::vector<char> finite;    // usable as data: finite coordinates
  std::vector<char> processed; // moved and reported; cleared where a fit fails
  std::vector<float> grids;   // the public compute_geometry_intensity_grids()'s
  Compact_grids compact;      // the pipeline's (compute_grids(..., compact = true))
  Neighbor_graph graph;
  std::vector<unsigned char> group; // interleaved group of each point (empty: one group; see neighbor_groups())
  unsigned groups = 1;
  double spacing = 0;
  std::vector<Index> input_index; // position of each point in the user's range (empty: the same)

  /// The position in the user's range: subsamples are taken by it, so that they do not
  /// depend on the internal order (which a rigid motion of the input changes).
  std::size_t input_position(std::size_t i) const { return input_index.empty() ? i : input_index[i]; }

  std::size_t size() const { return pos.size(); }
  void resize(std::size_t n)
  {
    pos.assign(n, Vec3::Zero());
    normal.assign(n, Vec3::Zero());
    tangent.assign(n, Vec3::Zero());
    H.assign(n, 0.);
    radius.assign(n, 0.);
    residual.assign(n, 0.);
    delta.assign(n, 0.);
    finite.assign(n, 0);
    processed.assign(n, 0);
  }
};

inline double elapsed(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// Builds the graph and |E| (mean distance to the nearest distinct neighbor). With
/// `groups` > 1 the points fall into that many interleaved groups, each point's row holds its
/// nearest neighbors in its group (see neighbor_groups()), and |E| is `sample_spacing`,
/// measured on the noise sample. The groups are dealt along the Hilbert order of the points
/// (the order of `cloud`: point i goes to group i mod G), so that each group thins the cloud
/// evenly in space, whatever the order of the input.
template <typename ConcurrencyTag>
bool build_neighborhoods(Cloud& cloud, std::size_t K, unsigned groups, double sample_spacing, Progress* progress)
{
  CGAL_assertion(groups >= 1 && groups <= 255);
  cloud.groups = groups;
  cloud.group.clear();
  if(groups > 1)
  {
    cloud.group.resize(cloud.size());
    for(std::size_t i = 0; i < cloud.size(); ++i) cloud.group[i] = (unsigned char)(i % groups);
  }
  if(!cloud.graph.build<ConcurrencyTag>(cloud.pos, cloud.finite, K, progress, groups > 1 ? &cloud.group : nullptr, groups))
    return false;
  if(groups > 1)
  {
    cloud.spacing = sample_spacing;
    return true;
  }
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.finite[i]) continue;
    const Index* nb = cloud.graph.row(i);
    for(std::size_t j = 0; j < cloud.graph.count(i); ++j)
    {
      const double d = (cloud.pos[nb[j]] - cloud.pos[i]).norm();
      if(d > 0) { sum += d; ++count; break; }
    }
  }
  cloud.spacing = count > 0 ? sum / double(count) : 0.;
  return true;
}

/// Clears `processed` where the k-neighborhood spans no surface (coincident or collinear
/// points): no jet can be fitted there, and CGAL's estimators must not see such input.
template <typename ConcurrencyTag>
void screen_degenerate(Cloud& cloud, std::size_t k)
{
  std::vector<char> ok(cloud.size(), 0);
  for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    Vec3 normal;
    const std::size_t c = (std::min)(k, cloud.graph.count(i));
    ok[i] = c >= 5 && covariance_normal(cloud.pos[i], cloud.pos, cloud.graph.row(i), c, normal);
  });
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(!ok[i]) cloud.processed[i] = 0;
}

/// Whether the point at position `i` of the user's range is in a subsample of one point in
/// `stride`: a hash of the input position, so that the subsample does not follow any order
/// the input has (scan lines) nor the internal order.
inline bool in_subsample(std::size_t i, std::size_t stride)
{
  std::uint64_t x = std::uint64_t(i) * 0x9E3779B97F4A7C15ull;
  x ^= x >> 29;
  return x % stride == 0;
}

/// Orients `cloud.normal` at the processed points: CGAL's `mst_orient_normals()` on a
/// Riemannian graph of `mst_k` neighbors over at most `mst_points` of them (see
/// cgal_normals()), then the others by the votes of their oriented neighbors among the first
/// `k` of their graph row.
template <typename ConcurrencyTag>
void orient_normals(Cloud& cloud, std::size_t k, std::size_t mst_k, std::size_t mst_points)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  const std::size_t n_processed =
    std::size_t(std::count_if(cloud.processed.begin(), cloud.processed.end(), [](char c) { return c != 0; }));
  const std::size_t stride = mst_points > 0 ? (n_processed + mst_points - 1) / mst_points : 1;
  std::vector<std::size_t> mst_range;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i] && (stride == 1 || in_subsample(cloud.input_position(i), stride))) mst_range.push_back(i);
  std::vector<char> oriented(cloud.size(), 0);
  if(mst_range.size() > mst_k)
  {
    // MST's copies of the points it sees, by their place in mst_range.
    std::vector<Epick::Point_3> points;
    std::vector<Epick::Vector_3> normals;
    std::vector<std::size_t> local(mst_range.size());
    for(std::size_t j = 0; j < mst_range.size(); ++j)
    {
      const std::size_t i = mst_range[j];
      points.push_back(Epick::Point_3(cloud.pos[i].x(), cloud.pos[i].y(), cloud.pos[i].z()));
      normals.push_back(Epick::Vector_3(cloud.normal[i].x(), cloud.normal[i].y(), cloud.normal[i].z()));
      local[j] = j;
    }
    auto pmap = CGAL::make_property_map(points);
    auto nmap = CGAL::make_property_map(normals);
    // MST moves the points it oriented to the front of its range.
    const auto end = CGAL::mst_orient_normals(local, unsigned(mst_k), CGAL::parameters::point_map(pmap).normal_map(nmap));
    for(auto it = local.begin(); it != end; ++it)
    {
      const std::size_t i = mst_range[*it];
      oriented[i] = 1;
      cloud.normal[i] = Vec3(normals[*it].x(), normals[*it].y(), normals[*it].z());
    }
  }
  std::vector<std::size_t>().swap(mst_range);
  std::vector<char> next(oriented);
  for(;;)
  {
    for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
      if(!cloud.processed[i] || oriented[i]) return;
      const Index* nb = cloud.graph.row(i);
      const std::size_t c = (std::min)(k, cloud.graph.count(i));
      double vote = 0;
      for(std::size_t j = 0; j < c; ++j)
        if(oriented[nb[j]]) vote += cloud.normal[i].dot(cloud.normal[nb[j]]);
      if(vote == 0) return;
      if(vote < 0) cloud.normal[i] = -cloud.normal[i];
      next[i] = 1;
    });
    if(next == oriented) break; // this pass oriented no point
    oriented = next;
  }
}

/// Normals by CGAL's `jet_estimate_normals()` on `k` neighbors, oriented by
/// `mst_orient_normals()` on a Riemannian graph of `mst_k` neighbors.
///
/// With k from the noise (adaptive_k()), the jets of CGAL's normals follow it: on the quick
/// accuracy preset (6 shapes, 10K points, benchmark/run_accuracy.sh) the defaults' mean
/// point-to-mesh error fell from 1.016 to 0.973 (2% noise) and from 2.019 to 1.671 (3%) when
/// these jets went from 24 neighbors to k (60 to 96 there), with the grid cell following k
/// (before, it came from the 24-neighbor fits). MST keeps k_min = 24 neighbors: with k for it
/// too, 0.989 / 1.660, with a Riemannian graph of 4 times the neighbors (not measured in memory).
///
/// MST sees at most `mst_points` points: beyond, a subsample of one point in `stride` (see
/// in_subsample()). CGAL's Riemannian graph and MST cost about 2.1 KB per point they see
/// (k = 24, measured with valgrind's massif) and run on one core: on 1M points they were most
/// of the peak memory and a third of the time of the normals. The points MST did not orient
/// (outside the subsample, or not reached) then take, pass after pass, the side of their
/// oriented neighbors among the first k of their graph row: the sign of the sum of the dot
/// products with the normals oriented in earlier passes (a pass sees only what the passes
/// before it oriented, so that the result does not depend on the tag). Points nothing
/// reaches keep their jet normal with its sign as fitted.
template <typename ConcurrencyTag>
bool cgal_normals(Cloud& cloud, std::size_t k, std::size_t mst_k, std::size_t mst_points, Progress& progress)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  std::vector<Epick::Point_3> points(cloud.size());
  std::vector<Epick::Vector_3> normals(cloud.size(), Epick::Vector_3(0, 0, 0));
  std::vector<std::size_t> range;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i])
    {
      points[i] = Epick::Point_3(cloud.pos[i].x(), cloud.pos[i].y(), cloud.pos[i].z());
      range.push_back(i);
    }
  if(range.size() <= k)
  {
    // Too few fit-able points for CGAL's estimation: none can be processed.
    std::fill(cloud.processed.begin(), cloud.processed.end(), char(0));
    return true;
  }
  auto pmap = CGAL::make_property_map(points);
  auto nmap = CGAL::make_property_map(normals);
  // With interleaved groups (neighbor_groups()), each group on its own: CGAL's jets then see
  // the neighbors every other stage sees (and screen_degenerate() screened), the nearest of
  // the point's group. A group with too few points for a jet: its points are not processed.
  for(unsigned g = 0; g < cloud.groups; ++g)
  {
    std::vector<std::size_t> part;
    if(cloud.groups > 1)
    {
      for(std::size_t i : range)
        if(cloud.group[i] == g) part.push_back(i);
      if(part.size() <= k)
      {
        for(std::size_t i : part) cloud.processed[i] = 0;
        continue;
      }
    }
    const std::function<bool(double)> whole = progress.stage_callback();
    const double G = double(cloud.groups);
    const std::function<bool(double)> cb =
      whole ? std::function<bool(double)>([&whole, g, G](double f) { return whole((g + f) / G); }) : whole;
    // By reference: CGAL 5.5's functions bind `const std::function<bool(double)>&` to the copy
    // of the callback that `get_parameter()` returns, a temporary that dies at once (ASan:
    // stack-use-after-scope, whether a callback was given or not). A `std::reference_wrapper`
    // converts to a reference to `cb` itself, which outlives the call.
    CGAL::jet_estimate_normals<ConcurrencyTag>(cloud.groups > 1 ? part : range, unsigned(k),
                                               CGAL::parameters::point_map(pmap).normal_map(nmap).callback(std::cref(cb)));
    if(progress.interrupted()) return false;
  }

  for(std::size_t i : range)
  {
    if(!cloud.processed[i]) continue;
    const Vec3 n(normals[i].x(), normals[i].y(), normals[i].z());
    const double len = n.norm();
    if(len > 0 && n.allFinite()) cloud.normal[i] = n / len;
    else cloud.processed[i] = 0;
  }
  std::vector<Epick::Point_3>().swap(points);
  std::vector<Epick::Vector_3>().swap(normals);
  orient_normals<ConcurrencyTag>(cloud, k, mst_k, mst_points);
  return true;
}

/// Jet fits at every processed point: curvature always; the normal too when
/// `update_normals`, oriented like the previous normal.
template <typename ConcurrencyTag>
bool fit_jets(Cloud& cloud, std::size_t k, bool update_normals, Progress* progress, bool keep_failures = false)
{
  // In place: the fit at i reads the positions and the normal of i alone.
  std::vector<char> ok(cloud.size(), 0);
  const bool done = for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    const std::size_t c = (std::min)(k, cloud.graph.count(i));
    const Jet jet = fit_jet(cloud.pos[i], cloud.pos, cloud.graph.row(i), c, cloud.normal[i]);
    if(!jet.valid) return;
    ok[i] = 1;
    // The fit's normal lies on the side of the axis it was given: the previous normal.
    const double sign = update_normals ? 1. : (jet.normal.dot(cloud.normal[i]) >= 0 ? 1. : -1.);
    if(update_normals) cloud.normal[i] = jet.normal;
    cloud.H[i] = sign * jet.mean_curvature;
    cloud.tangent[i] = jet.principal_direction;
    cloud.radius[i] = jet.radius;
    cloud.residual[i] = jet.residual;
  }, progress);
  if(!done) return false;
  if(!keep_failures)
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(!ok[i]) cloud.processed[i] = 0;
  return true;
}

/// Eq. 3 at every processed point.
template <typename ConcurrencyTag>
bool compute_intensities(Cloud& cloud, std::size_t k, Curvature_units units, Progress* progress)
{
  std::vector<char> ok(cloud.size(), 0);
  const bool done = for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    const std::size_t c = (std::min)(k, cloud.graph.count(i));
    const Intensity in = trilateral_intensity(i, cloud.pos, cloud.normal, cloud.H, cloud.graph.row(i), c, units);
    if(!in.valid) return;
    ok[i] = 1;
    cloud.delta[i] = in.delta;
  }, progress);
  if(!done) return false;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(!ok[i]) cloud.processed[i] = 0;
  return true;
}

/// Grid of every processed point (n x M² floats); `paper_frame` uses the covariance
/// frame (v2, v1) of the grid neighborhood, else the principal direction of the jet.
template <typename ConcurrencyTag>
bool compute_grids(Cloud& cloud, const Grid_layout& layout, double cell, bool paper_frame, Progress* progress,
                   bool compact = false)
{
  const std::size_t N = std::size_t(layout.nodes());
  if(compact) cloud.compact.assign(cloud.size(), int(N));
  else cloud.grids.assign(cloud.size() * N, std::numeric_limits<float>::quiet_NaN());
  const double c = (layout.M - 1) / 2.;
  const double R = (paper_frame ? (c * std::sqrt(2.) + 1) : (c + 1)) * cell;
  auto value = [&](std::size_t q) {
    return cloud.processed[q] ? cloud.delta[q] : std::numeric_limits<double>::quiet_NaN();
  };
  return for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    thread_local Grid_scratch scratch;
    const Index* nb = cloud.graph.row(i);
    std::size_t count = 0;
    while(count < cloud.graph.count(i) && (cloud.pos[nb[count]] - cloud.pos[i]).norm() <= R) ++count;
    Vec3 u, v;
    if(paper_frame)
    {
      const Covariance_frame f = covariance_frame(
        count + 1, [&](std::size_t j) -> const Vec3& { return j == count ? cloud.pos[i] : cloud.pos[nb[j]]; },
        cloud.normal[i]);
      if(!f.valid) return;
      u = f.v2;
      v = f.v1;
    }
    else
    {
      const Vec3& n = cloud.normal[i];
      u = (cloud.tangent[i] - cloud.tangent[i].dot(n) * n).normalized();
      v = n.cross(u);
    }
    // value() is NaN for unprocessed neighbors: build_grid gets only processed ones.
    thread_local std::vector<Index> kept;
    kept.clear();
    for(std::size_t j = 0; j < count; ++j)
      if(cloud.processed[nb[j]]) kept.push_back(nb[j]);
    thread_local std::vector<float> grid;
    grid.resize(N);
    build_grid(cloud.pos[i], u, v, i, kept.data(), kept.size(), cloud.pos, value, cell, layout,
               compact ? grid.data() : cloud.grids.data() + i * N, scratch);
    if(compact) cloud.compact.store(i, grid.data());
  }, progress);
}

/// The non-local candidates of point i: itself, then the members of its cluster among
/// its `k_nl` nearest neighbors (all members when k_nl = 0).
struct Candidates
{
  const Cloud& cloud;
  const std::vector<Index>& cluster;
  const std::vector<Index>& members;       // all points, grouped by cluster (for k_nl = 0)
  const std::vector<std::size_t>& offsets; // cluster c: members[offsets[c] .. offsets[c+1])
  std::size_t k_nl;

  template <typename F>
  void visit(std::size_t i, const F& f) const
  {
    f(i);
    if(k_nl == 0)
    {
      const Index c = cluster[i];
      for(std::size_t m = offsets[c]; m < offsets[c + 1]; ++m)
        if(members[m] != i && cloud.processed[members[m]]) f(members[m]);
      return;
    }
    const Index* nb = cloud.graph.row(i);
    const std::size_t c = (std::min)(k_nl, cloud.graph.count(i));
    for(std::size_t j = 0; j < c; ++j)
      if(cluster[nb[j]] == cluster[i] && cloud.processed[nb[j]]) f(nb[j]);
  }
};

/// h² from the data: the median similarity between a point and its other candidates,
/// over about 1024 points taken at a fixed stride of the input order.
inline double data_bandwidth2(const Cloud& cloud, const Candidates& cand, const Grid_layout& layout)
{
  const std::size_t stride = (std::max)(std::size_t(1), cloud.size() / 1024);
  std::vector<double> s;
  std::vector<float> gi(std::size_t(layout.nodes()));
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.processed[i] || cloud.input_position(i) % stride != 0) continue;
    cloud.compact.load(i, gi.data());
    cand.visit(i, [&](std::size_t j) {
      if(j == i) return;
      const double S = pair_similarity(cloud.compact, gi.data(), i, j, layout);
      if(std::isfinite(S)) s.push_back(S);
    });
  }
  if(s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

/// δ'_i by the non-local sum and p'_i = p_i + δ'_i n_i.
template <typename ConcurrencyTag>
bool nonlocal_update(Cloud& cloud, const Candidates& cand, const Grid_layout& layout, double h2, Update_rule rule,
                     Progress* progress)
{
  // In place: the move of i reads the position and normal of i alone (and the grids and
  // intensities, which stay as they are).
  std::vector<char> overflow(cloud.size(), 0);
  const bool done = for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    thread_local std::vector<float> gi;
    gi.resize(std::size_t(layout.nodes()));
    cloud.compact.load(i, gi.data());
    double num = 0, den = 0;
    cand.visit(i, [&](std::size_t j) {
      double phi = 1.;
      if(j != i)
      {
        const double S = pair_similarity(cloud.compact, gi.data(), i, j, layout);
        phi = h2 > 0 ? std::exp(-S / h2) : (S == 0 ? 1. : 0.);
      }
      else if(rule == Update_rule::residual)
        return;
      if(!(phi > 0)) return;
      num += phi * cloud.delta[j];
      den += phi;
    });
    double d;
    if(rule == Update_rule::paper) d = num / den;
    // No similar point: the shape part of δ_i cannot be told from its noise, and the filter
    // alone would shrink the surface (a sparse region, whose grids are nearly empty): the
    // point stays.
    else d = den > 0 ? cloud.delta[i] - num / den : 0.;
    const Vec3 p = cloud.pos[i] + d * cloud.normal[i];
    if(p.allFinite()) cloud.pos[i] = p;
    else overflow[i] = 1; // the move is not made
  }, progress);
  if(!done) return false;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(overflow[i]) cloud.processed[i] = 0;
  return true;
}

/// The grid cell from the data: with `paper`, the grid and its node neighborhoods fill
/// the paper's N_R radius M|E|; otherwise the grid spans the trilateral neighborhood
/// (the median radius of the jet neighborhoods).
inline double default_cell(const Cloud& cloud, const Settings& s)
{
  std::vector<double> r;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i]) r.push_back(cloud.radius[i]);
  if(s.paper || r.empty()) return 2. * s.M * cloud.spacing / (s.M + 1);
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return 2. * r[r.size() / 2] / (s.M - 1);
}

/// Mean-shift settings; the curvature feature is made dimensionless by the mean jet
/// radius unless `paper`. The estimator's window is the whole graph row (48 neighbors, 96
/// where the noise asks for k > 30): at 2% noise, a window of max(48, k) neighbors gave 2%
/// higher errors than the row of 96 (4 shapes, 10K points, benchmark/accuracy NLD_ONLY=1).
inline Mean_shift_settings mean_shift_settings(const Cloud& cloud, const Settings& s)
{
  Mean_shift_settings ms;
  ms.k = s.k_ms;
  ms.max_iterations = s.ms_max_iterations;
  double mean_r = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i]) { mean_r += cloud.radius[i]; ++count; }
  ms.curvature_scale = s.paper || count == 0 ? 1. : mean_r / double(count);
  return ms;
}

/// The exponent e of the power of two by which the finite positions are divided before the
/// method runs (exactly: a power of two), so that squared distances neither overflow nor
/// underflow and the grids' float intensities stay in range: 0 when the extent of the points
/// lies in [2^-64, 2^64] (ordinary input is not touched), else the extent's exponent (bounded
/// so that no scaled coordinate exceeds 2^513).
inline int normalizing_exponent(const std::vector<Vec3>& pos, const std::vector<char>& finite)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double largest = 0;
  for(std::size_t i = 0; i < pos.size(); ++i)
    if(finite[i])
    {
      lo = lo.cwiseMin(pos[i]);
      hi = hi.cwiseMax(pos[i]);
      largest = (std::max)(largest, pos[i].cwiseAbs().maxCoeff());
    }
  const double half_extent = (0.5 * hi - 0.5 * lo).maxCoeff(); // halves: no overflow
  if(!(half_extent > 0) || !std::isfinite(half_extent)) return 0; // none, or all coincident
  const int e = std::ilogb(half_extent) + 1;
  if(e >= -64 && e <= 64) return 0;
  return (std::max)(e, std::ilogb(largest) - 512);
}

/// The sample of sampled_relative_noise(): about 4096 finite points at a fixed stride of the
/// input order.
inline std::vector<Index> noise_sample(const Cloud& cloud)
{
  std::vector<Index> sample;
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  const std::size_t stride = (std::max)(std::size_t(1), n_finite / 4096);
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.finite[i] && cloud.input_position(i) % stride == 0) sample.push_back(Index(i));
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
    const std::pair<const Index*, std::size_t> nb = row(s);
    for(std::size_t j = 0; j < nb.second; ++j)
    {
      const double d = (cloud.pos[nb.first[j]] - p).norm();
      if(d > 0) { nearest[s] = d; break; }
    }
    const std::size_t c = (std::min)(k, nb.second), c2 = c / 2;
    Vec3 axis;
    if(c2 < 8 || !covariance_normal(p, cloud.pos, nb.first, c, axis)) return;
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
/// that over the points `sample` (noise_sample(): about 4096 points at a fixed stride of the
/// input order), before the neighbor graph is built (the graph is then built once, with the
/// size the noise asks for); the jets' axis is the covariance normal. The median residual
/// alone took the thin walls of casting for noise (ρ = 0.22 at 1%, as much as 2% noise on
/// smooth shapes).
template <typename ConcurrencyTag>
Noise_estimate sampled_relative_noise(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k)
{
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  if(n_finite <= k) return Noise_estimate();
  Neighbor_graph rows;
  rows.build_for<ConcurrencyTag>(cloud.pos, cloud.finite, sample, k, nullptr);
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
/// sampled_relative_noise(), on `k` neighbors among the points of `sample` (noise_sample(),
/// about 4096) alone.
/// Its neighborhoods span a fixed share of the cloud (about k / 4096 of its points) whatever
/// the density, so a noise that fills the 24-neighborhoods of a dense cloud (ρ saturates near
/// 0.23: σ̂_24 / σ fell to 0.46-0.60 at 3% noise on 10K points, 0.21 on 200K) is still measured
/// against the shape: at 3% noise on fandisk and kitten, σ̂ / σ = 0.90-0.95 at 10K, 50K and 200K
/// points. Coarse neighborhoods take thin parts and fine features for noise, which is why the
/// pipeline uses this only where the fine estimate has saturated.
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

/// The neighborhood size for a relative noise ρ = σ̂/r (r: radius of 24 neighbors): the
/// noisier, the larger, k = 24 (ρ/0.15)^3.6 within [k_min, k_max]. Calibrated on the accuracy
/// benchmark (benchmark/results): k = 24 was best at 1% noise (ρ from 0.13 to 0.15 on fandisk,
/// kitten, casting), k = 64 to 96 at 2% and 3% (ρ from 0.18 to 0.23).
inline std::size_t adaptive_k(double rho)
{
  if(!(rho > 0)) return Settings::k_min;
  const double k = double(Settings::k_min) * std::pow(rho / 0.15, 3.6);
  return std::size_t(std::lround((std::min)(double(Settings::k_max), (std::max)(double(Settings::k_min), k))));
}

/// ρ* = ρ σ̂ / σ̂₂₄ = √a σ̂ / r: the noise σ̂ (estimated_sigma()) against the radius r of the
/// 24-neighborhoods, without the saturation of ρ (0 where either was not measured).
inline double unsaturated_relative_noise(const Noise_estimate& fine, double sigma)
{
  if(!(fine.rho > 0) || !(fine.sigma > 0) || !(sigma > 0)) return 0;
  return fine.rho * sigma / fine.sigma;
}

/// round((ρ* / Settings::dense_rho)²): the group count that ρ* alone asks for (neighbor_groups()).
inline double groups_by_noise(double rho_star)
{
  return std::round((rho_star / Settings::dense_rho) * (rho_star / Settings::dense_rho));
}

/// Into how many interleaved groups the points fall for the neighbor graph (1: none). The
/// counts of the method (k <= k_max, the non-local candidates, the mean-shift window) are
/// numbers of points, calibrated on 10K points; on denser clouds the same counts span smaller
/// disks, too small for the noise: at 50K points and 3% noise the defaults' error was 1.5 times
/// that at 10K (4 shapes, mean p2m 2.766 against 1.87 x 1e-4). ρ* = ρ σ̂ / σ̂₂₄ = √a σ̂ / r (σ̂
/// the estimated_sigma(), r the radius of 24 neighbors) measures the noise against the
/// 24-neighborhoods without the saturation of ρ: on the 18 shapes at 10K it was at most 0.40
/// (medians 0.135 / 0.273 / 0.344 at 1% / 2% / 3%). The points are dealt into
/// G = round((ρ* / Settings::dense_rho)²) groups along their Hilbert order, and a point's
/// neighbors are the nearest of its group: each group is a cloud of 1/G of the density, whose
/// 24-neighborhoods have the radius √G r, and whose points are all alike (with one subsample
/// that the other points only read, those found few similar points in the denoised subsample
/// and moved less than half as far: on a noisy sphere of 40K points they ended with 2.9 times
/// the error of the subsample). At most ⌊n / (8 K)⌋ groups (each keeps 8 K points), and 255;
/// as rounding goes, the first groups (2) come at ρ* = √1.5 dense_rho = 0.43. Not with
/// `paper_faithful` (the paper's neighborhoods are the nearest points).
///
/// σ̂ comes from the coarse scale there, which takes thin parts for noise (casting at 1% noise
/// and 50K points: σ̂ = 2.7 σ, ρ* = 0.69); so the groups are made only where the noise does
/// fill the 24-neighborhoods: where ρ on 48 neighbors (`wider`, computed only when there would
/// be groups) is at least Settings::saturated_growth times ρ on 24. Where the noise saturates
/// them, a larger neighborhood measures more of it relative to its radius (camel, casting and
/// chair at 2% and 3%, 50K points: ρ₄₈ / ρ₂₄ = 1.11 to 1.13); where thin parts inflate σ̂ it does
/// not (casting and chair at 1%: 1.00 and 1.03).
///
/// Wider neighborhoods reach across thin parts: more than 2 groups only where the surface
/// bends little within neighborhoods of 4 K points, the scale of 4 groups: `wide` (computed
/// only when there would be more than 2 groups) is sampled_relative_noise() on 4 K neighbors,
/// and its median |H| r (Noise_estimate::bending) must be at most Settings::thin_bending
/// times its ρ (and be measured: a failed estimate, ρ = 0, gives 2 too). Noise alone bends the
/// jets in proportion to ρ; thin parts, whose other side the jets take in, bend them more. At
/// 50K points and 2% / 3% noise the ratio was 1.70 to 1.94 on the thin casting and chair, at
/// most 1.64 on the other cases that got groups.
template <typename Wider, typename Wide>
unsigned neighbor_groups(const Noise_estimate& fine, double sigma, std::size_t n_points, std::size_t K, const Wider& wider,
                         const Wide& wide)
{
  const double rho_star = unsaturated_relative_noise(fine, sigma);
  if(!(rho_star > 0) || K == 0) return 1;
  const double most = std::floor((std::min)(255., double(n_points) / double(8 * K)));
  const double g = (std::min)(most, groups_by_noise(rho_star));
  if(!(g >= 2)) return 1; // from ρ* = √1.5 dense_rho = 0.43 on
  if(!(wider().rho >= Settings::saturated_growth * fine.rho)) return 1;
  if(g > 2)
  {
    const Noise_estimate w = wide();
    if(!(w.rho > 0) || !(w.bending <= Settings::thin_bending * w.rho)) return 2;
  }
  return unsigned(g);
}

/// The share of the noise's σ that the 24-neighbor estimate (sampled_relative_noise() with
/// k = 24) measures on a plane, at its relative noise ρ: it falls as the noise fills the
/// neighborhoods (the covariance axis and the jets follow the noise). Measured on a noisy unit
/// square, 10K points, noise 0.2% to 2% of the radius (benchmark/run_saturation.sh); the shapes
/// of the accuracy benchmark follow it (at ρ = 0.18 they measured 0.78 σ, at 0.20 0.70 σ).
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

/// The number of iterations under light noise (see Settings::light_bent): 1, 2 or 3 by the
/// median bending.
inline unsigned int light_iterations(double bending)
{
  return bending > Settings::light_bent ? 1u : bending > Settings::light_flat ? 2u : 3u;
}

/// σ̂ for the discrepancy rule when the caller gives no σ. Once the 24-neighbor estimate has
/// saturated (ρ >= Settings::resolved_rho), coarse_relative_noise(). Below, the two are
/// compared: the fine one measures the noise less the share it loses (fine_noise_share()),
/// the coarse one all of it, plus the thin parts and fine features that fill its larger
/// neighborhoods. When the coarse σ̂ is within Settings::consistent times the fine one divided
/// by its share, it is used; else the fine one. (If the coarse scale measured nothing, the fine one.)
template <typename ConcurrencyTag>
double estimated_sigma(const Cloud& cloud, const std::vector<Index>& sample, const Noise_estimate& fine)
{
  const Noise_estimate coarse = coarse_relative_noise<ConcurrencyTag>(cloud, sample, Settings::coarse_noise_neighbors);
  if(!(coarse.sigma > 0)) return fine.sigma;
  if(fine.rho >= Settings::resolved_rho) return coarse.sigma;
  return coarse.sigma <= Settings::consistent * fine.sigma / fine_noise_share(fine.rho) ? coarse.sigma : fine.sigma;
}

/// The whole method on `cloud`, its points in an order that keeps neighbors close in memory.
template <typename ConcurrencyTag>
bool denoise_sorted(Cloud& cloud, const Settings& s, std::vector<Index>& cluster, Report& report, Progress& progress)
{
  typedef std::chrono::steady_clock Clock;
  const std::size_t n = cloud.size();
  cloud.processed = cloud.finite;
  if(s.normals_are_oriented)
    for(std::size_t i = 0; i < n; ++i)
      if(cloud.normal[i].squaredNorm() == 0) cloud.processed[i] = 0;
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  report.number_of_points = n;

  // number_of_neighbors = 0: k from the noise (see adaptive_k), measured on a sample before
  // the graph is built. The graph holds 2 k_min = 48 neighbors, k_max = 96 when k > 30: at
  // least 1.6 k (as many as a grid's disk of radius 1.25 r_k holds on average, r_k the radius
  // of the k-neighborhood) up to k = 60, fewer above (the grids then see 96).
  auto t0 = Clock::now();
  // The noise sample: the noise is measured on it, and it is watched after each iteration
  // (ρ again, and with the discrepancy rule the mean move).
  const std::vector<Index> watched = noise_sample(cloud);
  const Noise_estimate noise = sampled_relative_noise<ConcurrencyTag>(cloud, watched, Settings::k_min);
  report.relative_noise = noise.rho;
  const std::size_t k_adapted = adaptive_k(report.relative_noise);
  // No number_of_iterations: the discrepancy principle (see Settings::discrepancy) with the
  // caller's σ, else σ̂; at most Settings::discrepancy_max_iterations (on clouds dense for
  // their noise: the Settings::grouped_* values).
  // Under light noise (ρ < Settings::light_rho) and no σ given: 1 to 3 iterations, by how much
  // the surface bends within a neighborhood (light_iterations(), after the first jets).
  report.noise_standard_deviation = estimated_sigma<ConcurrencyTag>(cloud, watched, noise);
  report.unsaturated_relative_noise = unsaturated_relative_noise(noise, report.noise_standard_deviation);
  const double sigma = s.sigma > 0 ? s.sigma : report.noise_standard_deviation;
  const bool light = s.iterations_from_noise && !(s.sigma > 0) && noise.rho < Settings::light_rho;
  const bool by_discrepancy = s.iterations_from_noise && !light;
  unsigned int iterations = light ? 1u : by_discrepancy ? Settings::discrepancy_max_iterations : s.iterations;
  std::vector<Vec3> start;
  if(by_discrepancy)
    for(Index i : watched) start.push_back(cloud.pos[i]);
  // The jets (CGAL's normals, then the curvatures and normals of every iteration) and the
  // trilateral filter use the k the noise asks for; so does the grid cell (default_cell(): the
  // median radius of these neighborhoods). MST orients on the k_min-graph: see cgal_normals().
  std::size_t k = s.k > 0 ? s.k : k_adapted;
  std::size_t K = s.k > 0 ? s.k : (16 * k_adapted > 10 * 2 * Settings::k_min ? Settings::k_max : 2 * Settings::k_min);
  K = (std::max)({K, s.k_ms, s.k_nl, std::size_t(s.paper ? 512 : 0)});
  K = (std::min)(K, n_finite > 0 ? n_finite - 1 : 0);
  k = (std::min)(k, K);

  progress.enter_stage(0., 0.05);
  // Dense, noisy clouds: neighbors within interleaved groups (neighbor_groups()); not with a given
  // k nor with paper_faithful.
  report.neighbor_groups = s.k > 0 || s.paper ? 1 : neighbor_groups(noise, report.noise_standard_deviation, n_finite, K, [&] {
    return sampled_relative_noise<ConcurrencyTag>(cloud, watched, 2 * Settings::k_min);
  }, [&] { return sampled_relative_noise<ConcurrencyTag>(cloud, watched, 4 * K); });
  if(!build_neighborhoods<ConcurrencyTag>(cloud, K, report.neighbor_groups, noise.spacing, &progress)) return false;
  report.seconds_neighbors = elapsed(t0);
  // The discrepancy rule's grouped_* settings on clouds dense for their noise: wherever ρ* asks
  // for groups, made or not (see Settings::grouped_*; neighbor_groups() makes them only there,
  // from the same ρ*, so this covers every cloud with groups). Not with a given k
  // (paper_faithful does not reach the rule).
  const bool slow = s.k == 0 && groups_by_noise(report.unsaturated_relative_noise) >= 2;
  if(by_discrepancy && slow) iterations = Settings::grouped_max_iterations;
  const double tau = slow ? Settings::grouped_discrepancy : Settings::discrepancy;
  const double plateau = slow ? Settings::grouped_plateau : Settings::plateau;
  report.average_spacing = cloud.spacing;

  t0 = Clock::now();
  screen_degenerate<ConcurrencyTag>(cloud, k);
  progress.enter_stage(0.05, 0.25);
  if(!s.normals_are_oriented && !cgal_normals<ConcurrencyTag>(cloud, k, s.k > 0 ? s.k : Settings::k_min, s.mst_points, progress)) return false;
  report.seconds_normals = elapsed(t0);

  const Grid_layout layout(s.M, s.a > 0 ? s.a : (s.M - 1) / 4., s.rotations);
  std::vector<Index> members;
  std::vector<std::size_t> offsets;
  double cell = s.cell;
  // Progress: neighbors [0, .05], normals [.05, .25], first jets [.25, .3], mean shift
  // [.3, .4], then the iterations share [.4, .97], each split among its four stages.
  double per_iteration = 0.57 / (std::max)(1u, iterations);
  auto stage = [&](unsigned int it, double a, double b) {
    const double base = 0.40 + it * per_iteration;
    progress.enter_stage(base + a * per_iteration, base + b * per_iteration);
  };

  for(unsigned int it = 0; it < iterations; ++it)
  {
    t0 = Clock::now();
    if(it == 0) progress.enter_stage(0.25, 0.30);
    else stage(it, 0., 0.3);
    if(!fit_jets<ConcurrencyTag>(cloud, k, it > 0, &progress)) return false;

    if(it == 0)
    {
      report.bending = median_bending(cloud);
      if(light)
      {
        iterations = light_iterations(report.bending);
        per_iteration = 0.57 / iterations;
      }
      if(cell == 0) cell = default_cell(cloud, s);
      report.grid_cell_size = cell;

      // Mean shift once, on the input's normals and curvatures (T_MS of the paper).
      const double t_before = elapsed(t0);
      auto t_ms = Clock::now();
      progress.enter_stage(0.30, 0.40);
      const Mean_shift_settings ms = mean_shift_settings(cloud, s);
      Mean_shift_result msr;
      if(!mean_shift_clustering<ConcurrencyTag>(cloud.pos, cloud.normal, cloud.H, cloud.processed, cloud.graph, ms,
                                                1e-3 * cloud.spacing, msr, &progress))
        return false;
      cluster.swap(msr.cluster);
      report.number_of_clusters = msr.number_of_clusters;
      report.seconds_mean_shift = elapsed(t_ms);
      offsets.assign(msr.number_of_clusters + 1, 0);
      for(std::size_t i = 0; i < n; ++i)
        if(cluster[i] != Index(-1)) ++offsets[cluster[i] + 1];
      for(std::size_t c = 0; c < msr.number_of_clusters; ++c) offsets[c + 1] += offsets[c];
      members.assign(offsets.back(), 0);
      std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
      for(std::size_t i = 0; i < n; ++i)
        if(cluster[i] != Index(-1)) members[fill[cluster[i]]++] = Index(i);
      t0 = Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_before));
    }

    stage(it, 0.3, 0.5);
    if(!compute_intensities<ConcurrencyTag>(cloud, k, s.units(), &progress)) return false;
    stage(it, 0.5, 0.75);
    if(!compute_grids<ConcurrencyTag>(cloud, layout, cell, s.paper, &progress, true)) return false;

    const Candidates cand{cloud, cluster, members, offsets, s.k_nl};
    const double h2 = s.h > 0 ? s.h * s.h : data_bandwidth2(cloud, cand, layout);
    report.similarity_bandwidth.push_back(std::sqrt(h2));
    stage(it, 0.75, 1.);
    if(!nonlocal_update<ConcurrencyTag>(cloud, cand, layout, h2, s.rule(), &progress)) return false;
    report.seconds_per_iteration.push_back(elapsed(t0));
    report.relative_noise_after_iteration.push_back(graph_relative_noise<ConcurrencyTag>(cloud, watched, Settings::k_min).rho);
    ++report.number_of_iterations;
    if(by_discrepancy)
    {
      double sum = 0;
      std::size_t count = 0;
      for(std::size_t w = 0; w < watched.size(); ++w)
        if(cloud.processed[watched[w]])
        {
          sum += (cloud.pos[watched[w]] - start[w]).norm();
          ++count;
        }
      const double moved = count > 0 ? sum / double(count) : 0.;
      const double before = report.mean_displacement.empty() ? 0. : report.mean_displacement.back();
      report.mean_displacement.push_back(moved);
      if(count == 0 || moved >= tau * sigma || (it > 0 && moved - before < plateau * sigma))
        break;
    }
  }

  // Normals and curvatures at the denoised positions.
  t0 = Clock::now();
  progress.enter_stage(0.97, 1.);
  // A point whose last fit fails keeps the normal it moved along.
  const bool moved = report.number_of_iterations > 0;
  if(!fit_jets<ConcurrencyTag>(cloud, k, moved, &progress, moved)) return false;
  // Oriented again by MST, at the denoised positions: on 18 shapes (10K points, defaults) the
  // output normals against the mesh's fell from 26.5% to 10.8% on average at 1% noise (fandisk
  // 71% -> 0.4%, horse 96% -> 3.6%, armadillo 98% -> 4.1%: MST on the noisy input had flipped
  // them) and from 16.2% to 11.9% at 2%; thin shapes stay near half either way (casting, chair,
  // elk: 41-60%). Given oriented normals keep their side (the fits follow the previous normal).
  if(moved && !s.normals_are_oriented)
    orient_normals<ConcurrencyTag>(cloud, k, s.k > 0 ? s.k : Settings::k_min, s.mst_points);
  report.number_of_neighbors = k;
  report.seconds_final_normals = elapsed(t0);
  return true;
}

/// `v[i] = v[order[i]]` (gather) or `v[order[i]] = v[i]` (scatter).
template <typename T>
void permute(std::vector<T>& v, const std::vector<Index>& order, bool scatter)
{
  if(v.size() != order.size()) return;
  std::vector<T> out(v.size());
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    if(scatter) out[order[i]] = std::move(v[i]);
    else out[i] = std::move(v[order[i]]);
  }
  v.swap(out);
}

/// The whole method on `cloud` (positions, `finite`, and normals if oriented, set).
/// Returns false if interrupted.
///
/// The points are processed in the order of CGAL's `hilbert_sort()` (median policy: no
/// randomness, the same order for every tag), so that the neighbors of a point, its graph
/// row, its grid and its candidates' grids lie close in memory, and CGAL's own stages get
/// the same order; results come back in the input order, cluster ids numbered in the order
/// of their smallest input index. Measured on 1M points sampled in random order (fandisk,
/// 1% noise, benchmark/run_scaling.sh): see the README's speed section.
template <typename ConcurrencyTag>
bool denoise(Cloud& cloud, const Settings& s, std::vector<Index>& cluster, Report& report, Progress& progress)
{
  const std::size_t n = cloud.size();
  std::vector<Index> order;
  order.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
    if(cloud.finite[i]) order.push_back(Index(i));
  {
    typedef CGAL::Spatial_sort_traits_adapter_3<Search_kernel, Point_of_index> Sort_traits;
    CGAL::hilbert_sort<ConcurrencyTag>(order.begin(), order.end(), Sort_traits(Point_of_index{&cloud.pos}),
                                       CGAL::Hilbert_sort_median_policy());
  }
  for(std::size_t i = 0; i < n; ++i) // the non-finite points last, in their order
    if(!cloud.finite[i]) order.push_back(Index(i));
  auto each = [&](bool scatter) {
    permute(cloud.pos, order, scatter);
    permute(cloud.normal, order, scatter);
    permute(cloud.tangent, order, scatter);
    permute(cloud.H, order, scatter);
    permute(cloud.radius, order, scatter);
    permute(cloud.residual, order, scatter);
    permute(cloud.delta, order, scatter);
    permute(cloud.finite, order, scatter);
    permute(cloud.processed, order, scatter);
  };
  each(false);
  cloud.input_index = order;
  const bool done = denoise_sorted<ConcurrencyTag>(cloud, s, cluster, report, progress);
  each(true);
  cloud.input_index.clear();
  cloud.graph = Neighbor_graph(); // rows refer to the sorted order
  cloud.group.clear();
  cloud.groups = 1;
  cloud.compact.clear();
  if(!done) return false;
  permute(cluster, order, true);
  // Cluster ids in the order of their smallest input index, as mean_shift_clustering numbers them.
  std::vector<Index> label(n, Index(-1));
  Index next = 0;
  for(Index& c : cluster)
  {
    if(c == Index(-1)) continue;
    if(label[c] == Index(-1)) label[c] = next++;
    c = label[c];
  }
  return true;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
