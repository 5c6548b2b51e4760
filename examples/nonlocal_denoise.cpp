// Command-line non-local denoising of a point set (.xyz, .off, .ply in; .xyz, .ply out).
// Run with --help for the options.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3> Point_set;
namespace params = CGAL::Nonlocal_denoising::parameters;

namespace {

const char* usage = R"(usage: nonlocal_denoise INPUT [OUTPUT] [options]

Denoises the points of INPUT (.xyz, .off or .ply) by the non-local method of
Wang et al., "Similarity-based denoising of point-sampled surfaces" (2008), and writes
them with their normals to OUTPUT (.xyz or .ply; default: INPUT's name + _denoised.ply).

  --iterations N          non-local updates (default 3)
  --neighbors K           jet fits and trilateral filter neighborhood (default 24, >= 6)
  --mean-shift-neighbors K   adaptive mean-shift bandwidths (default 20)
  --mean-shift-iterations N  cap on mean-shift steps per point (default 50)
  --nonlocal-neighbors K  bound of the non-local sum, 0 = whole cluster (default 48)
  --grid-size M           odd M of the M x M grids (default 9)
  --grid-cell S           grid cell, input length unit (default 0: from the data)
  --grid-kernel A         width of G_a in Eq. 2, in cells (default 0: (M-1)/4)
  --grid-rotations R      1, 2 or 4 grid turns compared (default 2)
  --bandwidth H           similarity bandwidth h (default 0: from the data)
  --paper                 every choice as the paper makes it
  --oriented-normals      INPUT's normals are oriented: use them
  --sequential            one thread (the result is the same)
  --properties            with a .ply OUTPUT, also write per-point mean_curvature,
                          intensity, cluster and displacement
  --quiet                 no progress or timings
  --force                 allow OUTPUT to be INPUT (it is replaced only at the end)
  --help                  this text
)";

[[noreturn]] void fail(const std::string& message, int code = 1)
{
  std::cerr << "nonlocal_denoise: " << message << "\n";
  std::exit(code);
}

double number(const std::string& option, const std::string& text)
{
  std::istringstream in(text);
  double v;
  if(!(in >> v) || !in.eof()) fail("option " + option + " expects a number, got '" + text + "'", 2);
  return v;
}

} // namespace

int main(int argc, char** argv)
{
  std::map<std::string, double> values = {{"--iterations", 3},           {"--neighbors", 24},
                                          {"--mean-shift-neighbors", 20}, {"--mean-shift-iterations", 50},
                                          {"--nonlocal-neighbors", -1},   {"--grid-size", 9},
                                          {"--grid-cell", 0},             {"--grid-kernel", 0},
                                          {"--grid-rotations", -1},       {"--bandwidth", 0}};
  std::map<std::string, bool> flags = {{"--paper", false},      {"--oriented-normals", false}, {"--sequential", false},
                                       {"--properties", false}, {"--quiet", false},            {"--force", false}};
  std::vector<std::string> files;
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "--help" || arg == "-h") { std::cout << usage; return 0; }
    if(values.count(arg))
    {
      if(a + 1 >= argc) fail("option " + arg + " expects a value", 2);
      values[arg] = number(arg, argv[++a]);
    }
    else if(flags.count(arg)) flags[arg] = true;
    else if(arg.size() > 1 && arg[0] == '-') fail("unknown option " + arg + " (see --help)", 2);
    else files.push_back(arg);
  }
  if(files.empty() || files.size() > 2) fail("expects INPUT and optionally OUTPUT (see --help)", 2);
  const std::filesystem::path input = files[0];
  std::filesystem::path output = files.size() > 1 ? std::filesystem::path(files[1])
                                                  : input.parent_path() / (input.stem().string() + "_denoised.ply");
  const std::string ext = output.extension().string();
  if(ext != ".xyz" && ext != ".ply") fail("OUTPUT must end in .xyz or .ply: " + output.string(), 2);
  if(flags["--properties"] && ext != ".ply") fail("--properties needs a .ply OUTPUT", 2);
  std::error_code ec;
  if(std::filesystem::exists(output) && std::filesystem::equivalent(input, output, ec) && !flags["--force"])
    fail("OUTPUT is INPUT; pass --force to replace it", 2);
  if(!std::filesystem::is_regular_file(input)) fail("cannot read " + input.string() + ": no such file");

  Point_set points;
  if(!CGAL::IO::read_point_set(input.string(), points)) fail("cannot read points from " + input.string());
  if(points.empty()) fail(input.string() + " holds no points");
  if(flags["--oriented-normals"] && !points.has_normal_map()) fail("--oriented-normals: " + input.string() + " has no normals");
  points.add_normal_map(); // no-op if the file had normals
  const bool quiet = flags["--quiet"];

  auto H = points.add_property_map<double>("mean_curvature", 0.).first;
  auto delta = points.add_property_map<double>("intensity", 0.).first;
  auto cluster = points.add_property_map<int>("cluster", -1).first;
  auto moved = points.add_property_map<double>("displacement", 0.).first;

  int last_percent = -1;
  std::function<bool(double)> progress = [&](double f) {
    const int percent = int(f * 100);
    if(!quiet && percent / 5 != last_percent / 5)
    {
      std::cerr << "\rprogress " << percent << "%" << std::flush;
      last_percent = percent;
    }
    return true;
  };
  auto np = params::point_map(points.point_map())
              .normal_map(points.normal_map())
              .number_of_iterations(values["--iterations"])
              .number_of_neighbors(values["--neighbors"])
              .mean_shift_neighbors(values["--mean-shift-neighbors"])
              .mean_shift_max_iterations(values["--mean-shift-iterations"])
              .grid_size(values["--grid-size"])
              .grid_cell_size(values["--grid-cell"])
              .grid_kernel_width(values["--grid-kernel"])
              .similarity_bandwidth(values["--bandwidth"])
              .paper_faithful(flags["--paper"])
              .normals_are_oriented(flags["--oriented-normals"])
              .mean_curvature_map(H)
              .geometry_intensity_map(delta)
              .cluster_map(cluster)
              .displacement_map(moved)
              .callback(progress);
  const bool paper = flags["--paper"];
  const double nonlocal = values["--nonlocal-neighbors"] >= 0 ? values["--nonlocal-neighbors"] : (paper ? 0 : 48);
  const double rotations = values["--grid-rotations"] >= 0 ? values["--grid-rotations"] : (paper ? 1 : 2);

  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Nonlocal_denoising::Report report;
  try
  {
    auto full = np.nonlocal_neighbors(nonlocal).grid_rotations(rotations);
    report = flags["--sequential"] ? CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(points, full)
                                   : CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(points, full);
  }
  catch(const std::invalid_argument& e)
  {
    if(!quiet) std::cerr << "\n";
    fail(e.what(), 2);
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(!quiet)
  {
    std::cerr << "\r";
    std::cout << report.number_of_points << " points, " << report.number_of_skipped_points << " skipped, "
              << report.number_of_clusters << " clusters; |E| = " << report.average_spacing
              << ", grid cell = " << report.grid_cell_size << "\n";
    std::cout << "time (s): neighbors " << report.seconds_neighbors << ", normals " << report.seconds_normals
              << ", mean shift (T_MS) " << report.seconds_mean_shift;
    for(std::size_t i = 0; i < report.seconds_per_iteration.size(); ++i)
      std::cout << ", iteration " << i + 1 << " (T_D) " << report.seconds_per_iteration[i];
    std::cout << ", final normals " << report.seconds_final_normals << ", total " << total << "\n";
  }

  if(!flags["--properties"])
  {
    points.remove_property_map(H);
    points.remove_property_map(delta);
    points.remove_property_map(moved);
    points.remove_property_map(cluster);
  }

  // Write next to OUTPUT, then rename: a failure never leaves a half-written result.
  const std::filesystem::path temporary = output.string() + ".partial" + ext;
  bool written = ext == ".ply" ? CGAL::IO::write_PLY(temporary.string(), points, CGAL::parameters::stream_precision(17))
                               : CGAL::IO::write_XYZ(temporary.string(), points, CGAL::parameters::stream_precision(17));
  if(written) std::filesystem::rename(temporary, output, ec);
  if(!written || ec)
  {
    std::filesystem::remove(temporary, ec);
    fail("cannot write " + output.string());
  }
  if(!quiet) std::cout << "wrote " << output.string() << "\n";
  return 0;
}
