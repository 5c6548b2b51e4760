// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's update, stage by stage: the trilateral intensities (Eq. 3), the grids, the
// similarity-weighted non-local mean over the cluster (Eq. 1-2) and the move along the normal.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_UPDATE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_UPDATE_H

#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/grids.h>
#include <CGAL/Nonlocal_denoising/internal/intensity.h>
#include <CGAL/Nonlocal_denoising/internal/mean_shift.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>
#include <CGAL/Nonlocal_denoising/internal/settings.h>
#include <CGAL/Nonlocal_denoising/internal/sheets.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// Eq. 3 at every processed point, on its k nearest neighbors, or with `sheets` on the k
/// nearest of its graph row on its own sheet (Sheet_split: where the row reaches across a
/// thin part, the other side is shape, not noise, and Eq. 3 would pull the point towards it).
template <typename ConcurrencyTag>
bool compute_intensities(Cloud& cloud, std::size_t k, Curvature_units units, const Sheet_split* sheets,
                         Progress* progress, bool uniform = false)
{
  std::vector<char> ok(cloud.size(), 0);
  const bool done = for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    const Index* nb = cloud.graph.row(i);
    std::size_t c = (std::min)(k, cloud.graph.count(i));
    thread_local std::vector<Index> row;
    if(sheets)
    {
      c = sheets->k_nearest(i, nb, cloud.graph.count(i), k, row);
      nb = row.data();
    }
    const Intensity in = trilateral_intensity(i, cloud.pos, cloud.normal, cloud.H, nb, c, units, uniform);
    if(!in.valid) return;
    ok[i] = 1;
    cloud.delta[i] = in.delta;
  }, progress);
  if(!done) return false;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(!ok[i]) cloud.processed[i] = 0;
  return true;
}

/// Grid of every processed point (n x M² floats). `paper` is the paper's grid: the covariance
/// frame (v2, v1) of N_R(p_i), the points within M |E| (radius_neighbors(), however many), and an
/// empty node holds 0 (Eq. 2 then sums over every node, with no mask); else the frame of the
/// jet's principal direction, the graph's neighbors within a cell of the grid, empty nodes NaN.
template <typename ConcurrencyTag>
bool compute_grids(Cloud& cloud, const Grid_layout& layout, double cell, bool paper, Progress* progress,
                   bool compact = false)
{
  const std::size_t N = std::size_t(layout.nodes());
  if(compact) cloud.compact.assign(cloud.size(), int(N));
  else cloud.grids.assign(cloud.size() * N, std::numeric_limits<float>::quiet_NaN());
  const double c = (layout.M - 1) / 2.;
  const double R = paper ? layout.M * cloud.spacing : (c + 1) * cell;
  const std::vector<std::vector<Index>> within =
    paper ? radius_neighbors<ConcurrencyTag>(cloud.pos, cloud.processed, R) : std::vector<std::vector<Index>>();
  auto value = [&](std::size_t q) {
    return cloud.processed[q] ? cloud.delta[q] : std::numeric_limits<double>::quiet_NaN();
  };
  return for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    thread_local Grid_scratch scratch;
    const Index* nb = paper ? within[i].data() : cloud.graph.row(i);
    std::size_t count = 0;
    if(paper) count = within[i].size();
    else
      while(count < cloud.graph.count(i) && (cloud.pos[nb[count]] - cloud.pos[i]).norm() <= R) ++count;
    Vec3 u, v;
    if(paper)
    {
      const Covariance_frame f = covariance_frame(
        count + 1, [&](std::size_t j) -> const Vec3& { return j == count ? cloud.pos[i] : cloud.pos[nb[j]]; },
        cloud.normal[i]);
      if(!f.valid) return;
      u = f.v2;
      v = f.v1;
    }
    else
    {
      const Vec3& n = cloud.normal[i];
      u = (cloud.tangent[i] - cloud.tangent[i].dot(n) * n).normalized();
      v = n.cross(u);
    }
    // value() is NaN for unprocessed neighbors: build_grid gets only processed ones.
    thread_local std::vector<Index> kept;
    kept.clear();
    for(std::size_t j = 0; j < count; ++j)
      if(cloud.processed[nb[j]]) kept.push_back(nb[j]);
    thread_local std::vector<float> grid;
    grid.resize(N);
    float* out = compact ? grid.data() : cloud.grids.data() + i * N;
    build_grid(cloud.pos[i], u, v, i, kept.data(), kept.size(), cloud.pos, value, cell, layout, out, scratch);
    if(paper)
      for(std::size_t m = 0; m < N; ++m)
        if(!(out[m] == out[m])) out[m] = 0.f;
    if(compact) cloud.compact.store(i, grid.data());
  }, progress);
}

/// The non-local candidates of point i: itself, then, of its `k_nl` nearest neighbors, those
/// whose normal makes an acute angle with its own, or with `by_cluster` the members of its
/// mean-shift cluster among them (all members when k_nl = 0).
struct Candidates
{
  const Cloud& cloud;
  const std::vector<Index>& cluster;
  const std::vector<Index>& members;       // all points, grouped by cluster (for k_nl = 0)
  const std::vector<std::size_t>& offsets; // cluster c: members[offsets[c] .. offsets[c+1])
  std::size_t k_nl;
  bool by_cluster; // within p_i's cluster (Settings::clusters); else those of its k_nl nearest on its side

  template <typename F>
  void visit(std::size_t i, const F& f) const
  {
    f(i);
    if(k_nl == 0 && by_cluster) // the whole cluster (read_settings() makes the clusters then)
    {
      const Index c = cluster[i];
      for(std::size_t m = offsets[c]; m < offsets[c + 1]; ++m)
        if(members[m] != i && cloud.processed[members[m]]) f(members[m]);
      return;
    }
    const Index* nb = cloud.graph.row(i);
    const std::size_t c = (std::min)(k_nl, cloud.graph.count(i));
    if(by_cluster)
    {
      for(std::size_t j = 0; j < c; ++j)
        if(cluster[nb[j]] == cluster[i] && cloud.processed[nb[j]]) f(nb[j]);
      return;
    }
    // Without clusters, a neighbor whose oriented normal turns away from p_i's lies on another
    // surface (the other side of a thin part, of a fold): its intensity is not of p_i's surface.
    const Vec3& n = cloud.normal[i];
    for(std::size_t j = 0; j < c; ++j)
      if(cloud.processed[nb[j]] && n.dot(cloud.normal[nb[j]]) > 0) f(nb[j]);
  }
};

/// h² from the data: the median similarity between a point and its other candidates,
/// over about 1024 points taken at a fixed stride of the input order.
inline double data_bandwidth2(const Cloud& cloud, const Candidates& cand, const Grid_layout& layout)
{
  const std::size_t stride = (std::max)(std::size_t(1), cloud.size() / 1024);
  std::vector<double> s;
  std::vector<float> gi(std::size_t(layout.nodes()));
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.processed[i] || cloud.input_position(i) % stride != 0) continue;
    cloud.compact.load(i, gi.data());
    cand.visit(i, [&](std::size_t j) {
      if(j == i) return;
      const double S = pair_similarity(cloud.compact, gi.data(), i, j, layout);
      if(std::isfinite(S)) s.push_back(S);
    });
  }
  if(s.empty()) return 0;
  std::nth_element(s.begin(), s.begin() + s.size() / 2, s.end());
  return s[s.size() / 2];
}

/// δ'_i by the non-local sum, into `cloud.move` (0 where a point is not processed); the points
/// are not moved (apply_moves()).
template <typename ConcurrencyTag>
bool nonlocal_update(Cloud& cloud, const Candidates& cand, const Grid_layout& layout, double h2, Update_rule rule,
                     Progress* progress)
{
  cloud.move.assign(cloud.size(), 0.);
  return for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    thread_local std::vector<float> gi;
    gi.resize(std::size_t(layout.nodes()));
    cloud.compact.load(i, gi.data());
    double num = 0, den = 0;
    cand.visit(i, [&](std::size_t j) {
      double phi = 1.;
      if(j != i)
      {
        const double S = pair_similarity(cloud.compact, gi.data(), i, j, layout);
        phi = h2 > 0 ? std::exp(-S / h2) : (S == 0 ? 1. : 0.);
      }
      else if(rule == Update_rule::residual)
        return;
      if(!(phi > 0)) return;
      num += phi * cloud.delta[j];
      den += phi;
    });
    if(rule == Update_rule::paper) cloud.move[i] = num / den;
    // No similar point: the shape part of δ_i cannot be told from its noise, and the filter
    // alone would shrink the surface (a sparse region, whose grids are nearly empty): the
    // point stays.
    else cloud.move[i] = den > 0 ? cloud.delta[i] - num / den : 0.;
  }, progress);
}

/// p'_i = p_i + step δ'_i n_i at every processed point; a move that would overflow is not made,
/// and its point is no longer processed.
inline void apply_moves(Cloud& cloud, double step)
{
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.processed[i]) continue;
    const Vec3 p = cloud.pos[i] + (step * cloud.move[i]) * cloud.normal[i];
    if(p.allFinite()) cloud.pos[i] = p;
    else cloud.processed[i] = 0;
  }
}

/// The grid cell from the data: with `paper`, the grid and its node neighborhoods fill
/// the paper's N_R radius M|E|; otherwise the grid spans the trilateral neighborhood
/// (the median radius of the jet neighborhoods).
inline double default_cell(const Cloud& cloud, const Settings& s)
{
  std::vector<double> r;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i] && (s.core.empty() || s.core[cloud.input_position(i)])) r.push_back(cloud.radius[i]);
  if(s.paper || r.empty()) return 2. * s.M * cloud.spacing / (s.M + 1);
  std::nth_element(r.begin(), r.begin() + r.size() / 2, r.end());
  return 2. * r[r.size() / 2] / (s.M - 1);
}

/// Mean-shift settings; the curvature feature is made dimensionless by the mean jet
/// radius unless `paper`. The estimator's window is the whole graph row.
inline Mean_shift_settings mean_shift_settings(const Cloud& cloud, const Settings& s)
{
  Mean_shift_settings ms;
  ms.k = s.k_ms;
  ms.max_iterations = s.ms_max_iterations;
  double mean_r = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i]) { mean_r += cloud.radius[i]; ++count; }
  ms.curvature_scale = s.paper || count == 0 ? 1. : mean_r / double(count);
  return ms;
}

/// The points of each cluster, for the paper's sum over the whole cluster (k_nl = 0).
struct Cluster_table
{
  std::vector<Index> members;       // all clustered points, grouped by cluster
  std::vector<std::size_t> offsets; // cluster c: members[offsets[c] .. offsets[c+1])

  void build(const std::vector<Index>& cluster, std::size_t number_of_clusters)
  {
    const std::size_t n = cluster.size();
    offsets.assign(number_of_clusters + 1, 0);
    for(std::size_t i = 0; i < n; ++i)
      if(cluster[i] != Index(-1)) ++offsets[cluster[i] + 1];
    for(std::size_t c = 0; c < number_of_clusters; ++c) offsets[c + 1] += offsets[c];
    members.assign(offsets.back(), 0);
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for(std::size_t i = 0; i < n; ++i)
      if(cluster[i] != Index(-1)) members[fill[cluster[i]]++] = Index(i);
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_UPDATE_H
