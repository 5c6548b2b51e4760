// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The internal copy of the points and what is derived from them; its scaling and reordering.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_CLOUD_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_CLOUD_H

#include <CGAL/Nonlocal_denoising/internal/grids.h>
#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// The internal copy of the points and everything derived from them.
struct Cloud
{
  std::vector<Vec3> pos, normal, tangent;
  std::vector<double> H, radius, residual, delta;
  std::vector<double> move; // of the last update, along the normal (nonlocal_update())
  std::vector<char> finite;    // usable as data: finite coordinates
  std::vector<char> processed; // moved and reported; cleared where a fit fails
  std::vector<float> grids;   // the public compute_geometry_intensity_grids()'s
  Compact_grids compact;      // the pipeline's (compute_grids(..., compact = true))
  Neighbor_graph graph;
  std::vector<unsigned char> group; // interleaved group of each point (empty: one group; see neighbor_groups())
  unsigned groups = 1;
  double spacing = 0;
  std::vector<Index> input_index; // position of each point in the user's range (empty: the same)

  /// The position in the user's range: subsamples are taken by it, so that they do not
  /// depend on the internal order (which a rigid motion of the input changes).
  std::size_t input_position(std::size_t i) const { return input_index.empty() ? i : input_index[i]; }

  std::size_t size() const { return pos.size(); }
  void resize(std::size_t n)
  {
    pos.assign(n, Vec3::Zero());
    normal.assign(n, Vec3::Zero());
    tangent.assign(n, Vec3::Zero());
    H.assign(n, 0.);
    radius.assign(n, 0.);
    residual.assign(n, 0.);
    delta.assign(n, 0.);
    finite.assign(n, 0);
    processed.assign(n, 0);
  }
};

inline double elapsed(std::chrono::steady_clock::time_point t0)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

/// The seconds since `t`, which then moves to now (the stages of one iteration in turn).
inline double lap(std::chrono::steady_clock::time_point& t)
{
  const auto now = std::chrono::steady_clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

/// Whether the point at position `i` of the user's range is in a subsample of one point in
/// `stride`: a hash of the input position, so that the subsample does not follow any order
/// the input has (scan lines) nor the internal order.
inline bool in_subsample(std::size_t i, std::size_t stride)
{
  std::uint64_t x = std::uint64_t(i) * 0x9E3779B97F4A7C15ull;
  x ^= x >> 29;
  return x % stride == 0;
}

/// The exponent e of the power of two by which the finite positions are divided before the
/// method runs (exactly: a power of two), so that squared distances neither overflow nor
/// underflow and the grids' float intensities stay in range: 0 when the extent of the points
/// lies in [2^-64, 2^64] (ordinary input is not touched), else the extent's exponent (bounded
/// so that no scaled coordinate exceeds 2^513).
inline int normalizing_exponent(const std::vector<Vec3>& pos, const std::vector<char>& finite)
{
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  double largest = 0;
  for(std::size_t i = 0; i < pos.size(); ++i)
    if(finite[i])
    {
      lo = lo.cwiseMin(pos[i]);
      hi = hi.cwiseMax(pos[i]);
      largest = (std::max)(largest, pos[i].cwiseAbs().maxCoeff());
    }
  const double half_extent = (0.5 * hi - 0.5 * lo).maxCoeff(); // halves: no overflow
  if(!(half_extent > 0) || !std::isfinite(half_extent)) return 0; // none, or all coincident
  const int e = std::ilogb(half_extent) + 1;
  if(e >= -64 && e <= 64) return 0;
  return (std::max)(e, std::ilogb(largest) - 512);
}

/// `v[i] = v[order[i]]` (gather) or `v[order[i]] = v[i]` (scatter).
template <typename T>
void permute(std::vector<T>& v, const std::vector<Index>& order, bool scatter)
{
  if(v.size() != order.size()) return;
  std::vector<T> out(v.size());
  for(std::size_t i = 0; i < order.size(); ++i)
  {
    if(scatter) out[order[i]] = std::move(v[i]);
    else out[i] = std::move(v[order[i]]);
  }
  v.swap(out);
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_CLOUD_H
