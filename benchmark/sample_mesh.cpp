// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Samples a triangle mesh for the benchmarks and the bundled example data:
//   sample_mesh mesh.off N noise seed noisy.xyz [clean.xyz]
// The mesh is scaled into the unit bounding sphere (centered on its bounding box);
// N points are drawn uniformly on its surface (benchmark/sampling.h)
// with the seed, and Gaussian noise of standard deviation `noise` (a fraction of the
// radius, 1) is added to every coordinate.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include "sampling.h"

#include <fstream>
#include <iostream>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc < 6)
  {
    std::cerr << "usage: sample_mesh mesh.off N noise seed noisy.xyz [clean.xyz]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.number_of_faces() == 0)
  {
    std::cerr << "sample_mesh: cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  const std::size_t n = std::stoul(argv[2]);
  const double noise = std::stod(argv[3]);
  const unsigned seed = unsigned(std::stoul(argv[4]));
  sampling::normalize(mesh);
  std::mt19937 rng(seed);
  const std::vector<K::Point_3> points = sampling::sample(mesh, n, rng);
  std::normal_distribution<double> g(0, noise);
  std::ofstream noisy(argv[5]);
  std::ofstream clean(argc > 6 ? argv[6] : "/dev/null");
  noisy.precision(10);
  clean.precision(10);
  for(const K::Point_3& p : points)
  {
    clean << p << "\n";
    noisy << p.x() + g(rng) << " " << p.y() + g(rng) << " " << p.z() + g(rng) << "\n";
  }
  return noisy ? 0 : 1;
}
