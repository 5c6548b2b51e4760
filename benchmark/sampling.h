// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Uniform random points on a triangle mesh, reproducible from a seed (std::mt19937):
// a face with probability proportional to its area, then a uniform point in it.
#ifndef NLD_BENCHMARK_SAMPLING_H
#define NLD_BENCHMARK_SAMPLING_H

#include <CGAL/AABB_face_graph_triangle_primitive.h>
#include <CGAL/version.h>
#if CGAL_VERSION_NR >= 1060000000 // CGAL 6 renamed AABB_traits to AABB_traits_3 (the old header warns)
#include <CGAL/AABB_traits_3.h>
#else
#include <CGAL/AABB_traits.h>
#endif
#include <CGAL/AABB_tree.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Surface_mesh.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

namespace sampling {

/// An AABB tree of a mesh's triangles: exact point-to-triangle distances to the mesh.
#if CGAL_VERSION_NR >= 1060000000
template <typename K, typename Primitive>
using AABB_traits_of = CGAL::AABB_traits_3<K, Primitive>;
#else
template <typename K, typename Primitive>
using AABB_traits_of = CGAL::AABB_traits<K, Primitive>;
#endif
template <typename Mesh>
using Triangle_tree = CGAL::AABB_tree<AABB_traits_of<typename CGAL::Kernel_traits<typename Mesh::Point>::Kernel,
                                                     CGAL::AABB_face_graph_triangle_primitive<Mesh>>>;

/// Moves and scales the mesh into the unit sphere about its bounding box center.
template <typename Mesh>
void normalize(Mesh& mesh)
{
  typedef typename boost::property_traits<typename boost::property_map<Mesh, CGAL::vertex_point_t>::type>::value_type Point;
  typedef typename CGAL::Kernel_traits<Point>::Kernel::Vector_3 Vector;
  const CGAL::Bbox_3 b = CGAL::Polygon_mesh_processing::bbox(mesh);
  const Vector c((b.xmin() + b.xmax()) / 2, (b.ymin() + b.ymax()) / 2, (b.zmin() + b.zmax()) / 2);
  double r = 0;
  for(auto v : mesh.vertices()) r = (std::max)(r, std::sqrt((mesh.point(v) - CGAL::ORIGIN - c).squared_length()));
  for(auto v : mesh.vertices()) mesh.point(v) = CGAL::ORIGIN + (mesh.point(v) - CGAL::ORIGIN - c) / r;
}

template <typename Mesh, typename Point = typename Mesh::Point>
std::vector<Point> sample(const Mesh& mesh, std::size_t n, std::mt19937& rng)
{
  std::vector<std::array<Point, 3>> tri;
  std::vector<double> cumulative;
  double total = 0;
  for(auto f : mesh.faces())
  {
    auto h = mesh.halfedge(f);
    const Point a = mesh.point(mesh.target(h)), b = mesh.point(mesh.target(mesh.next(h))),
                c = mesh.point(mesh.target(mesh.next(mesh.next(h))));
    total += std::sqrt(CGAL::cross_product(b - a, c - a).squared_length()) / 2;
    tri.push_back({a, b, c});
    cumulative.push_back(total);
  }
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Point> out;
  out.reserve(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    const std::size_t f = std::min<std::size_t>(
      std::lower_bound(cumulative.begin(), cumulative.end(), u(rng) * total) - cumulative.begin(), tri.size() - 1);
    double s = u(rng), t = u(rng);
    if(s + t > 1) { s = 1 - s; t = 1 - t; }
    const auto& T = tri[f];
    out.push_back(T[0] + s * (T[1] - T[0]) + t * (T[2] - T[0]));
  }
  return out;
}

/// The benchmarks' noisy input: `n` points of `mesh` (normalized) drawn with `seed`, plus
/// Gaussian noise of standard deviation `noise` (a fraction of the radius) on every coordinate;
/// `noise` < 0: |noise| |E|, |E| the mean nearest-neighbor distance of the clean sample. `sigma`
/// gets the deviation used. The same draws as benchmark/accuracy.cpp (its clean sample first,
/// then its 2n reference points, then the noise from seed + 1).
template <typename Mesh, typename Point = typename Mesh::Point>
std::vector<Point> noisy_sample(const Mesh& mesh, std::size_t n, double noise, unsigned seed, double& sigma,
                                std::vector<Point>* clean_out = nullptr)
{
  typedef typename CGAL::Kernel_traits<Point>::Kernel Kernel;
  std::mt19937 sampler(seed);
  const std::vector<Point> clean = sample(mesh, n, sampler);
  if(clean_out) *clean_out = clean;
  sigma = noise;
  if(noise < 0)
  {
    typedef CGAL::Search_traits_3<Kernel> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    typename Search::Tree t(clean.begin(), clean.end());
    double e = 0;
    for(const Point& p : clean)
    {
      Search s(t, p, 2);
      auto it = s.begin();
      ++it;
      e += std::sqrt(it->second);
    }
    sigma = -noise * e / double(n);
  }
  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> g(0, sigma);
  std::vector<Point> noisy;
  for(const Point& p : clean) noisy.push_back(p + typename Kernel::Vector_3(g(rng), g(rng), g(rng)));
  return noisy;
}

} // namespace sampling

#endif
