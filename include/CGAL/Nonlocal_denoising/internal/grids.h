// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Local frames, M x M geometry-intensity grids and their similarity (Eq. 2).

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_GRIDS_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_GRIDS_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#include <limits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// (v2, v1, v0): eigenvectors of the covariance of a neighborhood, eigenvalues
/// λ2 >= λ1 >= λ0; v0 estimates the normal.
struct Covariance_frame
{
  bool valid = false;
  Vec3 v2 = Vec3::UnitX(), v1 = Vec3::UnitY(), v0 = Vec3::UnitZ();
  Vec3 eigenvalues = Vec3::Zero(); // (λ0, λ1, λ2)
  Vec3 centroid = Vec3::Zero();
};

/// Covariance analysis of `points` (Section "Measuring the geometry-intensity similarity").
/// The frame is made right-handed, v0 on the side of `orientation` when it is non-zero, and
/// the sign of v2 fixed by the third moment of the points along it, so that the frame
/// moves with the points under a rigid motion.
template <typename PointAt>
Covariance_frame covariance_frame(std::size_t count, const PointAt& point_at, const Vec3& orientation)
{
  Covariance_frame f;
  if(count < 3) return f;
  Vec3 c = Vec3::Zero();
  for(std::size_t j = 0; j < count; ++j) c += point_at(j);
  c /= double(count);
  Eigen::Matrix3d C = Eigen::Matrix3d::Zero();
  for(std::size_t j = 0; j < count; ++j) { const Vec3 d = point_at(j) - c; C += d * d.transpose(); }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es(C);
  if(es.info() != Eigen::Success || !(es.eigenvalues()(2) > 0)) return f;
  f.eigenvalues = es.eigenvalues().cwiseMax(0.);
  f.v0 = es.eigenvectors().col(0);
  f.v1 = es.eigenvectors().col(1);
  f.v2 = es.eigenvectors().col(2);
  f.centroid = c;
  if(orientation.squaredNorm() > 0 && f.v0.dot(orientation) < 0) f.v0 = -f.v0;
  double m3 = 0;
  for(std::size_t j = 0; j < count; ++j) m3 += std::pow(f.v2.dot(point_at(j) - c), 3);
  if(m3 < 0) f.v2 = -f.v2;
  f.v1 = f.v0.cross(f.v2);
  f.valid = f.eigenvalues(1) > 1e-12 * f.eigenvalues(2);
  return f;
}

/// Layout of an M x M grid: node m = a*M + b sits at ((a-c)s, (b-c)s), c = (M-1)/2,
/// in the grid's plane. G_a(|o|) of Eq. 2 is normalized to sum 1 over the nodes.
struct Grid_layout
{
  int M = 9;
  double kernel_width = 2; // a of Eq. 2, in cells
  int rotations = 2;       // 1, 2 or 4 in-plane rotations compared by the similarity
  std::vector<float> node_weight;
  std::vector<int> rotated; // rotated[r*M*M + m]: node m turned by r quarter turns

  Grid_layout() = default;
  Grid_layout(int M_, double a, int rot) : M(M_), kernel_width(a), rotations(rot)
  {
    const int N = M * M;
    const double c = (M - 1) / 2.;
    node_weight.resize(N);
    double sum = 0;
    for(int m = 0; m < N; ++m)
    {
      const double x = m / M - c, y = m % M - c;
      node_weight[m] = float(std::exp(-(x * x + y * y) / (2 * a * a)));
      sum += node_weight[m];
    }
    for(float& w : node_weight) w = float(w / sum);
    rotated.resize(4 * N);
    for(int m = 0; m < N; ++m)
    {
      int x = m / M, y = m % M;
      for(int r = 0; r < 4; ++r)
      {
        rotated[r * N + m] = x * M + y;
        const int nx = M - 1 - y, ny = x; // a quarter turn about the center
        x = nx;
        y = ny;
      }
    }
  }
  int nodes() const { return M * M; }
};

/// Lane `lane` of four partial sums gets w d² and w, if d (a node's difference) is not NaN,
/// which it is where either node is empty.
inline void add_node(float* s4, float* w4, int lane, float d, float w)
{
  const bool valid = d == d;
  s4[lane] += valid ? w * d * d : 0.f;
  w4[lane] += valid ? w : 0.f;
}

/// The four partial sums added in a fixed order (the result does not depend on the machine).
inline void reduce_lanes(const float* s4, const float* w4, float& s, float& wsum)
{
  s = (s4[0] + s4[1]) + (s4[2] + s4[3]);
  wsum = (w4[0] + w4[1]) + (w4[2] + w4[3]);
}

/// One rotation: Σ w_m (a_m - b_idx(m))² and Σ w_m over the nodes filled in both, node m in
/// lane m mod 4, the nodes after the last multiple of 4 in lane 0.
template <typename Index_of>
inline void masked_sums(const float* a, const float* b, const float* w, int N, const Index_of& idx, float& s,
                        float& wsum)
{
  float s4[4] = {0, 0, 0, 0}, w4[4] = {0, 0, 0, 0};
  int m = 0;
  for(; m + 4 <= N; m += 4)
    for(int k = 0; k < 4; ++k) add_node(s4, w4, k, a[m + k] - b[idx(m + k)], w[m + k]);
  for(; m < N; ++m) add_node(s4, w4, 0, a[m] - b[idx(m)], w[m]);
  reduce_lanes(s4, w4, s, wsum);
}

/// The half turn (node m meets node N-1-m, N odd) of masked_sums, summed so that swapping the
/// two grids gives the same bits: node m and node N-1-m are added together first (the swap
/// only exchanges the two addends), in lane m mod 4 for m < (N-1)/2, the center node last
/// into lane 0. With it S_ij == S_ji exactly whatever the order of i and j (copies of a
/// point get the same similarity to a third point). `half_turn_rest` adds the pairs from
/// `from` on and the center.
inline void half_turn_rest(const float* a, const float* b, const float* w, int N, int from, float* s4, float* w4)
{
  const int half = (N - 1) / 2;
  for(int m = from; m < half; ++m)
  {
    const float d1 = a[m] - b[N - 1 - m], d2 = a[N - 1 - m] - b[m];
    const bool v1 = d1 == d1, v2 = d2 == d2; // NaN where a node is empty
    s4[m % 4] += (v1 ? w[m] * d1 * d1 : 0.f) + (v2 ? w[m] * d2 * d2 : 0.f);
    w4[m % 4] += (v1 ? w[m] : 0.f) + (v2 ? w[m] : 0.f);
  }
  add_node(s4, w4, 0, a[half] - b[half], w[half]);
}

inline void half_turn_sums(const float* a, const float* b, const float* w, int N, float& s, float& wsum)
{
  float s4[4] = {0, 0, 0, 0}, w4[4] = {0, 0, 0, 0};
  half_turn_rest(a, b, w, N, 0, s4, w4);
  reduce_lanes(s4, w4, s, wsum);
}

#if defined(__SSE2__)
/// masked_sums (identity) and half_turn_sums with SSE2, four nodes at a time: the same
/// operations in the same order as the scalar loops, so the same bits, without their
/// data-dependent branches (empty nodes are scattered: the scalar loops mispredict).
inline __m128 reversed4(const float* p) // p[3], p[2], p[1], p[0]
{
  const __m128 v = _mm_loadu_ps(p);
  return _mm_shuffle_ps(v, v, _MM_SHUFFLE(0, 1, 2, 3));
}

inline void identity_sums_sse2(const float* a, const float* b, const float* w, int N, float& s, float& wsum)
{
  __m128 s4 = _mm_setzero_ps(), w4 = _mm_setzero_ps();
  int m = 0;
  for(; m + 4 <= N; m += 4)
  {
    const __m128 d = _mm_sub_ps(_mm_loadu_ps(a + m), _mm_loadu_ps(b + m));
    const __m128 valid = _mm_cmpord_ps(d, d);
    const __m128 wv = _mm_loadu_ps(w + m);
    s4 = _mm_add_ps(s4, _mm_and_ps(valid, _mm_mul_ps(_mm_mul_ps(wv, d), d)));
    w4 = _mm_add_ps(w4, _mm_and_ps(valid, wv));
  }
  alignas(16) float sl[4], wl[4];
  _mm_store_ps(sl, s4);
  _mm_store_ps(wl, w4);
  for(; m < N; ++m) add_node(sl, wl, 0, a[m] - b[m], w[m]);
  reduce_lanes(sl, wl, s, wsum);
}

inline void half_turn_sums_sse2(const float* a, const float* b, const float* w, int N, float& s, float& wsum)
{
  const int half = (N - 1) / 2;
  __m128 s4 = _mm_setzero_ps(), w4 = _mm_setzero_ps();
  int m = 0;
  for(; m + 4 <= half; m += 4)
  {
    // lane k: node m+k against N-1-m-k, and node N-1-m-k against m+k
    const __m128 d1 = _mm_sub_ps(_mm_loadu_ps(a + m), reversed4(b + N - 4 - m));
    const __m128 d2 = _mm_sub_ps(reversed4(a + N - 4 - m), _mm_loadu_ps(b + m));
    const __m128 v1 = _mm_cmpord_ps(d1, d1), v2 = _mm_cmpord_ps(d2, d2);
    const __m128 wv = _mm_loadu_ps(w + m);
    const __m128 t1 = _mm_and_ps(v1, _mm_mul_ps(_mm_mul_ps(wv, d1), d1));
    const __m128 t2 = _mm_and_ps(v2, _mm_mul_ps(_mm_mul_ps(wv, d2), d2));
    s4 = _mm_add_ps(s4, _mm_add_ps(t1, t2));
    w4 = _mm_add_ps(w4, _mm_add_ps(_mm_and_ps(v1, wv), _mm_and_ps(v2, wv)));
  }
  alignas(16) float sl[4], wl[4];
  _mm_store_ps(sl, s4);
  _mm_store_ps(wl, w4);
  half_turn_rest(a, b, w, N, m, sl, wl);
  reduce_lanes(sl, wl, s, wsum);
}
#endif

/// Eq. 2 on two grids: S = min over the allowed rotations of
/// Σ_o G_a(|o|) (G_i(o) - G_j(o))² / Σ_o G_a(|o|), over the nodes o valid in both
/// (an empty node holds NaN). +inf when the grids overlap on less than a quarter of
/// the kernel's weight.
inline double grid_similarity(const float* gi, const float* gj, const Grid_layout& L)
{
  const int N = L.nodes();
  const float* w = L.node_weight.data();
  double best = std::numeric_limits<double>::infinity();
  auto keep = [&](float s, float wsum) {
    if(wsum >= 0.25f) best = (std::min)(best, double(s) / double(wsum));
  };
  float s, wsum;
#if defined(__SSE2__)
  identity_sums_sse2(gi, gj, w, N, s, wsum);
#else
  masked_sums(gi, gj, w, N, [](int m) { return m; }, s, wsum);
#endif
  keep(s, wsum);
  if(L.rotations >= 2)
  {
#if defined(__SSE2__)
    half_turn_sums_sse2(gi, gj, w, N, s, wsum);
#else
    half_turn_sums(gi, gj, w, N, s, wsum);
#endif
    keep(s, wsum);
  }
  if(L.rotations == 4)
    for(int r = 1; r < 4; r += 2)
    {
      const int* rot = L.rotated.data() + r * N;
      masked_sums(gi, gj, w, N, [rot](int m) { return rot[m]; }, s, wsum);
      keep(s, wsum);
    }
  return best;
}

/// Similarity of grids i and j of an array of grids, evaluated in the order (min, max)
/// so that S_ij and S_ji are the same number to the last bit.
/// The grids of a point set at 16 bits a node: node m of grid i is q[i N + m] * scale[i],
/// an empty node (NaN) is -32768, and scale[i] = max |G_i| / 32767 (quantization error at
/// most 1.5e-5 of the grid's largest value). 166 bytes a 9 x 9 grid instead of 324: the
/// grids were the largest array of the pipeline after the neighbor graph.
class Compact_grids
{
  int m_N = 0;
  std::vector<std::int16_t> m_q;
  std::vector<float> m_scale;

public:
  static constexpr std::int16_t empty = -32768;

  void assign(std::size_t n, int N)
  {
    m_N = N;
    m_q.assign(n * std::size_t(N), empty);
    m_scale.assign(n, 0.f);
  }
  void clear()
  {
    std::vector<std::int16_t>().swap(m_q);
    std::vector<float>().swap(m_scale);
  }
  std::size_t memory_bytes() const { return m_q.capacity() * sizeof(std::int16_t) + m_scale.capacity() * sizeof(float); }

  /// x rounded to the nearest integer, ties to even: `std::nearbyint()` in the default
  /// rounding mode, which with SSE2 is one instruction instead of a library call per node.
  static int nearest(float x)
  {
#if defined(__SSE2__)
    return _mm_cvtss_si32(_mm_set_ss(x));
#else
    return int(std::nearbyint(x));
#endif
  }

  /// Stores grid i from N floats (NaN: empty).
  void store(std::size_t i, const float* g)
  {
    float m = 0;
    for(int k = 0; k < m_N; ++k)
      if(std::isfinite(g[k])) m = (std::max)(m, std::abs(g[k]));
    const float scale = m > 0 ? m / 32767.f : 1.f;
    std::int16_t* q = m_q.data() + i * std::size_t(m_N);
    for(int k = 0; k < m_N; ++k)
      q[k] = std::isfinite(g[k]) ? std::int16_t(nearest((std::max)(-32767.f, (std::min)(32767.f, g[k] / scale)))) : empty;
    m_scale[i] = scale;
  }

  /// Grid i as N floats into `out` (NaN: empty); the SSE2 and scalar paths give the same bits.
  void load(std::size_t i, float* out) const
  {
    const std::int16_t* q = m_q.data() + i * std::size_t(m_N);
    const float scale = m_scale[i];
    const float nan = std::numeric_limits<float>::quiet_NaN();
    int k = 0;
#if defined(__SSE2__)
    const __m128i e = _mm_set1_epi16(empty);
    const __m128 sv = _mm_set1_ps(scale), nv = _mm_set1_ps(nan);
    for(; k + 8 <= m_N; k += 8)
    {
      const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(q + k));
      const __m128i is_empty = _mm_cmpeq_epi16(v, e);
      const __m128i lo = _mm_srai_epi32(_mm_unpacklo_epi16(v, v), 16), hi = _mm_srai_epi32(_mm_unpackhi_epi16(v, v), 16);
      const __m128 elo = _mm_castsi128_ps(_mm_unpacklo_epi16(is_empty, is_empty));
      const __m128 ehi = _mm_castsi128_ps(_mm_unpackhi_epi16(is_empty, is_empty));
      const __m128 flo = _mm_mul_ps(_mm_cvtepi32_ps(lo), sv), fhi = _mm_mul_ps(_mm_cvtepi32_ps(hi), sv);
      _mm_storeu_ps(out + k, _mm_or_ps(_mm_andnot_ps(elo, flo), _mm_and_ps(elo, nv)));
      _mm_storeu_ps(out + k + 4, _mm_or_ps(_mm_andnot_ps(ehi, fhi), _mm_and_ps(ehi, nv)));
    }
#endif
    for(; k < m_N; ++k) out[k] = q[k] == empty ? nan : float(q[k]) * scale;
  }
};

/// S_ij of two grids of a Compact_grids store, `gi` being grid i already loaded (the same
/// value for (i, j) and (j, i): the grid of the smaller index comes first).
inline double pair_similarity(const Compact_grids& grids, const float* gi, std::size_t i, std::size_t j,
                              const Grid_layout& L)
{
  thread_local std::vector<float> gj;
  const std::size_t N = std::size_t(L.nodes());
  if(gj.size() < N) gj.resize(N);
  grids.load(j, gj.data());
  return i < j ? grid_similarity(gi, gj.data(), L) : grid_similarity(gj.data(), gi, L);
}

/// The working memory of build_grid(), kept by its caller (one per thread) across calls.
struct Grid_scratch
{
  // The node, squared distance in cells and value of every projection within a cell of a
  // node, found once (the Gaussian of each node then needs the largest distance first), in
  // arrays of their own: a record per hit written field by field and read back whole stalls
  // the loads on the stores.
  std::vector<int> node;
  std::vector<double> d2, value;
  std::vector<double> sums; // per node: the largest squared distance, the weighted sum, the weights
};

/// exp(x) for x in [-2, 0] (the Gaussian weights of build_grid()) to a relative 1.3e-7, a
/// float's precision (the grids are floats, stored at 16 bits: Compact_grids): exp(x/8)
/// by its Taylor polynomial of degree 6 (remainder (1/4)^7/7! < 1.3e-8), squared three
/// times: a third of the cost of `std::exp()` (1.4 ns against 3.4 ns a call), and branch-free.
inline double gaussian_exp(double x)
{
  const double y = x * 0.125;
  double e = 1. + y * (1. + y * (1. / 2 + y * (1. / 6 + y * (1. / 24 + y * (1. / 120 + y * (1. / 720))))));
  e *= e;
  e *= e;
  return e * e;
}

/// Builds the grid of one point: the intensities `value(q)` of its neighbors,
/// projected onto the plane (axis_u, axis_v) through p, interpolated at each node g_m
/// by a Gaussian over N(g_m) = {projections within `cell` of g_m}, with σ_g = r/2,
/// r the radius of the circle about g_m enclosing N(g_m). Empty nodes get NaN.
template <typename Value>
void build_grid(const Vec3& p, const Vec3& axis_u, const Vec3& axis_v, std::size_t self, const Index* nb,
                std::size_t count, const std::vector<Vec3>& pos, const Value& value, double cell,
                const Grid_layout& L, float* out, Grid_scratch& scratch)
{
  const int M = L.M, N = L.nodes();
  const double c = (M - 1) / 2.;
  scratch.sums.assign(3 * N, 0.);
  double* rmax2 = scratch.sums.data();
  double* num = rmax2 + N;
  double* den = num + N;
  // A projection is within a cell of at most 9 nodes (a 3 x 3 block about it).
  const std::size_t most = 9 * (count + 1);
  if(scratch.node.size() < most)
  {
    scratch.node.resize(most);
    scratch.d2.resize(most);
    scratch.value.resize(most);
  }
  int* hit_node = scratch.node.data();
  double* hit_d2 = scratch.d2.data();
  double* hit_value = scratch.value.data();
  std::size_t hits = 0;
  for(std::size_t j = 0; j <= count; ++j)
  {
    const std::size_t q = j == count ? self : nb[j];
    const Vec3 d = pos[q] - p;
    const double x = d.dot(axis_u) / cell + c, y = d.dot(axis_v) / cell + c;
    const int a0 = (std::max)(0, int(std::ceil(x - 1))), a1 = (std::min)(M - 1, int(std::floor(x + 1)));
    const int b0 = (std::max)(0, int(std::ceil(y - 1))), b1 = (std::min)(M - 1, int(std::floor(y + 1)));
    if(a0 > a1 || b0 > b1) continue;
    const double v = value(q);
    for(int a = a0; a <= a1; ++a)
      for(int b = b0; b <= b1; ++b)
      {
        // Without a branch (a quarter of the block's nodes fail, unpredictably): the hit is
        // written in any case and kept by advancing the count.
        const double d2 = (x - a) * (x - a) + (y - b) * (y - b);
        hit_node[hits] = a * M + b;
        hit_d2[hits] = d2;
        hit_value[hits] = v;
        hits += d2 <= 1. ? 1 : 0;
      }
  }
  for(std::size_t h = 0; h < hits; ++h) rmax2[hit_node[h]] = (std::max)(rmax2[hit_node[h]], hit_d2[h]);
  // σ_g = r/2: w = exp(-d²/(2 (r/2)²)) = exp(-2 d²/r²), -2/r² once per node (in rmax2's place);
  // a lone point at its node (r = 0): w = 1.
  for(int m = 0; m < N; ++m) rmax2[m] = rmax2[m] > 0 ? -2 / rmax2[m] : 0.;
  for(std::size_t h = 0; h < hits; ++h)
  {
    const int m = hit_node[h];
    const double w = gaussian_exp(hit_d2[h] * rmax2[m]); // d² <= r²: in [-2, 0]
    num[m] += w * hit_value[h];
    den[m] += w;
  }
  for(int m = 0; m < N; ++m)
    out[m] = den[m] > 0 ? float(num[m] / den[m]) : std::numeric_limits<float>::quiet_NaN();
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
