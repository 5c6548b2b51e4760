// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The k-nearest-neighbor graph of a point set, computed once with CGAL's k-d tree
// (`Orthogonal_k_neighbor_search`) and shared by every stage and iteration.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_NEIGHBOR_GRAPH_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_NEIGHBOR_GRAPH_H

#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <CGAL/Euclidean_distance.h>
#include <CGAL/Fuzzy_sphere.h>
#include <CGAL/Kd_tree.h>
#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Splitters.h>

#include <Eigen/Core>

#include <algorithm>
#include <cstdint>
#include <iterator>
#include <memory>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

typedef Eigen::Vector3d Vec3;
typedef std::uint32_t Index;
typedef CGAL::Simple_cartesian<double> Search_kernel;

/// Property map from a point index to its position, read from a vector of positions.
struct Point_of_index
{
  typedef Index key_type;
  typedef Search_kernel::Point_3 value_type;
  typedef value_type reference;
  typedef boost::readable_property_map_tag category;
  const std::vector<Vec3>* positions;
  friend value_type get(const Point_of_index& m, Index i)
  {
    const Vec3& p = (*m.positions)[i];
    return value_type(p.x(), p.y(), p.z());
  }
};

/// Rows of K neighbor indices per point, nearest first, the point itself left out.
/// A row of a point with fewer than K other points is padded with its last entry;
/// `count(i)` gives the number of true neighbors.
class Neighbor_graph
{
  std::size_t m_K = 0;
  std::vector<Index> m_ids;
  std::vector<Index> m_count;

public:
  std::size_t K() const { return m_K; }
  std::size_t size() const { return m_count.size(); }
  const Index* row(std::size_t i) const { return m_ids.data() + i * m_K; }
  std::size_t count(std::size_t i) const { return m_count[i]; }
  std::size_t memory_bytes() const { return (m_ids.capacity() + m_count.capacity()) * sizeof(Index); }

  /// Builds the graph over the points whose `active` flag is set; rows of
  /// inactive points are empty and no row refers to an inactive point. With `group` (a group
  /// number below `groups` per point), the neighbors of a point are the nearest among the
  /// active points of its group: the groups are interleaved clouds, each of its own density.
  template <typename ConcurrencyTag>
  bool build(const std::vector<Vec3>& positions, const std::vector<char>& active, std::size_t K,
             Progress* progress, const std::vector<unsigned char>* group = nullptr, unsigned groups = 1)
  {
    return build_rows<ConcurrencyTag>(positions, active, nullptr, K, progress, group, groups);
  }

  /// Builds rows only for the points `queries` (all active): row r is the r-th query's,
  /// neighbors among all active points. `size()` is then the number of queries.
  template <typename ConcurrencyTag>
  bool build_for(const std::vector<Vec3>& positions, const std::vector<char>& active,
                 const std::vector<Index>& queries, std::size_t K, Progress* progress)
  {
    return build_rows<ConcurrencyTag>(positions, active, &queries, K, progress);
  }

private:
  template <typename ConcurrencyTag>
  bool build_rows(const std::vector<Vec3>& positions, const std::vector<char>& active,
                  const std::vector<Index>* queries, std::size_t K, Progress* progress,
                  const std::vector<unsigned char>* group = nullptr, unsigned groups = 1)
  {
    typedef CGAL::Search_traits_3<Search_kernel> Base_traits;
    typedef CGAL::Search_traits_adapter<Index, Point_of_index, Base_traits> Traits;
    typedef CGAL::Distance_adapter<Index, Point_of_index, CGAL::Euclidean_distance<Base_traits>> Distance;
    typedef CGAL::Sliding_midpoint<Traits> Splitter;
    // With the points' coordinates cached in the tree (its last parameter): the search reads
    // them in the tree's order instead of through the index map, the same distances.
    typedef CGAL::Kd_tree<Traits, Splitter, CGAL::Tag_true, CGAL::Tag_true> Tree;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits, Distance, Splitter, Tree> Search;

    const std::size_t n = positions.size();
    const std::size_t rows = queries ? queries->size() : n;
    m_K = K;
    m_ids.assign(rows * K, 0);
    m_count.assign(rows, 0);

    if(!group) groups = 1;
    Point_of_index pmap{&positions};
    std::vector<std::vector<Index>> members(groups); // the active points of each group, in one pass
    for(std::size_t i = 0; i < n; ++i)
      if(active[i])
      {
        const unsigned g = group ? (*group)[i] : 0;
        CGAL_assertion(g < groups);
        members[g].push_back(Index(i));
      }
    std::vector<std::unique_ptr<Tree>> trees(groups);
    bool any = false;
    for(unsigned g = 0; g < groups; ++g)
    {
      std::vector<Index>& indices = members[g];
      if(indices.empty()) continue;
      any = true;
      trees[g].reset(new Tree(indices.begin(), indices.end(), typename Tree::Splitter(), Traits(pmap)));
      trees[g]->template build<ConcurrencyTag>(); // CGAL 5.5: parallel with Parallel_tag, the same tree
      std::vector<Index>().swap(indices); // the tree holds its own copy
    }
    if(!any || K == 0) return true;
    Distance distance(pmap);

    return for_each_index<ConcurrencyTag>(rows, [&](std::size_t r) {
      const Index i = queries ? (*queries)[r] : Index(r);
      if(!active[i]) return;
      const Tree& tree = *trees[group ? (*group)[i] : 0]; // the group of i holds i: not empty
      Search search(tree, get(pmap, i), unsigned(K + 1), 0, true, distance);
      Index* out = m_ids.data() + r * K;
      std::size_t c = 0;
      for(auto it = search.begin(); it != search.end() && c < K; ++it)
        if(it->first != i) out[c++] = it->first;
      m_count[r] = Index(c);
      for(std::size_t j = c; j < K; ++j) out[j] = c > 0 ? out[c - 1] : i;
    }, progress);
  }
};

/// Every active point within `radius` of each active point (itself left out), nearest first:
/// the paper's N_R(p_i), which no count of neighbors bounds. Inactive points get empty rows.
template <typename ConcurrencyTag>
std::vector<std::vector<Index>> radius_neighbors(const std::vector<Vec3>& positions, const std::vector<char>& active,
                                                 double radius)
{
  typedef CGAL::Search_traits_3<Search_kernel> Base_traits;
  typedef CGAL::Search_traits_adapter<Index, Point_of_index, Base_traits> Traits;
  typedef CGAL::Kd_tree<Traits> Tree;
  typedef CGAL::Fuzzy_sphere<Traits> Sphere;
  Point_of_index pmap{&positions};
  std::vector<Index> indices;
  for(std::size_t i = 0; i < positions.size(); ++i)
    if(active[i]) indices.push_back(Index(i));
  std::vector<std::vector<Index>> rows(positions.size());
  if(indices.empty()) return rows;
  Tree tree(indices.begin(), indices.end(), typename Tree::Splitter(), Traits(pmap));
  tree.template build<ConcurrencyTag>();
  for_each_index<ConcurrencyTag>(positions.size(), [&](std::size_t i) {
    if(!active[i]) return;
    std::vector<Index>& row = rows[i];
    tree.search(std::back_inserter(row), Sphere(get(pmap, Index(i)), radius, 0., Traits(pmap)));
    row.erase(std::remove(row.begin(), row.end(), Index(i)), row.end());
    std::sort(row.begin(), row.end(), [&](Index a, Index b) {
      const double da = (positions[a] - positions[i]).squaredNorm(), db = (positions[b] - positions[i]).squaredNorm();
      return da < db || (da == db && a < b);
    });
  });
  return rows;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
