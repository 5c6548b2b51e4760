// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The smallest complete use: read points, denoise them, write them with their normals.
//   ./minimal [input.xyz] [output.xyz]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/IO/write_points.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/property_map.h>

#include <iostream>
#include <utility>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef std::pair<Kernel::Point_3, Kernel::Vector_3> Point_with_normal;
namespace params = CGAL::Nonlocal_denoising::parameters;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL_NLD_DATA_DIR "/fandisk_noisy.xyz";
  const std::string output = argc > 2 ? argv[2] : "denoised.xyz";
  std::vector<Point_with_normal> points;
  auto maps = params::point_map(CGAL::First_of_pair_property_map<Point_with_normal>())
                .normal_map(CGAL::Second_of_pair_property_map<Point_with_normal>());
  if(!CGAL::IO::read_points(input, std::back_inserter(points), maps))
  {
    std::cerr << "cannot read " << input << "\n";
    return 1;
  }
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(points, maps);
  std::cout << points.size() << " points denoised in " << report.number_of_iterations << " iteration(s), "
            << report.number_of_skipped_points << " skipped\n";
  return CGAL::IO::write_points(output, points, maps.stream_precision(17)) ? 0 : 1;
}
