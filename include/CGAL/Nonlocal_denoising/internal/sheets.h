// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Thin parts: the neighbors of a point on its own sheet, where a neighborhood reaches across
// a part thinner than itself.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_SHEETS_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_SHEETS_H

#include <CGAL/Nonlocal_denoising/constants.h>
#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/jet_fitting.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// A quantile measured at m = 25, 33, 49, 65, 97 (`at(i)` for the i-th), linear in 1/√m
/// between them.
template <typename At>
double interpolated_in_m(std::size_t m, const At& at)
{
  static const double ms[5] = {25, 33, 49, 65, 97};
  const double x = 1. / std::sqrt(double((std::max)(m, std::size_t(2))));
  if(double(m) <= ms[0]) return at(0);
  for(int i = 1; i < 5; ++i)
    if(double(m) <= ms[i])
    {
      const double x0 = 1. / std::sqrt(ms[i - 1]), x1 = 1. / std::sqrt(ms[i]);
      return at(i - 1) + (at(i) - at(i - 1)) * (x - x0) / (x1 - x0);
    }
  return at(4);
}

/// The 0.999 quantile of the two-sheet ratio B/W (two_sheet_ratio()) of m points of a plane
/// with Gaussian noise of deviation σ: a neighborhood on one sheet exceeds it once in a
/// thousand. `t` = σ / r, r the distance of the farthest of the m (0: noise thin against the
/// neighborhood): where the noise is as thick as the neighborhood, its nearest points in space
/// clip the heights to a flatter law than the Gaussian, which splits more often. Monte-Carlo
/// (benchmark/two_sheet_null.cpp): for t = 0, m - 1 points uniform in a disk, 20,000 trials
/// per m; the growth with t, the nearest in space of a noisy plane in bins of t of width 0.1
/// (`two_sheet_null 80000`: 105,000 to 177,000 neighborhoods per bin), as a factor over the
/// first bin, linear in t between the bins' centres.
inline double one_sheet_ratio_quantile(std::size_t m, double t = 0)
{
  static const double disk[5] = {10.948, 7.349, 5.210, 4.472, 3.544};
  static const double nearest[5][8] = {{10.657, 10.991, 10.935, 11.237, 11.512, 11.929, 11.830, 11.815},
                                       {7.509, 7.525, 7.550, 7.620, 7.998, 8.245, 8.306, 8.367},
                                       {5.143, 5.266, 5.300, 5.438, 5.679, 5.858, 5.854, 5.996},
                                       {4.260, 4.323, 4.333, 4.563, 4.747, 4.898, 4.929, 4.992},
                                       {3.468, 3.485, 3.556, 3.747, 3.903, 4.017, 4.064, 4.114}};
  const double u = (std::min)(7., (std::max)(0., (std::isfinite(t) ? t : 1.) / 0.1 - 0.5)); // bin j's centre: 0.1 j + 0.05
  const int j = (std::min)(6, int(u));
  return interpolated_in_m(m, [&](int i) {
    const double* q = nearest[i];
    return disk[i] * ((q[j] + (q[j + 1] - q[j]) * (u - j)) / q[0]); // factor 1 at t = 0
  });
}

/// The split of a neighborhood in two sheets: a quadratic jet (axis `axis`) fitted to `p` and
/// its c neighbors `nb`, its residuals split in two classes of at least constants::fewest_on_a_sheet
/// points at the split of most between-class variance B (within-class W); then, for
/// constants::two_sheet_rounds rounds, the jet refitted with one offset per class (the two sheets, one
/// shape) and the heights above that jet split again. Returns B/W of the last split (0 if no
/// jet could be fitted); `mine[j]` is 1 where nb[j] is in the class of p; `radius`, if given,
/// receives the distance of the farthest neighbor.
inline double two_sheet_ratio(const Vec3& p, const std::vector<Vec3>& pos, const Index* nb, std::size_t c,
                              const Vec3& axis, std::vector<char>& mine, double* radius = nullptr)
{
  typedef Eigen::Matrix<double, 7, 1> Row;
  // Dynamic size (6 or 7), storage on the stack: no allocation per point and round.
  typedef Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 7, 7> Small_matrix;
  typedef Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 7, 1> Small_vector;
  const std::size_t m = c + 1;
  mine.assign(c, 1);
  if(c < 2 * constants::fewest_on_a_sheet) return 0;
  const double r = farthest_distance(p, pos, nb, c);
  if(radius) *radius = r;
  if(!(r > 0) || !std::isfinite(r)) return 0;
  const Vec3 u = axis.unitOrthogonal(), v = axis.cross(u);
  thread_local std::vector<Row> rows;
  thread_local std::vector<double> z;
  thread_local std::vector<char> upper; // the class of each of the m points in the round before
  rows.resize(m);
  z.resize(m);
  upper.assign(m, 0);
  for(std::size_t j = 0; j < m; ++j)
  {
    const Vec3 d = j == 0 ? Vec3::Zero() : Vec3((pos[nb[j - 1]] - p) / r);
    const double x = d.dot(u), y = d.dot(v);
    rows[j] << 1., x, y, x * x, x * y, y * y, 0.;
    z[j] = d.dot(axis);
  }
  thread_local std::vector<std::pair<double, std::size_t>> e; // (height, 0 for p, j + 1 for nb[j])
  thread_local std::vector<double> height;
  e.resize(m);
  height.resize(m);
  for(std::size_t j = 0; j < m; ++j) e[j].second = j;
  double ratio = 0;
  std::size_t split = 0;
  for(int round = 0; round <= constants::two_sheet_rounds; ++round)
  {
    // Least squares; from the second round on with the offset of the upper class (7th column).
    const int q = round == 0 ? 6 : 7;
    Eigen::Matrix<double, 7, 7> A = Eigen::Matrix<double, 7, 7>::Zero();
    Row b = Row::Zero();
    for(std::size_t j = 0; j < m; ++j)
    {
      rows[j](6) = upper[j] ? 1. : 0.;
      add_outer_lower(A, rows[j]);
      b += z[j] * rows[j];
    }
    A.triangularView<Eigen::StrictlyUpper>() = A.transpose().triangularView<Eigen::StrictlyUpper>();
    Eigen::LDLT<Small_matrix> ldlt(Small_matrix(A.topLeftCorner(q, q)));
    if(ldlt.info() != Eigen::Success) return 0;
    const Small_vector D = ldlt.vectorD();
    if(!(D.minCoeff() > 1e-10 * D.maxCoeff())) return 0;
    const Small_vector a = ldlt.solve(Small_vector(b.head(q)));
    // The heights above the shape (the jet without the offset).
    double sum = 0, sum2 = 0;
    for(std::size_t j = 0; j < m; ++j)
    {
      height[j] = z[j] - rows[j].head(6).dot(a.head(6));
      sum += height[j];
      sum2 += height[j] * height[j];
    }
    for(std::size_t j = 0; j < m; ++j) // after the first round, in the last round's order
      e[j].first = height[e[j].second];
    // (height, j) is a total order, so any sort gives the same sequence; after the first
    // round the last round's order is nearly sorted, where an insertion sort is linear.
    if(round == 0) std::sort(e.begin(), e.end());
    else
      for(std::size_t j = 1; j < m; ++j)
        for(std::size_t i = j; i > 0 && e[i] < e[i - 1]; --i) std::swap(e[i], e[i - 1]);
    const double total = sum2 - sum * sum / double(m);
    if(!(total > 0)) return 0;
    double best = 0, below = 0;
    split = 0;
    for(std::size_t j = 0; j + 1 < constants::fewest_on_a_sheet; ++j) below += e[j].first;
    for(std::size_t s = constants::fewest_on_a_sheet; s + constants::fewest_on_a_sheet <= m; ++s)
    {
      below += e[s - 1].first; // the sum of the s lowest
      const double n1 = double(s), n2 = double(m - s), m1 = below / n1, m2 = (sum - below) / n2;
      const double B = n1 * n2 / double(m) * (m1 - m2) * (m1 - m2);
      if(B > best) { best = B; split = s; }
    }
    if(split == 0 || !(total - best > 0)) return 0;
    ratio = best / (total - best);
    bool same = round > 0;
    for(std::size_t j = 0; j < m; ++j)
    {
      same = same && upper[e[j].second] == char(j >= split);
      upper[e[j].second] = char(j >= split);
    }
    if(same) break; // the classes the fit was given: every later round would repeat this one
  }
  for(std::size_t j = 0; j < c; ++j) mine[j] = char(upper[j + 1] == upper[0]);
  return ratio;
}

/// Whether the neighborhood of `p` lies on two sheets: its two-sheet ratio (two_sheet_ratio(),
/// which fills `mine`) exceeds what one sheet with noise of deviation `sigma` (0: not known,
/// thin against the neighborhood) gives once in a thousand (one_sheet_ratio_quantile()).
inline bool on_two_sheets(const Vec3& p, const std::vector<Vec3>& pos, const Index* nb, std::size_t c,
                          const Vec3& axis, std::vector<char>& mine, double sigma = 0)
{
  double r = 0;
  const double ratio = two_sheet_ratio(p, pos, nb, c, axis, mine, &r);
  return ratio > one_sheet_ratio_quantile(c + 1, sigma > 0 && r > 0 ? sigma / r : 0.);
}

/// The neighbors of `p` on its own sheet, where a neighborhood reaches across a part thinner
/// than itself: if the two-sheet ratio of p's neighborhood (two_sheet_ratio()) exceeds what one
/// noisy sheet gives once in a thousand (one_sheet_ratio_quantile()), the class of p is its
/// sheet. `nb` is reordered: the neighbors on p's sheet first (nearest first), then the
/// others; returns the number of the first (c on one sheet).
inline std::size_t same_sheet(const Vec3& p, const std::vector<Vec3>& pos, Index* nb, std::size_t c, const Vec3& axis)
{
  thread_local std::vector<char> mine;
  if(!on_two_sheets(p, pos, nb, c, axis, mine)) return c;
  thread_local std::vector<Index> out;
  out.clear();
  for(std::size_t j = 0; j < c; ++j)
    if(mine[j]) out.push_back(nb[j]);
  const std::size_t kept = out.size();
  for(std::size_t j = 0; j < c; ++j)
    if(!mine[j]) out.push_back(nb[j]);
  std::copy(out.begin(), out.end(), nb);
  return kept;
}

/// Which neighbors in each point's graph row lie on another sheet than the point
/// (on_two_sheets(), made by split_sheets()).
struct Sheet_split
{
  std::size_t words = 0;            // 64-bit words per point
  std::vector<std::uint64_t> other; // bit j of point i's words: graph.row(i)[j] on the other sheet
  std::size_t tested = 0, split = 0; // rows tested, rows split

  bool other_sheet(std::size_t i, std::size_t j) const { return (other[i * words + j / 64] >> (j % 64)) & 1u; }

  /// The first k of point i's c neighbors `nb` (its graph row, nearest first) on its own
  /// sheet, copied into `row`; returns their number.
  std::size_t k_nearest(std::size_t i, const Index* nb, std::size_t c, std::size_t k, std::vector<Index>& row) const
  {
    row.clear();
    for(std::size_t j = 0; j < c && row.size() < k; ++j)
      if(!other_sheet(i, j)) row.push_back(nb[j]);
    return row.size();
  }
};

/// The sheets of every processed point's whole graph row (on_two_sheets(), about its normal,
/// with the noise deviation `sigma`: the input's; 0 on the filter's output, whose noise is no
/// longer that thick), or with `rows` only of the points where it is non-zero (the others are
/// not tested). Returns false if interrupted through `progress`.
template <typename ConcurrencyTag>
bool split_sheets(const Cloud& cloud, Sheet_split& split, double sigma, Progress* progress,
                  const std::vector<char>* rows = nullptr)
{
  std::size_t longest = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i) longest = (std::max)(longest, cloud.graph.count(i));
  split.words = (longest + 63) / 64;
  split.other.assign(cloud.size() * split.words, 0);
  std::vector<char> state(cloud.size(), 0); // 1 tested, 2 split
  const bool done = for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i] || (rows && !(*rows)[i])) return;
    const std::size_t c = cloud.graph.count(i);
    if(c < 2 * constants::fewest_on_a_sheet) return;
    state[i] = 1;
    thread_local std::vector<char> mine;
    if(!on_two_sheets(cloud.pos[i], cloud.pos, cloud.graph.row(i), c, cloud.normal[i], mine, sigma)) return;
    state[i] = 2;
    std::uint64_t* w = split.other.data() + i * split.words;
    for(std::size_t j = 0; j < c; ++j)
      if(!mine[j]) w[j / 64] |= std::uint64_t(1) << (j % 64);
  }, progress);
  split.tested = std::size_t(std::count_if(state.begin(), state.end(), [](char c) { return c != 0; }));
  split.split = std::size_t(std::count(state.begin(), state.end(), char(2)));
  return done;
}

/// Whether `split`, made on the input, found more rows on two sheets than one noisy sheet gives:
/// each of its `tested` rows splits falsely with probability constants::two_sheet_level, so
/// their count exceeds n p + z √(n p (1 - p)) (normal approximation, z at the same level) only
/// once in a thousand. On a cloud of one sheet the split is then not made at all; later
/// iterations are no test of it (the heights left by the filter are no longer the noise).
inline bool more_than_one_sheet(const Sheet_split& split)
{
  const double n = double(split.tested), p = constants::two_sheet_level;
  return double(split.split) > n * p + constants::two_sheet_z * std::sqrt(n * p * (1 - p));
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_SHEETS_H
