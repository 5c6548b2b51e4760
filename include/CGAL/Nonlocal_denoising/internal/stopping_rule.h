// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// When to stop iterating without a given number of iterations: the discrepancy principle on
// the mean move of a sample of the points.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_STOPPING_RULE_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_STOPPING_RULE_H

#include <CGAL/Nonlocal_denoising/internal/cloud.h>

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// Morozov's discrepancy principle: noise of deviation σ along the normal moves a point by
/// 0.80 σ on average, so once the points have moved by `tau` σ on average the filter has taken
/// out about what the noise put in. Stop then, or once an iteration adds less than `plateau` σ
/// to the mean move (the filter has converged below the target), or once no point is watched.
class Stopping_rule
{
  double m_tau, m_plateau, m_sigma;
  double m_last = 0;
  bool m_first = true;

public:
  Stopping_rule(double tau, double plateau, double sigma) : m_tau(tau), m_plateau(plateau), m_sigma(sigma) {}

  /// After an iteration: `moved` is the mean distance of the watched points to their input
  /// positions, `count` the number of watched points still processed. True: stop here.
  bool stop_after(double moved, std::size_t count)
  {
    const bool first = m_first;
    const double before = m_last;
    m_first = false;
    m_last = moved;
    return count == 0 || moved >= m_tau * m_sigma || (!first && moved - before < m_plateau * m_sigma);
  }
};

/// A sample of the points and their input positions, to measure how far they moved.
class Watched_points
{
  std::vector<Index> m_points;
  std::vector<Vec3> m_start;

public:
  Watched_points(const Cloud& cloud, const std::vector<Index>& sample) : m_points(sample)
  {
    for(Index i : m_points) m_start.push_back(cloud.pos[i]);
  }

  /// The mean distance of the watched points still processed to their input positions (0 if
  /// none); `count` gets their number.
  double mean_move(const Cloud& cloud, std::size_t& count) const
  {
    double sum = 0;
    count = 0;
    for(std::size_t w = 0; w < m_points.size(); ++w)
      if(cloud.processed[m_points[w]])
      {
        sum += (cloud.pos[m_points[w]] - m_start[w]).norm();
        ++count;
      }
    return count > 0 ? sum / double(count) : 0.;
  }
};

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_STOPPING_RULE_H
