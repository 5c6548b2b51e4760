// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// PCL's MovingLeastSquares as a rival of the accuracy benchmark (benchmark/pcl_mls.cpp).
// Declared without any PCL or CGAL type so that PCL's headers and CGAL's never meet in one
// translation unit. Built only when CMake finds PCL (NLD_WITH_PCL).
#ifndef NLD_BENCHMARK_PCL_MLS_H
#define NLD_BENCHMARK_PCL_MLS_H

#include <array>
#include <vector>

/// Projects every point onto PCL's moving least squares surface: polynomial order 2,
/// neighbors within `radius`, PCL's default projection (SIMPLE) and Gaussian weight
/// (radius^2), no upsampling, no normals, `threads` OpenMP threads. The result has one point
/// per input point, in the input's order; a point MLS drops (fewer than 3 neighbors) keeps
/// its input position.
std::vector<std::array<double, 3>> pcl_mls(const std::vector<std::array<double, 3>>& points, double radius,
                                           int order, unsigned threads);

#endif
