// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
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
/// Stopping rule (discrepancy principle): stop once the points moved from the input by
/// `discrepancy` σ on average (a Gaussian's mean |x|, √(2/π) σ = 0.798 σ, to two digits), or
/// once an iteration adds less than `plateau` σ, at most `discrepancy_max_iterations`
/// iterations (these two fitted on the development set).
constexpr double discrepancy = 0.80, plateau = 0.02;
constexpr unsigned int discrepancy_max_iterations = 10;
/// The same on clouds dense for their noise, whose points converge for more iterations.
constexpr double grouped_discrepancy = 0.85, grouped_plateau = 0.015;
constexpr unsigned int grouped_max_iterations = 20;
/// And there, or where the noise fills the 24-neighborhoods (ρ >= resolved_rho; not on thin
/// parts), each move δ'_i made `saturated_step` times (over-relaxation): Eq. 3's range weight,
/// σ_s the spread of the projections, takes about half the step to the neighbors' mean height
/// (on a Gaussian spread the weighted mean sits halfway), so these clouds converge slowly; a
/// step below 2 keeps every mode of an averaging filter decaying (fitted on the development set
/// among 1, 1.6 and 2: 2 overshoots).
constexpr double saturated_step = 1.6;
/// σ̂: from ρ = resolved_rho on the 24-neighbor estimate has saturated and the coarse one is
/// used; below, the coarse one if within `consistent` times the saturation-corrected fine one.
constexpr double resolved_rho = 0.19, consistent = 1.2;
/// Neighbors of the coarse noise estimate, among the points of the noise sample.
constexpr std::size_t coarse_noise_neighbors = 64;
/// Where σ̂ resolves the noise (ρ < resolved_rho), the count is the one before SURE's first
/// rise: Stein's unbiased estimate of the mean squared error along the normals, its divergence
/// by Monte Carlo from a twin of the cloud moved by sure_perturbation σ along the normals, a
/// step small against σ (the filter about linear over it) and large against rounding (Ramani,
/// Blu and Unser 2008).
constexpr double sure_perturbation = 0.1;
/// Neighbor groups: round((ρ* / dense_rho)²) groups where the noise fills the 24-neighborhoods
/// (ρ₄₈ >= saturated_growth ρ₂₄), at most 2 where 4K-neighborhoods bend more than thin_bending
/// times their ρ (fitted on the development set).
constexpr double dense_rho = 0.35, saturated_growth = 1.07, thin_bending = 1.67;

/// Thin parts (internal/sheets.h): a neighborhood is split in two sheets where its jet
/// residuals are more bimodal than one noisy sheet's once in a thousand (a Monte-Carlo quantile
/// table, benchmark/two_sheet_null.cpp), each class holding at least `fewest_on_a_sheet`
/// points (a quadratic jet has 6 coefficients), after `two_sheet_rounds` refits of the jet with
/// one offset per sheet (the split has settled by then: five refits split as three,
/// benchmark/two_sheet_null.cpp).
constexpr std::size_t fewest_on_a_sheet = 6;
constexpr int two_sheet_rounds = 3;
/// The level of that test (the quantile table's), and the standard normal's quantile at
/// 1 - two_sheet_level: the split is made only where the rows of the input that split are more
/// than one sheet's false alarms, a binomial count at that level (more_than_one_sheet()).
constexpr double two_sheet_level = 0.001, two_sheet_z = 3.090;
/// Rows of the input on which that test is made (a uniform subsample beyond): n rows detect a
/// split fraction of twice the false alarms, f = 2p, with power 0.999 at the test's level when
/// n f - z √(n f) >= n p + z √(n p), i.e. n >= z² (1 + √2)² / p = 55,650 (p = two_sheet_level,
/// z = two_sheet_z); the next power of two.
constexpr std::size_t two_sheet_test_rows = 65536;

/// Tiles (`CGAL::nonlocal_denoise_point_file()`): the halo, in grid half-widths (the radius of
/// the trilateral neighborhoods): an iteration reaches about that far (jets, Eq. 3, the grids
/// and the candidates' grids each reach r), and past 2 r the tiled error no longer depended on
/// the halo (measured, see the manual); 3 r keeps a margin.
constexpr double tile_halo = 3;
/// The memory of the call per point of a tile, halo included (peak resident bytes over the
/// input, measured at k = 96, the largest graph, with the tile's own copies, rounded up to the
/// next hundred), and the memory the tiled path takes besides the tiles (the sample, the file buffers).
constexpr double tile_bytes_per_point = 1100, tile_fixed_bytes = 48. * 1024 * 1024;
/// The same for a call that makes the data's choices (the one-tile call, the patches' call):
/// where SURE decides, a twin of the cloud with a neighbor graph of its own nearly doubles it
/// (measured on the k_max graph, see the manual).
constexpr double choosing_bytes_per_point = 2000;
/// Points of the uniform sample that places the tiles (a median within about 0.2 %); the most
/// points on which the data's choices are made (enough for the noise sample of 4096 points
/// and its stopping rule, a fraction of a tile), in patches about that many points of the
/// sample, spread over the cloud as the sample is, so that the choices see its parts, not one:
/// the medians of the choices are then over a cluster sample of places, whose variance falls
/// as 1 / places. Each patch carries a margin of twice the radius of 4 k_max points: where the
/// patches with their margins would exceed the memory bound, the cores shrink down to about
/// noise_sample_points together, then the patches are halved.
constexpr std::size_t tile_sample_points = 262144, tile_plan_points = 131072, tile_plan_patches = 32;

} // namespace constants
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_CONSTANTS_H
