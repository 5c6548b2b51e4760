// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Tiles against the whole cloud (issue "Clouds larger than memory"):
//   tile_seams MESH N NOISE TILES HALO[,HALO...] [POINTS.csv]
// N points of MESH (normalized, benchmark/sampling.h, seed 1) with Gaussian noise NOISE (a
// fraction of the radius); the default call on the whole cloud (nonlocal_denoise_point_set),
// then nonlocal_denoise_point_file() forced into at least TILES tiles, for each halo (in grid
// half-widths). Printed per halo: p2m (mean squared distance to the mesh, 1e-4) of both, their
// ratio, the mean and largest distance between the two outputs (in sigma), and the p2m of
// the points by their distance to the nearest tile border (bands of one grid half-width r),
// whole cloud against tiles: a seam shows as a band where the tiles are worse. POINTS.csv (the
// last halo): x,y,z,err_whole,err_tiled,border (errors: distance to the mesh, in sigma;
// border: distance to the nearest tile border, in r) for benchmark/seam_picture.py.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/nonlocal_denoise_point_file.h>
#include "sampling.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef CGAL::Surface_mesh<K::Point_3> Mesh;

int main(int argc, char** argv)
{
  if(argc < 6)
  {
    std::cerr << "usage: tile_seams MESH N NOISE TILES HALO[,HALO...] [POINTS.csv]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.number_of_faces() == 0) { std::cerr << "cannot read " << argv[1] << "\n"; return 1; }
  sampling::normalize(mesh);
  const std::size_t n = std::stoul(argv[2]);
  double sigma = 0;
  const std::vector<K::Point_3> noisy = sampling::noisy_sample(mesh, n, std::stod(argv[3]), 1, sigma);
  const std::size_t tiles = std::stoul(argv[4]);
  std::vector<double> halos;
  {
    std::stringstream list(argv[5]);
    std::string h;
    while(std::getline(list, h, ',')) halos.push_back(std::stod(h));
  }
  sampling::Triangle_tree<Mesh> tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  auto error = [&](const K::Point_3& p) { return std::sqrt(CGAL::squared_distance(p, tree.closest_point(p))); };

  const std::filesystem::path dir = std::filesystem::temp_directory_path() / ("tile_seams_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string in = (dir / "in.xyz").string(), out = (dir / "out.xyz").string();
  {
    std::ofstream f(in);
    f.precision(17);
    for(const auto& p : noisy) f << p << "\n";
  }
  // The whole cloud, read back from the file as the tiled path reads it (17 digits: exact).
  std::vector<K::Point_3> whole = noisy;
  auto t0 = std::chrono::steady_clock::now();
  const CGAL::Nonlocal_denoising::Report r = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(whole);
  const double t_whole = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double r_grid = r.grid_cell_size * 4; // (M - 1) / 2 cells, M = 9
  std::vector<double> e_whole(n);
  double p2m_whole = 0;
  for(std::size_t i = 0; i < n; ++i) { e_whole[i] = error(whole[i]); p2m_whole += e_whole[i] * e_whole[i] / double(n); }
  std::printf("%zu points, noise %g, whole cloud: p2m %.4f (1e-4), %u iterations, k %zu, %.1f s\n", n, sigma,
              p2m_whole * 1e4, r.number_of_iterations, r.number_of_neighbors, t_whole);

  for(std::size_t hi = 0; hi < halos.size(); ++hi)
  {
    CGAL::Nonlocal_denoising::Tiling_options o;
    o.min_tiles = tiles;
    o.halo = halos[hi];
    t0 = std::chrono::steady_clock::now();
    const auto fr = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, out, o);
    const double t_tiled = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const auto& c = fr.choices;
    std::printf("tiles' choices: k %zu, %u iterations, %u groups, cell %.5g (whole %.5g), thin parts %d (whole %d), h",
                c.number_of_neighbors, c.number_of_iterations, c.neighbor_groups, c.grid_cell_size, r.grid_cell_size,
                int(c.thin_parts), int(r.thin_parts));
    for(double h : c.similarity_bandwidth) std::printf(" %.4g", h);
    std::printf(" (whole");
    for(double h : r.similarity_bandwidth) std::printf(" %.4g", h);
    std::printf(")\n");
    // The whole cloud with the tiles' choices: what the tiles would give without seams.
    std::vector<K::Point_3> fixed = noisy;
    CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
      fixed, CGAL::Nonlocal_denoising::parameters::choices_of(fr.choices));
    double p2m_fixed = 0;
    for(std::size_t i = 0; i < n; ++i) { const double e = error(fixed[i]); p2m_fixed += e * e / double(n); }
    std::vector<K::Point_3> tiled;
    {
      std::ifstream f(out);
      double x, y, z, a, b, c;
      while(f >> x >> y >> z >> a >> b >> c) tiled.emplace_back(x, y, z);
    }
    if(tiled.size() != n) { std::cerr << "tile_seams: " << out << " has " << tiled.size() << " points\n"; return 1; }
    // Distance of each point to the nearest inner tile border (a face of its box that is not at infinity).
    auto border = [&](const K::Point_3& p) {
      double d = std::numeric_limits<double>::infinity();
      for(const CGAL::Bbox_3& b : fr.tile_boxes)
        if(p.x() >= b.xmin() && p.x() < b.xmax() && p.y() >= b.ymin() && p.y() < b.ymax() && p.z() >= b.zmin() && p.z() < b.zmax())
          for(int a = 0; a < 3; ++a)
          {
            if(std::isfinite(b.min(a))) d = (std::min)(d, p[a] - b.min(a));
            if(std::isfinite(b.max(a))) d = (std::min)(d, b.max(a) - p[a]);
          }
      return d / r_grid;
    };
    double p2m_tiled = 0, diff = 0, most = 0;
    const int bands = 4;
    double band_whole[bands + 1] = {0}, band_tiled[bands + 1] = {0};
    std::size_t band_count[bands + 1] = {0};
    std::ofstream csv;
    if(hi + 1 == halos.size() && argc > 6) csv.open(argv[6]);
    if(csv) csv << "x,y,z,err_whole,err_tiled,border\n";
    for(std::size_t i = 0; i < n; ++i)
    {
      const double e = error(tiled[i]);
      p2m_tiled += e * e / double(n);
      const double d = std::sqrt(CGAL::squared_distance(tiled[i], whole[i]));
      diff += d / double(n);
      most = (std::max)(most, d);
      const double b = border(noisy[i]);
      const int band = b < bands ? int(b) : bands;
      band_whole[band] += e_whole[i] * e_whole[i];
      band_tiled[band] += e * e;
      ++band_count[band];
      if(csv) csv << tiled[i].x() << "," << tiled[i].y() << "," << tiled[i].z() << "," << e_whole[i] / sigma << "," << e / sigma << "," << b << "\n";
    }
    double fixed_diff = 0;
    for(std::size_t i = 0; i < n; ++i) fixed_diff += std::sqrt(CGAL::squared_distance(tiled[i], fixed[i])) / double(n);
    std::printf("whole cloud with the tiles' choices: p2m %.4f (%.4f the whole call's); tiled/it %.4f, mean |tiled - it| %.4f sigma\n",
                p2m_fixed * 1e4, p2m_fixed / p2m_whole, p2m_tiled / p2m_fixed, fixed_diff / sigma);
    std::printf("halo %g r (%.4f), %zu tiles, %zu points with halos (%.2fx), %zu flipped: p2m %.4f, tiled/whole %.4f; "
                "mean |tiled - whole| %.4f sigma, largest %.3f sigma; %.1f s (%.2fx the whole call)\n",
                halos[hi], fr.halo_width, fr.number_of_tiles, fr.points_processed, double(fr.points_processed) / double(n),
                fr.tiles_flipped, p2m_tiled * 1e4, p2m_tiled / p2m_whole, diff / sigma, most / sigma, t_tiled, t_tiled / t_whole);
    for(int b = 0; b <= bands; ++b)
      if(band_count[b] > 0)
        std::printf("  border %s%d r: %zu points, p2m whole %.4f, tiled %.4f (%.4f)\n", b == bands ? ">= " : "", b,
                    band_count[b], band_whole[b] / double(band_count[b]) * 1e4, band_tiled[b] / double(band_count[b]) * 1e4,
                    band_tiled[b] / band_whole[b]);
  }
  std::filesystem::remove_all(dir);
  return 0;
}
