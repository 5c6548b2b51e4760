// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_GEOMETRY_INTENSITY_SIMILARITY_H
#define CGAL_GEOMETRY_INTENSITY_SIMILARITY_H

#include <CGAL/Nonlocal_denoising/Geometry_intensity_grids.h>

#include <limits>
#include <utility>

namespace CGAL {

/**
   \ingroup PkgNonlocalDenoisingRef

   The geometry-intensity similarity of points i and j, Eq.\ 2 of Wang et al.\ (2008) on
   their grids: S_ij = Σ_o G_a(|o|) (G_i(o) - G_j(o))² over the nodes o, with a Gaussian G_a
   of width `grid_kernel_width` cells, normalized by Σ_o G_a(|o|) so that S is a weighted
   mean squared intensity difference (a squared length) that does not grow with M.
   Only nodes filled in both grids count; S is the least over the grid rotations the grids
   were built with (the in-plane axes are known up to sign).

   S_ii = 0, S_ij = S_ji, S >= 0. Returns +infinity if either grid is invalid or if the
   grids share less than a quarter of the kernel's weight.

   \param grids the grids of a point set, from `CGAL::compute_geometry_intensity_grids()`.
   \param i, j indices of two points in the range the grids were built from.

   \return S_ij, in squared input length units, or +infinity (see above).
*/
inline double geometry_intensity_similarity(const Nonlocal_denoising::Geometry_intensity_grids& grids, std::size_t i,
                                            std::size_t j)
{
  if(!grids.is_valid(i) || !grids.is_valid(j)) return std::numeric_limits<double>::infinity();
  if(j < i) std::swap(i, j);
  return Nonlocal_denoising::internal::grid_similarity(grids.data(i), grids.data(j), grids.layout());
}

} // namespace CGAL

#endif
