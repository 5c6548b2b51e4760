// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// Accuracy against ground truth, one shape, one sample size, one noise level, every method.
//
//   accuracy MESH NAME N NOISE SEED QUICK [CSV]
//
// The mesh is scaled into the unit bounding sphere; N points are drawn uniformly on it with
// SEED (benchmark/sampling.h); Gaussian noise of standard deviation
// NOISE (a fraction of the radius, 1) is added to every coordinate; NOISE < 0 means the
// paper's protocol, σ = |NOISE| |E| with |E| the mean nearest-neighbor distance of the
// clean sample. Each method runs on the same noisy points; a row per run goes to CSV
// (default stdout). QUICK=1 sweeps fewer settings.
//
// ACCURACY_RIVALS=tuned: the rivals a user could pick, each swept to be tuned per shape (the
// dev and test presets of run_accuracy.sh): CGAL jet_smooth_point_set, CGAL
// bilateral_smooth_point_set and, when built with PCL, PCL MovingLeastSquares; the package's
// rows are its defaults, sigma given and the paper-faithful 3 iterations, M = 9 (QUICK is
// ignored). Without it, the sweeps of the quick and full presets (no PCL rows).
// RIVALS_ONLY=1: the noisy input and the rivals' rows alone (they do not depend on the
// package's code: computed once and cached); NLD_ONLY below is the converse.
//
// Metrics (all on the unit-radius shape): Chamfer = mean squared nearest distance from the
// output to the clean sample plus from the clean sample to the output; p2m = mean squared
// distance of the output to the mesh (exact point-triangle distances, CGAL AABB tree);
// p2m2 = p2m plus the mean squared distance of a second, independent sample of the mesh
// (2N points) to the output; max/avg displacement from the noisy input (the paper's
// Table 1); normal error = mean angle (degrees) between the mesh normal at the closest
// point and the normal that CGAL::jet_estimate_normals (k = 24) fits to the output, the
// same estimator for every method; seconds.
//
// ACCURACY_DUMP_DIR=DIR also writes every run's points as DIR/run<i>.vtk (legacy VTK: the
// points with two scalar fields, `distance` to the mesh and `mean_curvature` by
// CGAL::jet_estimate_mean_curvatures, k = 24, on normals oriented by the mesh) and
// DIR/runs.csv (i, method, setting, is_default, p2m); run 0 is the clean sample. The
// figures of doc/ are rendered from these files (scripts/figures.sh).
#include "rivals.h"
#include "internal_cloud.h"
#include "sampling.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/bbox.h>
#include <CGAL/Polygon_mesh_processing/compute_normal.h>
#include <CGAL/Polygon_mesh_processing/triangulate_faces.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/bilateral_smooth_point_set.h>
#include <CGAL/jet_estimate_mean_curvatures.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/point_generators_3.h>

#include <chrono>
#include <fstream>
#include <functional>
#include <iomanip>
#include <map>
#include <iostream>
#include <random>
#include <sstream>
#include <tuple>

#ifdef NLD_WITH_PCL
#include "pcl_mls.h"
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::Surface_mesh<Point> Mesh;
typedef sampling::Triangle_tree<Mesh> Tree;
typedef CGAL::Parallel_if_available_tag Tag;
namespace params = CGAL::Nonlocal_denoising::parameters;
typedef CGAL::First_of_pair_property_map<PN> Pmap;
typedef CGAL::Second_of_pair_property_map<PN> Nmap;

static double mean_nearest2(const std::vector<Point>& from, const std::vector<Point>& to)
{
  typedef CGAL::Search_traits_3<K> Traits;
  typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
  Search::Tree tree(to.begin(), to.end());
  tree.build();
  double s = 0;
  for(const Point& p : from) s += Search(tree, p, 1).begin()->second;
  return s / from.size();
}

/// The finite points of one run with their distance to the mesh and their mean curvature,
/// as a legacy VTK poly data file. The normals of `pn` are the jet normals of the points,
/// oriented by the mesh normal at the closest point: the same rule for every method.
static void write_vtk(const std::string& file, const std::vector<PN>& pn, const std::vector<double>& distance)
{
  typedef std::tuple<Point, Vector, double> PNH;
  std::vector<PNH> pnh;
  for(const PN& x : pn) pnh.emplace_back(x.first, x.second, 0.);
  CGAL::jet_estimate_mean_curvatures<Tag>(
    pnh, CGAL::Nth_of_tuple_property_map<2, PNH>(),
    params::point_map(CGAL::Nth_of_tuple_property_map<0, PNH>()).normal_map(CGAL::Nth_of_tuple_property_map<1, PNH>())
      .number_of_neighbors(24));
  std::ofstream f(file);
  f.precision(9);
  f << "# vtk DataFile Version 3.0\n" << file << "\nASCII\nDATASET POLYDATA\nPOINTS " << pnh.size() << " double\n";
  for(const PNH& x : pnh) f << std::get<0>(x) << "\n";
  f << "VERTICES " << pnh.size() << " " << 2 * pnh.size() << "\n";
  for(std::size_t i = 0; i < pnh.size(); ++i) f << "1 " << i << "\n";
  f << "POINT_DATA " << pnh.size() << "\nSCALARS distance double 1\nLOOKUP_TABLE default\n";
  for(double d : distance) f << d << "\n";
  f << "SCALARS mean_curvature double 1\nLOOKUP_TABLE default\n";
  for(const PNH& x : pnh) f << std::get<2>(x) << "\n";
}

struct Result
{
  std::string method, setting;
  bool is_default;
  std::vector<Point> points;
  double seconds = 0, t_ms = 0, t_d = 0;
};

int main(int argc, char** argv)
{
  if(argc < 7)
  {
    std::cerr << "usage: accuracy MESH NAME N NOISE SEED QUICK [CSV]\n";
    return 2;
  }
  Mesh mesh;
  if(!CGAL::IO::read_polygon_mesh(argv[1], mesh) || mesh.number_of_faces() == 0)
  {
    std::cerr << "accuracy: cannot read a triangle mesh from " << argv[1] << "\n";
    return 1;
  }
  if(!CGAL::is_triangle_mesh(mesh)) // a polygon mesh: its faces triangulated (the same surface)
  {
    if(!CGAL::Polygon_mesh_processing::triangulate_faces(mesh) || !CGAL::is_triangle_mesh(mesh))
    {
      std::cerr << "accuracy: cannot triangulate the faces of " << argv[1] << "\n";
      return 1;
    }
    std::cerr << "accuracy: " << argv[1] << " has non-triangular faces, triangulated\n";
  }
  const std::string name = argv[2];
  const std::size_t n = std::stoul(argv[3]);
  const double noise_arg = std::stod(argv[4]);
  const unsigned seed = unsigned(std::stoul(argv[5]));
  const bool quick = std::string(argv[6]) == "1";
  const char* rival_set = std::getenv("ACCURACY_RIVALS");
  const bool tuned = rival_set && std::string(rival_set) == "tuned";
  if(rival_set && !tuned)
  {
    std::cerr << "accuracy: ACCURACY_RIVALS must be 'tuned' or unset\n";
    return 2;
  }
  if(std::getenv("RIVALS_ONLY") && std::getenv("NLD_ONLY"))
  {
    std::cerr << "accuracy: RIVALS_ONLY and NLD_ONLY exclude each other\n";
    return 2;
  }
  std::ofstream csv_file;
  if(argc > 7) csv_file.open(argv[7], std::ios::app);
  std::ostream& csv = argc > 7 ? csv_file : std::cout;

  sampling::normalize(mesh);
  std::mt19937 sampler(seed);
  const std::vector<Point> clean = sampling::sample(mesh, n, sampler);
  const std::vector<Point> reference = sampling::sample(mesh, 2 * n, sampler);
  Tree tree(faces(mesh).first, faces(mesh).second, mesh);
  tree.accelerate_distance_queries();
  double sigma = noise_arg;
  if(noise_arg < 0)
  {
    typedef CGAL::Search_traits_3<K> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    Search::Tree t(clean.begin(), clean.end());
    double e = 0;
    for(const Point& p : clean)
    {
      Search s(t, p, 2);
      auto it = s.begin();
      ++it;
      e += std::sqrt(it->second);
    }
    sigma = -noise_arg * e / n;
  }
  std::mt19937 rng(seed + 1);
  std::normal_distribution<double> g(0, sigma);
  std::vector<Point> noisy;
  for(const Point& p : clean) noisy.push_back(p + Vector(g(rng), g(rng), g(rng)));

  if(const char* dump = std::getenv("ACCURACY_DUMP"))
  {
    std::ofstream f(dump);
    f.precision(17);
    for(const Point& p : noisy) f << p << "\n";
  }
  auto with_normals = [&](const std::vector<Point>& pts) {
    std::vector<PN> pn;
    for(const Point& p : pts) pn.push_back({p, Vector(0, 0, 0)});
    return pn;
  };
  auto positions = [](const std::vector<PN>& pn) {
    std::vector<Point> p;
    for(const PN& x : pn) p.push_back(x.first);
    return p;
  };
  typedef std::chrono::steady_clock Clock;
  auto seconds_since = [](Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); };

  // The noisy points as the package's internal cloud (all finite), for the internal calls below.
  auto noisy_cloud = [&] { return sampling::internal_cloud(noisy); };
  std::vector<std::function<Result()>> runs;
  const char* dump_dir = std::getenv("ACCURACY_DUMP_DIR");
  if(dump_dir) runs.push_back([&] { Result r{"clean sample", "-", true, clean}; return r; });
  runs.push_back([&] { Result r{"noisy input", "-", true, noisy}; return r; });
  const std::size_t first_package_run = runs.size();
  auto nld = [&](const std::string& method, bool paper, unsigned it, int M, bool is_default) {
    runs.push_back([&, method, paper, it, M, is_default] {
      std::vector<PN> pn = with_normals(noisy);
      const auto t0 = Clock::now();
      // The package's defaults row passes no parameter but the maps (the iterations and k
      // come from the noise); the sigma row also the true noise deviation (the iterations by
      // the discrepancy principle); the other rows set iterations and M.
      const auto maps = params::point_map(Pmap()).normal_map(Nmap());
      const auto rep =
        method == "NLD (this package, defaults)"    ? CGAL::nonlocal_denoise_point_set<Tag>(pn, maps)
        : method == "NLD (this package, sigma given)" ? CGAL::nonlocal_denoise_point_set<Tag>(pn, maps.noise_standard_deviation(sigma))
                                                      : CGAL::nonlocal_denoise_point_set<Tag>(
                                                          pn, maps.paper_faithful(paper).number_of_iterations(it).grid_size(M));
      std::ostringstream setting;
      setting << "iterations=" << rep.number_of_iterations << " M=" << M << " (k=" << rep.number_of_neighbors << ", rho="
              << std::setprecision(2) << rep.relative_noise;
      if(rep.neighbor_groups > 1) setting << ", groups=" << rep.neighbor_groups; // neighbors within interleaved groups
      setting << ", split=" << rep.neighborhoods_split << (rep.thin_parts ? "+" : ""); // thin parts: rows split, + if used
      setting << ", rho*=" << rep.unsaturated_relative_noise << ")";
      Result r{method, setting.str(), is_default, positions(pn)};
      r.seconds = seconds_since(t0);
      r.t_ms = rep.seconds_mean_shift;
      for(double t : rep.seconds_per_iteration) r.t_d += t / rep.seconds_per_iteration.size();
      if(std::getenv("NLD_INWARD")) // NLD_INWARD=1: the share of output normals against the mesh's
      {
        std::size_t inward = 0;
        for(const PN& x : pn)
        {
          const auto cp = tree.closest_point_and_primitive(x.first);
          inward += CGAL::Polygon_mesh_processing::compute_face_normal(cp.second, mesh) * x.second < 0;
        }
        std::ostringstream share;
        share << std::setprecision(2) << 100. * double(inward) / double(pn.size());
        r.setting += " inward=" + share.str() + "%";
      }
      return r;
    });
  };
  nld("NLD (this package, defaults)", false, 3, 9, true);
  nld("NLD (this package, sigma given)", false, 3, 9, true);
  // Ablations and sweeps of the package: NLD_CONFIGS="k=48 it=5 h=1e-9;k=24 it=10" (h: the
  // similarity bandwidth, 1e-9 = the intensity alone, 1e9 = no grid similarity; sig=c: no
  // number_of_iterations, noise_standard_deviation c times the true sigma; it=0: no
  // number_of_iterations, the noise estimated; est=1: the setting
  // column also gives the noise estimates at other scales). benchmark/run_iterations.sh uses them.
  if(const char* configs = std::getenv("NLD_CONFIGS"))
  {
    std::stringstream all(configs);
    std::string config;
    while(std::getline(all, config, ';'))
      runs.push_back([&, config] {
        std::map<std::string, double> v = {{"k", 24}, {"it", 3}, {"h", 0}, {"ms", 20}, {"knl", 48}, {"M", 9}};
        std::stringstream words(config);
        std::string w;
        while(words >> w) v[w.substr(0, w.find('='))] = std::stod(w.substr(w.find('=') + 1));
        std::vector<PN> pn = with_normals(noisy);
        const auto t0 = Clock::now();
        const auto np = params::point_map(Pmap()).normal_map(Nmap()).number_of_neighbors(v["k"]).similarity_bandwidth(v["h"])
                          .mean_shift_neighbors(v["ms"]).nonlocal_neighbors(v["knl"]).grid_size(v["M"]);
        // sig=c: the discrepancy rule with c times the true sigma (no number_of_iterations)
        // it=0: the discrepancy rule with the package's own noise estimate
        const auto rep = v.count("sig") ? CGAL::nonlocal_denoise_point_set<Tag>(pn, np.noise_standard_deviation(v["sig"] * sigma))
                         : v["it"] == 0 ? CGAL::nonlocal_denoise_point_set<Tag>(pn, np)
                                        : CGAL::nonlocal_denoise_point_set<Tag>(pn, np.number_of_iterations(v["it"]));
        std::ostringstream setting;
        setting << config << " (k=" << rep.number_of_neighbors << ", rho=" << std::setprecision(3) << rep.relative_noise;
        if(rep.neighbor_groups > 1) setting << ", groups=" << rep.neighbor_groups;
        for(double rho : rep.relative_noise_after_iteration) setting << " " << rho;
        setting << ", sigma=" << rep.noise_standard_deviation << ", bending=" << rep.bending;
        if(v.count("est")) // est=1: the noise estimate at other scales, on the input (s: k neighbors, c: coarse)
        {
          CGAL::Nonlocal_denoising::internal::Cloud cloud = noisy_cloud();
          const auto sample = CGAL::Nonlocal_denoising::internal::noise_sample(cloud);
          for(std::size_t kk : {24, 48, 96, 160, 384, 640})
          {
            const auto e = CGAL::Nonlocal_denoising::internal::sampled_relative_noise<Tag>(cloud, sample, kk);
            setting << ", s" << kk << "=" << e.sigma << " r" << kk << "=" << e.rho;
          }
          for(std::size_t kk : {32, 48, 64, 96}) // the coarse scale: kk neighbors among the noise sample
          {
            const auto e = CGAL::Nonlocal_denoising::internal::coarse_relative_noise<Tag>(cloud, sample, kk);
            setting << ", c" << kk << "=" << e.sigma << " q" << kk << "=" << e.rho;
          }
        }
        setting << ")";
        Result r{"NLD " + config, setting.str(), false, positions(pn)};
        r.seconds = seconds_since(t0);
        r.t_ms = rep.seconds_mean_shift;
        return r;
      });
  }
  // NLD_ONLY=1: the input and the package's runs alone; NLD_ONLY=paper: and its paper-faithful
  // rows (every row that depends on the package's code: what to rerun after a change to it).
  const std::size_t package_runs = runs.size();
  if(tuned)
    nld("NLD paper-faithful", true, 3, 9, true);
  else
    for(unsigned it : {1u, 3u})
      for(int M : quick ? std::vector<int>{9} : std::vector<int>{5, 9})
        nld("NLD paper-faithful", true, it, M, it == 3 && M == 9);
  const std::size_t package_and_paper_runs = runs.size();
  auto bilateral = [&](unsigned k, double angle, unsigned it, bool is_default) {
    runs.push_back([&, k, angle, it, is_default] {
      std::vector<PN> pn = with_normals(noisy);
      const auto t0 = Clock::now();
      auto np = CGAL::parameters::point_map(Pmap()).normal_map(Nmap());
      CGAL::jet_estimate_normals<Tag>(pn, 24, np);
      CGAL::mst_orient_normals(pn, 24, np);
      for(unsigned i = 0; i < it; ++i) CGAL::bilateral_smooth_point_set<Tag>(pn, k, np.sharpness_angle(angle));
      Result r{"CGAL bilateral_smooth_point_set",
               "k=" + std::to_string(k) + " angle=" + std::to_string(int(angle)) + " iterations=" + std::to_string(it),
               is_default, positions(pn)};
      r.seconds = seconds_since(t0);
      return r;
    });
  };
  auto jet = [&](unsigned k, bool is_default) {
    runs.push_back([&, k, is_default] {
      std::vector<Point> pts = noisy;
      const auto t0 = Clock::now();
      CGAL::jet_smooth_point_set<Tag>(pts, k);
      Result r{"CGAL jet_smooth_point_set", "k=" + std::to_string(k), is_default, pts};
      r.seconds = seconds_since(t0);
      return r;
    });
  };
#ifdef NLD_WITH_PCL
  auto mls = [&](double radius, bool is_default) {
    runs.push_back([&, radius, is_default] {
      std::vector<std::array<double, 3>> in;
      in.reserve(noisy.size());
      for(const Point& p : noisy) in.push_back({p.x(), p.y(), p.z()});
      const auto t0 = Clock::now();
      const std::vector<std::array<double, 3>> out = pcl_mls(in, radius, 2, 2);
      const double seconds = seconds_since(t0);
      std::vector<Point> pts;
      pts.reserve(out.size());
      for(const auto& p : out) pts.emplace_back(p[0], p[1], p[2]);
      std::ostringstream setting;
      setting << "radius=" << radius << " order=2";
      Result r{"PCL MovingLeastSquares", setting.str(), is_default, pts};
      r.seconds = seconds;
      return r;
    });
  };
#endif
  // The paper's two rivals, as the paper describes them (benchmark/rivals.h).
  auto rival = [&](const std::string& method, bool ms, unsigned k, unsigned it, bool is_default) {
    runs.push_back([&, method, ms, k, it, is_default] {
      std::vector<Point> pts = noisy;
      std::vector<Vector> nrm(pts.size());
      const auto t0 = Clock::now();
      rivals::denoise<K>(pts, nrm, k, it, ms);
      Result r{method, "k=" + std::to_string(k) + " iterations=" + std::to_string(it), is_default, pts};
      r.seconds = seconds_since(t0);
      return r;
    });
  };
  if(tuned)
  {
    // The rivals a user could pick, each swept so that the best setting per shape can be
    // taken (a per-shape oracle); the defaults flagged: CGAL's example k = 24 for jet, k = 96
    // and 3 iterations for bilateral (the nearest to the example's k = 120), PCL 0.05.
    const bool above_20k = noisy.size() > 20000;
    for(unsigned k : above_20k ? std::vector<unsigned>{24, 48, 96, 192} : std::vector<unsigned>{12, 24, 48, 96})
      jet(k, k == 24);
    for(unsigned k : above_20k ? std::vector<unsigned>{48, 96} : std::vector<unsigned>{24, 48, 96})
      for(unsigned it : {1u, 3u, 6u}) bilateral(k, 25, it, k == 96 && it == 3);
#ifdef NLD_WITH_PCL
    for(double radius : {0.03, 0.05, 0.08, 0.11, 0.15, 0.2}) mls(radius, radius == 0.05);
#else
    std::cerr << "accuracy: built without PCL, no PCL MovingLeastSquares rows\n";
#endif
  }
  else
  {
    // The full sweeps at N > 20K add larger neighborhoods (the same radius holds 5 times the
    // points at 50K): on the quick six at 50K and 2% the best jet smoothing was at k = 48, the
    // quick sweep's largest, on all six (the results set quick_50k_2pct, removed from the tree:
    // git show 8a3415d:benchmark/results/quick_50k_2pct/tables.md).
    const bool dense = !quick && noisy.size() > 20000;
    bilateral(120, 25, 3, true); // the settings of CGAL's bilateral example
    if(dense)
      for(unsigned it : {1u, 3u}) bilateral(240, 25, it, false);
    for(unsigned k : quick ? std::vector<unsigned>{24, 48} : std::vector<unsigned>{24, 48, 120})
      for(double a : quick ? std::vector<double>{25} : std::vector<double>{15, 25, 45})
        for(unsigned it : {1u, 3u})
          if(!(k == 120 && a == 25 && it == 3)) bilateral(k, a, it, false);
    jet(24, true); // "24 for real-life point sets", CGAL's jet smoothing example
    for(unsigned k : quick ? std::vector<unsigned>{12, 48} : std::vector<unsigned>{12, 48, 96}) jet(k, false);
    if(dense) jet(192, false);
    for(bool ms : {false, true})
    {
      const std::string method = ms ? "MST mean shift (Hu et al. 2006)" : "BIL bilateral (Fleishman et al. 2003)";
      for(unsigned k : quick ? std::vector<unsigned>{24} : std::vector<unsigned>{16, 24, 48})
        for(unsigned it : {1u, 3u}) rival(method, ms, k, it, k == 24 && it == 1);
      if(dense)
        for(unsigned it : {1u, 3u}) rival(method, ms, 96, it, false);
    }
  }

  // ACCURACY_TABLE1="IT M K BIL_IT MST_IT": one row of the paper's Table 1 (benchmark/table1.sh):
  // the noisy input, the package's defaults, the paper-faithful setting with IT iterations, M x M
  // grids and K points in the mean-shift windows (the paper's k), and the paper's two rivals
  // with k = K, BIL_IT and MST_IT iterations; every other row is left out.
  if(const char* table1 = std::getenv("ACCURACY_TABLE1"))
  {
    unsigned it = 0, M = 0, k = 0, bil_it = 0, mst_it = 0;
    std::istringstream in(table1);
    if(!(in >> it >> M >> k >> bil_it >> mst_it))
    {
      std::cerr << "accuracy: ACCURACY_TABLE1 is \"IT M K BIL_IT MST_IT\", got '" << table1 << "'\n";
      return 2;
    }
    runs.resize(first_package_run + 1); // the input and the defaults
    runs.push_back([&, it, M, k] {
      std::vector<PN> pn = with_normals(noisy);
      const auto t0 = Clock::now();
      const auto rep = CGAL::nonlocal_denoise_point_set<Tag>(
        pn, params::point_map(Pmap()).normal_map(Nmap()).paper_faithful(true).number_of_iterations(it).grid_size(int(M))
              .mean_shift_neighbors(k));
      Result r{"NLD paper-faithful",
               "iterations=" + std::to_string(rep.number_of_iterations) + " M=" + std::to_string(M) +
                 " k=" + std::to_string(rep.number_of_neighbors),
               true, positions(pn)};
      r.seconds = seconds_since(t0);
      r.t_ms = rep.seconds_mean_shift;
      for(double t : rep.seconds_per_iteration) r.t_d += t / rep.seconds_per_iteration.size();
      return r;
    });
    rival("BIL bilateral (Fleishman et al. 2003)", false, k, bil_it, true);
    rival("MST mean shift (Hu et al. 2006)", true, k, mst_it, true);
  }
  else if(const char* only = std::getenv("NLD_ONLY")) // defaults: the input and the defaults' row alone
    runs.resize(std::string(only) == "paper" ? package_and_paper_runs
                : std::string(only) == "defaults" ? first_package_run + 1 : package_runs);
  // NLD_ABLATE="none,clusters,uniform_similarity,...": the defaults with one idea changed each
  // ("clusters": the mean-shift clusters on, as nonlocal_clusters(true); the others off, see
  // internal::Ablation; "none": the defaults' row again, by the internal call).
  if(const char* ablate = std::getenv("NLD_ABLATE"))
  {
    namespace ndi = CGAL::Nonlocal_denoising::internal;
    std::stringstream all(ablate);
    std::string name;
    while(std::getline(all, name, ','))
    {
      ndi::Settings s;
      s.iterations_from_noise = true;
      bool* const switches[] = {&s.clusters, &s.ablation.uniform_similarity, &s.ablation.uniform_trilateral,
                                &s.ablation.fixed_k, &s.ablation.no_sure, &s.ablation.no_groups,
                                &s.ablation.unit_step, &s.ablation.no_thin_parts, &s.ablation.paper_update};
      const char* const names[] = {"clusters", "uniform_similarity", "uniform_trilateral", "fixed_k", "no_sure",
                                   "no_groups", "unit_step", "no_thin_parts", "paper_update"};
      bool known = name == "none";
      for(std::size_t a = 0; a < sizeof(names) / sizeof(names[0]); ++a)
        if(name == names[a]) *switches[a] = known = true;
      if(!known)
      {
        std::cerr << "accuracy: unknown NLD_ABLATE entry '" << name << "'\n";
        return 2;
      }
      runs.push_back([&, s, name] {
        ndi::Cloud cloud = noisy_cloud();
        std::vector<ndi::Index> cluster;
        CGAL::Nonlocal_denoising::Report rep;
        ndi::Progress progress{std::function<bool(double)>()};
        const auto t0 = Clock::now();
        ndi::denoise<Tag>(cloud, s, cluster, rep, progress);
        std::vector<Point> p;
        for(const ndi::Vec3& x : cloud.pos) p.push_back(Point(x.x(), x.y(), x.z()));
        std::ostringstream setting;
        setting << "iterations=" << rep.number_of_iterations << " (k=" << rep.number_of_neighbors << ", rho="
                << std::setprecision(2) << rep.relative_noise << ", groups=" << rep.neighbor_groups << ", step=" << rep.step
                << ", thin=" << rep.thin_parts << ")";
        Result r{"NLD ablation " + name, setting.str(), false, p};
        r.seconds = seconds_since(t0);
        return r;
      });
    }
  }
  if(std::getenv("RIVALS_ONLY"))
    runs.erase(runs.begin() + std::ptrdiff_t(first_package_run), runs.begin() + std::ptrdiff_t(package_and_paper_runs));
  std::ofstream dump_index;
  if(dump_dir) dump_index.open(std::string(dump_dir) + "/runs.csv");
  for(std::size_t run_index = 0; run_index < runs.size(); ++run_index)
  {
    const Result r = runs[run_index]();
    double p2m = 0, nerr = 0, maxd = 0, avgd = 0;
    std::size_t finite = 0;
    std::vector<PN> pn = with_normals(r.points);
    CGAL::jet_estimate_normals<Tag>(pn, 24, CGAL::parameters::point_map(Pmap()).normal_map(Nmap()));
    std::vector<PN> dump_pn; // with ACCURACY_DUMP_DIR: the finite points, normals oriented by the mesh
    std::vector<double> dump_distance;
    for(std::size_t i = 0; i < r.points.size(); ++i)
    {
      const Point& p = r.points[i];
      if(!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) continue;
      ++finite;
      const auto cp = tree.closest_point_and_primitive(p);
      const double d2 = CGAL::squared_distance(p, cp.first);
      p2m += d2;
      const Vector fn = CGAL::Polygon_mesh_processing::compute_face_normal(cp.second, mesh);
      if(dump_dir)
      {
        dump_pn.push_back({p, fn * pn[i].second < 0 ? -pn[i].second : pn[i].second});
        dump_distance.push_back(std::sqrt(d2));
      }
      const double c = std::abs(fn * pn[i].second) / std::sqrt(pn[i].second.squared_length());
      nerr += std::acos(std::min(1., c)) * 180 / M_PI;
      const double d = std::sqrt(CGAL::squared_distance(p, noisy[i]));
      maxd = std::max(maxd, d);
      avgd += d;
    }
    p2m /= finite;
    if(dump_dir)
    {
      write_vtk(std::string(dump_dir) + "/run" + std::to_string(run_index) + ".vtk", dump_pn, dump_distance);
      dump_index << run_index << ",\"" << r.method << "\",\"" << r.setting << "\"," << r.is_default << "," << p2m * 1e4
                 << "\n";
      if(run_index == 0) continue; // the clean sample is not a method
    }
    const double chamfer = mean_nearest2(r.points, clean) + mean_nearest2(clean, r.points);
    const double p2m2 = p2m + mean_nearest2(reference, r.points);
    csv << name << "," << n << "," << noise_arg << "," << sigma << ",\"" << r.method << "\",\"" << r.setting << "\","
        << r.is_default << "," << chamfer * 1e4 << "," << p2m * 1e4 << "," << p2m2 * 1e4 << "," << maxd * 1e4 << ","
        << avgd / finite * 1e4 << "," << nerr / finite << "," << r.seconds << "," << r.t_ms << "," << r.t_d << ","
        << r.points.size() - finite << "\n";
    csv.flush();
  }
  return 0;
}
