// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Normals and curvatures: CGAL's jet normals and MST orientation, and the package's own
// jet fits (normal, mean curvature, principal direction) of every iteration.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_NORMALS_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_NORMALS_H

#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/jet_fitting.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>
#include <CGAL/Nonlocal_denoising/internal/sheets.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Monge_via_jet_fitting.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/pca_estimate_normals.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cstdint>
#include <functional>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// Orients `cloud.normal` at the processed points: CGAL's `mst_orient_normals()` on a
/// Riemannian graph of `mst_k` neighbors over at most `mst_points` of them (see
/// cgal_normals()), then the others by the votes of their oriented neighbors among the first
/// `k` of their graph row.
template <typename ConcurrencyTag>
void orient_normals(Cloud& cloud, std::size_t k, std::size_t mst_k, std::size_t mst_points)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  const std::size_t n_processed =
    std::size_t(std::count_if(cloud.processed.begin(), cloud.processed.end(), [](char c) { return c != 0; }));
  const std::size_t stride = mst_points > 0 ? (n_processed + mst_points - 1) / mst_points : 1;
  std::vector<std::size_t> mst_range;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i] && (stride == 1 || in_subsample(cloud.input_position(i), stride))) mst_range.push_back(i);
  std::vector<char> oriented(cloud.size(), 0);
  if(mst_range.size() > mst_k)
  {
    // MST's copies of the points it sees, by their place in mst_range.
    std::vector<Epick::Point_3> points;
    std::vector<Epick::Vector_3> normals;
    std::vector<std::size_t> local(mst_range.size());
    for(std::size_t j = 0; j < mst_range.size(); ++j)
    {
      const std::size_t i = mst_range[j];
      points.push_back(Epick::Point_3(cloud.pos[i].x(), cloud.pos[i].y(), cloud.pos[i].z()));
      normals.push_back(Epick::Vector_3(cloud.normal[i].x(), cloud.normal[i].y(), cloud.normal[i].z()));
      local[j] = j;
    }
    auto pmap = CGAL::make_property_map(points);
    auto nmap = CGAL::make_property_map(normals);
    // MST moves the points it oriented to the front of its range.
    const auto end = CGAL::mst_orient_normals(local, unsigned(mst_k), CGAL::parameters::point_map(pmap).normal_map(nmap));
    for(auto it = local.begin(); it != end; ++it)
    {
      const std::size_t i = mst_range[*it];
      oriented[i] = 1;
      cloud.normal[i] = Vec3(normals[*it].x(), normals[*it].y(), normals[*it].z());
    }
  }
  std::vector<std::size_t>().swap(mst_range);
  std::vector<char> next(oriented);
  for(;;)
  {
    for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
      if(!cloud.processed[i] || oriented[i]) return;
      const Index* nb = cloud.graph.row(i);
      const std::size_t c = (std::min)(k, cloud.graph.count(i));
      double vote = 0;
      for(std::size_t j = 0; j < c; ++j)
        if(oriented[nb[j]]) vote += cloud.normal[i].dot(cloud.normal[nb[j]]);
      if(vote == 0) return;
      if(vote < 0) cloud.normal[i] = -cloud.normal[i];
      next[i] = 1;
    });
    if(next == oriented) break; // this pass oriented no point
    oriented = next;
  }
}

/// The jet normal of CGAL's `jet_estimate_normals()` at every processed point, made from the
/// neighbor graph instead of a second k-d tree: CGAL's `Monge_via_jet_fitting` (degree 2,
/// Monge degree 1, CGAL's SVD traits: the fit `jet_estimate_normals()` makes) on the point and
/// the first `k` processed points of its graph row, the same points in the same order as
/// CGAL's own search gives, up to ties of distance (the point first, then its k nearest,
/// nearest first; with groups, the nearest of its group). Where screen_degenerate() left
/// points of a full row out, the fit has fewer than k + 1 points (CGAL's search, on the
/// processed points only, reached further). Zero where the fit fails. Returns false if
/// interrupted.
template <typename ConcurrencyTag>
bool cgal_jet_normals(const Cloud& cloud, std::size_t k, std::vector<Vec3>& normals, Progress& progress)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  typedef CGAL::Monge_via_jet_fitting<Epick> Monge_fit;
  normals.assign(cloud.size(), Vec3::Zero());
  return for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    thread_local std::vector<Epick::Point_3> points;
    points.clear();
    const Vec3& p = cloud.pos[i];
    points.push_back(Epick::Point_3(p.x(), p.y(), p.z()));
    const Index* nb = cloud.graph.row(i);
    for(std::size_t j = 0; j < cloud.graph.count(i) && points.size() <= k; ++j)
      if(cloud.processed[nb[j]])
      {
        const Vec3& q = cloud.pos[nb[j]];
        points.push_back(Epick::Point_3(q.x(), q.y(), q.z()));
      }
    if(points.size() < 6) return; // a quadratic jet has 6 coefficients
    Monge_fit fit;
    const Monge_fit::Monge_form form = fit(points.begin(), points.end(), 2, 1);
    const Epick::Vector_3 n = form.normal_direction();
    normals[i] = Vec3(n.x(), n.y(), n.z());
  }, &progress);
}

/// Normals by CGAL's jet fitting as `jet_estimate_normals()` makes them on `k` neighbors
/// (cgal_jet_normals(), on the graph; or with `pca`, CGAL's `pca_estimate_normals()`: the
/// paper's covariance v0), oriented by `mst_orient_normals()` on a Riemannian graph of `mst_k`
/// neighbors (see orient_normals()).
/// With interleaved groups, each group on its own. MST sees at most `mst_points` points:
/// beyond, a subsample of one point in `stride` (see in_subsample()), since CGAL's Riemannian
/// graph and MST are memory-hungry and sequential; the other points then take, pass after pass,
/// the side of their oriented neighbors among the first k of their graph row (a pass sees only
/// what the passes before it oriented, so the result does not depend on the tag). Points
/// nothing reaches keep their jet normal with its sign as fitted.
template <typename ConcurrencyTag>
bool cgal_normals(Cloud& cloud, std::size_t k, std::size_t mst_k, std::size_t mst_points, Progress& progress,
                  bool pca = false)
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Epick;
  std::vector<std::size_t> range;
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(cloud.processed[i]) range.push_back(i);
  if(range.size() <= k)
  {
    // Too few fit-able points for CGAL's estimation: none can be processed.
    std::fill(cloud.processed.begin(), cloud.processed.end(), char(0));
    return true;
  }
  // With interleaved groups (neighbor_groups()), each group on its own: CGAL's jets then see
  // the neighbors every other stage sees (and screen_degenerate() screened), the nearest of
  // the point's group. A group with too few points for a jet: its points are not processed.
  if(cloud.groups > 1)
  {
    std::vector<std::size_t> members(cloud.groups, 0);
    for(std::size_t i : range) ++members[cloud.group[i]];
    for(std::size_t i : range)
      if(members[cloud.group[i]] <= k) cloud.processed[i] = 0;
  }
  std::vector<Vec3> normals;
  if(pca)
  {
    std::vector<Epick::Point_3> points(cloud.size());
    std::vector<Epick::Vector_3> pca_normals(cloud.size(), Epick::Vector_3(0, 0, 0));
    for(std::size_t i : range) points[i] = Epick::Point_3(cloud.pos[i].x(), cloud.pos[i].y(), cloud.pos[i].z());
    auto pmap = CGAL::make_property_map(points);
    auto nmap = CGAL::make_property_map(pca_normals);
    for(unsigned g = 0; g < cloud.groups; ++g)
    {
      std::vector<std::size_t> part;
      for(std::size_t i : range)
        if(cloud.processed[i] && (cloud.groups == 1 || cloud.group[i] == g)) part.push_back(i);
      if(part.empty()) continue;
      const std::function<bool(double)> whole = progress.stage_callback();
      const double G = double(cloud.groups);
      const std::function<bool(double)> cb =
        whole ? std::function<bool(double)>([&whole, g, G](double f) { return whole((g + f) / G); }) : whole;
      // By reference: CGAL 5.5's functions bind `const std::function<bool(double)>&` to the copy
      // of the callback that `get_parameter()` returns, a temporary that dies at once (ASan:
      // stack-use-after-scope, whether a callback was given or not). A `std::reference_wrapper`
      // converts to a reference to `cb` itself, which outlives the call.
      const auto np = CGAL::parameters::point_map(pmap).normal_map(nmap).callback(std::cref(cb));
      CGAL::pca_estimate_normals<ConcurrencyTag>(part, unsigned(k), np);
      if(progress.interrupted()) return false;
    }
    normals.assign(cloud.size(), Vec3::Zero());
    for(std::size_t i : range) normals[i] = Vec3(pca_normals[i].x(), pca_normals[i].y(), pca_normals[i].z());
  }
  else if(!cgal_jet_normals<ConcurrencyTag>(cloud, k, normals, progress))
    return false;

  for(std::size_t i : range)
  {
    if(!cloud.processed[i]) continue;
    const Vec3& n = normals[i];
    const double len = n.norm();
    if(len > 0 && n.allFinite()) cloud.normal[i] = n / len;
    else cloud.processed[i] = 0;
  }
  std::vector<Vec3>().swap(normals);
  orient_normals<ConcurrencyTag>(cloud, k, mst_k, mst_points);
  return true;
}

/// Jet fits at every processed point: curvature always; the normal too when
/// `update_normals`, oriented like the previous normal (the jet's, or with
/// `covariance_normals` the covariance v0 of the same neighbors). With `sheets`, on the k
/// nearest of the point's graph row on its own sheet (Sheet_split).
template <typename ConcurrencyTag>
bool fit_jets(Cloud& cloud, std::size_t k, bool update_normals, Progress* progress, bool keep_failures = false,
              bool covariance_normals = false, const Sheet_split* sheets = nullptr)
{
  // In place: the fit at i reads the positions and the normal of i alone.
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
    Jet jet = fit_jet(cloud.pos[i], cloud.pos, nb, c, cloud.normal[i]);
    if(!jet.valid && sheets) // too few distinct points on the sheet (copies of points): the k nearest
    {
      nb = cloud.graph.row(i);
      c = (std::min)(k, cloud.graph.count(i));
      jet = fit_jet(cloud.pos[i], cloud.pos, nb, c, cloud.normal[i]);
    }
    if(!jet.valid) return;
    ok[i] = 1;
    // The fit's normal lies on the side of the axis it was given: the previous normal. With
    // `covariance_normals` (the paper's), the normal is v0 of the neighborhood instead (Eq. 4),
    // turned to the previous normal's side.
    Vec3 n = jet.normal;
    if(update_normals && covariance_normals)
    {
      if(!covariance_normal(cloud.pos[i], cloud.pos, nb, c, n)) return;
      if(n.dot(cloud.normal[i]) < 0) n = -n;
    }
    const Vec3& reference = update_normals ? n : cloud.normal[i];
    const double sign = jet.normal.dot(reference) >= 0 ? 1. : -1.;
    if(update_normals) cloud.normal[i] = n;
    cloud.H[i] = sign * jet.mean_curvature;
    cloud.tangent[i] = jet.principal_direction;
    cloud.radius[i] = jet.radius;
    cloud.residual[i] = jet.residual;
  }, progress);
  if(!done) return false;
  if(!keep_failures)
    for(std::size_t i = 0; i < cloud.size(); ++i)
      if(!ok[i]) cloud.processed[i] = 0;
  return true;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_NORMALS_H
