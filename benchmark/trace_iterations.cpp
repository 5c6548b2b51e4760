// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The error after every iteration: for studying stopping rules, on the same inputs as
// benchmark/accuracy.cpp, without rerunning the method for each count.
//
//   [TRACE_SURE=EPS] trace_iterations MESH NAME N NOISE SEED K T [CSV]
//
// Samples N points on the mesh (unit bounding sphere) with SEED and adds Gaussian noise NOISE
// (a fraction of the radius; negative: |NOISE| |E|), as accuracy.cpp does. Runs the method with
// number_of_neighbors K (0: from the data) for T iterations and writes, after each iteration
// (0: the input), the mean squared distance to the mesh of the processed points (p2m, x 1e-4)
// and the mean squared distance of the clean sample to them (x 1e-4); then the default call
// (K as given), with the iteration count its rule chose and its p2m, as the row `it = -1`.
//
// Columns of an iteration's row, after those two: the mean |move along the normal| / sigma,
// the correlation of that move with its 8 nearest input neighbors' (projected on the same
// normal), the median |move along the normal| / sigma, the mean 3D move / sigma; with the
// environment variable TRACE_SURE=EPS also SURE's parts along the normals, from a second run
// on the input moved by EPS sigma b_u n_u (b = +-1 at random, n the first iteration's normals):
// R = mean ((u - y).n)^2 / sigma^2, D = mean b ((u' - u).n) / (EPS sigma) (the Monte-Carlo
// divergence) and the true mean ((u - x).n)^2 / sigma^2 (x the clean sample), so that
// SURE / sigma^2 = R - 1 + 2 D estimates the last. The row `it = -1` adds sigma-hat / sigma,
// rho, the bending and Report::estimated_risk / sigma^2 of the default call.
#include "internal_cloud.h"
#include "sampling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/Search_traits_adapter.h>
#include <CGAL/property_map.h>
#include <boost/tuple/tuple.hpp>

#include <algorithm>
#include <cstdlib>
#include <cmath>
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

  ndi::Cloud cloud = sampling::internal_cloud(noisy);
  ndi::Settings s;
  s.k = k;
  s.iterations = T;
  std::vector<double> errors, reverse; // p2m, and the clean sample's to the moved points
  std::vector<double> moves, whiteness, medians, moves3;
  std::vector<std::vector<ndi::Vec3>> snap_pos, snap_normal, twin_pos; // in input order, after each iteration
  std::vector<std::vector<char>> snap_kept; // mean |move along the normal| / sigma; neighbor correlation of the moves
  // The removed part along the normals, d_i = (p0_i - p_i) . n_i, and its correlation with the
  // neighbors' (8 nearest in the input, projected on n_i): negative while the filter removes only
  // noise (a high-pass of white noise), positive once it removes shape.
  std::vector<ndi::Vec3> start(cloud.pos);
  std::vector<std::vector<std::size_t>> near(noisy.size());
  {
    typedef CGAL::Search_traits_3<K> Traits3;
    typedef boost::tuple<Point, std::size_t> PI;
    typedef CGAL::Search_traits_adapter<PI, CGAL::Nth_of_tuple_property_map<0, PI>, Traits3> TraitsI;
    typedef CGAL::Orthogonal_k_neighbor_search<TraitsI> SearchI;
    std::vector<PI> pis;
    for(std::size_t i = 0; i < noisy.size(); ++i) pis.push_back(PI(noisy[i], i));
    SearchI::Tree t(pis.begin(), pis.end());
    for(std::size_t i = 0; i < noisy.size(); ++i)
    {
      SearchI search(t, noisy[i], 9);
      for(auto it = search.begin(); it != search.end(); ++it)
        if(boost::get<1>(it->first) != i) near[i].push_back(boost::get<1>(it->first));
    }
  }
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
    double dd = 0, dn = 0, am = 0, a3 = 0;
    std::size_t m = 0;
    std::vector<double> ad;
    // The cloud is in its own (Hilbert) order: input_index[i] is the input point at i.
    std::vector<std::size_t> at(c.pos.size());
    auto input_of = [&](std::size_t i) { return c.input_index.empty() ? i : std::size_t(c.input_index[i]); };
    for(std::size_t i = 0; i < c.pos.size(); ++i) at[input_of(i)] = i;
    for(std::size_t i = 0; i < c.pos.size(); ++i)
    {
      const std::size_t u = input_of(i);
      if(!c.processed[i] || near[u].empty()) continue;
      const ndi::Vec3 n = c.normal[i];
      const double d = (start[u] - c.pos[i]).dot(n);
      double nb = 0;
      for(std::size_t v : near[u]) nb += (start[v] - c.pos[at[v]]).dot(n);
      nb /= double(near[u].size());
      dd += d * d;
      dn += d * nb;
      am += std::abs(d);
      ad.push_back(std::abs(d));
      a3 += (start[u] - c.pos[i]).norm();
      ++m;
    }
    moves.push_back(m > 0 ? am / double(m) / sigma : 0.);
    whiteness.push_back(dd > 0 ? dn / dd : 0.);
    std::nth_element(ad.begin(), ad.begin() + ad.size() / 2, ad.end());
    medians.push_back(ad.empty() ? 0. : ad[ad.size() / 2] / sigma);
    moves3.push_back(m > 0 ? a3 / double(m) / sigma : 0.);
    std::vector<ndi::Vec3> sp(c.pos.size()), sn(c.pos.size());
    std::vector<char> sk(c.pos.size());
    for(std::size_t i = 0; i < c.pos.size(); ++i) { sp[input_of(i)] = c.pos[i]; sn[input_of(i)] = c.normal[i]; sk[input_of(i)] = c.processed[i]; }
    snap_pos.push_back(sp); snap_normal.push_back(sn); snap_kept.push_back(sk);
  };
  std::vector<ndi::Index> cluster;
  CGAL::Nonlocal_denoising::Report report;
  ndi::Progress progress{std::function<bool(double)>()};
  const double input_error = p2m(cloud.pos, cloud.finite), input_reverse = clean_to(cloud.pos, cloud.finite);
  const ndi::Settings s_main = s;
  ndi::denoise<Tag>(cloud, s, cluster, report, progress);
  // SURE along the normals with a Monte-Carlo divergence: the same run on the input moved by
  // eps b_u n_u (b = +-1, n the normals of the first iteration); R = mean ((u - y).n)^2,
  // D = mean b ((u' - u).n) / eps, and the true mean ((u - x).n)^2 for checking.
  std::vector<double> sure_r, sure_d, sure_true;
  if(std::getenv("TRACE_SURE") && !snap_pos.empty())
  {
    const double eps = std::atof(std::getenv("TRACE_SURE")) * sigma;
    std::mt19937 rng(seed + 7);
    std::vector<double> b(noisy.size());
    for(double& x : b) x = (rng() & 1) ? 1. : -1.;
    ndi::Cloud twin;
    twin.resize(noisy.size());
    for(std::size_t u = 0; u < noisy.size(); ++u)
    {
      twin.pos[u] = ndi::Vec3(noisy[u].x(), noisy[u].y(), noisy[u].z()) + eps * b[u] * snap_normal[0][u];
      twin.finite[u] = 1;
    }
    ndi::Settings st = s_main;
    st.observer = [&](unsigned int, const ndi::Cloud& c) {
      std::vector<ndi::Vec3> sp(c.pos.size());
      for(std::size_t i = 0; i < c.pos.size(); ++i) sp[c.input_index.empty() ? i : std::size_t(c.input_index[i])] = c.pos[i];
      twin_pos.push_back(sp);
    };
    std::vector<ndi::Index> cl2;
    CGAL::Nonlocal_denoising::Report r2;
    ndi::denoise<Tag>(twin, st, cl2, r2, progress);
    for(std::size_t t = 0; t < snap_pos.size() && t < twin_pos.size(); ++t)
    {
      double R = 0, D = 0, E = 0;
      std::size_t m = 0;
      for(std::size_t u = 0; u < noisy.size(); ++u)
      {
        if(!snap_kept[t][u]) continue;
        const ndi::Vec3 n = snap_normal[t][u], y(noisy[u].x(), noisy[u].y(), noisy[u].z()), x(clean[u].x(), clean[u].y(), clean[u].z());
        R += std::pow((snap_pos[t][u] - y).dot(n), 2);
        D += b[u] * (twin_pos[t][u] - snap_pos[t][u]).dot(n) / eps;
        E += std::pow((snap_pos[t][u] - x).dot(n), 2);
        ++m;
      }
      sure_r.push_back(R / double(m) / (sigma * sigma));
      sure_d.push_back(D / double(m));
      sure_true.push_back(E / double(m) / (sigma * sigma));
    }
  }
  csv << name << "," << n << "," << noise_arg << "," << sigma << "," << report.number_of_neighbors << ",0,"
      << input_error * 1e4 << "," << input_reverse * 1e4 << "\n";
  for(std::size_t it = 0; it < errors.size(); ++it)
  {
    csv << name << "," << n << "," << noise_arg << "," << sigma << "," << report.number_of_neighbors << "," << it + 1
        << "," << errors[it] * 1e4 << "," << reverse[it] * 1e4 << "," << moves[it] << "," << whiteness[it] << "," << medians[it] << "," << moves3[it];
    if(it < sure_r.size()) csv << "," << sure_r[it] << "," << sure_d[it] << "," << sure_true[it];
    csv << "\n";
  }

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
      << "," << rep.number_of_iterations << "," << rep.noise_standard_deviation / sigma << "," << rep.relative_noise << "," << rep.bending;
  for(double r : rep.estimated_risk) csv << "," << r / (sigma * sigma);
  csv << "\n";
  return 0;
}
