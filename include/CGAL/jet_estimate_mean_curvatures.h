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
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{the number k of nearest neighbors (k-d tree) of the quadratic jet fitted at each point; 0 means the default}
       \cgalParamType{unsigned int, 0 or in [6, 1024]}
       \cgalParamDefault{24}
     \cgalParamNEnd
     \cgalParamNBegin{geom_traits}
       \cgalParamDescription{an instance of a geometric traits class}
       \cgalParamType{a model of `Kernel`}
       \cgalParamDefault{a \cgal kernel deduced from the point type, using `CGAL::Kernel_traits`}
     \cgalParamNEnd
   \cgalNamedParamsEnd

   The package's other named parameters are checked as in `CGAL::nonlocal_denoise_point_set()` (a
   value out of range throws) but not used.

   \return the number of points where no jet could be fitted (non-finite coordinates or
   normal, coincident or collinear neighbors); their H is written as 0.

   \throws std::invalid_argument, before anything is written, if a named parameter is out of range, if a
   `CGAL::Point_set_3` given without `normal_map` has no normal map, or if fewer than `number_of_neighbors` + 1 points have
   
   finite coordinates (and at least one does); the message starts with `jet_estimate_mean_curvatures:`.
*/
template <typename ConcurrencyTag, typename PointRange, typename CurvatureMap,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
std::size_t jet_estimate_mean_curvatures(PointRange& points, CurvatureMap curvature_map,
                                         const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  typedef typename Access::Kernel::FT FT;
  const ndi::Settings s = ndi::read_stage_settings(np, "jet_estimate_mean_curvatures");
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
