// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Parallel loops over point indices, in chunks so that progress can be reported
// and the run interrupted from the calling thread between chunks.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_PARALLEL_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_PARALLEL_H

#include <CGAL/for_each.h>
#include <CGAL/tags.h>

#include <boost/range/irange.hpp>

#include <algorithm>
#include <cstddef>
#include <functional>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// Reports progress of the whole call in [0,1] to the user's callback and
/// remembers whether it asked to stop. Stages own a share of [0,1].
class Progress
{
  std::function<bool(double)> m_callback;
  double m_begin = 0., m_end = 1.;
  bool m_interrupted = false;

public:
  explicit Progress(std::function<bool(double)> callback) : m_callback(std::move(callback)) {}

  void enter_stage(double begin, double end) { m_begin = begin; m_end = end; }

  /// `fraction` of the current stage is done; false if the user asked to stop.
  bool report(double fraction)
  {
    if(m_interrupted) return false;
    if(m_callback && !m_callback(m_begin + (m_end - m_begin) * fraction))
      m_interrupted = true;
    return !m_interrupted;
  }

  bool interrupted() const { return m_interrupted; }

  /// A callback for one of CGAL's functions, mapped onto the current stage.
  std::function<bool(double)> stage_callback()
  {
    if(!m_callback) return std::function<bool(double)>();
    return [this](double f) { return report(f); };
  }
};

/// Calls `f(i)` for every i in [0,n), in parallel when `ConcurrencyTag` is
/// `Parallel_tag`. `f` writes only to slots of index i, so the result does not
/// depend on the tag. Returns false if interrupted through `progress`.
template <typename ConcurrencyTag, typename F>
bool for_each_index(std::size_t n, const F& f, Progress* progress = nullptr)
{
  const std::size_t chunk = progress ? std::size_t(1) << 14 : (std::max)(n, std::size_t(1));
  for(std::size_t begin = 0; begin < n; begin += chunk)
  {
    const std::size_t end = (std::min)(n, begin + chunk);
    auto range = boost::irange(begin, end);
    CGAL::for_each<ConcurrencyTag>(range, [&](std::size_t i) { f(i); return true; });
    if(progress && !progress->report(double(end) / double(n)))
      return false;
  }
  return true;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
