// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_COVARIANCE_LOCAL_FRAME_H
#define CGAL_COVARIANCE_LOCAL_FRAME_H

#include <CGAL/Nonlocal_denoising/internal/grids.h>

#include <CGAL/Kernel_traits.h>
#include <CGAL/number_utils.h>

#include <iterator>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {

/// \ingroup PkgNonlocalDenoisingRef
/// The local frame (v2, v1, v0) of a neighborhood by covariance analysis, as returned by
/// `CGAL::covariance_local_frame()`.
/// \tparam Kernel a model of `Kernel`.
template <typename Kernel>
struct Local_frame
{
  /// \var v2
  /// eigenvector of the largest eigenvalue λ2 of C (unit): the first in-plane axis.
  /// \var v1
  /// eigenvector of the middle eigenvalue λ1 (unit), v1 = v0 x v2: the second in-plane axis.
  /// \var lambda2
  /// the largest eigenvalue of C.
  /// \var lambda1
  /// the middle eigenvalue of C.
  typename Kernel::Vector_3 v2, v1, v0; ///< eigenvector of λ0 (unit): the normal; (v2, v1, v0) is right-handed
  typename Kernel::FT lambda2, lambda1, lambda0; ///< the least eigenvalue of C; λ2 >= λ1 >= λ0 >= 0
  typename Kernel::Point_3 centroid; ///< p̄
  bool valid; ///< false if the points are fewer than 3, coincident or collinear (λ1 = 0)

  /// Eq.\ 4: the surface variation σ = λ0 / (λ0 + λ1 + λ2), in [0, 1/3]; 0 when all the
  /// eigenvalues are 0.
  typename Kernel::FT surface_variation() const
  {
    const typename Kernel::FT s = lambda0 + lambda1 + lambda2;
    return s > 0 ? lambda0 / s : typename Kernel::FT(0);
  }
};

} // namespace Nonlocal_denoising

/**
   \ingroup PkgNonlocalDenoisingRef

   Covariance analysis of a neighborhood (Wang et al.\ 2008, after Pauly et al.\ 2002):
   the eigenvectors of C = Σ_k (p_k - p̄)(p_k - p̄)^T, sorted by decreasing eigenvalue, give
   the frame (v2, v1, v0); v0 is the normal of the plane through p̄ that best fits the
   points. Signs: v0 on the side of `orientation` (if non-zero), v2 such that the third
   moment of the points along it is non-negative, v1 = v0 x v2; the frame thus follows the
   points under a rigid motion.

   \tparam PointRange a range of `Kernel::Point_3` (any container with `const_iterator`).
   \tparam Kernel a model of `Kernel`; by default the kernel of the point type.

   \param points a range of `Kernel::Point_3`.
   \param orientation a vector giving the side of v0, or the null vector.

   \return the frame, its eigenvalues and the centroid p̄; `valid` is false (and the rest
   unspecified) if the points are fewer than 3, coincident or collinear.
*/
template <typename PointRange, typename Kernel = typename CGAL::Kernel_traits<
                                   typename std::iterator_traits<typename PointRange::const_iterator>::value_type>::Kernel>
Nonlocal_denoising::Local_frame<Kernel>
covariance_local_frame(const PointRange& points,
                       const typename Kernel::Vector_3& orientation = typename Kernel::Vector_3(0, 0, 0))
{
  namespace ndi = Nonlocal_denoising::internal;
  std::vector<ndi::Vec3> p;
  for(const auto& q : points)
    p.emplace_back(CGAL::to_double(q.x()), CGAL::to_double(q.y()), CGAL::to_double(q.z()));
  const ndi::Vec3 o(CGAL::to_double(orientation.x()), CGAL::to_double(orientation.y()),
                    CGAL::to_double(orientation.z()));
  const ndi::Covariance_frame f =
    ndi::covariance_frame(p.size(), [&](std::size_t j) -> const ndi::Vec3& { return p[j]; }, o);
  auto vec = [](const ndi::Vec3& v) { return typename Kernel::Vector_3(v.x(), v.y(), v.z()); };
  Nonlocal_denoising::Local_frame<Kernel> out;
  out.v2 = vec(f.v2);
  out.v1 = vec(f.v1);
  out.v0 = vec(f.v0);
  out.lambda0 = f.eigenvalues(0);
  out.lambda1 = f.eigenvalues(1);
  out.lambda2 = f.eigenvalues(2);
  out.centroid = typename Kernel::Point_3(f.centroid.x(), f.centroid.y(), f.centroid.z());
  out.valid = f.valid;
  return out;
}

} // namespace CGAL

#endif
