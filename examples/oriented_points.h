// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// For the tutorials: a point file read into arrays, with normals from CGAL's jet fitting
// oriented by CGAL's MST; the range is the indices, so that any per-point result can go
// to a plain std::vector through CGAL::make_property_map.
#ifndef NLD_EXAMPLES_ORIENTED_POINTS_H
#define NLD_EXAMPLES_ORIENTED_POINTS_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/Nonlocal_denoising/parameters.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>

#include <algorithm>
#include <iostream>
#include <iterator>
#include <numeric>
#include <string>
#include <vector>

struct Oriented_points
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  std::vector<Kernel::Point_3> points;
  std::vector<Kernel::Vector_3> normals;
  std::vector<std::size_t> range;

  /// The point and normal maps, as a named-parameter pack of the package.
  auto maps()
  {
    return CGAL::Nonlocal_denoising::parameters::point_map(CGAL::make_property_map(points))
      .normal_map(CGAL::make_property_map(normals));
  }

  /// Reads `file` (.xyz, .off, .ply) and orients normals with k = 24; false if unreadable.
  bool read(const std::string& file)
  {
    if(!CGAL::IO::read_points(file, std::back_inserter(points)) || points.empty())
    {
      std::cerr << "cannot read points from " << file << "\n";
      return false;
    }
    normals.resize(points.size());
    range.resize(points.size());
    std::iota(range.begin(), range.end(), 0);
    CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(range, 24, maps());
    // MST moves the points it cannot orient (a disconnected graph) to the end of the range;
    // the range goes back to the input order, so that a position in it is a point's index.
    const auto unoriented = CGAL::mst_orient_normals(range, 24, maps());
    if(unoriented != range.end())
      std::cerr << std::distance(unoriented, range.end()) << " normals that MST could not orient\n";
    std::sort(range.begin(), range.end());
    return true;
  }
};

#endif
