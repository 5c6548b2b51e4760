// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line non-local denoising of a point set (.xyz, .off, .ply in; .xyz, .ply out).
// Run with --help for the options.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3> Point_set;
namespace params = CGAL::Nonlocal_denoising::parameters;

namespace {

const char* usage = R"(usage: nonlocal_denoise INPUT [OUTPUT] [options]

Denoises the points of INPUT (.xyz, .off or .ply) by the non-local method of
Wang et al., "Similarity-based denoising of point-sampled surfaces" (2008), and writes
them with their normals to OUTPUT (.xyz or .ply; default: INPUT's name + _denoised.ply).

  --iterations N          non-local updates (default: from the noise: 1 to 3 under
                          light noise, by how much the surface bends within a
                          neighborhood, else until the points moved by 0.75 sigma on average
                          or stop moving, at most 10 (on clouds dense for their noise:
                          0.85 sigma, plateau 0.015 sigma, at most 20); sigma measured
                          unless --noise;
                          3 with --paper)
  --noise SIGMA           standard deviation of the noise, input length unit, if known
                          (a scanner's spec): replaces the measured sigma in the rule
                          above (default 0: not known)
  --neighbors K           jet fits and trilateral filter neighborhood (default 0: from
                          the noise, 24 to 96, among interleaved groups of the points
                          on clouds dense for their noise; else >= 6, the K nearest)
  --mean-shift-neighbors K   adaptive mean-shift bandwidths (default 20)
  --mean-shift-iterations N  cap on mean-shift steps per point (default 50)
  --nonlocal-neighbors K  bound of the non-local sum, 0 = whole cluster (default 48;
                          0 with --paper)
  --grid-size M           odd M of the M x M grids (default 9)
  --grid-cell S           grid cell, input length unit (default 0: from the data)
  --grid-kernel A         width of G_a in Eq. 2, in cells (default 0: (M-1)/4)
  --grid-rotations R      1, 2 or 4 grid turns compared (default 2; 1 with --paper)
  --bandwidth H           similarity bandwidth h (default 0: from the data)
  --paper                 every choice as the paper makes it
  --oriented-normals      INPUT's normals are oriented: use them
  --sequential            one thread (the result is the same)
  --properties            with a .ply OUTPUT, also write per-point mean_curvature,
                          intensity, cluster and displacement
  --quiet                 no progress or timings
  --force                 allow OUTPUT to be INPUT (it is replaced only at the end)
  --help                  this text

OUTPUT is written to OUTPUT.partial.EXT and renamed when complete. An error is one line
on stderr; the exit status is 2 for a usage error (an unknown option, a value out of
range, too few points), 1 if INPUT cannot be read or OUTPUT cannot be written.
)";

// Every failure is one line on stderr and a non-zero exit: 2 for a usage error, 1 otherwise.
[[noreturn]] void fail(const std::string& message, int code = 1)
{
  std::cerr << "nonlocal_denoise: " << message << "\n";
  std::exit(code);
}

// The library's messages start with the function's name; the option is what the user gave.
std::string without_prefix(const std::string& what)
{
  const std::string prefix = "nonlocal_denoise_point_set: ";
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

// CGAL's readers and writers report errors on std::cerr, on lines of their own; while one
// runs, std::cerr goes to a buffer, whose first line then becomes part of our one-line message.
class Captured_cerr
{
  std::ostringstream m_text;
  std::streambuf* m_previous;

public:
  Captured_cerr() : m_previous(std::cerr.rdbuf(m_text.rdbuf())) {}
  ~Captured_cerr() { release(); }
  void release()
  {
    if(m_previous) std::cerr.rdbuf(m_previous);
    m_previous = nullptr;
  }
  // " (first line of what was written)", or "" if nothing was.
  std::string detail() const
  {
    std::string line = m_text.str();
    line = line.substr(0, line.find('\n'));
    return line.empty() ? line : " (" + line + ")";
  }
  // Passes on what a successful call wrote (warnings).
  void forward()
  {
    release();
    std::cerr << m_text.str();
  }
};

// The temporary output, removed if the program is interrupted while writing it.
char partial_path[4096] = {0};
extern "C" void remove_partial_and_exit(int signal)
{
  if(partial_path[0]) ::unlink(partial_path); // async-signal-safe, as _exit
  ::_exit(128 + signal);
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
  std::map<std::string, double> values = {{"--iterations", 3},           {"--neighbors", 0},
                                          {"--mean-shift-neighbors", 20}, {"--mean-shift-iterations", 50},
                                          {"--nonlocal-neighbors", -1},   {"--grid-size", 9},
                                          {"--grid-cell", 0},             {"--grid-kernel", 0},
                                          {"--grid-rotations", -1},       {"--bandwidth", 0},
                                          {"--noise", 0}};
  std::map<std::string, bool> flags = {{"--paper", false},      {"--oriented-normals", false}, {"--sequential", false},
                                       {"--properties", false}, {"--quiet", false},            {"--force", false}};
  std::vector<std::string> files;
  bool iterations_given = false; // else the library chooses them from the noise
  for(int a = 1; a < argc; ++a)
  {
    const std::string arg = argv[a];
    if(arg == "--help" || arg == "-h") { std::cout << usage; return 0; }
    if(values.count(arg))
    {
      if(a + 1 >= argc) fail("option " + arg + " expects a value", 2);
      values[arg] = number(arg, argv[++a]);
      iterations_given = iterations_given || arg == "--iterations";
    }
    else if(flags.count(arg)) flags[arg] = true;
    else if(arg.size() > 1 && arg[0] == '-') fail("unknown option " + arg + " (see --help)", 2);
    else files.push_back(arg);
  }
  if(files.empty() || files.size() > 2) fail("expects INPUT and optionally OUTPUT (see --help)", 2);
  // Every parameter is checked before INPUT is read: the call checks them before it looks
  // at the points, and an empty range is then left as it is.
  {
    const bool paper = flags["--paper"];
    std::vector<Kernel::Point_3> none;
    try
    {
      // number_of_iterations is checked here only if given (1 is a valid value).
      CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
        none, params::number_of_iterations(iterations_given ? values["--iterations"] : 1)
                .number_of_neighbors(values["--neighbors"])
                .mean_shift_neighbors(values["--mean-shift-neighbors"])
                .mean_shift_max_iterations(values["--mean-shift-iterations"])
                .nonlocal_neighbors(values["--nonlocal-neighbors"] >= 0 ? values["--nonlocal-neighbors"] : (paper ? 0 : 48))
                .grid_size(values["--grid-size"])
                .grid_cell_size(values["--grid-cell"])
                .grid_kernel_width(values["--grid-kernel"])
                .grid_rotations(values["--grid-rotations"] >= 0 ? values["--grid-rotations"] : (paper ? 1 : 2))
                .similarity_bandwidth(values["--bandwidth"])
                .noise_standard_deviation(values["--noise"])
                .paper_faithful(paper));
    }
    catch(const std::invalid_argument& e)
    {
      fail(without_prefix(e.what()), 2);
    }
  }
  const std::filesystem::path input = files[0];
  std::filesystem::path output = files.size() > 1 ? std::filesystem::path(files[1])
                                                  : input.parent_path() / (input.stem().string() + "_denoised.ply");
  const std::string ext = output.extension().string();
  if(ext != ".xyz" && ext != ".ply") fail("OUTPUT must end in .xyz or .ply: " + output.string(), 2);
  if(flags["--properties"] && ext != ".ply") fail("--properties needs a .ply OUTPUT", 2);
  std::error_code ec;
  if(std::filesystem::exists(output) && std::filesystem::equivalent(input, output, ec) && !flags["--force"])
    fail("OUTPUT is INPUT; pass --force to replace it", 2);
  // Where OUTPUT goes is checked before the work, not after.
  const std::filesystem::path output_dir = output.parent_path().empty() ? "." : output.parent_path();
  if(!std::filesystem::is_directory(output_dir, ec)) fail("cannot write " + output.string() + ": no directory " + output_dir.string());
  if(std::filesystem::is_directory(output, ec)) fail("cannot write " + output.string() + ": is a directory");
  const auto status = std::filesystem::status(input, ec);
  if(!std::filesystem::exists(status)) fail("cannot read " + input.string() + ": no such file");
  if(!std::filesystem::is_regular_file(status)) fail("cannot read " + input.string() + ": not a regular file");
  {
    std::ifstream probe(input);
    if(!probe) fail("cannot read " + input.string() + ": " + std::strerror(errno));
  }

  Point_set points;
  {
    Captured_cerr errors;
    bool read = false;
    try
    {
      read = CGAL::IO::read_point_set(input.string(), points);
    }
    catch(const std::exception& e)
    {
      errors.release();
      fail("cannot read points from " + input.string() + " (" + e.what() + ")");
    }
    if(!read)
    {
      errors.release();
      fail("cannot read points from " + input.string() + errors.detail());
    }
    errors.forward();
  }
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
              .number_of_neighbors(values["--neighbors"])
              .mean_shift_neighbors(values["--mean-shift-neighbors"])
              .mean_shift_max_iterations(values["--mean-shift-iterations"])
              .grid_size(values["--grid-size"])
              .grid_cell_size(values["--grid-cell"])
              .grid_kernel_width(values["--grid-kernel"])
              .similarity_bandwidth(values["--bandwidth"])
              .noise_standard_deviation(values["--noise"])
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
    const auto full = np.nonlocal_neighbors(nonlocal).grid_rotations(rotations);
    auto run = [&](const auto& parameters) {
      return flags["--sequential"] ? CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(points, parameters)
                                   : CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(points, parameters);
    };
    report = iterations_given ? run(full.number_of_iterations(values["--iterations"])) : run(full);
  }
  catch(const std::invalid_argument& e)
  {
    if(last_percent >= 0) std::cerr << "\n"; // end the progress line
    fail(without_prefix(e.what()), 2);
  }
  catch(const std::exception& e)
  {
    if(last_percent >= 0) std::cerr << "\n";
    fail(std::string("denoising failed: ") + e.what());
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(!quiet)
  {
    std::cerr << "\r";
    std::cout << report.number_of_points << " points, " << report.number_of_skipped_points << " skipped, "
              << report.number_of_clusters << " clusters; |E| = " << report.average_spacing
              << ", grid cell = " << report.grid_cell_size << "; relative noise " << report.relative_noise
              << " (noise deviation " << report.noise_standard_deviation << ", rho* " << report.unsaturated_relative_noise
              << ") -> k = " << report.number_of_neighbors;
    if(report.neighbor_groups > 1) std::cout << " within " << report.neighbor_groups << " interleaved groups";
    std::cout << ", " << report.number_of_iterations << " iteration(s) (bending " << report.bending << ")\n";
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
  if(temporary.string().size() < sizeof partial_path)
  {
    std::strcpy(partial_path, temporary.c_str());
    std::signal(SIGINT, remove_partial_and_exit);
    std::signal(SIGTERM, remove_partial_and_exit);
  }
  std::string detail;
  bool written = false;
  {
    Captured_cerr errors;
    try
    {
      written = ext == ".ply" ? CGAL::IO::write_PLY(temporary.string(), points, CGAL::parameters::stream_precision(17))
                              : CGAL::IO::write_XYZ(temporary.string(), points, CGAL::parameters::stream_precision(17));
    }
    catch(const std::exception& e)
    {
      written = false;
      detail = std::string(" (") + e.what() + ")";
    }
    if(detail.empty()) detail = errors.detail();
  }
  if(written) std::filesystem::rename(temporary, output, ec);
  if(!written || ec)
  {
    std::error_code ignored;
    std::filesystem::remove(temporary, ignored);
    fail("cannot write " + output.string() + (ec ? " (" + ec.message() + ")" : detail));
  }
  partial_path[0] = 0;
  if(!quiet) std::cout << "wrote " << output.string() << "\n";
  return 0;
}
