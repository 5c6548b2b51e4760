// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Time and peak memory of one method on N points sampled from a mesh with Gaussian noise
// (NOISE times the radius, default 0.01).
//   scaling MESH N METHOD [NOISE]
// METHOD: nld-seq, nld-par (this package, defaults but 3 iterations, as CGAL bilateral's 3),
// nld-auto (this package, defaults: Parallel_if_available_tag, the iterations by the
// discrepancy rule; nld-auto-seq: the same with Sequential_tag), bilateral (CGAL: jet_estimate_normals
// k = 48, then bilateral_smooth_point_set k = 48, 3 iterations), jet (CGAL
// jet_smooth_point_set k = 24), none (only sampling: the baseline memory). CGAL's functions run
// with Parallel_if_available_tag. Prints one CSV line: method,N,seconds,peak_rss_MiB,
// baseline_rss_MiB, then for NLD the stage times (neighbors, normals, mean shift, iterations,
// final normals), the k chosen, the peak memory (MiB) at the end of each stage, and the
// number of iterations and of neighbor groups, and the seconds of the iterations' stages summed
// over the iterations (jets, sheets, intensities, grids, update); for every method, last, p2m_1e4: the mean squared
// distance of the output to the mesh (x 1e-4, exact point-triangle distances, CGAL AABB tree;
// computed after the timing and the memory readings, on the mesh read again).
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/point_generators_3.h>

#include "sampling.h"

#include <sys/resource.h>

#include <chrono>
#include <fstream>
#include <mutex>
#include <string>
#include <vector>
#include <iostream>
#include <random>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef std::pair<K::Point_3, K::Vector_3> PN;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;
typedef CGAL::First_of_pair_property_map<PN> Pmap;
typedef CGAL::Second_of_pair_property_map<PN> Nmap;
namespace params = CGAL::Nonlocal_denoising::parameters;

/// VmHWM (peak resident set so far) in MiB, from /proc/self/status.
static double hwm_mib()
{
  std::ifstream f("/proc/self/status");
  std::string line;
  while(std::getline(f, line))
    if(line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.;
  return 0;
}

static double rss_mib()
{
  rusage u;
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.;
}

int main(int argc, char** argv)
{
  if(argc < 4) { std::cerr << "usage: scaling MESH N METHOD [NOISE]\n"; return 2; }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) { std::cerr << "cannot read " << argv[1] << "\n"; return 1; }
  const std::size_t n = std::stoul(argv[2]);
  const std::string method = argv[3];
  sampling::normalize(mesh);
  std::mt19937 rng(1);
  std::normal_distribution<double> g(0, argc > 4 ? std::stod(argv[4]) : 0.01);
  std::vector<PN> pts;
  pts.reserve(n);
  for(const K::Point_3& p : sampling::sample(mesh, n, rng)) pts.push_back({p + K::Vector_3(g(rng), g(rng), g(rng)), K::Vector_3(0, 0, 0)});
  mesh.clear();
  const double baseline = rss_mib();
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Nonlocal_denoising::Report rep;
  auto np = CGAL::parameters::point_map(Pmap()).normal_map(Nmap());
  // Peak memory at the end of each stage, sampled by the progress callback at the stage
  // boundaries of the package's progress (neighbors 0.05, CGAL normals 0.25, mean shift 0.40,
  // iterations 0.97, final normals 1).
  const double bounds[5] = {0.05, 0.25, 0.40, 0.97, 1.0};
  double stage_hwm[5] = {0, 0, 0, 0, 0};
  std::mutex mutex;
  int stage = 0;
  auto callback = [&](double f) {
    std::lock_guard<std::mutex> lock(mutex);
    while(stage < 4 && f > bounds[stage]) stage_hwm[stage++] = hwm_mib();
    return true;
  };
  auto nld_np = params::point_map(Pmap()).normal_map(Nmap()).callback(callback);
  if(method == "nld-seq")
    rep = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, nld_np.number_of_iterations(3));
  else if(method == "nld-par")
    rep = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(pts, nld_np.number_of_iterations(3));
  else if(method == "nld-auto") rep = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(pts, nld_np);
  else if(method == "nld-auto-seq") rep = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, nld_np);
  else if(method == "bilateral")
  {
    CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(pts, 48, np);
    for(int i = 0; i < 3; ++i) CGAL::bilateral_smooth_point_set<CGAL::Parallel_if_available_tag>(pts, 48, np);
  }
  else if(method == "jet") CGAL::jet_smooth_point_set<CGAL::Parallel_if_available_tag>(pts, 24, np);
  else if(method != "none") { std::cerr << "unknown method " << method << "\n"; return 2; }
  stage_hwm[4] = hwm_mib();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::cout << method << "," << n << "," << seconds << "," << rss_mib() << "," << baseline;
  // The package's columns (stage times, k, stage memory, iterations, groups): empty for the others.
  std::vector<double> nld = {rep.seconds_neighbors, rep.seconds_normals, rep.seconds_mean_shift, 0,
                             rep.seconds_final_normals, double(rep.number_of_neighbors)};
  for(double t : rep.seconds_per_iteration) nld[3] += t;
  nld.insert(nld.end(), stage_hwm, stage_hwm + 5);
  nld.push_back(double(rep.number_of_iterations));
  nld.push_back(double(rep.neighbor_groups));
  // The iterations' stages, summed over the iterations (the roofline of run_scaling.sh).
  for(double t : {rep.seconds_jets, rep.seconds_sheets, rep.seconds_intensities, rep.seconds_grids, rep.seconds_update})
    nld.push_back(t);
  const bool is_nld = method.rfind("nld", 0) == 0;
  for(double x : nld)
  {
    std::cout << ",";
    if(is_nld) std::cout << x;
  }
  // Accuracy against the mesh (after the readings above).
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh)) { std::cerr << "cannot read " << argv[1] << "\n"; return 1; }
  sampling::normalize(mesh);
  sampling::Triangle_tree<Mesh> tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  double p2m = 0;
  for(const PN& x : pts) p2m += tree.squared_distance(x.first);
  std::cout << "," << p2m / double(pts.size()) * 1e4 << "\n";
  return 0;
}
