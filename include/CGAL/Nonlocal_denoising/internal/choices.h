// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// What the data chooses when the caller does not: the neighborhood size, the neighbor groups
// of dense clouds.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_CHOICES_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_CHOICES_H

#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/noise.h>

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// The neighborhood size for a relative noise ρ = σ̂/r (r: radius of 24 neighbors): the
/// noisier, the larger, k = k_min (ρ / constants::k_rho)^constants::k_exponent within [k_min, k_max].
inline std::size_t adaptive_k(double rho)
{
  if(!(rho > 0)) return constants::k_min;
  const double k = double(constants::k_min) * std::pow(rho / constants::k_rho, constants::k_exponent);
  return std::size_t(std::lround((std::min)(double(constants::k_max), (std::max)(double(constants::k_min), k))));
}

/// round((ρ* / constants::dense_rho)²): the group count that ρ* alone asks for (neighbor_groups()).
inline double groups_by_noise(double rho_star)
{
  return std::round((rho_star / constants::dense_rho) * (rho_star / constants::dense_rho));
}

/// Into how many interleaved groups the points fall for the neighbor graph (1: none): on
/// clouds dense for their noise, counts of points span disks too small for it. With
/// ρ* = unsaturated_relative_noise(), G = groups_by_noise(ρ*), at most ⌊n / (8 K)⌋ and 255;
/// made only where the noise fills the 24-neighborhoods (`wider`, ρ on 48 neighbors, at least
/// constants::saturated_growth times ρ on 24), and at most 2 where the surface bends within
/// neighborhoods of 4 K points (`wide`) more than constants::thin_bending times their ρ (thin
/// parts, which wider neighborhoods reach across). Each group is a cloud of 1/G of the density,
/// dealt along the Hilbert order. Not with `paper_faithful` nor a given k (the caller's test).
template <typename Wider, typename Wide>
unsigned neighbor_groups(const Noise_estimate& fine, double sigma, std::size_t n_points, std::size_t K, const Wider& wider,
                         const Wide& wide)
{
  const double rho_star = unsaturated_relative_noise(fine, sigma);
  if(!(rho_star > 0) || K == 0) return 1;
  const double most = std::floor((std::min)(255., double(n_points) / double(8 * K)));
  const double g = (std::min)(most, groups_by_noise(rho_star));
  if(!(g >= 2)) return 1; // from ρ* = √1.5 dense_rho = 0.43 on
  if(!(wider().rho >= constants::saturated_growth * fine.rho)) return 1;
  if(g > 2)
  {
    const Noise_estimate w = wide();
    if(!(w.rho > 0) || !(w.bending <= constants::thin_bending * w.rho)) return 2;
  }
  return unsigned(g);
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_CHOICES_H
