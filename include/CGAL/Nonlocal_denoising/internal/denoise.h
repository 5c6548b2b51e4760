// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The method as a whole: the order of the stages of one call, on the internal copy of the points.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_DENOISE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_DENOISE_H

#include <CGAL/Nonlocal_denoising/Report.h>
#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/choices.h>
#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/neighborhoods.h>
#include <CGAL/Nonlocal_denoising/internal/noise.h>
#include <CGAL/Nonlocal_denoising/internal/normals.h>
#include <CGAL/Nonlocal_denoising/internal/settings.h>
#include <CGAL/Nonlocal_denoising/internal/stopping_rule.h>
#include <CGAL/Nonlocal_denoising/internal/update.h>

#include <CGAL/Spatial_sort_traits_adapter_3.h>
#include <CGAL/hilbert_sort.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// What the data decides before the neighbor graph is built (see choices.h), from the noise
/// measured on `watched` (noise_sample()); it also fills the noise fields of `report`.
struct Plan
{
  std::size_t k = 0, K = 0;  // jets and trilateral filter; the graph's row length
  unsigned groups = 1;       // interleaved neighbor groups (neighbor_groups())
  bool sure = false;         // no number_of_iterations, σ̂ resolves the noise: SURE decides (sure_risk())
  bool by_discrepancy = false; // no number_of_iterations, not sure: the Stopping_rule decides
  bool slow = false;         // dense for its noise: the constants::grouped_* rule
  double step = 1;           // each move δ'_i made `step` times: constants::saturated_step where slow and by_discrepancy (choices_of: the earlier call's; denoise_sorted() may raise it)
  unsigned int iterations = 0; // the given count, or the most the rule may make
  double sigma = 0;          // σ of the stopping rule and the thin-part test: the caller's, else choices_of's, else σ̂
  double sample_spacing = 0; // |E| on the noise sample (the graph's |E| with groups)
};

template <typename ConcurrencyTag>
Plan choose_plan(const Cloud& cloud, const Settings& s, const std::vector<Index>& watched, Report& report)
{
  Plan plan;
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  const Noise_estimate noise = sampled_relative_noise<ConcurrencyTag>(cloud, watched, constants::k_min);
  report.relative_noise = noise.rho;
  report.noise_standard_deviation = estimated_sigma<ConcurrencyTag>(cloud, watched, noise, s.coarse_sigma);
  report.unsaturated_relative_noise = unsaturated_relative_noise(noise, report.noise_standard_deviation);
  // `choices_of`: the earlier call's k, groups, iterations, step, σ and |E| (a given k or number_of_iterations still wins).
  const Fixed_choices& fixed = s.fixed;
  plan.sample_spacing = fixed.given ? fixed.spacing : noise.spacing;
  plan.sigma = s.sigma > 0 ? s.sigma : fixed.given && fixed.sigma > 0 ? fixed.sigma : report.noise_standard_deviation;
  plan.by_discrepancy = !fixed.given && s.iterations_from_noise; // SURE may take over below
  // The paper's k: the k of its Table 1, that of the mean-shift windows.
  plan.k = s.k > 0 ? s.k : fixed.given ? fixed.k : s.paper ? s.k_ms
           : s.ablation.fixed_k ? constants::k_min : adaptive_k(report.relative_noise);
  // The graph holds 2 k_min neighbors, k_max when k > 30 (at least 1.6 k up to k = 60).
  std::size_t K = s.k > 0 ? s.k
                  : !s.paper && 16 * plan.k > 10 * 2 * constants::k_min ? constants::k_max : 2 * constants::k_min;
  K = (std::max)({K, s.k_ms, s.k_nl, plan.k});
  plan.K = (std::min)(K, n_finite > 0 ? n_finite - 1 : 0);
  plan.k = (std::min)(plan.k, plan.K);
  // Dense, noisy clouds: neighbors within interleaved groups; not with a given k nor the paper's
  // setting; the earlier call's, at most as neighbor_groups() allows (8 K points per group).
  const std::size_t most_groups = plan.K > 0 ? n_finite / (8 * plan.K) : 1;
  plan.groups = s.k > 0 || s.paper || s.ablation.no_groups ? 1
                : fixed.given ? unsigned((std::max)(std::size_t(1), (std::min)(std::size_t(fixed.groups), most_groups)))
                : neighbor_groups(noise, report.noise_standard_deviation, n_finite, plan.K, [&] {
                    return sampled_relative_noise<ConcurrencyTag>(cloud, watched, 2 * constants::k_min);
                  }, [&] { return sampled_relative_noise<ConcurrencyTag>(cloud, watched, 4 * plan.K); });
  report.neighbor_groups = plan.groups;
  // The grouped_* stopping rule wherever ρ* asks for groups, made or not; not with a given k.
  plan.slow = s.k == 0 && groups_by_noise(report.unsaturated_relative_noise) >= 2;
  // SURE where σ̂ resolves the noise (below constants::resolved_rho its 24-neighbor jets are
  // not saturated; σ given or not): its choice weighs the residual against the divergence by
  // σ². Its perturbation and σ² must be representable numbers.
  const double eps = constants::sure_perturbation * plan.sigma;
  plan.sure = plan.by_discrepancy && !plan.slow && eps > 0 && std::isfinite(plan.sigma * plan.sigma)
              && noise.rho < constants::resolved_rho && !s.ablation.no_sure;
  if(plan.sure) plan.by_discrepancy = false;
  plan.step = fixed.given ? (s.iterations_from_noise ? fixed.step : 1.)
              : plan.by_discrepancy && plan.slow && !s.ablation.unit_step ? constants::saturated_step : 1.;
  report.step = plan.step;
  plan.iterations = plan.sure ? constants::discrepancy_max_iterations
                    : plan.by_discrepancy ? (plan.slow ? constants::grouped_max_iterations : constants::discrepancy_max_iterations)
                                          : fixed.given && s.iterations_from_noise ? fixed.iterations : s.iterations;
  return plan;
}

inline Stopping_rule stopping_rule(const Plan& plan)
{
  return plan.slow ? Stopping_rule(constants::grouped_discrepancy, constants::grouped_plateau, plan.sigma)
                   : Stopping_rule(constants::discrepancy, constants::plateau, plan.sigma);
}

/// The share of the progress bar of each stage: neighbors [0, .05], normals [.05, .25], the
/// sheets [.25, .27], first jets [.27, .3], mean shift [.3, .4], then the iterations share
/// [.4, .97], each split among its stages, and the final normals [.97, 1].
struct Progress_plan
{
  Progress& progress;
  double per_iteration;
  Progress_plan(Progress& p, unsigned int iterations) : progress(p), per_iteration(0.57 / (std::max)(1u, iterations)) {}
  void iteration_count(unsigned int iterations) { per_iteration = 0.57 / iterations; }
  void stage(unsigned int it, double a, double b)
  {
    const double base = 0.40 + it * per_iteration;
    progress.enter_stage(base + a * per_iteration, base + b * per_iteration);
  }
};

/// Once, in the first iteration (T_MS of the paper): the mean-shift clusters on the input's
/// normals and curvatures, and the grid cell from the first jets.
template <typename ConcurrencyTag>
bool cluster_once(Cloud& cloud, const Settings& s, std::vector<Index>& cluster, Cluster_table& table, Report& report,
                  Progress& progress)
{
  const auto t_ms = std::chrono::steady_clock::now();
  progress.enter_stage(0.30, 0.40);
  Mean_shift_result msr;
  if(!mean_shift_clustering<ConcurrencyTag>(cloud.pos, cloud.normal, cloud.H, cloud.processed, cloud.graph,
                                            mean_shift_settings(cloud, s), 1e-3 * cloud.spacing, msr, &progress))
    return false;
  cluster.swap(msr.cluster);
  report.number_of_clusters = msr.number_of_clusters;
  report.seconds_mean_shift = elapsed(t_ms);
  table.build(cluster, msr.number_of_clusters);
  return true;
}

/// One non-local update (T_D of the paper) after the jets: intensities (Eq. 3), grids,
/// the similarity bandwidth, and the move of every point along its normal (Eq. 1-2), `step`
/// times δ'_i (1: the paper's).
template <typename ConcurrencyTag>
bool nonlocal_iteration(Cloud& cloud, const Settings& s, const Grid_layout& layout, double cell,
                        const std::vector<Index>& cluster, const Cluster_table& table, std::size_t k, Sheet_split* sheets,
                        unsigned int it, double step, Progress_plan& stages, Report& report)
{
  auto t = std::chrono::steady_clock::now();
  if(sheets && it > 0) // about the normals just fitted
  {
    stages.stage(it, 0.3, 0.4);
    if(!split_sheets<ConcurrencyTag>(cloud, *sheets, 0., &stages.progress)) return false;
    report.seconds_sheets += lap(t);
  }
  stages.stage(it, sheets && it > 0 ? 0.4 : 0.3, 0.5);
  if(!compute_intensities<ConcurrencyTag>(cloud, k, s.units(), sheets, &stages.progress, s.ablation.uniform_trilateral)) return false;
  report.seconds_intensities += lap(t);
  stages.stage(it, 0.5, 0.75);
  if(!compute_grids<ConcurrencyTag>(cloud, layout, cell, s.paper, &stages.progress, true)) return false;
  report.seconds_grids += lap(t);
  const Candidates cand{cloud, cluster, table.members, table.offsets, s.k_nl, s.clusters};
  // h² as the reported h squares back (h = √h² rounds): `choices_of` then repeats the call bit for bit.
  const double h = s.ablation.uniform_similarity ? std::numeric_limits<double>::infinity()
                   : s.h > 0 ? s.h : std::sqrt(data_bandwidth2(cloud, cand, layout));
  const double h2 = h * h;
  report.similarity_bandwidth.push_back(h);
  stages.stage(it, 0.75, 1.);
  if(!nonlocal_update<ConcurrencyTag>(cloud, cand, layout, h2, s.rule(), &stages.progress)) return false;
  apply_moves(cloud, step);
  report.seconds_update += lap(t);
  return true;
}

/// Stein's unbiased risk estimate of the mean squared error along the normals n of `cloud`, the
/// input `input` filtered: R − σ² + 2σ² D, R the mean squared move along n_i from the input and
/// D the mean divergence ∂(p_i·n_i)/∂(y_i·n_i), estimated (Monte Carlo) from `twin`, the same
/// filter on the input moved by eps sign_i dir_i (dir the normals it started from; n_i may have
/// flipped since, hence the sign).
/// Only the points of `core` (by input position; empty: all) are measured, as for the other choices.
inline double sure_risk(const Cloud& cloud, const Cloud& twin, const std::vector<Vec3>& input,
                        const std::vector<Vec3>& dir, const std::vector<signed char>& sign, double eps, double sigma,
                        const std::vector<char>& core)
{
  double R = 0, D = 0;
  std::size_t m = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i] && twin.processed[i] && sign[i] != 0 && (core.empty() || core[cloud.input_position(i)]))
    {
      const Vec3& n = cloud.normal[i];
      const double r = (cloud.pos[i] - input[i]).dot(n);
      R += r * r;
      D += sign[i] * (twin.pos[i] - cloud.pos[i]).dot(n) * (n.dot(dir[i]) < 0 ? -1 : 1) / eps;
      ++m;
    }
  if(m == 0) return 0.;
  return R / double(m) - sigma * sigma + 2 * sigma * sigma * D / double(m);
}

/// Calls f(a.x, b.x) on each array of a Cloud that an iteration changes (not the graph, grids
/// or groups): the one list that saving and undoing an iteration share.
template <typename A, typename B, typename F>
void for_each_iteration_array(A& a, B& b, const F& f)
{
  f(a.pos, b.pos);
  f(a.normal, b.normal);
  f(a.tangent, b.tangent);
  f(a.H, b.H);
  f(a.radius, b.radius);
  f(a.residual, b.residual);
  f(a.delta, b.delta);
  f(a.move, b.move);
  f(a.processed, b.processed);
}
/// What an iteration changes in `cloud`, into `to`, to undo it.
inline void save_state(const Cloud& cloud, Cloud& to)
{
  for_each_iteration_array(cloud, to, [](const auto& x, auto& y) { y = x; });
}
inline void restore_state(Cloud& cloud, Cloud& from)
{
  for_each_iteration_array(cloud, from, [](auto& x, auto& y) { x.swap(y); });
}

/// ±1 for the input position `u`, the same for every order and tag (splitmix64's finalizer).
inline signed char random_sign(std::uint64_t u)
{
  u += 0x9e3779b97f4a7c15ULL;
  u = (u ^ (u >> 30)) * 0xbf58476d1ce4e5b9ULL;
  u = (u ^ (u >> 27)) * 0x94d049bb133111ebULL;
  return ((u ^ (u >> 31)) & 1) ? 1 : -1;
}

/// The whole method on `cloud`, its points in an order that keeps neighbors close in memory:
/// the data's choices, the neighbor graph, the normals, then the paper's iterations.
template <typename ConcurrencyTag>
bool denoise_sorted(Cloud& cloud, const Settings& s, std::vector<Index>& cluster, Report& report, Progress& progress)
{
  typedef std::chrono::steady_clock Clock;
  cloud.processed = cloud.finite;
  if(s.normals_are_oriented)
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.normal[i].squaredNorm() == 0) cloud.processed[i] = 0;
  report.number_of_points = cloud.size();

  auto t0 = Clock::now();
  const std::vector<Index> sample = noise_sample(cloud, s.core); // the noise is measured there, the moves watched
  const Plan plan = choose_plan<ConcurrencyTag>(cloud, s, sample, report);
  const Watched_points watched(cloud, sample);
  Stopping_rule rule = stopping_rule(plan);
  unsigned int iterations = plan.iterations;
  progress.enter_stage(0., 0.05);
  if(!build_neighborhoods<ConcurrencyTag>(cloud, plan.K, plan.groups, plan.sample_spacing, &progress)) return false;
  if(s.fixed.given && s.fixed.spacing > 0) cloud.spacing = s.fixed.spacing;
  report.seconds_neighbors = elapsed(t0);
  report.average_spacing = cloud.spacing;

  t0 = Clock::now();
  screen_degenerate<ConcurrencyTag>(cloud, plan.k);
  progress.enter_stage(0.05, 0.25);
  const std::size_t mst_k = s.k > 0 ? s.k : constants::k_min;
  if(!s.normals_are_oriented && !cgal_normals<ConcurrencyTag>(cloud, plan.k, mst_k, s.mst_points, progress, s.paper))
    return false;

  // Thin parts: jets and Eq. 3 on each point's own sheet (Sheet_split), on clouds whose input
  // has more rows on two sheets than false alarms (more_than_one_sheet()); not with
  // `paper_faithful` (the k nearest). Split again before each stage that uses it, about the
  // normals of that stage.
  Sheet_split split;
  const bool test_sheets = !s.paper && (!s.fixed.given || s.fixed.thin_parts);
  bool thin_parts = s.fixed.given && s.fixed.thin_parts;
  if(test_sheets && thin_parts) // choices_of: the earlier call's decision
  {
    progress.enter_stage(0.25, 0.27);
    if(!split_sheets<ConcurrencyTag>(cloud, split, plan.sigma, &progress)) return false;
    report.neighborhoods_split = split.split;
    report.neighborhoods_tested = split.tested;
  }
  else if(test_sheets)
  {
    // The test's rows: those of the points measured for the choices (all, or s.core), beyond
    // constants::two_sheet_test_rows a uniform subsample of them.
    std::vector<char> rows(cloud.size(), 0);
    std::size_t candidates = 0;
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.processed[i] && (s.core.empty() || s.core[cloud.input_position(i)])) { rows[i] = 1; ++candidates; }
    const std::size_t stride = (candidates + constants::two_sheet_test_rows - 1) / constants::two_sheet_test_rows;
    if(stride > 1)
      for(std::size_t i = 0; i < cloud.size(); ++i)
        if(rows[i] && !in_subsample(cloud.input_position(i), stride)) rows[i] = 0;
    // Every row is split where the split is used: the test's own split, if it tested them all.
    const bool all_rows = s.core.empty() && stride <= 1;
    progress.enter_stage(0.25, all_rows ? 0.27 : 0.26); // then every row, if thin parts are found
    if(!split_sheets<ConcurrencyTag>(cloud, split, plan.sigma, &progress, all_rows ? nullptr : &rows)) return false;
    report.neighborhoods_split = split.split;
    report.neighborhoods_tested = split.tested;
    thin_parts = more_than_one_sheet(split);
    progress.enter_stage(0.26, 0.27);
    if(thin_parts && !all_rows && !split_sheets<ConcurrencyTag>(cloud, split, plan.sigma, &progress)) return false;
  }
  report.seconds_normals = elapsed(t0);
  Sheet_split* sheets = test_sheets && thin_parts && !s.ablation.no_thin_parts ? &split : nullptr;
  report.thin_parts = sheets != nullptr;
  // Where the noise fills the 24-neighborhoods (ρ >= constants::resolved_rho), Eq. 3's range
  // weight halves each move as on the dense clouds: their step (not on thin parts, whose
  // neighborhoods are cut to one sheet, measured on the development set; not with a given k,
  // as the dense clouds' rule).
  double step = plan.step;
  if(plan.by_discrepancy && !plan.slow && s.k == 0 && !sheets && report.relative_noise >= constants::resolved_rho
     && !s.ablation.unit_step)
    report.step = step = constants::saturated_step;
  if(!sheets) split = Sheet_split(); // not used: its words go
  const Grid_layout layout(s.M, s.a > 0 ? s.a : (s.M - 1) / 4., s.rotations);
  Cluster_table table;
  double cell = s.cell > 0 ? s.cell : s.fixed.cell;
  Progress_plan stages(progress, iterations);
  // SURE (plan.sure): a twin of the cloud, each point moved by eps = sure_perturbation σ along
  // its normal, one way or the other at random, makes every iteration too: its own neighbor
  // graph and sheets (which neighbors a point gets depends on its position, a part of the
  // filter's divergence), the main run's normals to start from, cell, clusters and h; the count
  // is the last before the estimated risk rises.
  // The twin's stages report where the main run stands (its progress stays monotone).
  Progress twin_progress([&progress](double) { return progress.report(1.); });
  Progress_plan twin_stages(twin_progress, iterations);
  Cloud twin, previous; // previous: the main run before the iteration, to undo it
  Sheet_split twin_split;
  Sheet_split* twin_sheets = sheets ? &twin_split : nullptr;
  std::vector<Vec3> input, dir;
  std::vector<signed char> sign;
  const double eps = constants::sure_perturbation * plan.sigma;
  double last_risk = 0; // the first iteration is always made
  if(plan.sure)
  {
    input = cloud.pos;
    dir = cloud.normal;
    sign.assign(cloud.size(), 0);
    twin = cloud;
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.processed[i])
      {
        sign[i] = random_sign(cloud.input_position(i));
        twin.pos[i] += eps * sign[i] * cloud.normal[i];
      }
    if(!build_neighborhoods<ConcurrencyTag>(twin, plan.K, plan.groups, plan.sample_spacing, &twin_progress)) return false;
    twin.spacing = cloud.spacing;
    if(twin_sheets && !split_sheets<ConcurrencyTag>(twin, twin_split, plan.sigma, &twin_progress)) return false;
  }
  for(unsigned int it = 0; it < iterations; ++it)
  {
    t0 = Clock::now();
    if(plan.sure && it > 0) save_state(cloud, previous);
    auto t = t0;
    if(it == 0) progress.enter_stage(0.27, 0.30);
    else
    {
      stages.stage(it, 0., 0.15);
      if(sheets)
      {
        if(!split_sheets<ConcurrencyTag>(cloud, split, 0., &progress)) return false;
        report.seconds_sheets += lap(t);
      }
      stages.stage(it, 0.15, 0.3);
    }
    if(!fit_jets<ConcurrencyTag>(cloud, plan.k, it > 0, &progress, false, s.paper, sheets)) return false;
    report.seconds_jets += lap(t);
    if(it == 0)
    {
      report.bending = median_bending(cloud);
      if(cell == 0) cell = default_cell(cloud, s);
      report.grid_cell_size = cell;
      const double t_before = elapsed(t0); // T_D leaves out T_MS
      if(s.clusters && !cluster_once<ConcurrencyTag>(cloud, s, cluster, table, report, progress)) return false;
      t0 = Clock::now() - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(t_before));
    }
    Settings fixed_h; // choices_of: the bandwidth of the earlier call's iteration
    const bool h_fixed = s.h == 0 && s.fixed.given && it < s.fixed.h.size() && s.fixed.h[it] > 0;
    if(h_fixed) { fixed_h = s; fixed_h.h = s.fixed.h[it]; }
    if(!nonlocal_iteration<ConcurrencyTag>(cloud, h_fixed ? fixed_h : s, layout, cell, cluster, table, plan.k, sheets, it,
                                           step, stages, report))
      return false;
    if(plan.sure)
    {
      Settings twin_s = h_fixed ? fixed_h : s;
      twin_s.h = report.similarity_bandwidth.back(); // the main run's
      Report scratch;
      if(it > 0 && twin_sheets && !split_sheets<ConcurrencyTag>(twin, twin_split, 0., &twin_progress)) return false;
      if(!fit_jets<ConcurrencyTag>(twin, plan.k, it > 0, &twin_progress, false, s.paper, twin_sheets)) return false;
      if(!nonlocal_iteration<ConcurrencyTag>(twin, twin_s, layout, cell, cluster, table, plan.k, twin_sheets, it, step,
                                             twin_stages, scratch))
        return false;
    }
    report.seconds_per_iteration.push_back(elapsed(t0));
    report.relative_noise_after_iteration.push_back(graph_relative_noise<ConcurrencyTag>(cloud, sample, constants::k_min).rho);
    ++report.number_of_iterations;
    if(s.observer) s.observer(it + 1, cloud);
    if(plan.sure)
    {
      const double risk = sure_risk(cloud, twin, input, dir, sign, eps, plan.sigma, s.core);
      report.estimated_risk.push_back(risk);
      if(it > 0 && !(risk <= last_risk)) // one too many (or not a number): back to the state before it
      {
        restore_state(cloud, previous);
        --report.number_of_iterations; // its time stays in the total, not in seconds_per_iteration
        report.seconds_per_iteration.pop_back();
        report.similarity_bandwidth.pop_back();
        report.relative_noise_after_iteration.pop_back();
        break;
      }
      last_risk = risk;
    }
    if(plan.by_discrepancy)
    {
      std::size_t count = 0;
      const double moved = watched.mean_move(cloud, count);
      report.mean_displacement.push_back(moved);
      if(rule.stop_after(moved, count)) break;
    }
  }

  // Normals and curvatures at the denoised positions (a point whose last fit fails keeps the
  // normal it moved along), oriented again by MST there unless the given ones keep their side.
  t0 = Clock::now();
  const bool moved = report.number_of_iterations > 0;
  progress.enter_stage(0.97, 0.98);
  if(moved && sheets && !split_sheets<ConcurrencyTag>(cloud, split, 0., &progress)) return false;
  progress.enter_stage(0.98, 1.);
  if(!fit_jets<ConcurrencyTag>(cloud, plan.k, moved, &progress, moved, s.paper, sheets)) return false;
  // (The paper orients once, on the input.)
  if(moved && !s.normals_are_oriented && !s.paper) orient_normals<ConcurrencyTag>(cloud, plan.k, mst_k, s.mst_points);
  report.number_of_neighbors = plan.k;
  report.seconds_final_normals = elapsed(t0);
  return true;
}


/// The whole method on `cloud` (positions, `finite`, and normals if oriented, set).
/// Returns false if interrupted.
///
/// The points are processed in the order of CGAL's `hilbert_sort()` (median policy: no
/// randomness, the same order for every tag), so that the neighbors of a point, its graph
/// row, its grid and its candidates' grids lie close in memory, and CGAL's own stages get
/// the same order; results come back in the input order, cluster ids numbered in the order
/// of their smallest input index.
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
  if(!cluster.empty()) permute(cluster, order, true);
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

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_DENOISE_H
