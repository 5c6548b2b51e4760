// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COMPUTE_GEOMETRY_INTENSITY_H
#define CGAL_COMPUTE_GEOMETRY_INTENSITY_H

#include <CGAL/Nonlocal_denoising/internal/interface.h>
#include <CGAL/Nonlocal_denoising/internal/update.h>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   Computes the geometry intensity δ_i of each point by the trilateral filter of Eq.\ 3 of
   Wang et al.\ (2008):

   δ_i = Σ_j w_ij <n_i, q_ij - p_i> / Σ_j w_ij, with
   w_ij = w_c(|q_ij - p_i|) w_s(|<n_i, q_ij - p_i>|) w_h(|H_ij - H_i|),

   over the `number_of_neighbors` nearest neighbors q_ij (k-d tree), with Gaussian w_c and
   w_s, σ_c = r/2 (r: the radius of the sphere about p_i that encloses the neighborhood) and
   σ_s the standard deviation of the projections <n_i, q_ij - p_i>, as the paper sets them,
   and w_h(x) = exp(-exp(-x²/2)). p_i + δ_i n_i is the filtered position of p_i.

   The paper's w_h reads |ΔH| in the input's length unit, so its effect changes with the
   scale of the input. By default |ΔH| is multiplied by r, which makes δ scale with the
   input; `paper_faithful(true)` uses the raw |ΔH|.

   \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`.
   \tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`.
   \tparam IntensityMap a model of `WritablePropertyMap` with value type `FT`.
   \tparam NamedParameters a sequence of named parameters (see `CGAL::Nonlocal_denoising::parameters`).

   \param points the points, with oriented normals (`normal_map` required).
   \param intensity_map output: δ_i (a `WritablePropertyMap` with value type `FT`, a length).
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
       \cgalParamDescription{the number k of nearest neighbors (k-d tree) of the trilateral filter N(p_i) of Eq. 3 (and of the jets when `mean_curvature_map` is absent); 0 means the default}
       \cgalParamType{unsigned int, 0 or in [6, 1024]}
       \cgalParamDefault{24}
     \cgalParamNEnd
     \cgalParamNBegin{mean_curvature_map}
       \cgalParamDescription{input: the mean curvature H per point, as `CGAL::jet_estimate_mean_curvatures()` gives
         it (signed by the normal); absent, it is estimated by jet fitting on `number_of_neighbors`}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::FT`}
       \cgalParamDefault{none (estimated)}
     \cgalParamNEnd
     \cgalParamNBegin{paper_faithful}
       \cgalParamDescription{if true, w_h reads the raw |ΔH| (the paper's, in the input's length unit) instead of |ΔH| r}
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

   \return the number of points with no intensity (non-finite data, degenerate
   neighborhood); their δ is written as 0.

   \throws std::invalid_argument, before anything is written, if a named parameter is out of range, if a
   `CGAL::Point_set_3` given without `normal_map` has no normal map, or if fewer than `number_of_neighbors` + 1 points have
   
   finite coordinates (and at least one does); the message starts with `compute_geometry_intensity:`.
*/
template <typename ConcurrencyTag, typename PointRange, typename IntensityMap,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
std::size_t compute_geometry_intensity(PointRange& points, IntensityMap intensity_map,
                                       const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  typedef typename Access::Kernel::FT FT;
  const ndi::Settings s = ndi::read_stage_settings(np, "compute_geometry_intensity");
  Access access(points, np);
  ndi::Cloud cloud;
  ndi::prepare_stage<ConcurrencyTag>(access, cloud, s.k, s.k, "compute_geometry_intensity");
  ndi::curvatures_for_stage<ConcurrencyTag>(access, cloud, np, s.k);
  ndi::compute_intensities<ConcurrencyTag>(cloud, s.k, s.units(), nullptr, nullptr);
  std::size_t failed = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.processed[i]) ++failed;
    put(intensity_map, *access.items[i], FT(cloud.processed[i] ? cloud.delta[i] : 0.));
  }
  return failed;
}

} // namespace CGAL

#endif
