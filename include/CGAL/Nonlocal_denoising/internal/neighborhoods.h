// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The neighbor graph of the cloud (optionally within interleaved groups) and the screen of
// neighborhoods on which no surface can be fitted.

#ifndef CGAL_NONLOCAL_DENOISING_INTERNAL_NEIGHBORHOODS_H
#define CGAL_NONLOCAL_DENOISING_INTERNAL_NEIGHBORHOODS_H

#include <CGAL/Nonlocal_denoising/internal/cloud.h>
#include <CGAL/Nonlocal_denoising/internal/jet_fitting.h>
#include <CGAL/Nonlocal_denoising/internal/parallel.h>

#include <algorithm>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// Builds the graph and |E| (mean distance to the nearest distinct neighbor). With
/// `groups` > 1 the points fall into that many interleaved groups, each point's row holds its
/// nearest neighbors in its group (see neighbor_groups()), and |E| is `sample_spacing`,
/// measured on the noise sample. The groups are dealt along the Hilbert order of the points
/// (the order of `cloud`: point i goes to group i mod G), so that each group thins the cloud
/// evenly in space, whatever the order of the input.
template <typename ConcurrencyTag>
bool build_neighborhoods(Cloud& cloud, std::size_t K, unsigned groups, double sample_spacing, Progress* progress)
{
  CGAL_assertion(groups >= 1 && groups <= 255);
  cloud.groups = groups;
  cloud.group.clear();
  if(groups > 1)
  {
    cloud.group.resize(cloud.size());
    for(std::size_t i = 0; i < cloud.size(); ++i) cloud.group[i] = (unsigned char)(i % groups);
  }
  if(!cloud.graph.build<ConcurrencyTag>(cloud.pos, cloud.finite, K, progress, groups > 1 ? &cloud.group : nullptr, groups))
    return false;
  if(groups > 1)
  {
    cloud.spacing = sample_spacing;
    return true;
  }
  double sum = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < cloud.size(); ++i)
  {
    if(!cloud.finite[i]) continue;
    const Index* nb = cloud.graph.row(i);
    for(std::size_t j = 0; j < cloud.graph.count(i); ++j)
    {
      const double d = (cloud.pos[nb[j]] - cloud.pos[i]).norm();
      if(d > 0) { sum += d; ++count; break; }
    }
  }
  cloud.spacing = count > 0 ? sum / double(count) : 0.;
  return true;
}

/// Clears `processed` where the k-neighborhood spans no surface (coincident or collinear
/// points): no jet can be fitted there, and CGAL's estimators must not see such input.
template <typename ConcurrencyTag>
void screen_degenerate(Cloud& cloud, std::size_t k)
{
  std::vector<char> ok(cloud.size(), 0);
  for_each_index<ConcurrencyTag>(cloud.size(), [&](std::size_t i) {
    if(!cloud.processed[i]) return;
    Vec3 normal;
    const std::size_t c = (std::min)(k, cloud.graph.count(i));
    ok[i] = c >= 5 && covariance_normal(cloud.pos[i], cloud.pos, cloud.graph.row(i), c, normal);
  });
  for(std::size_t i = 0; i < cloud.size(); ++i)
    if(!ok[i]) cloud.processed[i] = 0;
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISING_INTERNAL_NEIGHBORHOODS_H
