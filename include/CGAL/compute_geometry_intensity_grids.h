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
   \param np optional named parameters among the ones listed below (`normal_map` is required unless
          `points` is a `CGAL::Point_set_3` with a normal map).

   \cgalNamedParamsBegin
     \cgalParamNBegin{point_map}
       \cgalParamDescription{a property map associating points to the elements of `points`}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::Point_3`}
       \cgalParamDefault{`CGAL::Identity_property_map<geom_traits::Point_3>`; for a `CGAL::Point_set_3`, its point map}
     \cgalParamNEnd
     \cgalParamNBegin{normal_map}
       \cgalParamDescription{a property map associating oriented normals to the elements of `points` (input;
         they need not be unit). Required: a point whose normal is zero or not finite is not processed}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::Vector_3`}
       \cgalParamDefault{none (required); for a `CGAL::Point_set_3`, its normal map}
     \cgalParamNEnd
     \cgalParamNBegin{grid_size}
       \cgalParamDescription{M of the M x M grids}
       \cgalParamType{odd unsigned int, in [3, 63]}
       \cgalParamDefault{9}
     \cgalParamNEnd
     \cgalParamNBegin{grid_cell_size}
       \cgalParamDescription{distance between grid nodes, in the input's length unit. 0: from the data, as in
         `CGAL::nonlocal_denoise_point_set()`: 2 r / (M-1), r the median radius of the jet neighborhoods
         (with `paper_faithful`, 2 M |E| / (M+1))}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{grid_kernel_width}
       \cgalParamDescription{a of the Gaussian G_a of Eq. 2, in cells, kept with the grids for
         `CGAL::geometry_intensity_similarity()`; 0: (M-1)/4}
       \cgalParamType{double, finite, >= 0}
       \cgalParamDefault{0}
     \cgalParamNEnd
     \cgalParamNBegin{grid_rotations}
       \cgalParamDescription{the in-plane turns of a grid that `CGAL::geometry_intensity_similarity()` compares:
         1 (none), 2 (half turn) or 4 (quarter turns)}
       \cgalParamType{1, 2 or 4}
       \cgalParamDefault{2 (1 with `paper_faithful`)}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{the number k of nearest neighbors (k-d tree) of the quadratic jet whose principal direction gives the in-plane axes, and whose radius gives the default cell; 0 means the default}
       \cgalParamType{unsigned int, 0 or in [6, 1024]}
       \cgalParamDefault{24}
     \cgalParamNEnd
     \cgalParamNBegin{paper_faithful}
       \cgalParamDescription{if true, the in-plane axes are the covariance frame (v2, v1) of the grid's neighborhood, and the default cell is the paper's}
       \cgalParamType{bool}
       \cgalParamDefault{`false`}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   The package's other named parameters are checked as in `CGAL::nonlocal_denoise_point_set()` (a
   value out of range throws) but not used.

   \return the grids of all the points, in the order of the range.

   \throws std::invalid_argument, before anything is written, if a named parameter is out of range, if a
   `CGAL::Point_set_3` given without `normal_map` has no normal map, or if fewer than `number_of_neighbors` + 1 points have
   
   finite coordinates (and at least one does); the message starts with `compute_geometry_intensity_grids:`.
*/
template <typename ConcurrencyTag, typename PointRange, typename IntensityMap,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
Nonlocal_denoising::Geometry_intensity_grids
compute_geometry_intensity_grids(PointRange& points, IntensityMap intensity_map,
                                 const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  const ndi::Settings s = ndi::read_stage_settings(np, "compute_geometry_intensity_grids");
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
