// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What a call of `CGAL::nonlocal_denoise_point_set()` did.

#ifndef CGAL_NONLOCAL_DENOISING_REPORT_H
#define CGAL_NONLOCAL_DENOISING_REPORT_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {

/// \ingroup PkgNonlocalDenoisingRef
/// The outcome of `CGAL::nonlocal_denoise_point_set()`: what was done, with which
/// data-derived settings, and how long each stage took.
struct Report
{
  /// false if the callback interrupted the call; then no point, normal or output map was written.
  bool completed = false;
  /// points in the range.
  std::size_t number_of_points = 0;
  /// points that could not be processed: non-finite coordinates, a zero or non-finite given
  /// normal (with `normals_are_oriented`), a neighborhood on which no normal, curvature or
  /// intensity could be fitted (coincident or collinear points), or a move that would
  /// overflow. They are left where they were, or, if the fit failed only in a later
  /// iteration, where the previous iteration left them.
  std::size_t number_of_skipped_points = 0;
  /// clusters found by the mean shift (Eq. 5-7); within each group when `neighbor_groups` > 1;
  /// 0 when the clusters are not made (`nonlocal_clusters` false, the default).
  std::size_t number_of_clusters = 0;
  /// |E| of the paper: mean distance of a point to its nearest distinct neighbor (over the
  /// noise sample of `relative_noise` when `neighbor_groups` > 1).
  double average_spacing = 0;
  /// ρ = √a σ̂₂₄ / r: the noise part of the RMS residual of jets fitted to 24 neighbors (told
  /// from the shape's part by a second fit to 12; σ̂₂₄ the noise deviation it implies, a = 19/25
  /// the share of it that a 6-coefficient fit to 25 points leaves), over their median radius r,
  /// on a sample: every ⌊n/4096⌋-th point, 4096 to 8191 of them (all of them below 4096).
  double relative_noise = 0;
  /// σ̂: the standard deviation of the noise along the normals (input length units). Measured
  /// by jets on 64 neighbors among the points of the same sample (the coarse scale) when
  /// ρ >= 0.19 (24 neighbors no longer span the noise), or when ρ < 0.19 and this coarse σ̂ is
  /// at most 1.2 times the 24-neighbor one divided by the share of the noise that 24 neighbors
  /// measure at this ρ (0.93 at low ρ to 0.74 at 0.18, measured on a plane); else the
  /// 24-neighbor one (the coarse jets took thin parts for noise), divided by the share it loses
  /// to saturation, that share at ρ over that at low ρ (0.81 at 0.18). A given
  /// `coarse_noise_deviation` takes the place of the coarse σ̂ of the sample.
  double noise_standard_deviation = 0;
  /// ρ measured again after each iteration, at the moved points.
  std::vector<double> relative_noise_after_iteration;
  /// Interleaved groups of the neighbor graph: 1 (every point may be a neighbor of every
  /// point), unless the cloud is dense for its noise and neither `number_of_neighbors` nor
  /// `paper_faithful` is given: with ρ* = √a σ̂ / r (as `relative_noise`, with the measured σ̂
  /// of `noise_standard_deviation` in place of σ̂₂₄, which saturates; a given σ does not enter),
  /// G = round((ρ* / 0.35)²), at most ⌊n / (8 K)⌋ (n the points with finite coordinates, K the
  /// graph's row length) and 255; groups are made when G >= 2 (from ρ* = 0.43 on) and ρ on 48
  /// neighbors is at least 1.07 times ρ on 24 (the noise fills the 24-neighborhoods; thin parts,
  /// which inflate σ̂, do not do this); at most 2 where the surface bends within neighborhoods of
  /// 4 K points more than their noise does (at the noise sample, the median |H| r of their jets
  /// above 1.67 times their ρ: thin parts, which wider neighborhoods would reach across). The points are dealt into the G groups along their Hilbert
  /// order (evenly thinned clouds, whatever the input's order), and every stage (CGAL's jet normals included, fitted on
  /// each group; MST orients on all the points) takes a point's neighbors among its group, so
  /// that the counts of the method span the disks they span on a sparser cloud. Then clusters
  /// never span two groups, `relative_noise_after_iteration` is measured at the scale of a
  /// group, and `average_spacing` on the noise sample. None of the 10K-point cases of the
  /// accuracy benchmark reached ρ* = 0.43 (at most 0.40).
  unsigned int neighbor_groups = 1;
  /// ρ* = √a σ̂ / r, as `relative_noise` with the σ̂ of `noise_standard_deviation` in place of
  /// σ̂₂₄ (which saturates): how dense the cloud is for its noise (0 if not measured; thin
  /// parts raise it, as they raise σ̂). From √1.5 · 0.35 = 0.4287 on, the cloud may get
  /// `neighbor_groups`, and the iterations stop by the rule of dense clouds
  /// (`number_of_iterations`).
  double unsaturated_relative_noise = 0;
  /// neighborhoods of the input (graph rows) split in two sheets by the thin-part test (the
  /// heights above a jet more bimodal than one noisy sheet's once in a thousand); the jets and
  /// the trilateral filter then take each point's neighbors on its own sheet, in every
  /// iteration (`thin_parts`), if these are more than that test's false alarms (their count
  /// over the rows tested above a binomial law's 0.999 quantile); 0 with `paper_faithful`.
  /// The rows tested: every row, beyond `constants::two_sheet_test_rows` a uniform subsample.
  std::size_t neighborhoods_split = 0;
  /// neighborhoods of the input (graph rows) the thin-part test was made on (see
  /// `neighborhoods_split`): at most `constants::two_sheet_test_rows` (with `choices_of` and
  /// thin parts, whose test is not made again: every row); 0 with `paper_faithful`.
  std::size_t neighborhoods_tested = 0;
  /// whether the jets and the trilateral filter took each point's neighbors on its own sheet
  /// (see `neighborhoods_split`).
  bool thin_parts = false;
  /// k used by the jet fits and the trilateral filter (chosen from ρ when
  /// `number_of_neighbors` is 0, the default).
  std::size_t number_of_neighbors = 0;
  /// Non-local updates made: the given `number_of_iterations` (3 with `paper_faithful` if not
  /// given); else, where σ̂ resolves the noise (`relative_noise` below
  /// `constants::resolved_rho`), the last count before `estimated_risk` rises (at least 1, at
  /// most 10; the iteration that raised it is undone);
  /// else until the points moved by 0.80 σ on
  /// average or stopped moving, at most 10 (σ: `noise_standard_deviation` if given, else σ̂);
  /// with `neighbor_groups` > 1, or `unsaturated_relative_noise` >= 0.4287 (`number_of_neighbors`
  /// not given), until 0.85 σ or a plateau below 0.015 σ, at most 20; each move made `step` times.
  unsigned int number_of_iterations = 0;
  /// the factor of each move δ'_i along the normal: 1 (the paper's), or
  /// `constants::saturated_step` where the iterations follow the rule of `neighbor_groups` > 1,
  /// or the discrepancy rule with `relative_noise` >= `constants::resolved_rho` and no
  /// `thin_parts` (see `number_of_iterations`; not with a given `number_of_iterations` or
  /// `number_of_neighbors`); with
  /// `choices_of`, the earlier call's where its number of iterations is used.
  double step = 1;
  /// the median over the processed points of |H| r on the input, the mean curvature times
  /// the radius of the jet neighborhood: how far the surface bends within a neighborhood
  /// (0 on a plane; about 0.1 to 0.6 at 10K points on the shapes of the benchmark). Measured
  /// after the jets of the first iteration (0 with `number_of_iterations(0)`), on the k of the
  /// jets (a larger k widens r, about as the square root of k); reported, it decides nothing.
  double bending = 0;
  /// when SURE decides the number of iterations (see `number_of_iterations`): after each
  /// iteration, Stein's unbiased estimate of the mean squared error along the normals (squared
  /// length units), R − σ² + 2σ² D, R the mean squared move along the normal and D the mean
  /// divergence of the filter, estimated from a twin of the cloud moved by
  /// `constants::sure_perturbation` σ along the normals; the last entry is the iteration undone
  /// when it rose (0 or infinite where the squared length underflows or overflows a double).
  std::vector<double> estimated_risk;
  /// when the iterations stop by the rule above: the mean distance of about 4096 points to
  /// their input positions after each iteration.
  std::vector<double> mean_displacement;
  /// the grid cell used (input length units).
  double grid_cell_size = 0;
  /// h of Φ = exp(-S/h²) used in each iteration.
  std::vector<double> similarity_bandwidth;
  /// seconds: the neighbor graph (k-d tree and k-NN queries).
  double seconds_neighbors = 0;
  /// seconds: CGAL's jet normals (`Monge_via_jet_fitting`) and `mst_orient_normals()`, then the thin-part test of
  /// the input (`neighborhoods_split`).
  double seconds_normals = 0;
  /// seconds: mean-shift clustering (T_MS of the paper); 0 when the clusters are not made.
  double seconds_mean_shift = 0;
  /// seconds of each iteration: curvature, intensity, grids, similarity, update (T_D of the paper),
  /// with SURE's twin of the iteration where SURE decides (see `estimated_risk`); an undone
  /// iteration has no entry.
  std::vector<double> seconds_per_iteration;
  /// seconds, summed over the iterations: the jet fits (normals, curvatures).
  double seconds_jets = 0;
  /// seconds, summed over the iterations: the thin-part split (`thin_parts`; 0 without).
  double seconds_sheets = 0;
  /// seconds, summed over the iterations: the intensities (Eq. 3).
  double seconds_intensities = 0;
  /// seconds, summed over the iterations: the grids.
  double seconds_grids = 0;
  /// seconds, summed over the iterations: the similarity bandwidth and the non-local update (Eq. 1-2).
  double seconds_update = 0;
  /// seconds: final normals and curvatures at the denoised positions.
  double seconds_final_normals = 0;
};

} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
