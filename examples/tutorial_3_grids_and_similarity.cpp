// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tutorial 3: the local frame by covariance analysis (Eq. 4), the M x M geometry-intensity
// grids, and the similarity of two grids (Eq. 2).
//   ./tutorial_3_grids_and_similarity [points.xyz]
#include "oriented_points.h"

#include <CGAL/compute_geometry_intensity.h>
#include <CGAL/compute_geometry_intensity_grids.h>
#include <CGAL/covariance_local_frame.h>
#include <CGAL/geometry_intensity_similarity.h>

#include <algorithm>
#include <iostream>
#include <vector>

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL_NLD_DATA_DIR "/fandisk_noisy.xyz";
  Oriented_points in;
  if(!in.read(input)) return 1;
  auto& points = in.points;
  auto& normals = in.normals;
  auto& range = in.range;
  auto np = in.maps();
  std::vector<double> delta(points.size());
  CGAL::compute_geometry_intensity<CGAL::Parallel_if_available_tag>(range, CGAL::make_property_map(delta), np);

  // The frame of the 30 points nearest to point 0 (a brute-force neighborhood, for the example).
  std::vector<std::size_t> order(range);
  std::partial_sort(order.begin(), order.begin() + 30, order.end(), [&](std::size_t a, std::size_t b) {
    return CGAL::squared_distance(points[a], points[0]) < CGAL::squared_distance(points[b], points[0]);
  });
  std::vector<Oriented_points::Kernel::Point_3> neighborhood;
  for(std::size_t j = 0; j < 30; ++j) neighborhood.push_back(points[order[j]]);
  const auto frame = CGAL::covariance_local_frame(neighborhood, normals[0]);
  std::cout << "frame at point 0: v0 = " << frame.v0 << " (normal " << normals[0] << "), surface variation "
            << frame.surface_variation() << "\n";

  const auto grids = CGAL::compute_geometry_intensity_grids<CGAL::Parallel_if_available_tag>(
    range, CGAL::make_property_map(delta), np.grid_size(9));
  std::cout << grids.size() << " grids of " << grids.grid_size() << " x " << grids.grid_size() << ", cell "
            << grids.cell_size() << "\n";
  std::cout << "similarity of point 0 to itself " << CGAL::geometry_intensity_similarity(grids, 0, 0)
            << ", to its nearest neighbor " << CGAL::geometry_intensity_similarity(grids, 0, order[1])
            << ", to a far point " << CGAL::geometry_intensity_similarity(grids, 0, order.back()) << "\n";
  return 0;
}
