// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Geometry intensity by the trilateral filter (Eq. 3 of the paper).

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_INTENSITY_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_INTENSITY_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <cmath>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// How the curvature term w_h of Eq. 3 reads |H_j - H_i|.
enum class Curvature_units
{
  input_length,        ///< the paper: |ΔH| in the units of the input (not scale-invariant)
  neighborhood_radius  ///< |ΔH| * r, r the radius of N(p_i): scale-invariant
};

struct Intensity
{
  bool valid = false;
  double delta = 0; // δ_i of Eq. 3: offset along n_i towards the filtered surface
};

/// Eq. 3: δ_i = Σ w_ij <n_i, q_ij - p_i> / Σ w_ij over the k nearest neighbors, with
/// w_ij = w_c(|q_ij - p_i|) w_s(|<n_i, q_ij - p_i>|) w_h(|H_ij - H_i|),
/// w_c, w_s Gaussian with σ_c = r/2 (r: radius of the sphere about p_i enclosing N(p_i))
/// and σ_s = standard deviation of the projections <n_i, q_ij - p_i>, and
/// w_h(x) = exp(-exp(-x²/2)); with `uniform` every w_ij = 1 (an ablation: the mean height).
inline Intensity trilateral_intensity(std::size_t i, const std::vector<Vec3>& pos, const std::vector<Vec3>& normals,
                                      const std::vector<double>& H, const Index* nb, std::size_t k,
                                      Curvature_units units, bool uniform = false)
{
  Intensity out;
  const Vec3& p = pos[i];
  const Vec3& n = normals[i];
  double r = 0, mean = 0, mean2 = 0;
  for(std::size_t j = 0; j < k; ++j)
  {
    const Vec3 d = pos[nb[j]] - p;
    r = (std::max)(r, d.norm());
    const double h = n.dot(d);
    mean += h;
    mean2 += h * h;
  }
  if(!(r > 0) || k == 0) return out;
  mean /= double(k);
  if(uniform)
  {
    out.valid = true;
    out.delta = mean;
    return out;
  }
  const double var_s = (std::max)(0., mean2 / double(k) - mean * mean);
  const double sigma_c = r / 2;
  const double inv_2sc2 = 1. / (2 * sigma_c * sigma_c);
  // σ_s = 0: every projection is equal and w_s is constant.
  const double inv_2ss2 = var_s > 1e-24 * r * r ? 1. / (2 * var_s) : 0.;
  const double h_scale = units == Curvature_units::neighborhood_radius ? r : 1.;

  double num = 0, den = 0;
  for(std::size_t j = 0; j < k; ++j)
  {
    const Vec3 d = pos[nb[j]] - p;
    const double h = n.dot(d);
    const double dH = (H[nb[j]] - H[i]) * h_scale;
    const double w = std::exp(-d.squaredNorm() * inv_2sc2 - h * h * inv_2ss2 - std::exp(-dH * dH / 2));
    num += w * h;
    den += w;
  }
  if(!(den > 0)) return out;
  out.valid = true;
  out.delta = num / den;
  return out;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
