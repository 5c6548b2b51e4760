// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The error after every iteration: for studying stopping rules, on the same inputs as
// benchmark/accuracy.cpp, without rerunning the method for each count.
//
//   trace_iterations MESH NAME N NOISE SEED K T [CSV]
//
// Samples N points on the mesh (unit bounding sphere) with SEED and adds Gaussian noise NOISE
// (a fraction of the radius; negative: |NOISE| |E|), as accuracy.cpp does. Runs the method with
// number_of_neighbors K (0: from the data) for T iterations and writes, after each iteration
// (0: the input), the mean squared distance to the mesh of the processed points (p2m, x 1e-4)
// and the mean squared distance of the clean sample to them (x 1e-4); then the default call
// (K as given), with the iteration count its rule chose and its p2m, as the row `it = -1`.
#include "sampling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <fstream>
#include <iostream>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Parallel_if_available_tag Tag;
namespace ndi = CGAL::Nonlocal_denoising::internal;

int main(int argc, char** argv)
{
  if(argc < 8)
  {
    std::cerr << "usage: trace_iterations MESH NAME N NOISE SEED K T [CSV]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.number_of_faces() == 0 || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "trace_iterations: cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  const std::string name = argv[2];
  const std::size_t n = std::stoul(argv[3]);
  const double noise_arg = std::stod(argv[4]);
  const unsigned seed = unsigned(std::stoul(argv[5]));
  const std::size_t k = std::stoul(argv[6]);
  const unsigned T = unsigned(std::stoul(argv[7]));
  std::ofstream csv_file;
  if(argc > 8) csv_file.open(argv[8], std::ios::app);
  std::ostream& csv = argc > 8 ? csv_file : std::cout;

  sampling::normalize(mesh);
  double sigma = 0;
  std::vector<Point> clean;
  const std::vector<Point> noisy = sampling::noisy_sample(mesh, n, noise_arg, seed, sigma, &clean);
  sampling::Triangle_tree<Mesh> tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  auto p2m = [&](const std::vector<ndi::Vec3>& pos, const std::vector<char>& which) {
    double s = 0;
    std::size_t m = 0;
    for(std::size_t i = 0; i < pos.size(); ++i)
      if(which[i])
      {
        s += CGAL::squared_distance(Point(pos[i].x(), pos[i].y(), pos[i].z()),
                                    tree.closest_point(Point(pos[i].x(), pos[i].y(), pos[i].z())));
        ++m;
      }
    return m > 0 ? s / double(m) : 0.;
  };

  ndi::Cloud cloud;
  cloud.resize(noisy.size());
  for(std::size_t i = 0; i < noisy.size(); ++i)
  {
    cloud.pos[i] = ndi::Vec3(noisy[i].x(), noisy[i].y(), noisy[i].z());
    cloud.finite[i] = 1;
  }
  ndi::Settings s;
  s.k = k;
  s.iterations = T;
  std::vector<double> errors, reverse; // p2m, and the clean sample's to the moved points
  auto clean_to = [&](const std::vector<ndi::Vec3>& pos, const std::vector<char>& which) {
    std::vector<Point> pts;
    for(std::size_t i = 0; i < pos.size(); ++i)
      if(which[i]) pts.push_back(Point(pos[i].x(), pos[i].y(), pos[i].z()));
    typedef CGAL::Search_traits_3<K> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    Search::Tree t(pts.begin(), pts.end());
    double sum = 0;
    for(const Point& p : clean) sum += Search(t, p, 1).begin()->second;
    return sum / double(clean.size());
  };
  s.observer = [&](unsigned int, const ndi::Cloud& c) {
    errors.push_back(p2m(c.pos, c.processed));
    reverse.push_back(clean_to(c.pos, c.processed));
  };
  std::vector<ndi::Index> cluster;
  CGAL::Nonlocal_denoising::Report report;
  ndi::Progress progress{std::function<bool(double)>()};
  const double input_error = p2m(cloud.pos, cloud.finite), input_reverse = clean_to(cloud.pos, cloud.finite);
  ndi::denoise<Tag>(cloud, s, cluster, report, progress);
  csv << name << "," << n << "," << noise_arg << "," << sigma << "," << report.number_of_neighbors << ",0,"
      << input_error * 1e4 << "," << input_reverse * 1e4 << "\n";
  for(std::size_t it = 0; it < errors.size(); ++it)
    csv << name << "," << n << "," << noise_arg << "," << sigma << "," << report.number_of_neighbors << "," << it + 1
        << "," << errors[it] * 1e4 << "," << reverse[it] * 1e4 << "\n";

  // The default call (the iterations by its rule), K as given.
  typedef std::pair<Point, Vector> PN;
  std::vector<PN> pn;
  for(const Point& p : noisy) pn.push_back({p, Vector(0, 0, 0)});
  namespace params = CGAL::Nonlocal_denoising::parameters;
  const auto maps = params::point_map(CGAL::First_of_pair_property_map<PN>()).normal_map(CGAL::Second_of_pair_property_map<PN>());
  const auto rep = k > 0 ? CGAL::nonlocal_denoise_point_set<Tag>(pn, maps.number_of_neighbors(k))
                         : CGAL::nonlocal_denoise_point_set<Tag>(pn, maps);
  double e = 0;
  for(const PN& x : pn) e += CGAL::squared_distance(x.first, tree.closest_point(x.first));
  csv << name << "," << n << "," << noise_arg << "," << sigma << "," << rep.number_of_neighbors << ",-1," << e / pn.size() * 1e4
      << "," << rep.number_of_iterations << "\n";
  return 0;
}
