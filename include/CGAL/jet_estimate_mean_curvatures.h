// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_JET_ESTIMATE_MEAN_CURVATURES_H
#define CGAL_JET_ESTIMATE_MEAN_CURVATURES_H

#include <CGAL/Nonlocal_denoising/internal/interface.h>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   Estimates the mean curvature H_i at each point by fitting a quadratic jet z = f(x, y) to
   the point and its `number_of_neighbors` nearest neighbors (k-d tree), in a frame whose z
   axis is the point's oriented normal, and evaluating
   H = ((1+f_y²) f_xx - 2 f_x f_y f_xy + (1+f_x²) f_yy) / (2 (1+f_x²+f_y²)^{3/2}) at the point.
   The sign follows the normal: H > 0 where the surface bends away from it (a sphere of
   radius R with outward normals: H = 1/R); flipping every normal flips every H.

   \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`.
   \tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`.
   \tparam CurvatureMap a model of `WritablePropertyMap` with value type `FT`.
   \tparam NamedParameters a sequence of named parameters (see `CGAL::Nonlocal_denoising::parameters`).

   \param points the points, with oriented normals (`normal_map` is required).
   \param curvature_map output: H per point (a `WritablePropertyMap` with value type `FT`).
   \param np `point_map`, `normal_map` (required), `number_of_neighbors` (default 24, >= 6).

   \return the number of points where no jet could be fitted (non-finite coordinates or
   normal, coincident or collinear neighbors); their H is written as 0.
*/
template <typename ConcurrencyTag, typename PointRange, typename CurvatureMap, typename NamedParameters>
std::size_t jet_estimate_mean_curvatures(PointRange& points, CurvatureMap curvature_map, const NamedParameters& np)
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  typedef typename Access::Kernel::FT FT;
  const ndi::Settings s = ndi::read_stage_settings(np);
  Access access(points, np);
  ndi::Cloud cloud;
  ndi::prepare_stage<ConcurrencyTag>(access, cloud, s.k, s.k, "jet_estimate_mean_curvatures");
  ndi::fit_jets<ConcurrencyTag>(cloud, s.k, false, nullptr);
  std::size_t failed = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.processed[i]) ++failed;
    put(curvature_map, *access.items[i], FT(cloud.processed[i] ? cloud.H[i] : 0.));
  }
  return failed;
}

} // namespace CGAL

#endif
