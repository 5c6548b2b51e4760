// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPUTE_GEOMETRY_INTENSITY_GRIDS_H
#define CGAL_COMPUTE_GEOMETRY_INTENSITY_GRIDS_H

#include <CGAL/Nonlocal_denoising/Geometry_intensity_grids.h>
#include <CGAL/Nonlocal_denoising/internal/interface.h>
#include <CGAL/Nonlocal_denoising/internal/update.h>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   Builds, for each point p_i, the M x M grid G_i of geometry intensities of
   Wang et al.\ (2008): on the plane through p_i spanned by the in-plane axes (u_i, v_i),
   node g_m takes δ_m = Σ w_g(v_g) δ_g / Σ w_g(v_g) over N(g_m), the neighbors whose
   projections v_g lie within one cell of g_m, with w_g Gaussian of σ_g = r/2, r the radius
   of the circle about g_m that encloses N(g_m).

   In-plane axes: the paper's covariance frame (v2, v1) of the grid's neighborhood with
   `paper_faithful(true)`; by default the principal direction of the largest curvature of
   a quadratic jet (a direction of the surface, where the covariance axes of an evenly
   sampled patch are a direction of its sampling), and v = n x u. Both are defined up to
   sign; `geometry_intensity_similarity()` compares over the `grid_rotations` turns.

   \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`.
   \tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`.
   \tparam IntensityMap a model of `ReadablePropertyMap` with value type `FT`.
   \tparam NamedParameters a sequence of named parameters (see `CGAL::Nonlocal_denoising::parameters`).

   \param points the points with oriented normals (`normal_map` required).
   \param intensity_map input: δ per point (see `CGAL::compute_geometry_intensity()`).
   \param np `point_map`, `normal_map`, `grid_size` (9), `grid_cell_size` (0: from the data,
     as in `CGAL::nonlocal_denoise_point_set()`), `grid_kernel_width` (0: (M-1)/4 cells),
     `grid_rotations` (2), `number_of_neighbors` (24: the jet fit and the default cell),
     `paper_faithful` (false).

   \return the grids of all the points, in the order of the range.
*/
template <typename ConcurrencyTag, typename PointRange, typename IntensityMap, typename NamedParameters>
Nonlocal_denoising::Geometry_intensity_grids
compute_geometry_intensity_grids(PointRange& points, IntensityMap intensity_map, const NamedParameters& np)
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  const ndi::Settings s = ndi::read_stage_settings(np);
  Access access(points, np);
  ndi::Cloud cloud;
  ndi::prepare_stage<ConcurrencyTag>(access, cloud, (std::max)(s.k, std::size_t(s.paper ? 512 : 48)), s.k,
                                     "compute_geometry_intensity_grids");
  ndi::fit_jets<ConcurrencyTag>(cloud, s.k, false, nullptr);
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.finite[i]) cloud.delta[i] = CGAL::to_double(get(intensity_map, *access.items[i]));
  const double cell = s.cell > 0 ? s.cell : ndi::default_cell(cloud, s);
  const ndi::Grid_layout layout(s.M, s.a > 0 ? s.a : (s.M - 1) / 4., s.rotations);
  ndi::compute_grids<ConcurrencyTag>(cloud, layout, cell, s.paper, nullptr);
  std::vector<char> valid(cloud.processed);
  return Nonlocal_denoising::Geometry_intensity_grids(layout, cell, std::move(cloud.grids), std::move(valid));
}

} // namespace CGAL

#endif
