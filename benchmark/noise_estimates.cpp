// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The noise estimates against the true sigma, without denoising: for studying sigma-hat.
//
//   noise_estimates MESH NAME N NOISE SEED [CSV]
//
// Samples N points on the mesh (unit bounding sphere) with SEED and adds Gaussian noise NOISE
// (a fraction of the radius; negative: |NOISE| |E|), as accuracy.cpp does, and writes one row:
// name, N, noise, sigma, rho (24-neighbor), then over sigma: the 24-neighbor estimate, the
// coarse one, the call's (estimated_sigma()), and the cylinder estimates at 24 and 48
// neighbors (cylinder_sigma() below), each followed by its share of points whose pool was too
// small to hold their cylinder.
#include "internal_cloud.h"
#include "sampling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <cmath>
#include <fstream>
#include <iostream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef CGAL::Parallel_if_available_tag Tag;
namespace ndi = CGAL::Nonlocal_denoising::internal;

namespace CGAL {
namespace Nonlocal_denoising {
namespace internal {

/// σ̂ from jets fitted on cylinders instead of balls: the k neighbors of a sample point nearest
/// in the tangent plane, among a pool of its nearest in 3D wide enough to hold the noise's
/// heights (the pool reaches `guide` σ̂ times pool_heights beyond the cylinder's radius). Chosen
/// by 3D distance, the neighbors of a noisy point sit in a ball that cuts the noise's tails once
/// the noise fills it (the saturation of ρ); chosen by tangential distance, which the noise does
/// not change, the jet's residual keeps the share a_m of the noise at any ρ. The axis is the
/// covariance normal of the pool; the other sheet of a thin part is left out (same_sheet()); the
/// two scales k and k/2 remove the cubic misfit as sampled_relative_noise() does, with the
/// cylinders' radii. `short_share`: the share of points whose pool was too short.
template <typename ConcurrencyTag>
double cylinder_sigma(const Cloud& cloud, const std::vector<Index>& sample, std::size_t k, double guide,
                      double* short_share = nullptr, std::vector<double>* single = nullptr)
{
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t n_finite = std::size_t(std::count(cloud.finite.begin(), cloud.finite.end(), char(1)));
  const std::size_t P = (std::min)(16 * k, n_finite > 0 ? n_finite - 1 : 0);
  if(P < 4 * k || !(guide > 0)) return 0;
  Neighbor_graph rows;
  rows.build_for<ConcurrencyTag>(cloud.pos, cloud.finite, sample, P, nullptr);
  std::vector<double> var(sample.size(), nan), one(sample.size(), nan);
  std::vector<char> is_short(sample.size(), 0);
  const double reach = 4 * guide; // the heights the pool must hold beyond the cylinder
  for_each_index<ConcurrencyTag>(sample.size(), [&](std::size_t s) {
    const Vec3& p = cloud.pos[sample[s]];
    const Index* row = rows.row(s);
    const std::size_t c = rows.count(s);
    if(c < 4 * k) return;
    // The pool: at least 4k, out to 1.5 reach (the axis of a pool wider than the noise).
    std::size_t m = 4 * k;
    while(m < c && (cloud.pos[row[m]] - p).norm() <= 1.5 * reach) ++m;
    Vec3 axis;
    if(!covariance_normal(p, cloud.pos, row, m, axis)) return;
    thread_local std::vector<Index> own;
    own.assign(row, row + m);
    const std::size_t kept = same_sheet(p, cloud.pos, own.data(), m, axis);
    if(kept < k + 1) return;
    thread_local std::vector<std::pair<double, Index>> tangential;
    tangential.clear();
    for(std::size_t j = 0; j < kept; ++j)
    {
      const Vec3 d = cloud.pos[own[j]] - p;
      tangential.push_back(std::make_pair((d - d.dot(axis) * axis).norm(), own[j]));
    }
    std::nth_element(tangential.begin(), tangential.begin() + (k - 1), tangential.end());
    std::sort(tangential.begin(), tangential.begin() + k);
    thread_local std::vector<Index> cyl;
    cyl.clear();
    for(std::size_t j = 0; j < k; ++j) cyl.push_back(tangential[j].second);
    const std::size_t k2 = k / 2;
    const double rt = tangential[k - 1].first, rt2 = tangential[k2 - 1].first;
    const double pool_radius = (cloud.pos[row[m - 1]] - p).norm();
    if(pool_radius * pool_radius < rt * rt + reach * reach) is_short[s] = 1;
    const Jet jet = fit_jet(p, cloud.pos, cyl.data(), k, axis);
    const Jet half = fit_jet(p, cloud.pos, cyl.data(), k2, axis);
    if(!jet.valid || !half.valid || !(rt > 0)) return;
    const double a1 = double(k + 1 - 6) / double(k + 1), a2 = double(k2 + 1 - 6) / double(k2 + 1);
    const double q = std::pow(rt2 / rt, 6);
    one[s] = jet.residual * jet.residual / a1;
    if(a2 - q * a1 > 0.1) var[s] = (half.residual * half.residual - q * jet.residual * jet.residual) / (a2 - q * a1);
  });
  if(short_share != nullptr)
    *short_share = double(std::count(is_short.begin(), is_short.end(), char(1))) / double((std::max)(std::size_t(1), sample.size()));
  var.erase(std::remove_if(var.begin(), var.end(), [](double x) { return !(x == x); }), var.end());
  one.erase(std::remove_if(one.begin(), one.end(), [](double x) { return !(x == x); }), one.end());
  if(single != nullptr) single->swap(one);
  if(var.empty()) return 0;
  std::nth_element(var.begin(), var.begin() + var.size() / 2, var.end());
  return std::sqrt((std::max)(0., var[var.size() / 2]));
}

} // namespace internal
} // namespace Nonlocal_denoising
} // namespace CGAL

int main(int argc, char** argv)
{
  if(argc < 6)
  {
    std::cerr << "usage: noise_estimates MESH NAME N NOISE SEED [CSV]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.number_of_faces() == 0 || !CGAL::is_triangle_mesh(mesh))
  {
    std::cerr << "noise_estimates: cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  const std::string name = argv[2];
  const std::size_t n = std::stoul(argv[3]);
  const double noise_arg = std::stod(argv[4]);
  const unsigned seed = unsigned(std::stoul(argv[5]));
  std::ofstream csv_file;
  if(argc > 6) csv_file.open(argv[6], std::ios::app);
  std::ostream& csv = argc > 6 ? csv_file : std::cout;

  sampling::normalize(mesh);
  double sigma = 0;
  const std::vector<Point> noisy = sampling::noisy_sample(mesh, n, noise_arg, seed, sigma);
  ndi::Cloud cloud = sampling::internal_cloud(noisy);
  const std::vector<ndi::Index> sample = ndi::noise_sample(cloud);
  const ndi::Noise_estimate fine = ndi::sampled_relative_noise<Tag>(cloud, sample, CGAL::Nonlocal_denoising::constants::k_min);
  const double coarse =
    ndi::coarse_relative_noise<Tag>(cloud, sample, CGAL::Nonlocal_denoising::constants::coarse_noise_neighbors).sigma;
  const double call = ndi::estimated_sigma<Tag>(cloud, sample, fine);
  csv << name << ',' << n << ',' << noise_arg << ',' << sigma << ',' << fine.rho << ',' << fine.sigma / sigma << ','
      << coarse / sigma << ',' << call / sigma;
  for(std::size_t k : {std::size_t(24), std::size_t(48)})
  {
    double short_pools = 0;
    std::vector<double> one;
    const double c = ndi::cylinder_sigma<Tag>(cloud, sample, k, call, &short_pools, &one);
    csv << ',' << c / sigma << ',' << short_pools;
    // Single-scale jets: var ~ sigma^2 chi2_nu / nu, nu = k + 1 - 6; quantiles against Wilson-Hilferty's.
    const double nu = double(k + 1 - 6);
    for(double pr : {0.5, 0.25, 0.1})
    {
      const double z = pr == 0.5 ? 0. : pr == 0.25 ? -0.6744898 : -1.2815516;
      const double chi = std::pow(1 - 2 / (9 * nu) + z * std::sqrt(2 / (9 * nu)), 3);
      std::vector<double> v(one);
      if(v.empty()) { csv << ",0"; continue; }
      std::nth_element(v.begin(), v.begin() + std::size_t(pr * double(v.size())), v.end());
      csv << ',' << std::sqrt(v[std::size_t(pr * double(v.size()))] / chi) / sigma;
    }
  }
  csv << '\n';
  return 0;
}
