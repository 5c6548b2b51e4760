// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Adaptive mean-shift clustering in R^7 (position; normal and mean curvature) with
// separable normal kernels (Eq. 5-7 of the paper), over the shared k-d-tree graph.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_MEAN_SHIFT_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_MEAN_SHIFT_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <Eigen/Core>

#include <cmath>
#include <limits>
#include <numeric>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

typedef Eigen::Matrix<double, 4, 1> Vec4;

struct Mean_shift_settings
{
  std::size_t k = 20;             // h_i1 = distance to the k-th neighbor; h_i2 over the k neighbors
  std::size_t max_iterations = 50;
  double curvature_scale = 1;     // q_i = (n_i, H_i * curvature_scale)
};

struct Mean_shift_result
{
  std::vector<Index> cluster;     // per point; Index(-1) for inactive points
  std::size_t number_of_clusters = 0;
  std::vector<Vec3> mode_position;
  std::vector<Vec4> mode_feature;
};

inline Index find_root(std::vector<Index>& parent, Index i)
{
  while(parent[i] != i) { parent[i] = parent[parent[i]]; i = parent[i]; }
  return i;
}

/// Mean shift of Eq. 7 from every point. The window of the estimator at y is the anchor and
/// its graph row, the anchor being the data point nearest to y among the current window, so
/// no tree query is made per step. Points whose modes lie within half of both bandwidths of a
/// graph neighbor's mode share a cluster. Cluster ids are numbered in the order of their
/// smallest point index.
template <typename ConcurrencyTag>
bool mean_shift_clustering(const std::vector<Vec3>& pos, const std::vector<Vec3>& normals,
                           const std::vector<double>& H, const std::vector<char>& active,
                           const Neighbor_graph& graph, const Mean_shift_settings& s, double min_bandwidth,
                           Mean_shift_result& result, Progress* progress)
{
  const std::size_t n = pos.size();
  const std::size_t k = (std::min)(s.k, graph.K());
  std::vector<Vec4> q(n, Vec4::Zero());
  std::vector<double> h1(n, 1.), h2(n, 1.);
  // Per data point j: 1/(2 h_j1²), 1/(2 h_j2²) and log(1/(h_j1^5 h_j2^6)) of Eq. 6.
  std::vector<double> c1(n, 0.), c2(n, 0.), lognorm(n, 0.);
  for(std::size_t i = 0; i < n; ++i)
    if(active[i]) q[i] << normals[i], H[i] * s.curvature_scale;

  // Adaptive bandwidths from the k nearest neighbors (the pilot estimate of the paper).
  if(!for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
       if(!active[i]) return;
       const Index* nb = graph.row(i);
       const std::size_t c = (std::min)(k, graph.count(i));
       double b1 = c > 0 ? (pos[nb[c - 1]] - pos[i]).norm() : 0., b2 = 0;
       for(std::size_t j = 0; j < c; ++j) b2 = (std::max)(b2, (q[nb[j]] - q[i]).norm());
       h1[i] = (std::max)(b1, min_bandwidth);
       h2[i] = (std::max)(b2, 1e-6);
       c1[i] = 1. / (2 * h1[i] * h1[i]);
       c2[i] = 1. / (2 * h2[i] * h2[i]);
       lognorm[i] = -5 * std::log(h1[i]) - 6 * std::log(h2[i]);
     }, nullptr))
    return false;

  result.mode_position.assign(n, Vec3::Zero());
  result.mode_feature.assign(n, Vec4::Zero());
  const bool done = for_each_index<ConcurrencyTag>(n, [&](std::size_t i) {
    if(!active[i]) return;
    Vec3 yc = pos[i];
    Vec4 yq = q[i];
    std::size_t anchor = i;
    for(std::size_t it = 0; it < s.max_iterations; ++it)
    {
      const Index* nb = graph.row(anchor);
      const std::size_t c = graph.count(anchor);
      // log-weights: g(|(y-x_j)/h_j|²)/h_j^(d+2) for both components (d = 3 and 4).
      double lmax = -std::numeric_limits<double>::infinity();
      thread_local std::vector<double> lw;
      lw.resize(c + 1);
      for(std::size_t jj = 0; jj <= c; ++jj)
      {
        const std::size_t j = jj == c ? anchor : nb[jj];
        lw[jj] = lognorm[j] - (yc - pos[j]).squaredNorm() * c1[j] - (yq - q[j]).squaredNorm() * c2[j];
        lmax = (std::max)(lmax, lw[jj]);
      }
      Vec3 sc = Vec3::Zero();
      Vec4 sq = Vec4::Zero();
      double sw = 0, best_d = std::numeric_limits<double>::infinity();
      std::size_t nearest = anchor;
      for(std::size_t jj = 0; jj <= c; ++jj)
      {
        const std::size_t j = jj == c ? anchor : nb[jj];
        const double w = std::exp(lw[jj] - lmax);
        sc += w * pos[j];
        sq += w * q[j];
        sw += w;
      }
      const Vec3 nc = sc / sw;
      const Vec4 nq = sq / sw;
      const bool converged = (nc - yc).norm() < 1e-3 * h1[i] && (nq - yq).norm() < 1e-3 * h2[i];
      yc = nc;
      yq = nq;
      for(std::size_t jj = 0; jj <= c; ++jj)
      {
        const std::size_t j = jj == c ? anchor : nb[jj];
        const double d = (pos[j] - yc).squaredNorm();
        if(d < best_d) { best_d = d; nearest = j; }
      }
      anchor = nearest;
      if(converged) break;
    }
    result.mode_position[i] = yc;
    result.mode_feature[i] = yq;
  }, progress);
  if(!done) return false;

  // Merge points whose modes coincide, through graph edges.
  std::vector<Index> parent(n);
  std::iota(parent.begin(), parent.end(), Index(0));
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!active[i]) continue;
    const Index* nb = graph.row(i);
    const std::size_t c = (std::min)(k, graph.count(i));
    for(std::size_t jj = 0; jj < c; ++jj)
    {
      const std::size_t j = nb[jj];
      if((result.mode_position[i] - result.mode_position[j]).norm() < 0.5 * (std::min)(h1[i], h1[j])
         && (result.mode_feature[i] - result.mode_feature[j]).norm() < 0.5 * (std::min)(h2[i], h2[j]))
      {
        const Index a = find_root(parent, Index(i)), b = find_root(parent, Index(j));
        if(a != b) parent[(std::max)(a, b)] = (std::min)(a, b);
      }
    }
  }
  result.cluster.assign(n, Index(-1));
  std::vector<Index> label(n, Index(-1));
  result.number_of_clusters = 0;
  for(std::size_t i = 0; i < n; ++i)
  {
    if(!active[i]) continue;
    const Index root = find_root(parent, Index(i));
    if(label[root] == Index(-1)) label[root] = Index(result.number_of_clusters++);
    result.cluster[i] = label[root];
  }
  return true;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
