// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Non-local denoising of point sets:
// Jian-Ping Wang et al., "Similarity-based denoising of point-sampled surfaces",
// Journal of Zhejiang University SCIENCE A, 2008.

#ifndef CGAL_NONLOCAL_DENOISE_POINT_SET_H
#define CGAL_NONLOCAL_DENOISE_POINT_SET_H

#include <CGAL/Nonlocal_denoising/Report.h>
#include <CGAL/Nonlocal_denoising/parameters.h>
#include <CGAL/Nonlocal_denoising/internal/interface.h>
#include <CGAL/Nonlocal_denoising/internal/denoise.h>

#include <CGAL/Named_function_parameters.h>

#include <algorithm>
#include <stdexcept>
#include <string>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   Denoises a point set in place by the non-local method of Wang et al.\ (2008),
   "Similarity-based denoising of point-sampled surfaces": each point moves along its
   normal by the geometry intensity (Eq.\ 3) averaged over its nearest points (with
   `nonlocal_clusters`, as the paper: those of its mean-shift cluster, Eq.\ 5-7), each weighted
   by the similarity of their geometry-intensity grids (Eq.\ 1-2), for `number_of_iterations`
   iterations (each move times `Report::step`).

   Stages: the points in CGAL's Hilbert order (`hilbert_sort()`, median policy); the relative
   noise from jets at two scales on about 4096 points; a k-nearest-neighbor graph (CGAL's
   `Orthogonal_k_neighbor_search`), built once and reused by every stage and iteration; normals by CGAL's jet fitting (`CGAL::Monge_via_jet_fitting`, the fit of `CGAL::jet_estimate_normals()`, on the graph's rows)
   oriented by `CGAL::mst_orient_normals()` (unless `normals_are_oriented`; beyond 32,768
   points MST orients a hashed subsample and the others take the side of their oriented
   neighbors); then per
   iteration: normals (from the second iteration on) and mean curvatures by quadratic
   jet fitting, intensities (Eq. 3), grids, similarities (Eq. 2), update; with
   `nonlocal_clusters`, mean shift once, in the first iteration, as in the paper's Table 1
   (T_MS once, T_D per iteration).
   Finally normals and curvatures are re-estimated at the denoised positions, and the normals
   oriented again by MST there (unless `normals_are_oriented`, then they keep their side, or
   `paper_faithful`, which orients once, on the input).

   Points with non-finite coordinates, points whose given normal is zero or not finite (with
   `normals_are_oriented`), and points on whose neighborhood no surface can be fitted
   (coincident or collinear neighbors) are skipped: they keep their position and normal (a
   point skipped only in a later iteration stays where the previous one left it) and are
   flagged in `skipped_map`. A point with non-finite coordinates is nobody's neighbor; the
   positions of the other skipped points still count in their neighbors' fits. A point none
   of whose candidates has a grid that overlaps its own (an isolated feature; a region far
   sparser than the rest, whose grids at the data's cell are nearly empty) is not moved by
   that iteration, since the part of its intensity that the shape explains is unknown (with
   `paper_faithful`, the paper's rule moves it by its own intensity). A point set whose extent
   is outside [2^-64, 2^64] is processed divided by a power of two (exactly), so that no square
   overflows or underflows and the result is the scaled result of the unit-size set. No point
   is ever written with a non-finite coordinate: a move that would overflow is not made, and
   its point is reported skipped.

   If the callback interrupts the call, no point, normal or output map is written.

   \tparam ConcurrencyTag `CGAL::Sequential_tag`, `CGAL::Parallel_tag` or
           `CGAL::Parallel_if_available_tag`. The result does not depend on it.
   \tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`.
   \tparam NamedParameters a sequence of named parameters: CGAL's (`CGAL::parameters`) or
           this package's (`CGAL::Nonlocal_denoising::parameters`), which chain with CGAL's.

   \param points the points; positions, and normals if a normal map is given, are
           replaced by the denoised ones.
   \param np optional named parameters among the ones listed below.

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of `points`}
       \cgalParamType{a model of `ReadWritePropertyMap` with value type `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating normals to the elements of `points`.
         Output: the normals at the denoised points, oriented again there by MST (with
         `normals_are_oriented`: on the side of the given ones; with `paper_faithful`: on the side
         of the input's).
         Input too when `normals_are_oriented` is true. Without it normals are estimated and not written.}
       \cgalParamType{a model of `ReadWritePropertyMap` with value type `geom_traits::Vector_3`}
       \cgalParamDefault{none; for a `CGAL::Point_set_3`, its normal map if it has one (none is added)}
     \cgalParamNEnd
     \cgalParamNBegin{normals_are_oriented}
       \cgalParamDescription{if true, the normals of `normal_map` are taken as oriented and used for
         the first iteration instead of jet estimation and MST orientation. They need not be unit; a
         point whose given normal is zero or not finite is skipped (its position and its normal are
         left as they were). Each point keeps the side of its given normal through the iterations
         and in the output. The orientation is not checked: normals of random signs are used as
         they are, the result stays finite, but little noise is removed (the signs of the curvatures,
         the mean-shift features and the grids then mix both sides, and the non-local sum keeps only
         the neighbors whose normal is on the point's side); with `false`, the given normals
         are not read and are estimated and oriented instead}
       \cgalParamType{bool}
       \cgalParamDefault{`false`}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_iterations}
       \cgalParamDescription{number of non-local updates. Not given: where σ̂ resolves the noise
         (relative noise ρ < `constants::resolved_rho`, 0.19, `Report::relative_noise`), the count
         before the first rise of SURE, Stein's unbiased estimate of the mean squared error along
         the normals, its divergence estimated by Monte Carlo from a twin of the cloud moved by
         `constants::sure_perturbation` σ along the normals, which makes every iteration too
         (`Report::estimated_risk`; at most 10; the iteration that raised it is undone); else the iterations go on until the points have moved from the input by 0.80 σ on average
         (measured on about 4096 points; the discrepancy principle: noise of deviation σ along the normal
         moves a point by 0.80 σ on average), or until an iteration adds less than 0.02 σ to that mean, at
         most 10 (`Report::mean_displacement`); on clouds dense for their noise (neighbor groups,
         `Report::neighbor_groups` > 1, or `Report::unsaturated_relative_noise` >= 0.4287 with
         `number_of_neighbors` not given) 0.85 σ, 0.015 σ, at most 20, each move made
         `constants::saturated_step` (1.6) times, as where ρ >= 0.19 (`constants::resolved_rho`) without thin parts (`Report::step`; 1 with a given count or k). σ: `noise_standard_deviation` if given, else the measured
         σ̂ (`Report::noise_standard_deviation`: two scales of jets, see there). On shapes with thin parts and fine detail the
         discrepancy rule iterates too long (the iterations erode them too): give 1 to 3 there. `paper_faithful(true)`: 3.
         `Report::number_of_iterations` tells how many were made}
       \cgalParamType{unsigned int, in [0, 1000]}
       \cgalParamDefault{from the noise, 1 to 20 (1 to 10 on clouds not dense for their noise)}
     \cgalParamNEnd
     \cgalParamNBegin{noise_standard_deviation}
       \cgalParamDescription{the standard deviation σ of the noise, in the unit of the points, if it is
         known (a scanner's specification); 0: not known (then measured). Without `number_of_iterations`
         it replaces σ̂ in the stopping rule above. It changes neither k nor the neighbor groups nor which
         of the two stopping settings applies, which come from the measured noise; `paper_faithful(true)` keeps 3 iterations}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{k of the jet fits (normals, curvature) and of the trilateral filter N(p_i) of Eq. 3.
         0: from the data: before anything else, jets fitted to 24 and to 12 neighbors at about 4096
         points measure the relative noise ρ (the noise part of the 24-neighbor residual, told from the
         shape's part by the two scales, over the median radius); then everything uses
         k = 24 (ρ / 0.15)^3.6 within [24, 96], CGAL's jet normals included
         (`CGAL::mst_orient_normals()` orients on 24 neighbors)
         (`Report::number_of_neighbors` and `Report::relative_noise` tell which). On a cloud dense
         for its noise (ρ* = ρ σ̂ / σ̂₂₄ >= √1.5 · 0.35 = 0.43 and the noise filling the 24-neighborhoods, see
         `Report::neighbor_groups`) the points are dealt into G interleaved groups and the neighbors
         of a point (of every stage, CGAL's jet normals included; MST orients on all the
         points) are the nearest of its group, so that k points span the disk they span on a cloud of
         1/G of the density. A given k (or `paper_faithful`): the k nearest points, whatever the density}
       \cgalParamType{unsigned int, 0 or in [6, 1024]}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{mean_shift_neighbors}
       \cgalParamDescription{k of the adaptive mean-shift bandwidths: h_i1 is the distance to the k-th
         neighbor, h_i2 the largest feature distance to the k neighbors (the paper's Table 1 uses 15 to 23);
         read when the clusters are made (`nonlocal_clusters`), as the k of the jets with `paper_faithful`,
         and as a floor on the neighbor graph's row length}
       \cgalParamType{unsigned int, in [1, 1024]}
       \cgalParamDefault{20}
     \cgalParamNEnd
     \cgalParamNBegin{mean_shift_max_iterations}
       \cgalParamDescription{cap on the iterations of Eq. 7 per point (when the clusters are made)}
       \cgalParamType{unsigned int, in [1, 100000]}
       \cgalParamDefault{50}
     \cgalParamNEnd
     \cgalParamNBegin{nonlocal_neighbors}
       \cgalParamDescription{bound on the non-local sum: the `nonlocal_neighbors` nearest neighbors of
         p_i (with `nonlocal_clusters`, the members of its cluster C(p_i) among them); 0 sums over the
         whole cluster as the paper does (quadratic in the cluster size; the clusters are then made)}
       \cgalParamType{unsigned int, in [0, 1024]}
       \cgalParamDefault{48}
     \cgalParamNEnd
     \cgalParamNBegin{nonlocal_clusters}
       \cgalParamDescription{if true, the mean-shift clusters of the paper (Eq. 5-7, on the input's
         normals and curvatures, once) are made, and the non-local sum of p_i runs over the members of
         its cluster only; if false, no clusters are made and the similarity weights alone decide among
         the `nonlocal_neighbors` nearest whose normal makes an acute angle with n_i (on the development
         shapes at 10K points this removed more noise at every level: see the manual's ablation
         table). `nonlocal_neighbors(0)` (the whole cluster) makes the clusters whatever this says}
       \cgalParamType{bool}
       \cgalParamDefault{`false` (`true` with `paper_faithful`, or with `nonlocal_neighbors` 0)}
     \cgalParamNEnd
     \cgalParamNBegin{grid_size}
       \cgalParamDescription{M of the M x M geometry-intensity grids}
       \cgalParamType{odd unsigned int, in [3, 63]}
       \cgalParamDefault{9}
     \cgalParamNEnd
     \cgalParamNBegin{grid_cell_size}
       \cgalParamDescription{distance between grid nodes, in the input's length unit; node neighborhoods
         N(g_m) are the projected neighbors within one cell of the node. 0: from the data, the grid then
         spans the trilateral neighborhood (2 r / (M-1), r the median radius of N(p_i)); with
         `paper_faithful`, 2 M |E| / (M+1), so that the grid and its node neighborhoods fill the
         paper's N_R radius M |E|}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{grid_kernel_width}
       \cgalParamDescription{a of the Gaussian G_a of Eq. 2, in cells}
       \cgalParamType{double, finite, >= 0 (0: (M-1)/4)}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{grid_rotations}
       \cgalParamDescription{the grid's in-plane axes are defined up to sign: the similarity is the least
         over 1 (no turn), 2 (half turn) or 4 (quarter turns) rotations of one grid}
       \cgalParamType{1, 2 or 4}
       \cgalParamDefault{2 (1 with `paper_faithful`)}
     \cgalParamNEnd
     \cgalParamNBegin{similarity_bandwidth}
       \cgalParamDescription{h of Φ = exp(-S/h²), a length (S is a mean squared intensity difference).
         0: from the data, each iteration: h² is the median similarity of a point to its other candidates}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{paper_faithful}
       \cgalParamDescription{if true, every choice the paper makes is made as it says: k (jets and
         trilateral filter) = `mean_shift_neighbors`, the k of the paper's Table 1, not one from the
         noise, and no neighbor groups; initial normals by `CGAL::pca_estimate_normals()` oriented by
         `CGAL::mst_orient_normals()`, later ones the covariance v0 (Eq. 4), no final re-orientation;
         grids on N_R, the points within M|E| (a radius search), in the covariance frame (v2, v1) with
         no rotation search, nodes without points at 0 and Eq. 2 over every node; w_h and the mean-shift
         features on the raw mean curvature (not scale-invariant); the whole mean-shift cluster in the non-local
         sum (`nonlocal_clusters`), δ'_i = Σ Φ δ_j / Σ Φ; 3 iterations. Explicitly given parameters still apply.}
       \cgalParamType{bool}
       \cgalParamDefault{`false`}
     \cgalParamNEnd
     \cgalParamNBegin{choices_of}
       \cgalParamDescription{the `Report` of an earlier completed call: the choices that call made from
         its data are made again as it made them, instead of from this call's data: k
         (`Report::number_of_neighbors`), the neighbor groups, the number of iterations and their step, |E|,
         the grid cell, σ (the thin-part test's), the thin-part split (used or not) and the similarity
         bandwidth of each iteration.
         `number_of_neighbors`, `number_of_iterations`, `grid_cell_size` and `similarity_bandwidth`, if
         given, still win. Parts of one cloud processed apart (tiles) then agree where they meet}
       \cgalParamType{`CGAL::Nonlocal_denoising::Report`}
       \cgalParamDefault{none: the choices come from the data}
     \cgalParamNEnd
     \cgalParamNBegin{choice_points_map}
       \cgalParamDescription{the points measured for the choices made from the data (the noise sample
         and the stopping rule's watched points among them, the thin-part count over their rows, the
         grid cell from their radii); the others are denoised as well. For a part of a larger cloud
         cut out with a margin (`CGAL::nonlocal_denoise_point_file()`): the points away from the
         cut, whose neighborhoods are whole}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `bool`}
       \cgalParamDefault{every point}
     \cgalParamNEnd
     \cgalParamNBegin{coarse_noise_deviation}
       \cgalParamDescription{for a part of a larger cloud (usually with `choice_points_map`): the coarse σ̂
         of the noise, measured by the caller on a uniform sample of the whole cloud at the scale the whole
         call measures it (`constants::coarse_noise_neighbors` neighbors among about
         `constants::noise_sample_points` points of the cloud), in the unit of the points. It takes the
         place of the coarse candidate of `Report::noise_standard_deviation` (the fine one is still
         measured on the points); a part's own sample spans too little of the cloud for that scale, and
         would choose other neighbor groups and iterations than the whole. `noise_standard_deviation` and
         `choices_of` still win where they apply. `CGAL::nonlocal_denoise_point_file()` passes it to the
         call that makes its choices. 0: measured on the points}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{mean_curvature_map}
       \cgalParamDescription{output: mean curvature H at each denoised point, positive where the surface
         bends away from the normal (a sphere with outward normals: 1/R)}
       \cgalParamType{a model of `WritablePropertyMap` with value type `geom_traits::FT`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{geometry_intensity_map}
       \cgalParamDescription{output: the geometry intensity δ_i (Eq. 3) of the last iteration, at the positions it started from}
       \cgalParamType{a model of `WritablePropertyMap` with value type `geom_traits::FT`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{cluster_map}
       \cgalParamDescription{output: mean-shift cluster id, in [0, number_of_clusters); skipped points
         that were never clustered get `std::size_t(-1)`, and every point when no clusters are made (the
         default, see `nonlocal_clusters`; `CGAL::mean_shift_cluster_point_set()` makes them alone)}
       \cgalParamType{a model of `WritablePropertyMap` with value type `std::size_t`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{displacement_map}
       \cgalParamDescription{output: signed distance from the input point to the denoised point, positive
         along the final normal}
       \cgalParamType{a model of `WritablePropertyMap` with value type `geom_traits::FT`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{skipped_map}
       \cgalParamDescription{output: true for the points that could not be processed (see above)}
       \cgalParamType{a model of `WritablePropertyMap` with value type `bool`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{callback}
       \cgalParamDescription{called with the progress in [0,1]; returning false interrupts the call,
         which then leaves every point and normal of `points` as it was}
       \cgalParamType{`std::function<bool(double)>`}
       \cgalParamDefault{none}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   \return a `CGAL::Nonlocal_denoising::Report`: whether the call completed, the number of
   skipped points and of clusters, the data-derived spacing, cell and bandwidths, and the
   time of each stage.

   \throws std::invalid_argument, before any point is touched, if a parameter is out of range,
   if `normals_are_oriented` is true without a `normal_map`, or if the range has fewer than
   `number_of_neighbors + 1` points with finite coordinates (25 when `number_of_neighbors`
   is 0, the default), and at least one.
*/
template <typename ConcurrencyTag, typename PointRange,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
Nonlocal_denoising::Report
nonlocal_denoise_point_set(PointRange& points,
                           const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  namespace own = Nonlocal_denoising::internal_np;
  using CGAL::parameters::get_parameter;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  typedef typename Access::Kernel::FT FT;

  ndi::Settings settings = ndi::read_settings(np, "nonlocal_denoise_point_set");
  Access access(points, np);
  if(settings.normals_are_oriented && !access.has_normals())
    throw std::invalid_argument("nonlocal_denoise_point_set: normals_are_oriented needs a normal_map");
  Nonlocal_denoising::Report report;
  report.number_of_points = access.items.size();

  ndi::Cloud cloud;
  access.load(cloud, settings.normals_are_oriented);
  ndi::read_choice_points(get_parameter(np, own::choice_points_map), access.items, settings);
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  if(n_finite == 0)
  {
    report.completed = true;
    report.number_of_skipped_points = report.number_of_points;
    for(std::size_t i = 0; i < access.items.size(); ++i)
      ndi::put_if_given(get_parameter(np, own::skipped_map), *access.items[i], true);
    return report;
  }
  const std::size_t k_needed = settings.k > 0 ? settings.k : Nonlocal_denoising::constants::k_min;
  if(n_finite < k_needed + 1)
    throw std::invalid_argument("nonlocal_denoise_point_set: " + std::to_string(n_finite)
                                + " points with finite coordinates; number_of_neighbors = "
                                + std::to_string(k_needed) + " needs at least "
                                + std::to_string(k_needed + 1));

  // Far from unit size, the method runs on the points divided by 2^e (exact), lengths too.
  const int e = ndi::normalizing_exponent(cloud.pos, cloud.finite);
  auto unscaled = [e](double x, int power) { return e == 0 ? x : std::ldexp(x, power * e); }; // x 2^(power e)
  if(e != 0)
  {
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(cloud.finite[i]) cloud.pos[i] = cloud.pos[i].unaryExpr([e](double c) { return std::ldexp(c, -e); });
    // A given length stays given (> 0) and finite.
    auto length = [e](double x) {
      return x > 0 ? (std::min)((std::max)(std::ldexp(x, -e), std::numeric_limits<double>::denorm_min()),
                                (std::numeric_limits<double>::max)())
                   : x;
    };
    settings.cell = length(settings.cell);
    settings.h = length(settings.h);
    settings.sigma = length(settings.sigma);
    settings.coarse_sigma = length(settings.coarse_sigma);
    settings.fixed.spacing = length(settings.fixed.spacing);
    settings.fixed.cell = length(settings.fixed.cell);
    settings.fixed.sigma = length(settings.fixed.sigma);
    for(double& h : settings.fixed.h) h = length(h);
  }

  const std::vector<ndi::Vec3> input = cloud.pos;
  ndi::Progress progress(ndi::user_callback(np));
  std::vector<ndi::Index> cluster;
  if(!ndi::denoise<ConcurrencyTag>(cloud, settings, cluster, report, progress))
    return report; // interrupted: nothing written
  report.average_spacing = unscaled(report.average_spacing, 1);
  report.grid_cell_size = unscaled(report.grid_cell_size, 1);
  report.noise_standard_deviation = unscaled(report.noise_standard_deviation, 1);
  for(double& h : report.similarity_bandwidth) h = unscaled(h, 1);
  for(double& d : report.mean_displacement) d = unscaled(d, 1);
  for(double& r : report.estimated_risk) r = unscaled(r, 2); // a squared length (0 or inf where it cannot be represented)

  for(std::size_t i = 0; i < access.items.size(); ++i)
  {
    const auto& key = *access.items[i];
    // A point whose denoised position overflows once scaled back stays where it was.
    const ndi::Vec3 p = cloud.pos[i].unaryExpr([&](double c) { return unscaled(c, 1); });
    const bool overflow = cloud.finite[i] && !p.allFinite();
    const bool moved = cloud.finite[i] && !overflow && cloud.pos[i] != input[i];
    const bool skipped = !cloud.processed[i] || overflow;
    if(skipped) ++report.number_of_skipped_points;
    ndi::put_if_given(get_parameter(np, own::skipped_map), key, skipped);
    if(!cloud.finite[i])
    {
      ndi::put_if_given(get_parameter(np, own::cluster_map), key, std::size_t(-1));
      continue; // a non-finite point is left exactly as it was
    }
    const ndi::Vec3& n = cloud.normal[i];
    if(moved) access.store_point(i, p);
    if(n.squaredNorm() > 0) access.store_normal(i, n);
    ndi::put_if_given(get_parameter(np, own::mean_curvature_map), key, FT(unscaled(cloud.H[i], -1)));
    ndi::put_if_given(get_parameter(np, own::geometry_intensity_map), key, FT(unscaled(cloud.delta[i], 1)));
    ndi::put_if_given(get_parameter(np, own::cluster_map), key,
                      cluster.empty() || cluster[i] == ndi::Index(-1) ? std::size_t(-1) : std::size_t(cluster[i]));
    const ndi::Vec3 d = moved ? ndi::Vec3(cloud.pos[i] - input[i]) : ndi::Vec3(ndi::Vec3::Zero());
    ndi::put_if_given(get_parameter(np, own::displacement_map), key,
                      FT(unscaled(n.dot(d) >= 0 ? d.norm() : -d.norm(), 1)));
  }
  report.completed = true;
  return report;
}

} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISE_POINT_SET_H
