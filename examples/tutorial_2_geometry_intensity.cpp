// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tutorial 2: the geometry intensity δ_i of the trilateral filter (Eq. 3), the offset along
// the normal from p_i to a weighted mean of its neighbors.
//   ./tutorial_2_geometry_intensity [points.xyz]
#include "oriented_points.h"

#include <CGAL/compute_geometry_intensity.h>

#include <cmath>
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

  // The curvature term w_h needs H: given here through mean_curvature_map it would be
  // read; absent, the function estimates it by jet fitting.
  std::vector<double> delta(points.size());
  CGAL::compute_geometry_intensity<CGAL::Parallel_if_available_tag>(range, CGAL::make_property_map(delta),
                                                                    np.number_of_neighbors(24));
  double rms = 0;
  for(double d : delta) rms += d * d;
  rms = std::sqrt(rms / delta.size());
  std::cout << "RMS geometry intensity " << rms << " (the input's noise is 0.01)\n";

  // p_i + δ_i n_i is the trilateral filter's position: the local filter alone.
  for(std::size_t i = 0; i < points.size(); ++i) points[i] = points[i] + delta[i] * normals[i];
  std::cout << "moved every point by its intensity: the trilateral filter\n";
  return 0;
}
