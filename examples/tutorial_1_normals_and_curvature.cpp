// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tutorial 1: oriented normals (CGAL's jet fitting and MST) and the mean curvature H_i.
//   ./tutorial_1_normals_and_curvature [points.xyz]
#include "oriented_points.h"

#include <CGAL/jet_estimate_mean_curvatures.h>

#include <algorithm>
#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL_NLD_DATA_DIR "/fandisk_noisy.xyz";
  Oriented_points in;
  if(!in.read(input)) return 1;
  auto& points = in.points;
  auto& range = in.range;
  auto np = in.maps();

  std::vector<double> H(points.size());
  const std::size_t failed =
    CGAL::jet_estimate_mean_curvatures<CGAL::Parallel_if_available_tag>(range, CGAL::make_property_map(H), np);

  std::vector<double> sorted = H;
  std::sort(sorted.begin(), sorted.end());
  std::cout << points.size() << " points, " << failed << " without a jet\n"
            << "mean curvature H: 5% " << sorted[sorted.size() / 20] << ", median " << sorted[sorted.size() / 2]
            << ", 95% " << sorted[sorted.size() * 19 / 20] << " (unit sphere: 1)\n";
  return 0;
}
