// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// A CGAL::Point_set_3 as the range: its own point and normal maps by default, and the
// outputs (mean curvature, intensity, displacement) as properties of the set,
// written with it to a PLY file (scalar fields in CloudCompare and MeshLab).
//   ./point_set_3 [input.xyz|.off|.ply] [output.ply]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3> Point_set;
namespace params = CGAL::Nonlocal_denoising::parameters;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL_NLD_DATA_DIR "/fandisk_noisy.xyz";
  const std::string output = argc > 2 ? argv[2] : "denoised_with_properties.ply";

  // CGAL's reader of a Point_set_3 (by the extension; normals if the file has them).
  Point_set points;
  if(!CGAL::IO::read_point_set(input, points) || points.empty())
  {
    std::cerr << "cannot read points from " << input << "\n";
    return 1;
  }
  // With a normal map, the set receives the denoised points' normals (without one, none is added).
  points.add_normal_map();

  // The outputs, as properties of the set; the names become PLY property names.
  auto curvature = points.add_property_map<double>("mean_curvature", 0.).first;
  auto intensity = points.add_property_map<double>("intensity", 0.).first;
  auto displacement = points.add_property_map<double>("displacement", 0.).first;

  // No point_map or normal_map: those of the Point_set_3, as in CGAL's own functions.
  const CGAL::Nonlocal_denoising::Report report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    points, params::mean_curvature_map(curvature)
              .geometry_intensity_map(intensity)
              .displacement_map(displacement));

  double largest_move = 0;
  for(Point_set::Index i : points) largest_move = (std::max)(largest_move, std::abs(displacement[i]));
  std::cout << points.size() << " points, "
            << report.number_of_iterations << " iteration(s), largest move " << largest_move << "\n";

  // CGAL's writer of a Point_set_3: positions, normals and every property above.
  if(!CGAL::IO::write_point_set(output, points, CGAL::parameters::stream_precision(17)))
  {
    std::cerr << "cannot write " << output << "\n";
    return 1;
  }
  std::cout << "wrote " << output << " with the properties mean_curvature, intensity, displacement\n";
  return 0;
}
