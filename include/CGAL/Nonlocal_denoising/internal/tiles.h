// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Spatial tiles of a cloud too large for memory: a k-d partition of a uniform sample of the
// points into boxes, each processed with a halo around it; the orientation of the tiles'
// normals made consistent from the halos where they overlap.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_TILES_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_TILES_H

#include <CGAL/Nonlocal_denoising/internal/neighbor_graph.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <numeric>
#include <utility>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// A k-d partition of space into tiles (the leaves): every finite point is inside exactly one
/// (lo <= x < hi on each axis; the outer leaves reach infinity), and within `halo` of others.
struct Tile_tree
{
  struct Node
  {
    int axis = -1;      // -1: a leaf
    double value = 0;   // left: x[axis] < value
    int left = -1, right = -1;
    int tile = -1;      // a leaf's tile number
    Vec3 lo = Vec3::Constant(-std::numeric_limits<double>::infinity());
    Vec3 hi = Vec3::Constant(std::numeric_limits<double>::infinity());
  };
  std::vector<Node> nodes;
  std::vector<int> leaves{0}; // tile -> node
  Tile_tree() : nodes(1) { nodes[0].tile = 0; }

  std::size_t size() const { return leaves.size(); }

  /// The tile of p (the leaf whose box holds it).
  int owner(const Vec3& p) const
  {
    int v = 0;
    while(nodes[v].axis >= 0) v = p[nodes[v].axis] < nodes[v].value ? nodes[v].left : nodes[v].right;
    return nodes[v].tile;
  }

  /// Calls f(tile) for each tile whose box widened by `halo` holds p.
  template <typename F>
  void within(const Vec3& p, double halo, const F& f, int v = 0) const
  {
    const Node& n = nodes[v];
    if(n.axis < 0) { f(n.tile); return; }
    if(p[n.axis] < n.value + halo) within(p, halo, f, n.left);
    if(p[n.axis] >= n.value - halo) within(p, halo, f, n.right);
  }

  /// Splits tile t at x[axis] = value: t keeps the left half, the new tile (returned) the right.
  int split(int t, int axis, double value)
  {
    const int v = leaves[t];
    Node left = nodes[v], right = nodes[v];
    left.hi[axis] = value;
    right.lo[axis] = value;
    right.tile = int(leaves.size());
    nodes[v].axis = axis;
    nodes[v].value = value;
    nodes[v].tile = -1;
    nodes[v].left = int(nodes.size());
    nodes.push_back(left);
    nodes[v].right = int(nodes.size());
    nodes.push_back(right);
    leaves[t] = nodes[v].left;
    leaves.push_back(nodes[v].right);
    return right.tile;
  }

  bool inside(int t, const Vec3& p, double halo) const
  {
    const Node& n = nodes[leaves[t]];
    for(int a = 0; a < 3; ++a)
      if(!(p[a] >= n.lo[a] - halo && p[a] < n.hi[a] + halo)) return false;
    return true;
  }
};

/// Cuts `sample` (a uniform sample of the finite points, each standing for `weight` points)
/// until every tile widened by `halo` holds at most `capacity` points, and there are at least
/// `min_tiles`: the tile of most points (halo included) is split at the median of its sample
/// on its longest axis. A tile holds at least the cube of half-side `halo` about any of its
/// points (its halo, were it cut down to that point): once a tile must be cut for the bound,
/// returns false if about one of 64 points spread over the sample that cube holds more than
/// half of `capacity` (tiles that fit could then hold fewer of their own points than of halo
/// points); and if a tile too large has fewer than 2 points of the sample.
inline bool cut_tiles(Tile_tree& tree, const std::vector<Vec3>& sample, double weight, double halo, double capacity,
                      std::size_t min_tiles)
{
  auto halo_fits = [&] {
    for(std::size_t s = 0; s < sample.size(); s += (std::max)(std::size_t(1), sample.size() / 64))
    {
      std::size_t c = 0;
      for(const Vec3& p : sample) c += (p - sample[s]).cwiseAbs().maxCoeff() <= halo ? 1 : 0;
      if(double(c) * weight > 0.5 * capacity) return false;
    }
    return true;
  };
  bool probed = false;
  auto load = [&](int t) {
    std::size_t c = 0;
    for(const Vec3& p : sample)
      if(tree.inside(t, p, halo)) ++c;
    return double(c) * weight;
  };
  std::vector<double> loads(tree.size());
  for(std::size_t t = 0; t < tree.size(); ++t) loads[t] = load(int(t));
  for(;;)
  {
    const int t = int(std::max_element(loads.begin(), loads.end()) - loads.begin());
    if(loads[t] <= capacity && tree.size() >= min_tiles) return true;
    if(loads[t] > capacity && !probed)
    {
      if(!halo_fits()) return false;
      probed = true;
    }
    std::vector<Vec3> mine;
    for(const Vec3& p : sample)
      if(tree.inside(t, p, 0)) mine.push_back(p);
    if(mine.size() < 2) return false;
    Vec3 lo = mine[0], hi = mine[0];
    for(const Vec3& p : mine) { lo = lo.cwiseMin(p); hi = hi.cwiseMax(p); }
    int axis;
    (hi - lo).maxCoeff(&axis);
    std::vector<double> x;
    x.reserve(mine.size());
    for(const Vec3& p : mine) x.push_back(p[axis]);
    std::nth_element(x.begin(), x.begin() + std::ptrdiff_t(x.size() / 2), x.end());
    const double value = x[x.size() / 2];
    if(!(value > lo[axis])) return false; // all on one plane along that axis
    const int u = tree.split(t, axis, value);
    loads[t] = load(t);
    loads.push_back(load(u));
  }
}

/// Whether the normals of two tiles point the same way: votes from the points of one tile's
/// halo, each +1 (its normal agrees with its owner's) or -1, per pair of tiles; then a flip
/// per tile, greedily along the pairs of largest |vote| (a maximum spanning forest, as
/// mst_orient_normals() does for points), tile 0 of each component unflipped.
class Tile_orientation
{
  std::map<std::pair<int, int>, long> m_votes;

public:
  void vote(int a, int b, bool agree)
  {
    if(a == b) return;
    m_votes[std::make_pair((std::min)(a, b), (std::max)(a, b))] += agree ? 1 : -1;
  }

  std::vector<char> flips(std::size_t tiles) const
  {
    std::vector<int> parent(tiles);
    std::vector<char> parity(tiles, 0); // relative to the parent
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&](int v, char& p) {
      p = 0;
      while(parent[v] != v) { p ^= parity[v]; v = parent[v]; }
      return v;
    };
    std::vector<std::pair<std::pair<int, int>, long>> edges(m_votes.begin(), m_votes.end());
    std::stable_sort(edges.begin(), edges.end(), [](const auto& a, const auto& b) {
      return std::abs(a.second) > std::abs(b.second);
    });
    for(const auto& e : edges)
    {
      if(e.second == 0) continue;
      char pa, pb;
      const int ra = find(e.first.first, pa), rb = find(e.first.second, pb);
      if(ra == rb) continue;
      const char want = e.second < 0 ? 1 : 0; // flip(a) xor flip(b)
      // Attach the larger-numbered root under the smaller: tile 0's side wins.
      const int lo = (std::min)(ra, rb), hi = (std::max)(ra, rb);
      parent[hi] = lo;
      parity[hi] = char(pa ^ pb ^ want);
    }
    std::vector<char> flip(tiles);
    for(std::size_t t = 0; t < tiles; ++t)
    {
      char p;
      find(int(t), p);
      flip[t] = p;
    }
    return flip;
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_TILES_H
