// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The benchmarks' points as the package's internal cloud (every point finite), for the tools
// that call its stages directly (accuracy's noise rows, trace_iterations, noise_estimates).
#ifndef NLD_BENCHMARK_INTERNAL_CLOUD_H
#define NLD_BENCHMARK_INTERNAL_CLOUD_H

#include <CGAL/Nonlocal_denoising/internal/cloud.h>

#include <vector>

namespace sampling {

template <typename Point>
CGAL::Nonlocal_denoising::internal::Cloud internal_cloud(const std::vector<Point>& points)
{
  CGAL::Nonlocal_denoising::internal::Cloud cloud;
  cloud.resize(points.size());
  for(std::size_t i = 0; i < points.size(); ++i)
  {
    cloud.pos[i] = CGAL::Nonlocal_denoising::internal::Vec3(points[i].x(), points[i].y(), points[i].z());
    cloud.finite[i] = 1;
  }
  return cloud;
}

} // namespace sampling

#endif // NLD_BENCHMARK_INTERNAL_CLOUD_H
