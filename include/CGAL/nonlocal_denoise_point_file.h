// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Non-local denoising of a point file larger than memory: in spatial tiles with halos,
// the file read and written in passes.

#ifndef CGAL_NONLOCAL_DENOISE_POINT_FILE_H
#define CGAL_NONLOCAL_DENOISE_POINT_FILE_H

#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/Nonlocal_denoising/internal/point_files.h>
#include <CGAL/Nonlocal_denoising/internal/tiles.h>

#include <CGAL/Bbox_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Kernel_traits.h>
#include <CGAL/property_map.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <cstring>
#include <functional>
#include <iterator>
#include <numeric>
#include <random>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <unistd.h>

namespace CGAL {
namespace Nonlocal_denoising {

/// \ingroup PkgNonlocalDenoisingRef
/// How `CGAL::nonlocal_denoise_point_file()` cuts a cloud into tiles.
struct Tiling_options
{
  /// the most memory the call should take, in MiB (its peak resident memory is about that);
  /// 0: no bound (one tile, unless `min_tiles`).
  double max_memory_mb = 0;
  /// at least this many tiles (0 or 1: as few as `max_memory_mb` allows).
  std::size_t min_tiles = 0;
  /// the width of each tile's halo, in grid half-widths (`Report::grid_cell_size` (M-1)/2,
  /// the radius of the trilateral neighborhoods): the points within it are processed with the
  /// tile and written by their own tile. See `constants::tile_halo`.
  double halo = constants::tile_halo;
  /// where the temporary files go (about 56 bytes a point, then 56 a point more), in a
  /// directory OUTPUT's name + .tiles made there (empty: OUTPUT.tiles/ beside OUTPUT); the call
  /// refuses to start if it exists, and removes it at the end, also after an error.
  std::string temporary_directory;
  /// the tiles' bucket files written at once (each open with a 64 KiB buffer) while the points
  /// are dealt to them; with more tiles the file is read once for each this many. The default
  /// keeps 16 MiB of buffers and a quarter of the usual limit of 1024 open files (0 is taken as 1).
  std::size_t bucket_files_at_once = 256;
  /// called with one line for each step (the tiles, each tile's time); may be empty.
  std::function<void(const std::string&)> log;
};

/// \ingroup PkgNonlocalDenoisingRef
/// What `CGAL::nonlocal_denoise_point_file()` did.
struct File_report
{
  std::size_t number_of_points = 0;   ///< points in the file, every one of them written
  std::size_t number_of_skipped_points = 0; ///< written as they were read (see `Report`)
  std::size_t number_of_tiles = 0;
  std::size_t points_processed = 0;   ///< points of all the tiles, halos included
  double halo_width = 0;              ///< in the input's length unit
  std::size_t tiles_flipped = 0;      ///< tiles whose normals were turned to agree with their neighbors'
  /// each tile's box (the outer ones reach infinity); a point is in the tile whose box holds it,
  /// min <= x < max on each axis
  std::vector<CGAL::Bbox_3> tile_boxes;
  /// the choices made from the data, on `constants::tile_plan_patches` patches of the cloud
  /// with the coarse σ̂ of its sample (with one tile: its whole report); every tile is given
  /// them (`choices_of`)
  Report choices;
  double seconds_reading = 0, seconds_denoising = 0, seconds_writing = 0;
};

namespace internal {

inline void write_all(int fd, const void* data, std::size_t size, std::uint64_t offset, const std::string& path)
{
  const char* p = static_cast<const char*>(data);
  while(size > 0)
  {
    errno = 0;
    const ssize_t w = ::pwrite(fd, p, size, off_t(offset));
    if(w <= 0)
    {
      if(w < 0 && errno == EINTR) continue;
      throw File_error("cannot write " + path + errno_text());
    }
    p += w;
    size -= std::size_t(w);
    offset += std::uint64_t(w);
  }
}

inline void read_all(int fd, void* data, std::size_t size, std::uint64_t offset, const std::string& path)
{
  char* p = static_cast<char*>(data);
  while(size > 0)
  {
    errno = 0;
    const ssize_t r = ::pread(fd, p, size, off_t(offset));
    if(r <= 0)
    {
      if(r < 0 && errno == EINTR) continue;
      throw File_error("cannot read " + path + (r == 0 ? std::string(": truncated") : errno_text()));
    }
    p += r;
    size -= std::size_t(r);
    offset += std::uint64_t(r);
  }
}

/// A file descriptor closed on destruction.
struct Descriptor
{
  int fd = -1;
  Descriptor() = default;
  Descriptor(const std::string& path, int flags) : fd(::open(path.c_str(), flags, 0644)) {}
  Descriptor(const Descriptor&) = delete;
  Descriptor& operator=(const Descriptor&) = delete;
  ~Descriptor() { if(fd >= 0) ::close(fd); }
};

/// A point of a tile's bucket file: its position in the file, its position, its given normal.
struct Bucket_record
{
  std::uint64_t index;
  double p[3], n[3];
};

/// A point's result, at 56 × its position in the results file: the tile that wrote it
/// (+1; 0: not written, the point is written as read), whether it was skipped.
struct Result_record
{
  double p[3], n[3];
  std::uint32_t tile_plus_one, skipped;
};
static_assert(sizeof(Result_record) == 56, "results are 56 bytes a point");

/// A halo point's normal as its guest tile found it (for the orientation of the tiles).
struct Halo_record
{
  std::uint64_t index;
  double n[3];
  std::uint64_t skipped; // the guest tile did not fit this point's normal
};

inline Point_format format_of(const std::string& path)
{
  std::string ext = std::filesystem::path(path).extension().string();
  for(char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  if(ext == ".xyz") return Point_format::xyz;
  if(ext == ".ply") return Point_format::ply;
  throw std::invalid_argument("nonlocal_denoise_point_file: " + path + ": the tiled path reads and writes .xyz and binary .ply only");
}

/// The steps of a tiled run, for a single process (run()) or for ranks that share a file
/// system (prepare() and finish() on one rank, process() on each, the job in `directory`).
template <typename ConcurrencyTag, typename NamedParameters>
class Tiled_job
{
  typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
  typedef Kernel::Point_3 Point_3;
  typedef Kernel::Vector_3 Vector_3;
  typedef std::chrono::steady_clock Clock;

public:
  std::string input, output, directory;
  Tiling_options options;
  const NamedParameters& np;
  const Settings settings; // np's, read once
  File_report report;
  Tile_tree tree;
  bool given_normals = false; // the input has normals
  bool oriented = false;      // normals_are_oriented: they keep their side, no tile is flipped
  bool choices_made = false;  // prepare() made the choices (on patches): every tile is given them

  Tiled_job(const std::string& in, const std::string& out, const Tiling_options& o, const NamedParameters& p)
    : input(in), output(out), options(o), np(p), settings(read_settings(p, "nonlocal_denoise_point_file"))
  {
    // A directory of its own, made by make_directory() (which refuses one that exists): only what the
    // job made is ever removed.
    directory = o.temporary_directory.empty()
                  ? out + ".tiles"
                  : (std::filesystem::path(o.temporary_directory) / (std::filesystem::path(out).filename().string() + ".tiles")).string();
    oriented = settings.normals_are_oriented;
  }

  std::string bucket(int t) const { return directory + "/tile" + std::to_string(t) + ".points"; }
  std::string halo(int t) const { return directory + "/tile" + std::to_string(t) + ".halo"; }
  std::string results() const { return directory + "/results"; }
  std::string job() const { return directory + "/job"; }
  void log(const std::string& line) const { if(options.log) options.log(line); }

  /// The call on `points` (their given normals in `normals` if any); `fixed`: with the
  /// choices of `report.choices`.
  Report denoise(std::vector<Point_3>& points, std::vector<Vector_3>& normals, std::vector<char>& skipped, bool fixed,
                 std::vector<char>* measured = nullptr, double coarse_sigma = 0)
  {
    std::vector<std::size_t> ids(points.size());
    std::iota(ids.begin(), ids.end(), std::size_t(0));
    skipped.assign(points.size(), 0);
    const auto maps = np.point_map(CGAL::make_property_map(points))
                        .normal_map(CGAL::make_property_map(normals))
                        .skipped_map(CGAL::make_property_map(skipped));
    if(fixed) return CGAL::nonlocal_denoise_point_set<ConcurrencyTag>(ids, maps.choices_of(report.choices));
    if(measured)
      return CGAL::nonlocal_denoise_point_set<ConcurrencyTag>(
        ids, maps.choice_points_map(CGAL::make_property_map(*measured)).coarse_noise_deviation(coarse_sigma));
    return CGAL::nonlocal_denoise_point_set<ConcurrencyTag>(ids, maps);
  }

  /// One process: every step.
  void run()
  {
    Temporary_directory guard(*this);
    prepare();
    process(0, 1);
    finish();
  }

  std::atomic<bool> created{false}; // make_directory() made `directory` (read by a caller's signal watcher too)

  /// OUTPUT's temporary name while finish() writes it, renamed to OUTPUT at the end.
  std::string partial() const { return output + ".partial" + std::filesystem::path(output).extension().string(); }

  /// Removes the job's directory on destruction, if the job made it.
  struct Temporary_directory
  {
    const Tiled_job* job;
    explicit Temporary_directory(const Tiled_job& j) : job(&j) {}
    ~Temporary_directory()
    {
      std::error_code ignored;
      if(job->created) std::filesystem::remove_all(job->directory, ignored);
    }
  };

  /// Checks the files' formats, then makes the job's directory, refusing one that exists (the
  /// first thing prepare() does, unless done).
  void make_directory()
  {
    format_of(input); // a usage error before any file is made
    format_of(output);
    std::error_code ec;
    if(std::filesystem::exists(directory, ec))
      throw File_error("cannot create " + directory + ": it exists (another run's, or left by one that was killed: remove it)");
    if(!std::filesystem::create_directories(directory, ec) || ec)
      throw File_error("cannot create " + directory + (ec ? ": " + ec.message() : std::string()));
    created = true;
  }

  /// The first pass (count, bounds, sample), the choices on patches, the tiles, the second
  /// pass (the points to their tiles' buckets), the results file; the job saved.
  void prepare()
  {
    const auto t0 = Clock::now();
    if(!created) make_directory();
    // Pass 1: the count and a uniform sample of the finite points (reservoir sampling, seeded: the same tiles every run).
    std::vector<Vec3> sample;
    std::size_t n = 0, n_finite = 0;
    {
      Point_file_reader in(input, format_of(input));
      std::mt19937_64 random(0x5eed);
      Vec3 p, nn;
      while(in.next(p, nn))
      {
        ++n;
        if(!p.allFinite()) continue;
        if(sample.size() < constants::tile_sample_points) sample.push_back(p);
        else
        {
          const std::uint64_t j = random() % std::uint64_t(n_finite + 1);
          if(j < sample.size()) sample[j] = p;
        }
        ++n_finite;
      }
      given_normals = in.has_normals();
    }
    if(oriented && !given_normals)
      throw std::invalid_argument("nonlocal_denoise_point_file: normals_are_oriented, but " + input + " has no normals");
    report.number_of_points = n;
    const double weight = sample.empty() ? 1. : double(n_finite) / double(sample.size());
    const double mb = 1024. * 1024.;
    const double room = (std::max)(0., options.max_memory_mb * mb - constants::tile_fixed_bytes);
    const double capacity = options.max_memory_mb > 0 ? room / constants::tile_bytes_per_point
                                                      : std::numeric_limits<double>::infinity();
    // A call that makes the choices may run SURE's twin (the tiles, given the choices, do not).
    const double choosing_capacity = options.max_memory_mb > 0 ? room / constants::choosing_bytes_per_point
                                                               : std::numeric_limits<double>::infinity();
    const std::size_t min_tiles = (std::max)(std::size_t(1), options.min_tiles);
    const bool one_tile = (double(n_finite) <= choosing_capacity && min_tiles <= 1) || sample.empty(); // nothing to cut

    // The choices from the data: on the whole cloud if it is one tile, else on patches of it.
    if(!one_tile)
    {
      // Patches about constants::tile_plan_patches points of the sample (a uniform random
      // sample: the centers are spread over the surface as the points are), each the points
      // nearest its center (a cube), together at most constants::tile_plan_points.
      std::size_t patches = (std::min)(constants::tile_plan_patches, sample.size());
      const double total = (std::min)(choosing_capacity, double(constants::tile_plan_points));
      std::size_t per_patch = (std::max)(std::size_t(1), std::size_t(total / double(patches) / weight));
      // Each patch with a margin as wide as twice the widest neighborhood the choices measure
      // (4 k_max points, the groups' bending test), so that the points measured
      // (choice_points_map: the core) have whole neighborhoods.
      std::vector<Vec3> centers;
      for(std::size_t j = 0; j < patches; ++j) centers.push_back(sample[j * (sample.size() / patches)]);
      std::vector<double> sides(patches), margins(patches, -1.);
      std::vector<double> d(sample.size());
      const std::size_t wide = (std::min)(d.size(), std::size_t(std::ceil(4. * double(constants::k_max) / weight)));
      auto nth = [&](std::size_t m) { // the m-th smallest of d, m >= 1
        std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(m - 1), d.end());
        return d[m - 1];
      };
      // The cores shrunk until the patches with their margins fit the memory bound, while they
      // hold about the points of a noise sample (constants::noise_sample_points, what the whole
      // call measures; overlaps counted twice); then half the patches (every other center:
      // still spread), whose cores hold that many; one patch's core then shrinks further. One
      // patch whose margin alone exceeds the bound is kept.
      const double least = double(constants::noise_sample_points) / weight; // in points of the sample
      for(;;)
      {
        for(std::size_t j = 0; j < patches; ++j)
        {
          for(std::size_t i = 0; i < sample.size(); ++i) d[i] = (sample[i] - centers[j]).cwiseAbs().maxCoeff();
          if(margins[j] < 0) margins[j] = 2 * nth((std::max)(std::size_t(1), wide));
          sides[j] = nth((std::min)(per_patch, d.size()));
        }
        std::size_t held = 0;
        for(const Vec3& p : sample)
          for(std::size_t j = 0; j < patches; ++j)
            if((p - centers[j]).cwiseAbs().maxCoeff() <= sides[j] + margins[j]) { ++held; break; }
        if(double(held) * weight <= choosing_capacity) break;
        if(per_patch > 1 && (patches == 1 || double(per_patch / 2) * double(patches) >= least)) per_patch /= 2;
        else if(patches > 1)
        {
          for(std::size_t j = 0; 2 * j < patches; ++j)
          {
            centers[j] = centers[2 * j];
            margins[j] = margins[2 * j];
          }
          patches = (patches + 1) / 2;
          centers.resize(patches);
          margins.resize(patches);
          sides.resize(patches);
          per_patch = (std::max)(per_patch, std::size_t(std::ceil(least / double(patches))));
        }
        else break;
      }
      std::vector<double>().swap(d);
      std::vector<Point_3> points;
      std::vector<Vector_3> normals;
      std::vector<char> core;
      {
        Point_file_reader in(input, format_of(input));
        Vec3 p, nn;
        while(in.next(p, nn))
        {
          if(!p.allFinite()) continue;
          bool taken = false, measured = false;
          for(std::size_t j = 0; j < patches; ++j)
          {
            const double d = (p - centers[j]).cwiseAbs().maxCoeff();
            taken = taken || d <= sides[j] + margins[j];
            measured = measured || d <= sides[j];
          }
          if(!taken) continue;
          points.emplace_back(p.x(), p.y(), p.z());
          normals.emplace_back(nn.x(), nn.y(), nn.z());
          core.push_back(measured ? 1 : 0);
        }
      }
      std::vector<char> skipped;
      const auto t_plan = Clock::now();
      report.choices = denoise(points, normals, skipped, false, &core, sampled_coarse_sigma<ConcurrencyTag>(sample));
      log("choices from the data on " + std::to_string(std::count(core.begin(), core.end(), char(1))) + " points of "
          + std::to_string(patches) + " patches (" + std::to_string(points.size()) + " with their margins): k = "
          + std::to_string(report.choices.number_of_neighbors) + ", " + std::to_string(report.choices.number_of_iterations)
          + " iteration(s), " + std::to_string(report.choices.neighbor_groups) + " group(s) ("
          + std::to_string(elapsed(t_plan)) + " s)");
      choices_made = true;
      const int M = settings.M;
      report.halo_width = options.halo * report.choices.grid_cell_size * (M - 1) / 2.;
      if(!cut_tiles(tree, sample, weight, report.halo_width, capacity, min_tiles))
        throw std::invalid_argument("nonlocal_denoise_point_file: max_memory is too small for the tiles' halos ("
                                    + std::to_string(options.max_memory_mb) + " MiB)");
    }
    boxes();

    // Pass 3: each finite point to the bucket of every tile whose box widened by the halo holds
    // it, for options.bucket_files_at_once tiles at a time (one read of the file each).
    const std::size_t at_once = (std::max)(std::size_t(1), options.bucket_files_at_once);
    for(std::size_t first = 0; first < tree.size(); first += at_once)
    {
      const std::size_t last = (std::min)(tree.size(), first + at_once);
      std::vector<std::vector<char>> buffers(last - first, std::vector<char>(1 << 16)); // outlive the files
      std::vector<File> buckets;
      for(std::size_t t = first; t < last; ++t)
      {
        errno = 0;
        buckets.emplace_back(bucket(int(t)), "wb");
        if(!buckets.back()) throw File_error("cannot write " + bucket(int(t)) + errno_text());
        std::setvbuf(buckets.back().f, buffers[t - first].data(), _IOFBF, buffers[t - first].size());
      }
      Point_file_reader in(input, format_of(input));
      Vec3 p, nn;
      std::uint64_t index = 0;
      for(; in.next(p, nn); ++index)
      {
        if(!p.allFinite()) continue;
        const Bucket_record r{index, {p.x(), p.y(), p.z()}, {nn.x(), nn.y(), nn.z()}};
        tree.within(p, one_tile ? 0. : report.halo_width, [&](int t) {
          if(std::size_t(t) < first || std::size_t(t) >= last) return;
          if(std::fwrite(&r, sizeof r, 1, buckets[std::size_t(t) - first].f) != 1)
            throw File_error("cannot write " + bucket(t) + errno_text());
          ++report.points_processed;
        });
      }
      if(index != n) throw File_error("cannot read points from " + input + ": its count changed while it was processed");
      for(std::size_t t = first; t < last; ++t)
        if(!buckets[t - first].close()) throw File_error("cannot write " + bucket(int(t)) + errno_text());
    }
    {
      Descriptor r(results(), O_CREAT | O_TRUNC | O_WRONLY);
      if(r.fd < 0 || ::ftruncate(r.fd, off_t(n * sizeof(Result_record))) != 0)
        throw File_error("cannot write " + results() + errno_text());
    }
    save();
    report.seconds_reading = elapsed(t0);
    log(std::to_string(n) + " points, " + std::to_string(tree.size()) + " tile(s), halo " + std::to_string(report.halo_width)
        + ", " + std::to_string(report.points_processed) + " points with the halos");
  }

  /// The tiles t with t mod `ranks` = `rank`, each denoised with the choices, its points'
  /// results written at their places; the job loaded first if this process did not prepare it.
  void process(unsigned rank, unsigned ranks)
  {
    if(rank != 0) load();
    const auto t0 = Clock::now();
    const bool choosing = !choices_made; // one tile, the whole cloud: its call makes the choices
    Descriptor out(results(), O_WRONLY);
    if(out.fd < 0) throw File_error("cannot write " + results() + errno_text());
    for(std::size_t t = rank; t < tree.size(); t += ranks)
    {
      const auto t_tile = Clock::now();
      std::vector<Bucket_record> records;
      {
        errno = 0;
        File in(bucket(int(t)), "rb");
        if(!in) throw File_error("cannot read " + bucket(int(t)) + errno_text());
        Bucket_record r;
        while(std::fread(&r, sizeof r, 1, in.f) == 1) records.push_back(r);
        if(std::ferror(in.f)) throw File_error("cannot read " + bucket(int(t)) + errno_text());
      }
      std::error_code ec;
      std::filesystem::remove(bucket(int(t)), ec);
      std::vector<Point_3> points;
      std::vector<Vector_3> normals;
      points.reserve(records.size());
      normals.reserve(records.size());
      for(const Bucket_record& r : records)
      {
        points.emplace_back(r.p[0], r.p[1], r.p[2]);
        normals.emplace_back(r.n[0], r.n[1], r.n[2]);
      }
      std::vector<char> skipped(points.size(), 1);
      // Too few for a fit: written as read, skipped.
      if(points.size() >= (std::max)(settings.k + 1, constants::k_min + 1))
      {
        Report r = denoise(points, normals, skipped, !choosing);
        if(choosing) report.choices = r;
      }
      File halo_out;
      if(tree.size() > 1 && !oriented)
      {
        errno = 0;
        halo_out = File(halo(int(t)), "wb");
        if(!halo_out) throw File_error("cannot write " + halo(int(t)) + errno_text());
      }
      std::size_t interior = 0;
      for(std::size_t i = 0; i < records.size(); ++i)
      {
        const Vec3 q(records[i].p[0], records[i].p[1], records[i].p[2]);
        const Vector_3& nv = normals[i];
        if(tree.owner(q) == int(t))
        {
          const Point_3& p = points[i];
          const Result_record r{{p.x(), p.y(), p.z()}, {nv.x(), nv.y(), nv.z()}, std::uint32_t(t + 1), std::uint32_t(skipped[i] ? 1 : 0)};
          write_all(out.fd, &r, sizeof r, records[i].index * sizeof(Result_record), results());
          ++interior;
        }
        else if(halo_out)
        {
          const Halo_record h{records[i].index, {nv.x(), nv.y(), nv.z()}, std::uint64_t(skipped[i] ? 1 : 0)};
          if(std::fwrite(&h, sizeof h, 1, halo_out.f) != 1) throw File_error("cannot write " + halo(int(t)) + errno_text());
        }
      }
      if(halo_out && !halo_out.close()) throw File_error("cannot write " + halo(int(t)) + errno_text());
      log("tile " + std::to_string(t + 1) + " of " + std::to_string(tree.size()) + ": " + std::to_string(interior)
          + " points, " + std::to_string(records.size() - interior) + " in its halo, " + std::to_string(elapsed(t_tile)) + " s");
    }
    report.seconds_denoising = elapsed(t0);
  }

  /// The tiles' normals made to agree (from their halos), then the output: every point of
  /// the input in its order, its result or, if it has none, as read; written beside OUTPUT
  /// and renamed when complete.
  void finish()
  {
    const auto t0 = Clock::now();
    std::vector<char> flip(tree.size(), 0);
    Descriptor res(results(), O_RDONLY);
    if(res.fd < 0) throw File_error("cannot read " + results() + errno_text());
    if(tree.size() > 1 && !oriented)
    {
      Tile_orientation votes;
      for(std::size_t t = 0; t < tree.size(); ++t)
      {
        File in(halo(int(t)), "rb");
        if(!in) throw File_error("cannot read " + halo(int(t)) + errno_text());
        Halo_record h;
        while(std::fread(&h, sizeof h, 1, in.f) == 1)
        {
          Result_record r;
          read_all(res.fd, &r, sizeof r, h.index * sizeof(Result_record), results());
          if(r.tile_plus_one == 0 || r.skipped || h.skipped) continue;
          const double dot = h.n[0] * r.n[0] + h.n[1] * r.n[1] + h.n[2] * r.n[2];
          if(dot != 0) votes.vote(int(t), int(r.tile_plus_one - 1), dot > 0);
        }
      }
      flip = votes.flips(tree.size());
      report.tiles_flipped = std::size_t(std::count(flip.begin(), flip.end(), char(1)));
    }
    const std::string partial = this->partial();
    try
    {
      Point_file_reader in(input, format_of(input));
      Point_file_writer out(partial, format_of(output), in, report.number_of_points);
      File results_in(results(), "rb");
      if(!results_in) throw File_error("cannot read " + results() + errno_text());
      Vec3 p, n;
      std::size_t written = 0;
      while(in.next(p, n))
      {
        Result_record r;
        if(std::fread(&r, sizeof r, 1, results_in.f) != 1) throw File_error("cannot read " + results() + ": truncated");
        if(r.tile_plus_one > 0)
        {
          const double s = flip[r.tile_plus_one - 1] && !r.skipped ? -1. : 1.; // a skipped point's normal is as read
          p = Vec3(r.p[0], r.p[1], r.p[2]);
          n = s * Vec3(r.n[0], r.n[1], r.n[2]);
          if(r.skipped) ++report.number_of_skipped_points;
        }
        else ++report.number_of_skipped_points;
        out.write(p, n, in.record());
        ++written;
      }
      if(written != report.number_of_points)
        throw File_error("cannot read points from " + input + ": it changed while it was processed");
      out.finish(in);
      std::error_code ec;
      std::filesystem::rename(partial, output, ec);
      if(ec) throw File_error("cannot write " + output + ": " + ec.message());
    }
    catch(...)
    {
      std::error_code ignored;
      std::filesystem::remove(partial, ignored);
      throw;
    }
    report.seconds_writing = elapsed(t0);
  }

  /// The job, for the other ranks: the tiles, the choices, the report so far (hex floats: exact).
  void save() const
  {
    File f(job(), "w");
    if(!f) throw File_error("cannot write " + job() + errno_text());
    const Report& c = report.choices;
    std::fprintf(f.f, "%zu %zu %d %d %d %a\n", report.number_of_points, report.points_processed, given_normals ? 1 : 0,
                 oriented ? 1 : 0, choices_made ? 1 : 0, report.halo_width);
    std::fprintf(f.f, "%d %zu %u %u %a %a %d %a %a %zu\n", c.completed ? 1 : 0, c.number_of_neighbors, c.neighbor_groups,
                 c.number_of_iterations, c.average_spacing, c.grid_cell_size, c.thin_parts ? 1 : 0, c.step,
                 c.noise_standard_deviation, c.similarity_bandwidth.size());
    for(double h : c.similarity_bandwidth) std::fprintf(f.f, "%a\n", h);
    std::fprintf(f.f, "%zu\n", tree.nodes.size());
    for(const auto& v : tree.nodes) std::fprintf(f.f, "%d %a %d %d %d\n", v.axis, v.value, v.left, v.right, v.tile);
    if(!f.close()) throw File_error("cannot write " + job() + errno_text());
  }

  void load()
  {
    File f(job(), "r");
    if(!f) throw File_error("cannot read " + job() + errno_text());
    Report& c = report.choices;
    int normals = 0, orient = 0, made = 0, completed = 0, thin = 0;
    std::size_t hs = 0, nodes = 0;
    bool ok = std::fscanf(f.f, "%zu %zu %d %d %d %la", &report.number_of_points, &report.points_processed, &normals, &orient,
                          &made, &report.halo_width) == 6
              && std::fscanf(f.f, "%d %zu %u %u %la %la %d %la %la %zu", &completed, &c.number_of_neighbors,
                             &c.neighbor_groups, &c.number_of_iterations, &c.average_spacing, &c.grid_cell_size, &thin,
                             &c.step, &c.noise_standard_deviation, &hs) == 10;
    given_normals = normals != 0;
    oriented = orient != 0;
    choices_made = made != 0;
    c.completed = completed != 0;
    c.thin_parts = thin != 0;
    c.similarity_bandwidth.resize(ok ? hs : 0);
    for(double& h : c.similarity_bandwidth) ok = ok && std::fscanf(f.f, "%la", &h) == 1;
    ok = ok && std::fscanf(f.f, "%zu", &nodes) == 1;
    tree.nodes.assign(ok ? nodes : 0, Tile_tree::Node());
    tree.leaves.clear();
    for(auto& v : tree.nodes)
      ok = ok && std::fscanf(f.f, "%d %la %d %d %d", &v.axis, &v.value, &v.left, &v.right, &v.tile) == 5;
    if(!ok) throw File_error("cannot read " + job() + ": malformed");
    int leaves = 0;
    for(const auto& v : tree.nodes) leaves += v.axis < 0 ? 1 : 0;
    tree.leaves.assign(std::size_t(leaves), -1);
    for(std::size_t i = 0; i < tree.nodes.size(); ++i)
      if(tree.nodes[i].axis < 0) tree.leaves[std::size_t(tree.nodes[i].tile)] = int(i);
    boxes();
  }

  void boxes()
  {
    report.number_of_tiles = tree.size();
    report.tile_boxes.clear();
    for(int v : tree.leaves)
    {
      const auto& n = tree.nodes[v];
      report.tile_boxes.emplace_back(n.lo.x(), n.lo.y(), n.lo.z(), n.hi.x(), n.hi.y(), n.hi.z());
    }
  }
};

/// A point of a streamed range: a `Point_3` (`n` untouched), or a pair of a `Point_3` and its
/// normal (whether there is one is the value type's: Stream_value::with_normals).
template <typename Point>
void stream_coordinates(const Point& p, Vec3& q, Vec3&)
{
  q = Vec3(CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z()));
}
template <typename Point, typename Vector>
void stream_coordinates(const std::pair<Point, Vector>& pn, Vec3& q, Vec3& n)
{
  stream_coordinates(pn.first, q, n);
  n = Vec3(CGAL::to_double(pn.second.x()), CGAL::to_double(pn.second.y()), CGAL::to_double(pn.second.z()));
}

/// The point type of a streamed range's value type and the pair the output receives.
template <typename T>
struct Stream_value
{
  typedef T Point;
  typedef typename CGAL::Kernel_traits<T>::Kernel::Vector_3 Vector;
  static constexpr bool with_normals = false;
};
template <typename P, typename V>
struct Stream_value<std::pair<P, V>>
{
  typedef P Point;
  typedef V Vector;
  static constexpr bool with_normals = true;
};

/// A directory of the streamed call's own (its spooled input and output) in `parent` (empty:
/// the system's temporary directory), which must exist; removed with what it holds on
/// destruction. Its name takes a random suffix until it is new (a killed run's directory
/// stays, but no later call stumbles on it).
struct Stream_directory
{
  std::string path;
  explicit Stream_directory(const std::string& parent)
  {
    const std::filesystem::path base = parent.empty() ? std::filesystem::temp_directory_path() : std::filesystem::path(parent);
    std::error_code ec;
    if(!std::filesystem::is_directory(base, ec)) throw File_error("cannot create a directory in " + base.string() + ": no such directory");
    std::random_device device;
    std::mt19937_64 random((std::uint64_t(device()) << 32) ^ device() ^ std::uint64_t(::getpid()));
    for(int attempt = 0; attempt < 64; ++attempt)
    {
      char name[32];
      std::snprintf(name, sizeof name, "nld_stream_%016llx", static_cast<unsigned long long>(random()));
      path = (base / name).string();
      if(std::filesystem::create_directory(path, ec)) return; // false, no error: it exists
      if(ec) throw File_error("cannot create " + path + ": " + ec.message());
    }
    throw File_error("cannot create a directory in " + base.string() + ": 64 names taken");
  }
  Stream_directory(const Stream_directory&) = delete;
  Stream_directory& operator=(const Stream_directory&) = delete;
  ~Stream_directory()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};

/// Writes the points of [first, last) to a binary little-endian PLY file at `path` (x y z
/// and, for pairs, nx ny nz, as doubles: exact), in one pass; the count is written last, in
/// a header field of fixed width.
template <typename InputIterator>
void spool_points(InputIterator first, InputIterator last, const std::string& path)
{
  typedef Stream_value<typename std::iterator_traits<InputIterator>::value_type> Value;
  std::vector<char> buffer(1 << 16); // outlives the file, which flushes it when closed (after an error too)
  errno = 0;
  File f(path, "wb");
  if(!f) throw File_error("cannot write " + path + errno_text());
  std::setvbuf(f.f, buffer.data(), _IOFBF, buffer.size());
  const char* head = "ply\nformat binary_little_endian 1.0\nelement vertex ";
  const int digits = 20; // any std::uint64_t
  std::string header = std::string(head) + std::string(digits, '0') + "\nproperty double x\nproperty double y\nproperty double z\n";
  if(Value::with_normals) header += "property double nx\nproperty double ny\nproperty double nz\n";
  header += "end_header\n";
  if(std::fwrite(header.data(), 1, header.size(), f.f) != header.size()) throw File_error("cannot write " + path + errno_text());
  std::uint64_t count = 0;
  Vec3 p = Vec3::Zero(), n = Vec3::Zero();
  const std::size_t doubles = Value::with_normals ? 6 : 3;
  for(; first != last; ++first, ++count)
  {
    stream_coordinates(*first, p, n);
    double record[6] = {p.x(), p.y(), p.z(), n.x(), n.y(), n.z()};
    if(std::fwrite(record, sizeof(double), doubles, f.f) != doubles) throw File_error("cannot write " + path + errno_text());
  }
  char digits_text[32];
  std::snprintf(digits_text, sizeof digits_text, "%0*llu", digits, static_cast<unsigned long long>(count));
  if(std::fflush(f.f) != 0 || std::fseek(f.f, long(std::strlen(head)), SEEK_SET) != 0
     || std::fwrite(digits_text, 1, std::size_t(digits), f.f) != std::size_t(digits))
    throw File_error("cannot write " + path + errno_text());
  errno = 0;
  if(!f.close()) throw File_error("cannot write " + path + errno_text());
}

} // namespace internal
} // namespace Nonlocal_denoising

/**
   \ingroup PkgNonlocalDenoisingRef

   Denoises the points of the file `input` into the file `output` as
   `CGAL::nonlocal_denoise_point_set()` does, with memory bounded by `options.max_memory_mb`
   rather than by the size of the file: the file is read in passes and the cloud cut into
   spatial tiles (a k-d partition of a uniform sample of the points), each processed with the
   points of a halo around it (`Tiling_options::halo`) and writing only its own points. The
   choices the method makes from the data (k, groups, iterations and their step, σ, grid cell,
   bandwidths, thin parts) are made once, on patches of the cloud, and every tile is given them
   (`choices_of`), so that the tiles agree where they meet; the normals of each tile are then
   turned, if need be, to agree with those of the tiles around it (votes of the halo points).
   With one tile (the file fits the memory bound at `constants::choosing_bytes_per_point` a
   point, the call that makes the choices possibly running SURE's twin, and `min_tiles` <= 1)
   this is the call on the whole cloud. Otherwise the choices are made on patches, and the
   tiles, given them, are sized at `constants::tile_bytes_per_point`: a cloud may then be one
   tile given the choices.

   Formats: .xyz (x y z [nx ny nz]) and binary little-endian .ply (the vertex element first,
   scalar properties only; every property of a vertex and the other elements are copied to a
   .ply output; nx ny nz added if there were none). Every point of `input` is written, in its
   order; a point with non-finite coordinates, or skipped, as it was read. The output is
   written beside `output` and renamed when complete: after an error there is no `output`.

   \tparam ConcurrencyTag as for `CGAL::nonlocal_denoise_point_set()`; the result does not depend on it.
   \param np the package's named parameters, as for `CGAL::nonlocal_denoise_point_set()`, without
          maps (the points and normals are the file's) and without `callback`.

   \throws std::invalid_argument for a parameter out of range or a file of another format;
   `CGAL::Nonlocal_denoising::internal::File_error` (a `std::runtime_error`) if a file cannot be
   read or written: the message is one line naming the file.
*/
template <typename ConcurrencyTag, typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
Nonlocal_denoising::File_report
nonlocal_denoise_point_file(const std::string& input, const std::string& output,
                            const Nonlocal_denoising::Tiling_options& options = Nonlocal_denoising::Tiling_options(),
                            const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  Nonlocal_denoising::internal::read_settings(np, "nonlocal_denoise_point_file");
  if(!(options.max_memory_mb >= 0) || !(options.halo >= 0))
    throw std::invalid_argument("nonlocal_denoise_point_file: max_memory_mb and halo must be >= 0");
  Nonlocal_denoising::internal::Tiled_job<ConcurrencyTag, NamedParameters> job(input, output, options, np);
  job.run();
  return job.report;
}

/**
   \ingroup PkgNonlocalDenoisingRef

   `CGAL::nonlocal_denoise_point_file()` on a range the caller streams: the points of
   [`first`, `last`) are read once, in order (an input iterator is enough: a reader, a
   generator), spooled to a binary file in a directory of the call's own under
   `options.temporary_directory` (which must exist; empty: the system's temporary directory), denoised there in
   tiles within `options.max_memory_mb`, and each point is then written to `output`, in the
   order of the range, as a `std::pair` of its denoised position and its normal; a point with
   non-finite coordinates, or skipped, as it was read (its normal: the given one, or zero).
   The call holds no more of the cloud in memory than the file call does; the spooled files
   (24 bytes a point in, 48 with normals, and 48 out, beside the tiles' 112) are removed at
   the end, also after an error (a killed call's stay: remove them). The output is written only after the whole cloud is denoised.

   \tparam InputIterator its value type is a \cgal `Point_3` (of any kernel) or a `std::pair`
   of a `Point_3` and its normal (a `Vector_3`)
   \tparam OutputIterator receives `std::pair<Point, Vector>`: the range's point type, and its
   normal's type (the point's kernel's `Vector_3` for a range of points)
   \param np as for `CGAL::nonlocal_denoise_point_file()`
   \returns the report of `CGAL::nonlocal_denoise_point_file()`
   \throws as `CGAL::nonlocal_denoise_point_file()`; an exception of the range or of `output` goes through.
*/
template <typename ConcurrencyTag, typename InputIterator, typename OutputIterator,
          typename NamedParameters = Nonlocal_denoising::parameters::Default_named_parameters>
Nonlocal_denoising::File_report
nonlocal_denoise_point_stream(InputIterator first, InputIterator last, OutputIterator output,
                              const Nonlocal_denoising::Tiling_options& options = Nonlocal_denoising::Tiling_options(),
                              const NamedParameters& np = Nonlocal_denoising::parameters::default_values())
{
  namespace ndi = Nonlocal_denoising::internal;
  typedef ndi::Stream_value<typename std::iterator_traits<InputIterator>::value_type> Value;
  ndi::read_settings(np, "nonlocal_denoise_point_stream"); // a parameter error before any point is read
  const ndi::Stream_directory directory(options.temporary_directory);
  const std::string in = directory.path + "/points.ply", out = directory.path + "/denoised.ply";
  ndi::spool_points(first, last, in);
  Nonlocal_denoising::Tiling_options o = options;
  o.temporary_directory.clear(); // the tiles beside `out`, in the call's directory
  const Nonlocal_denoising::File_report report = nonlocal_denoise_point_file<ConcurrencyTag>(in, out, o, np);
  ndi::Point_file_reader reader(out, ndi::Point_format::ply);
  ndi::Vec3 p, n;
  while(reader.next(p, n))
    *output++ = std::make_pair(typename Value::Point(p.x(), p.y(), p.z()), typename Value::Vector(n.x(), n.y(), n.z()));
  return report;
}

} // namespace CGAL

#endif // CGAL_NONLOCAL_DENOISE_POINT_FILE_H
