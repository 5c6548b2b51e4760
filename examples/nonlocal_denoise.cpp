// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Command-line non-local denoising of a point set (.xyz, .pwn, .off, .ply in; .xyz, .ply out).
// Run with --help for the options. Built with NLD_MPI (CMake finding MPI) it is
// nonlocal_denoise_mpi: `mpirun -np R nonlocal_denoise_mpi INPUT OUTPUT [options]` deals the
// tiles of the tiled path to the R ranks (on one file system) and writes the output of the
// single-process tiled run, bit for bit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Point_set_3/IO.h>
#include <CGAL/nonlocal_denoise_point_file.h>
#include <CGAL/nonlocal_denoise_point_set.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <unistd.h>

#ifdef NLD_MPI
#include <mpi.h>
#endif

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
typedef CGAL::Point_set_3<Kernel::Point_3, Kernel::Vector_3> Point_set;
namespace params = CGAL::Nonlocal_denoising::parameters;

namespace {

const char* usage = R"(usage: nonlocal_denoise INPUT [OUTPUT] [options]

Denoises the points of INPUT (.xyz, .pwn, .off or .ply) by the non-local method of
Wang et al., "Similarity-based denoising of point-sampled surfaces" (2008), and writes
them with their normals to OUTPUT (.xyz or .ply; default: INPUT's name + _denoised.ply).
Points with non-finite coordinates (nan, inf in a .xyz) are kept as they are.

  --iterations N          non-local updates (default: from the noise: where the
                          measured noise is resolved (rho < 0.19), the count before
                          SURE, the estimated mean squared error, rises (a twin run
                          gives its divergence), else until the points moved by 0.80 sigma on average
                          or stop moving, at most 10 (on clouds dense for their noise:
                          0.85 sigma, plateau 0.015 sigma, at most 20; there and
                          where the noise fills 24-neighborhoods without thin
                          parts, each move made 1.6 times); sigma measured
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
  --clusters              the non-local sum within the mean-shift clusters, as the
                          paper (default: the nearest on the point's side; on with
                          --paper and with --nonlocal-neighbors 0)
  --grid-size M           odd M of the M x M grids (default 9)
  --grid-cell S           grid cell, input length unit (default 0: from the data)
  --grid-kernel A         width of G_a in Eq. 2, in cells (default 0: (M-1)/4)
  --grid-rotations R      1, 2 or 4 grid turns compared (default 2; 1 with --paper)
  --bandwidth H           similarity bandwidth h (default 0: from the data)
  --paper                 every choice as the paper makes it
  --oriented-normals      INPUT's normals are oriented: use them
  --sequential            one thread (the result is the same)
  --properties            with a .ply OUTPUT, also write per-point mean_curvature,
                          intensity, displacement, and the cluster if the clusters
                          were made (--clusters, --paper, --nonlocal-neighbors 0)
  --max-memory MB         at most about MB MiB of memory: the file is read in passes
                          and processed in spatial tiles with halos (.xyz and binary
                          .ply only; --properties not available); 0: in memory
  --tiles N               at least N tiles (implies the tiled path)
  --halo W                tile halo, in grid half-widths (default 3)
  --quiet                 no progress, summary or timings
  --force                 allow OUTPUT to be INPUT (it is replaced only at the end)
  --help                  this text

Progress goes to stderr: on a terminal one line redrawn in place (stage, percent,
elapsed and estimated remaining time), else one line per stage. The summary (points,
skipped points and why, clusters, the choices made from the data) and the time of each
stage go to stdout.

OUTPUT is written to OUTPUT.partial.EXT and renamed when complete. An error is one line
on stderr; the exit status is 2 for a usage error (an unknown option, a value out of
range, too few points), 1 if INPUT cannot be read or OUTPUT cannot be written. Stopped
by SIGINT, SIGTERM or SIGHUP (mpirun sends SIGTERM to the other ranks when one dies),
the run removes its OUTPUT.partial.EXT and OUTPUT.tiles/, then ends by the signal.
)";

// Every failure is one line on stderr and a non-zero exit: 2 for a usage error, 1 otherwise.
#ifdef NLD_MPI
int mpi_rank = 0, mpi_ranks = 1; // this process among the MPI ranks
#else
constexpr int mpi_rank = 0, mpi_ranks = 1; // one process
#endif

[[noreturn]] void fail(const std::string& message, int code = 1)
{
  std::cerr << "nonlocal_denoise: " << message << "\n";
#ifdef NLD_MPI
  MPI_Abort(MPI_COMM_WORLD, code); // the other ranks stop too
#endif
  std::exit(code);
}

// The library's messages start with the name of the function called; the option is what the user gave.
std::string without_prefix(const std::string& what)
{
  const std::string prefix = "nonlocal_denoise_point_set: ";
  return what.compare(0, prefix.size(), prefix) == 0 ? what.substr(prefix.size()) : what;
}

// The stages of the progress that nonlocal_denoise_point_set() reports, by the bands of its
// fraction (Progress_plan in CGAL/Nonlocal_denoising/internal/denoise.h).
struct Stage
{
  double end;
  const char* name;
};
const Stage stages[] = {{0.05, "neighbors"}, {0.25, "normals"},    {0.30, "first jets"},
                        {0.40, "mean shift"}, {0.97, "iterations"}, {2.00, "final normals"}};
// Whether the mean-shift clusters are made (--clusters, --paper, --nonlocal-neighbors 0);
// without them the mean-shift band is the end of the first jets.
bool clusters_made = false;
std::size_t stage_of(double fraction)
{
  std::size_t s = 0;
  while(fraction >= stages[s].end) ++s;
  return s == 3 && !clusters_made ? 2 : s;
}

std::string minutes_seconds(double seconds)
{
  const long s = long(seconds + 0.5);
  std::ostringstream out;
  out << s / 60 << ":" << (s % 60 < 10 ? "0" : "") << s % 60;
  return out.str();
}

// Progress on stderr: on a terminal one line redrawn in place (stage, percent, elapsed,
// estimated remaining); elsewhere (a log, a pipe) one line per stage, each ended.
class Progress_display
{
  const bool m_terminal;
  const std::chrono::steady_clock::time_point m_start = std::chrono::steady_clock::now();
  std::chrono::steady_clock::time_point m_last_draw;
  std::size_t m_stage = std::size_t(-1);
  int m_percent = -1;
  bool m_line_open = false; // a terminal line to clear before other output

public:
  explicit Progress_display(bool terminal) : m_terminal(terminal) {}

  double elapsed() const { return std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count(); }

  void update(double fraction)
  {
    fraction = (std::min)((std::max)(fraction, 0.), 1.);
    const std::size_t stage = stage_of(fraction);
    const int percent = int(fraction * 100);
    if(!m_terminal)
    {
      if(m_stage != std::size_t(-1) && stage <= m_stage) return; // a stage is said once
      // On a small input the call first reports at the end of the neighbors (5%); it began there.
      if(m_stage == std::size_t(-1) && stage > 0)
        std::cerr << "nonlocal_denoise: " << stages[0].name << " (0%, " << minutes_seconds(0) << " elapsed)\n";
      m_stage = stage;
      std::cerr << "nonlocal_denoise: " << stages[stage].name << " (" << percent << "%, "
                << minutes_seconds(elapsed()) << " elapsed)\n"
                << std::flush;
      return;
    }
    const auto now = std::chrono::steady_clock::now();
    // Redrawn when the stage or the percent changes, else every 0.1 s at most (the clocks).
    if(stage == m_stage && percent == m_percent && now - m_last_draw < std::chrono::milliseconds(100)) return;
    m_stage = stage;
    m_percent = percent;
    m_last_draw = now;
    const double t = elapsed();
    std::cerr << "\r\033[Knonlocal_denoise: " << stages[stage].name << " " << percent << "%, elapsed "
              << minutes_seconds(t);
    if(fraction >= 0.01) std::cerr << ", remaining ~" << minutes_seconds(t * (1 - fraction) / fraction);
    std::cerr << std::flush;
    m_line_open = true;
  }

  // Clears the terminal line, so that what follows starts on a clean line.
  void finish()
  {
    if(m_line_open) std::cerr << "\r\033[K" << std::flush;
    m_line_open = false;
  }
};

// Lower-case extension of a path, with its dot.
std::string lower_extension(const std::filesystem::path& p)
{
  std::string ext = p.extension().string();
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

// A .xyz/.pwn as CGAL reads it (x y z [nx ny nz] per line, '#' comments, an optional count
// on the first line), except that nan and inf are numbers here: CGAL's number scanner
// (CGAL/IO/io.h, Input_rep<double>) takes digits, '.', 'e', '+' and '-' only, and rejects a
// file with a non-finite coordinate. Read into `points` (normals if a line has them); false
// if a line is malformed.
bool read_xyz_with_non_finite(const std::string& file, Point_set& points)
{
  std::ifstream in(file);
  if(!in) return false;
  Point_set read;
  read.add_normal_map();
  bool any_normal = false;
  std::string line;
  for(std::size_t number = 1; std::getline(in, line); ++number)
  {
    std::istringstream words(line);
    std::vector<double> v;
    std::string word;
    bool comment = false;
    while(words >> word)
    {
      if(v.empty() && word[0] == '#') { comment = true; break; }
      char* end = nullptr;
      const double x = std::strtod(word.c_str(), &end);
      if(end == word.c_str() || *end != 0) return false;
      v.push_back(x);
    }
    if(comment || v.empty()) continue;
    if(number == 1 && v.size() == 1) continue; // the count
    if(v.size() != 3 && v.size() < 6) return false;
    const Kernel::Vector_3 n = v.size() >= 6 ? Kernel::Vector_3(v[3], v[4], v[5]) : CGAL::NULL_VECTOR;
    any_normal = any_normal || n != CGAL::NULL_VECTOR;
    read.insert(Kernel::Point_3(v[0], v[1], v[2]), n);
  }
  if(!any_normal) read.remove_normal_map();
  points = std::move(read);
  return true;
}

bool is_finite(const Kernel::Point_3& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
bool is_usable_normal(const Kernel::Vector_3& n)
{
  const double l = n.squared_length();
  return l > 0 && std::isfinite(l);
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

// `handler` for signal `s`, unless the program was started with `s` ignored (a background job
// of a shell ignores SIGINT, nohup SIGHUP): that choice is the caller's.
void catch_signal(int s, void (*handler)(int))
{
  struct sigaction action = {}, before = {};
  action.sa_handler = handler;
  action.sa_flags = SA_RESTART; // the program's own reads and writes go on until it ends
  sigemptyset(&action.sa_mask);
  if(::sigaction(s, nullptr, &before) == 0 && before.sa_handler != SIG_IGN) ::sigaction(s, &action, nullptr);
}

// Stopped by a signal in the tiled path: the handler only writes the signal's number to a
// pipe (async-signal-safe); a thread of its own then removes the run's temporary files (work
// that is not) and ends the process by the signal. Until destroyed. The pipe stays open to the
// end of the program: a handler still running on another thread may write to it.
int signal_pipe[2] = {-1, -1};
extern "C" void forward_signal(int signal)
{
  const int saved = errno;
  const unsigned char c = static_cast<unsigned char>(signal);
  const ssize_t ignored = ::write(signal_pipe[1], &c, 1);
  (void)ignored;
  errno = saved;
}

class Removal_on_signal
{
public:
  explicit Removal_on_signal(std::function<void()> remove) : m_remove(std::move(remove))
  {
    if(signal_pipe[0] < 0 && ::pipe(signal_pipe) != 0) fail(std::string("cannot make a pipe: ") + std::strerror(errno));
    m_watcher = std::thread([this] {
      unsigned char signal = 0;
      while(::read(signal_pipe[0], &signal, 1) < 0 && errno == EINTR) {}
      if(signal == 0) return; // the run is over
      m_remove();
      std::cerr << "nonlocal_denoise: stopped by signal " << int(signal) << " (" << strsignal(signal)
                << "), its temporary files removed\n";
      std::signal(signal, SIG_DFL); // ended by the signal, as the caller asked (a shell's loop stops)
      ::raise(signal);
      ::_exit(128 + signal);
    });
    for(int s : {SIGINT, SIGTERM, SIGHUP}) catch_signal(s, forward_signal);
  }
  Removal_on_signal(const Removal_on_signal&) = delete;
  Removal_on_signal& operator=(const Removal_on_signal&) = delete;
  ~Removal_on_signal()
  {
    for(int s : {SIGINT, SIGTERM, SIGHUP}) catch_signal(s, SIG_DFL);
    const unsigned char over = 0;
    const ssize_t ignored = ::write(signal_pipe[1], &over, 1);
    (void)ignored;
    m_watcher.join();
  }

private:
  std::function<void()> m_remove;
  std::thread m_watcher;
};

double number(const std::string& option, const std::string& text)
{
  std::istringstream in(text);
  double v;
  if(!(in >> v) || !in.eof()) fail("option " + option + " expects a number, got '" + text + "'", 2);
  return v;
}

// The method's parameters as the options give them (no maps, no number_of_iterations, no
// normals_are_oriented): one pack for the parameter check, the in-memory and the tiled path.
auto method_parameters(std::map<std::string, double>& values, std::map<std::string, bool>& flags)
{
  const bool paper = flags["--paper"];
  clusters_made = paper || flags["--clusters"] || values["--nonlocal-neighbors"] == 0;
  return params::number_of_neighbors(values["--neighbors"])
    .mean_shift_neighbors(values["--mean-shift-neighbors"])
    .mean_shift_max_iterations(values["--mean-shift-iterations"])
    .nonlocal_neighbors(values["--nonlocal-neighbors"] >= 0 ? values["--nonlocal-neighbors"] : (paper ? 0 : 48))
    .nonlocal_clusters(paper || flags["--clusters"])
    .grid_size(values["--grid-size"])
    .grid_cell_size(values["--grid-cell"])
    .grid_kernel_width(values["--grid-kernel"])
    .grid_rotations(values["--grid-rotations"] >= 0 ? values["--grid-rotations"] : (paper ? 1 : 2))
    .similarity_bandwidth(values["--bandwidth"])
    .noise_standard_deviation(values["--noise"])
    .paper_faithful(paper);
}

// An error said on stderr already, by the rank it happened on: the exit status.
struct Said
{
  int status;
  explicit Said(int s) : status(s) {}
};

// The tiled path (CGAL::nonlocal_denoise_point_file()): the file in passes, the cloud in tiles.
int run_tiled(const std::string& input, const std::string& output, std::map<std::string, double>& values,
              std::map<std::string, bool>& flags, bool iterations_given)
{
  if(flags["--properties"]) fail("--properties is not available with --max-memory or --tiles", 2);
  if(values["--max-memory"] < 0 || values["--tiles"] < 0) fail("--max-memory and --tiles must be >= 0", 2);
  CGAL::Nonlocal_denoising::Tiling_options options;
  options.max_memory_mb = values["--max-memory"];
  options.min_tiles = std::size_t(values["--tiles"]);
  if(values["--halo"] >= 0) options.halo = values["--halo"];
  const bool quiet = flags["--quiet"];
  if(!quiet) options.log = [](const std::string& line) { std::cerr << "nonlocal_denoise: " << line << "\n"; };
  const auto np = method_parameters(values, flags).normals_are_oriented(flags["--oriented-normals"]);
  // A file that grows past `ulimit -f` gives an error to report, not a signal that kills.
  std::signal(SIGXFSZ, SIG_IGN);
  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Nonlocal_denoising::File_report report;
  try
  {
    // Rank 0 prepares (the passes, the tiles, the choices), every rank denoises its tiles, rank 0
    // writes; the job goes through OUTPUT.tiles/, on the file system the ranks share. One
    // process (no MPI): the same steps, those of CGAL::nonlocal_denoise_point_file().
    if(mpi_rank != 0) options.log = nullptr;
    auto steps = [&](auto tag, const auto& parameters) {
      typedef std::decay_t<decltype(parameters)> NP;
      CGAL::Nonlocal_denoising::internal::Tiled_job<decltype(tag), NP> job(input, output, options, parameters);
      auto barrier = [&](bool ok) {
#ifdef NLD_MPI
        int mine = ok ? 1 : 0, all = 0;
        MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MIN, MPI_COMM_WORLD);
        return all == 1;
#else
        return ok;
#endif
      };
      std::string error;
      bool usage = false; // the error is a usage error (status 2)
      auto step = [&](auto f) {
        try
        {
          f();
          return true;
        }
        catch(const std::exception& e)
        {
          usage = dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
          error = usage ? without_prefix(e.what()) : e.what();
          return false;
        }
      };
      // Stopped by a signal (Ctrl-C, or mpirun stopping the job when a rank dies): what this run
      // made goes, on whichever ranks are left: OUTPUT.tiles/ once rank 0 made it (renamed first,
      // so that nothing more is made in it while it goes), OUTPUT.partial.EXT once pass 4 began.
      std::atomic<bool> made{false}, finishing{false};
      const Removal_on_signal removal([&] {
        std::error_code ignored;
        if(job.created || made) // on rank 0 from its making, on the others from the barrier after it
        {
          const std::string gone = job.directory + ".removed." + std::to_string(::getpid());
          std::filesystem::rename(job.directory, gone, ignored);
          std::filesystem::remove_all(gone, ignored);
        }
        if(finishing) std::filesystem::remove(job.partial(), ignored);
      });
      typename decltype(job)::Temporary_directory guard(job); // removes what rank 0 made
      bool ok = barrier(mpi_rank != 0 || step([&] { job.make_directory(); }));
      made = ok;
      if(ok) ok = barrier(mpi_rank != 0 || step([&] { job.prepare(); }));
      if(ok) ok = barrier(step([&] { job.process(unsigned(mpi_rank), unsigned(mpi_ranks)); }));
      finishing = ok;
      if(ok) ok = barrier(mpi_rank != 0 || step([&] { job.finish(); }));
      if(!ok)
      {
#ifdef NLD_MPI
        if(!error.empty()) std::cerr << "nonlocal_denoise: " << error << "\n";
        if(mpi_rank == 0 && error.empty()) std::cerr << "nonlocal_denoise: another rank failed\n";
        throw Said(usage ? 2 : 1);
#else
        if(usage) throw std::invalid_argument(error);
        throw std::runtime_error(error);
#endif
      }
      return job.report;
    };
    report = flags["--sequential"]
               ? (iterations_given ? steps(CGAL::Sequential_tag(), np.number_of_iterations(values["--iterations"]))
                                   : steps(CGAL::Sequential_tag(), np))
               : (iterations_given ? steps(CGAL::Parallel_if_available_tag(), np.number_of_iterations(values["--iterations"]))
                                   : steps(CGAL::Parallel_if_available_tag(), np));
  }
  catch(const Said& said) // by the rank that failed
  {
#ifdef NLD_MPI
    MPI_Finalize();
#endif
    std::exit(said.status);
  }
  catch(const std::invalid_argument& e)
  {
    fail(without_prefix(e.what()), 2);
  }
  catch(const std::exception& e)
  {
    fail(e.what());
  }
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if(!quiet && mpi_rank == 0)
  {
    const auto& c = report.choices;
    std::cout << report.number_of_points << " points, " << report.number_of_skipped_points << " skipped (written as read), "
              << report.number_of_tiles << " tile(s), halo " << report.halo_width << " (" << report.points_processed
              << " points processed with the halos), " << report.tiles_flipped << " tile(s) flipped to agree; k = "
              << c.number_of_neighbors;
    if(c.neighbor_groups > 1) std::cout << " within " << c.neighbor_groups << " interleaved groups";
    if(c.thin_parts) std::cout << " on each point's own sheet";
    std::cout << ", " << c.number_of_iterations << " iteration(s)";
    if(c.step != 1) std::cout << " of step " << c.step;
    std::cout << ", grid cell " << c.grid_cell_size << "\n";
    std::cout << "time (s): reading and tiles " << report.seconds_reading << ", denoising " << report.seconds_denoising
              << ", writing " << report.seconds_writing << ", total " << total << "\n";
    std::cout << "wrote " << output << "\n";
  }
  return 0;
}

} // namespace

int run(int argc, char** argv);

int main(int argc, char** argv)
{
#ifdef NLD_MPI
  MPI_Init(&argc, &argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &mpi_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &mpi_ranks);
  const int status = run(argc, argv);
  MPI_Finalize();
  return status;
#else
  return run(argc, argv);
#endif
}

int run(int argc, char** argv)
{
  std::map<std::string, double> values = {{"--iterations", 3},           {"--neighbors", 0},
                                          {"--mean-shift-neighbors", 20}, {"--mean-shift-iterations", 50},
                                          {"--nonlocal-neighbors", -1},   {"--grid-size", 9},
                                          {"--grid-cell", 0},             {"--grid-kernel", 0},
                                          {"--grid-rotations", -1},       {"--bandwidth", 0},
                                          {"--noise", 0},                 {"--max-memory", 0},
                                          {"--tiles", 0},                 {"--halo", -1}};
  std::map<std::string, bool> flags = {{"--paper", false},      {"--oriented-normals", false}, {"--sequential", false},
                                       {"--properties", false}, {"--quiet", false},            {"--force", false},
                                       {"--clusters", false}};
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
    std::vector<Kernel::Point_3> none;
    try
    {
      // number_of_iterations is checked here only if given (1 is a valid value).
      CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
        none, method_parameters(values, flags).number_of_iterations(iterations_given ? values["--iterations"] : 1));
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
  const std::string input_ext = lower_extension(input);
  if(input_ext != ".xyz" && input_ext != ".pwn" && input_ext != ".off" && input_ext != ".ply")
    fail("cannot read points from " + input.string() + ": unsupported extension '" + input.extension().string()
         + "' (supported: .xyz, .pwn, .off, .ply)");

#ifdef NLD_MPI
  return run_tiled(input.string(), output.string(), values, flags, iterations_given); // always tiled
#endif
  if(values["--max-memory"] > 0 || values["--tiles"] > 0)
    return run_tiled(input.string(), output.string(), values, flags, iterations_given);

  // CGAL's readers (CGAL::IO::read_point_set(), which calls CGAL::IO::read_points() for each format).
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
      // CGAL's XYZ reader rejects nan and inf; such a file is read here, its points kept as they are.
      Point_set tolerant;
      if(!((input_ext == ".xyz" || input_ext == ".pwn") && read_xyz_with_non_finite(input.string(), tolerant)
           && std::any_of(tolerant.begin(), tolerant.end(), [&](Point_set::Index i) { return !is_finite(tolerant.point(i)); })))
        fail("cannot read points from " + input.string() + errors.detail());
      points = std::move(tolerant);
    }
    else
      errors.forward();
  }
  if(points.empty()) fail(input.string() + " holds no points");
  if(flags["--oriented-normals"] && !points.has_normal_map()) fail("--oriented-normals: " + input.string() + " has no normals");
  points.add_normal_map(); // no-op if the file had normals
  const bool quiet = flags["--quiet"];
  const std::size_t non_finite =
    std::size_t(std::count_if(points.begin(), points.end(), [&](Point_set::Index i) { return !is_finite(points.point(i)); }));
  if(!quiet && non_finite > 0)
    std::cout << input.string() << ": " << points.size() << " points, " << non_finite
              << " with non-finite coordinates (skipped, written back as they are)\n";

  auto H = points.add_property_map<double>("mean_curvature", 0.).first;
  auto delta = points.add_property_map<double>("intensity", 0.).first;
  auto cluster = points.add_property_map<int>("cluster", -1).first;
  auto moved = points.add_property_map<double>("displacement", 0.).first;

  auto skipped = points.add_property_map<bool>("skipped", false).first;
  // Which points had a usable given normal, for the reasons of the skipped ones.
  std::vector<char> usable_normal;
  if(flags["--oriented-normals"])
    for(Point_set::Index i : points) usable_normal.push_back(is_usable_normal(points.normal(i)) ? 1 : 0);

  Progress_display display(::isatty(STDERR_FILENO) == 1);
  std::function<bool(double)> progress = [&](double f) {
    if(!quiet) display.update(f);
    return true;
  };
  const auto np = method_parameters(values, flags)
              .normals_are_oriented(flags["--oriented-normals"])
              .point_map(points.point_map())
              .normal_map(points.normal_map())
              .mean_curvature_map(H)
              .geometry_intensity_map(delta)
              .cluster_map(cluster)
              .displacement_map(moved)
              .skipped_map(skipped)
              .callback(progress);

  const auto t0 = std::chrono::steady_clock::now();
  CGAL::Nonlocal_denoising::Report report;
  try
  {
    auto run = [&](const auto& parameters) {
      return flags["--sequential"] ? CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(points, parameters)
                                   : CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(points, parameters);
    };
    report = iterations_given ? run(np.number_of_iterations(values["--iterations"])) : run(np);
  }
  catch(const std::invalid_argument& e)
  {
    display.finish();
    fail(without_prefix(e.what()), 2);
  }
  catch(const std::exception& e)
  {
    display.finish();
    fail(std::string("denoising failed: ") + e.what());
  }
  display.finish();
  const double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  // Why points were skipped, from what is known here: the coordinates, the given normals;
  // the library does not say which of the other reasons applied.
  std::size_t skipped_non_finite = 0, skipped_normal = 0, skipped_other = 0;
  {
    std::size_t j = 0;
    for(Point_set::Index i : points)
    {
      const bool bad_normal = !usable_normal.empty() && !usable_normal[j++];
      if(!skipped[i]) continue;
      if(!is_finite(points.point(i))) ++skipped_non_finite;
      else if(bad_normal) ++skipped_normal;
      else ++skipped_other;
    }
  }
  points.remove_property_map(skipped);
  if(!quiet)
  {
    std::cout << report.number_of_points << " points, " << report.number_of_skipped_points << " skipped";
    if(report.number_of_skipped_points > 0)
    {
      std::string sep = " (";
      auto reason = [&](std::size_t n, const char* why) {
        if(n == 0) return;
        std::cout << sep << n << " " << why;
        sep = ", ";
      };
      reason(skipped_non_finite, "with non-finite coordinates");
      reason(skipped_normal, "with a zero or non-finite given normal");
      reason(skipped_other, "where no surface could be fitted to the neighbors (coincident or collinear), or whose "
                            "move would overflow");
      std::cout << ")";
    }
    if(report.number_of_clusters > 0) std::cout << ", " << report.number_of_clusters << " clusters";
    std::cout << "; |E| = " << report.average_spacing
              << ", grid cell = " << report.grid_cell_size << "; relative noise " << report.relative_noise
              << " (noise deviation " << report.noise_standard_deviation << ", rho* " << report.unsaturated_relative_noise
              << ") -> k = " << report.number_of_neighbors;
    if(report.neighbor_groups > 1) std::cout << " within " << report.neighbor_groups << " interleaved groups";
    if(report.thin_parts)
      std::cout << " on each point's own sheet (" << report.neighborhoods_split << " of " << report.neighborhoods_tested
                << " neighborhoods split)";
    std::cout << ", " << report.number_of_iterations << " iteration(s)";
    if(report.step != 1) std::cout << " of step " << report.step;
    std::cout << " (bending " << report.bending << ")\n";
    std::cout << "time (s): neighbors " << report.seconds_neighbors << ", normals " << report.seconds_normals;
    if(report.number_of_clusters > 0) std::cout << ", mean shift (T_MS) " << report.seconds_mean_shift;
    for(std::size_t i = 0; i < report.seconds_per_iteration.size(); ++i)
      std::cout << ", iteration " << i + 1 << " (T_D) " << report.seconds_per_iteration[i];
    std::cout << ", final normals " << report.seconds_final_normals << ", total " << total << "\n";
    std::cout << "iterations' stages (s): jets " << report.seconds_jets;
    if(report.thin_parts) std::cout << ", sheets " << report.seconds_sheets;
    std::cout << ", intensities " << report.seconds_intensities << ", grids " << report.seconds_grids
              << ", similarity and update " << report.seconds_update << "\n";
  }

  if(flags["--properties"] && report.number_of_clusters == 0) points.remove_property_map(cluster); // not made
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
    for(int s : {SIGINT, SIGTERM, SIGHUP}) catch_signal(s, remove_partial_and_exit);
  }
  std::string detail;
  bool written = false;
  {
    Captured_cerr errors;
    try
    {
      // CGAL's writer for a Point_set_3, by the extension (.xyz or .ply, with every property).
      written = CGAL::IO::write_point_set(temporary.string(), points, CGAL::parameters::stream_precision(17));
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
