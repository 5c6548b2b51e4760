// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The constants of the package's data-driven choices, in one place: each with its meaning and
// the reason for its value. The manual (chapter "Design choices") gives the measurements behind
// them; the documentation, `Report` and the tests refer to them by these names.

#ifndef CGAL_NONLOCAL_DENOISING_CONSTANTS_H
#define CGAL_NONLOCAL_DENOISING_CONSTANTS_H

#include <cstddef>

namespace CGAL {
namespace Nonlocal_denoising {

/// \ingroup PkgNonlocalDenoisingRef
/// The constants of the data-driven defaults (see the manual's chapter "Design choices").
namespace constants {

/// Fewest neighbors of the jet fits and the trilateral filter: a quadratic jet has 6
/// coefficients, and 24 is CGAL's own default for jet estimation on real scans.
constexpr std::size_t k_min = 24;
/// Most neighbors chosen from the noise: the graph then holds 96 per point (its memory bound).
constexpr std::size_t k_max = 96;
/// k = k_min (ρ / k_rho)^k_exponent: the relative noise at which k_min suffices, and how fast k
/// grows past it (fitted on the development set).
constexpr double k_rho = 0.15, k_exponent = 3.6;
/// Points of the noise sample: enough for a median within about 2 % (1/√4096).
constexpr std::size_t noise_sample_points = 4096;
/// Most points given to CGAL's `mst_orient_normals()`, whose Riemannian graph costs about 2 KB
/// a point and runs on one core; the others follow their oriented neighbors.
constexpr std::size_t mst_points = 32768;
/// σ̂: from ρ = resolved_rho on the 24-neighbor estimate has saturated and the coarse one is
/// used; below, the coarse one if within `consistent` times the saturation-corrected fine one.
constexpr double resolved_rho = 0.19, consistent = 1.2;
/// Neighbors of the coarse noise estimate, among the points of the noise sample.
constexpr std::size_t coarse_noise_neighbors = 64;
/// Neighbor groups: round((ρ* / dense_rho)²) groups where the noise fills the 24-neighborhoods
/// (ρ₄₈ >= saturated_growth ρ₂₄), at most 2 where 4K-neighborhoods bend more than thin_bending
/// times their ρ (fitted on the development set).
constexpr double dense_rho = 0.35, saturated_growth = 1.07, thin_bending = 1.67;

/// Cross-validation (the stopping rule): one finite point in `held_out_stride` is held out
/// (5 %), at least `min_held_out` and at most `max_held_out` of them (the standard error of a
/// mean of squared residuals falls as 1/√n: 4096 points give it within about 2 %).
constexpr std::size_t held_out_stride = 20, min_held_out = 64, max_held_out = 4096;
/// Candidate surface points of a held-out point: its nearest training points in the input.
constexpr std::size_t held_out_pool = 64;
/// A surface point is taken for a held-out point only within `outlier_sigmas` robust deviations
/// of the residuals along the normal (the three-sigma rule: 0.3 % of a Gaussian lies beyond).
constexpr double outlier_sigmas = 3.0;
/// An iteration is better (worse) when the mean change of the held-out squared residuals is
/// beyond `confidence` standard errors (a one-sided test at about 97.7 %).
constexpr double confidence = 2.0;
/// Most a step along the filter's moves may be, in times the filter's own move: the bound on
/// the trust in one least-squares estimate (it is 1 to 3 where the filter is too timid).
constexpr double max_step = 4.0;
/// Iterations on clouds too small to hold points out (the paper's count).
constexpr unsigned int small_cloud_iterations = 3;
/// Most iterations the stopping rule makes: a bound on the cost.
constexpr unsigned int max_iterations = 20;

} // namespace constants
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_CONSTANTS_H
