// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tutorial 4: mean-shift clustering in R^7 (position, normal, mean curvature), Eq. 5-7:
// the clusters bound the non-local sum of the update.
//   ./tutorial_4_mean_shift_clustering [points.xyz]
#include "oriented_points.h"

#include <CGAL/mean_shift_cluster_point_set.h>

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

  std::vector<std::size_t> cluster(points.size());
  const std::size_t count = CGAL::mean_shift_cluster_point_set<CGAL::Parallel_if_available_tag>(
    range, CGAL::make_property_map(cluster), np.mean_shift_neighbors(20));
  std::vector<std::size_t> size(count, 0);
  for(std::size_t c : cluster)
    if(c < count) ++size[c];
  std::sort(size.begin(), size.end());
  std::cout << count << " clusters; sizes: median " << size[size.size() / 2] << ", largest " << size.back() << "\n";
  return 0;
}
