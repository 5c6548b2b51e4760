// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The user's choices of a call, and their checks.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_SETTINGS_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_SETTINGS_H

#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/intensity.h>

#include <cmath>
#include <cstddef>
#include <functional>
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

/// The data's choices of an earlier call (`choices_of`, read from its Report), made again
/// as they were instead of from the data: the tiles of one cloud then agree at their seams.
struct Fixed_choices
{
  bool given = false;
  std::size_t k = 0;          // jets and trilateral filter
  unsigned groups = 1;        // interleaved neighbor groups
  unsigned int iterations = 0;
  double step = 1;            // factor of each move
  double spacing = 0;         // |E|
  double cell = 0;            // grid cell
  double sigma = 0;           // noise deviation (the thin-part test's)
  bool thin_parts = false;    // neighbors on each point's own sheet
  std::vector<double> h;      // similarity bandwidth of each iteration
};

/// For benchmarks (internal API only): the switches of the ablation table, each turning one
/// idea of the method off (benchmark/accuracy.cpp, NLD_ABLATE); every public call has them all off.
struct Ablation
{
  bool uniform_similarity = false; // Eq. 1-2: every Φ_ij = 1, the plain mean over the candidates
  bool uniform_trilateral = false; // Eq. 3: every w_ij = 1, δ_i the mean height of the k neighbors
  bool fixed_k = false;            // k = constants::k_min whatever the noise
  bool no_sure = false;            // the discrepancy rule where SURE decides the count
  bool no_groups = false;          // no interleaved neighbor groups
  bool unit_step = false;          // every move made once (no over-relaxation)
  bool no_thin_parts = false;      // the k nearest everywhere, never one sheet
  bool paper_update = false;       // δ'_i by the paper's rule (Update_rule::paper)
};

/// The user's choices, read and checked by read_settings() (interface.h); 0 means "from the
/// data" where a choice has a data-driven default (see choices.h).
struct Settings
{
  unsigned int iterations = 3;
  bool iterations_from_noise = false; // number_of_iterations not given: the stopping rule decides
  std::size_t k = 0;         // neighbors of the jet fits and of the trilateral filter; 0 = from the noise
  std::size_t mst_points = constants::mst_points; // most points given to mst_orient_normals (0: all)
  double sigma = 0;          // the noise's standard deviation if the caller knows it (0: not known)
  double coarse_sigma = 0;   // coarse_noise_deviation: the coarse σ̂ measured on a sample of the whole cloud (0: on this call's points)
  std::size_t k_ms = 20;     // mean-shift bandwidth neighbors (k of the paper's Table 1)
  std::size_t k_nl = 48;     // candidates of the non-local sum; 0 = the whole cluster (paper)
  bool clusters = false;     // the candidates within the mean-shift clusters (Eq. 5-7): nonlocal_clusters, paper, k_nl = 0
  std::size_t ms_max_iterations = 50;
  int M = 9;                 // grid size
  double cell = 0;           // grid cell, 0 = from the data
  double a = 0;              // G_a width in cells, 0 = (M-1)/4
  int rotations = 2;         // in-plane rotations compared
  double h = 0;              // similarity bandwidth, 0 = from the data
  bool normals_are_oriented = false;
  bool paper = false;
  Fixed_choices fixed;       // choices_of: the data's choices of an earlier call
  std::vector<char> core;    // choice_points_map, by position in the user's range: the points measured for the choices (empty: all)
  // For benchmarks (internal API only): called after each iteration with the cloud.
  std::function<void(unsigned int, const struct Cloud&)> observer;
  Ablation ablation; // for benchmarks (internal API only)

  Update_rule rule() const { return paper || ablation.paper_update ? Update_rule::paper : Update_rule::residual; }
  Curvature_units units() const { return paper ? Curvature_units::input_length : Curvature_units::neighborhood_radius; }

  /// Throws std::invalid_argument("who: ...") for a value out of range; `who` is the public
  /// function that was called.
  void check(const char* who = "nonlocal_denoise_point_set") const
  {
    auto fail = [who](const std::string& what) { throw std::invalid_argument(std::string(who) + ": " + what); };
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
    if(!(coarse_sigma >= 0) || !std::isfinite(coarse_sigma)) fail("coarse_noise_deviation must be finite and >= 0 (0: measured on the points)");
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_SETTINGS_H
