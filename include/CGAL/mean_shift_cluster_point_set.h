// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_MEAN_SHIFT_CLUSTER_POINT_SET_H
#define CGAL_MEAN_SHIFT_CLUSTER_POINT_SET_H

#include <CGAL/Nonlocal_denoising/internal/interface.h>
#include <CGAL/Nonlocal_denoising/internal/update.h>
#include <CGAL/Nonlocal_denoising/internal/mean_shift.h>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   Clusters a point set by adaptive mean shift in R^7 (Wang et al.\ 2008, Eq.\ 5-7, after
   Georgescu et al.\ 2003): each point is the sample x_i = (c_i, q_i), c_i its position and
   q_i = (n_i, H_i) its normal and mean curvature, with bandwidths h_i1 = |c_i - c_{i,k}|
   (the k-th nearest neighbor) and h_i2 = max_j |q_i - q_{i,j}| over the k nearest, and
   separable normal kernels. From each point, y <- m_G(y) + y (Eq. 6-7) until the shift is
   below 1e-3 of the bandwidths or `mean_shift_max_iterations`; the estimator's window at y
   is the k-d-tree neighborhood of the data point nearest to y. Points whose modes lie
   within half of both bandwidths of a neighbor's mode share a cluster.

   H has the unit 1/length, so the paper's q mixes units: by default H is multiplied by the
   mean radius of the jet neighborhoods, which makes the clustering scale-invariant;
   `paper_faithful(true)` uses the raw H.

   \tparam ConcurrencyTag `Sequential_tag`, `Parallel_tag` or `Parallel_if_available_tag`.
   \tparam PointRange a model of `Range` whose iterator is a `ForwardIterator`.
   \tparam ClusterMap a model of `WritablePropertyMap` with value type `std::size_t`.
   \tparam NamedParameters a sequence of named parameters (see `CGAL::Nonlocal_denoising::parameters`).

   \param points the points with oriented normals (`normal_map` required).
   \param cluster_map output: cluster id per point, in [0, number of clusters), numbered in
     the order of the range; `std::size_t(-1)` for points that could not be clustered.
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
     \cgalParamNBegin{mean_shift_neighbors}
       \cgalParamDescription{k of the adaptive bandwidths: h_i1 is the distance to the k-th neighbor, h_i2 the
         largest feature distance to the k nearest}
       \cgalParamType{unsigned int, in [1, 1024]}
       \cgalParamDefault{20}
     \cgalParamNEnd
     \cgalParamNBegin{mean_shift_max_iterations}
       \cgalParamDescription{cap on the iterations of Eq. 7 from each point}
       \cgalParamType{unsigned int, in [1, 100000]}
       \cgalParamDefault{50}
     \cgalParamNEnd
     \cgalParamNBegin{mean_curvature_map}
       \cgalParamDescription{input: the mean curvature H per point, as `CGAL::jet_estimate_mean_curvatures()` gives
         it (signed by the normal); absent, it is estimated by jet fitting on `number_of_neighbors`}
       \cgalParamType{a model of `ReadablePropertyMap` with value type `geom_traits::FT`}
       \cgalParamDefault{none (estimated)}
     \cgalParamNEnd
     \cgalParamNBegin{number_of_neighbors}
       \cgalParamDescription{the number k of nearest neighbors (k-d tree) of the jets that estimate H when `mean_curvature_map` is absent (they also give the radius that scales H); 0 means the default}
       \cgalParamType{unsigned int, 0 or in [6, 1024]}
       \cgalParamDefault{24}
     \cgalParamNEnd
     \cgalParamNBegin{paper_faithful}
       \cgalParamDescription{if true, the features use the raw H (not scale-invariant)}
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

   \return the number of clusters.

   \throws std::invalid_argument, before anything is written, if a named parameter is out of range, if a
   `CGAL::Point_set_3` given without `normal_map` has no normal map, or if fewer than `mean_shift_neighbors` + 1 points have
   
   finite coordinates (and at least one does); the message starts with `mean_shift_cluster_point_set:`.
*/
template <typename ConcurrencyTag, typename PointRange, typename ClusterMap,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
std::size_t mean_shift_cluster_point_set(PointRange& points, ClusterMap cluster_map,
                                         const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Access<PointRange, NamedParameters> Access;
  const ndi::Settings s = ndi::read_stage_settings(np, "mean_shift_cluster_point_set");
  Access access(points, np);
  ndi::Cloud cloud;
  // The estimator's window: the graph row, at least 2 k_min neighbors as in nonlocal_denoise_point_set.
  ndi::prepare_stage<ConcurrencyTag>(access, cloud, (std::max)({s.k, s.k_ms, 2 * Nonlocal_denoising::constants::k_min}), s.k_ms,
                                     "mean_shift_cluster_point_set");
  ndi::curvatures_for_stage<ConcurrencyTag>(access, cloud, np, s.k);
  ndi::Mean_shift_result result;
  ndi::mean_shift_clustering<ConcurrencyTag>(cloud.pos, cloud.normal, cloud.H, cloud.processed, cloud.graph,
                                             ndi::mean_shift_settings(cloud, s), 1e-3 * cloud.spacing, result,
                                             nullptr);
  for(std::size_t i = 0; i < cloud.size(); ++i)
    put(cluster_map, *access.items[i],
        result.cluster[i] == ndi::Index(-1) ? std::size_t(-1) : std::size_t(result.cluster[i]));
  return result.number_of_clusters;
}

} // namespace CGAL

#endif
