// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// CGAL::nonlocal_denoise_point_file(): the tiled, streamed path, on inputs whose answer is known.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include <CGAL/nonlocal_denoise_point_file.h>

#include "shapes.h"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <string>
#include <vector>

namespace params = CGAL::Nonlocal_denoising::parameters;
namespace ndi = CGAL::Nonlocal_denoising::internal;
using shapes::PN;

namespace {

std::string temporary(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / ("nld_point_file_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

void write_xyz(const std::string& path, const std::vector<PN>& points)
{
  std::ofstream out(path);
  out.precision(17);
  for(const PN& p : points) out << p.first << "\n";
}

std::vector<PN> read_xyz(const std::string& path)
{
  std::vector<PN> out;
  std::ifstream in(path);
  double x, y, z, a, b, c;
  while(in >> x >> y >> z >> a >> b >> c) out.push_back({shapes::Point(x, y, z), shapes::Vector(a, b, c)});
  return out;
}

double mean_squared_sphere_error(const std::vector<PN>& points, double r)
{
  double s = 0;
  for(const PN& p : points)
  {
    const double e = std::sqrt((p.first - CGAL::ORIGIN).squared_length()) - r;
    s += e * e;
  }
  return s / double(points.size());
}

/// An input iterator over points whose source fails at the 1000th (a reader meeting a bad record).
struct Failing_reader
{
  typedef std::input_iterator_tag iterator_category;
  typedef shapes::Point value_type;
  typedef std::ptrdiff_t difference_type;
  typedef const shapes::Point* pointer;
  typedef const shapes::Point& reference;
  const std::vector<shapes::Point>* points;
  std::size_t i;
  reference operator*() const
  {
    if(i == 1000) throw std::runtime_error("bad record");
    return (*points)[i];
  }
  Failing_reader& operator++() { ++i; return *this; }
  bool operator!=(const Failing_reader& other) const { return i != other.i; }
  bool operator==(const Failing_reader& other) const { return i == other.i; }
};

} // namespace

TEST_CASE("choices_of an earlier call's report repeats that call exactly", "[slow]")
{
  std::vector<PN> pn = shapes::sphere(6000, 1.);
  shapes::add_noise(pn, 0.01, 7);
  shapes::Set a(pn), b(pn);
  const auto first = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(a.range, params::point_map(a.point_map()));
  REQUIRE(first.completed);
  const auto again = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    b.range, params::point_map(b.point_map()).choices_of(first));
  CHECK(again.number_of_iterations == first.number_of_iterations);
  CHECK(again.number_of_neighbors == first.number_of_neighbors);
  CHECK(again.similarity_bandwidth == first.similarity_bandwidth);
  CHECK(a.points == b.points);

  // A cloud whose noise fills the neighborhoods (10K points, 4%): its longer step is repeated too.
  std::vector<PN> heavy = shapes::sphere(10000, 1.);
  shapes::add_noise(heavy, 0.04, 11);
  shapes::Set c(heavy), d(heavy);
  const auto long_step = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(c.range, params::point_map(c.point_map()));
  REQUIRE(long_step.step > 1.);
  const auto repeated = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    d.range, params::point_map(d.point_map()).choices_of(long_step));
  CHECK(repeated.step == long_step.step);
  CHECK(repeated.number_of_iterations == long_step.number_of_iterations);
  // (Not bit for bit here, unlike the lighter-noise call above: the two calls' points differ by
  // rounding, 2.6e-10 measured, a thousand-millionth of the noise; where from is open.)
  double largest = 0;
  for(std::size_t i = 0; i < c.points.size(); ++i)
    largest = (std::max)(largest, std::sqrt(CGAL::squared_distance(c.points[i], d.points[i])));
  INFO("largest distance between the two calls' points: " << largest);
  CHECK(largest < 1e-8);
}

TEST_CASE("choices_of a report of an unfinished call is refused")
{
  shapes::Set s(shapes::sphere(100, 1.));
  CGAL::Nonlocal_denoising::Report unfinished;
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                    s.range, params::point_map(s.point_map()).choices_of(unfinished)),
                  std::invalid_argument);
}

TEST_CASE("choices_of carries the step of the earlier call's iterations, and refuses one that diverges")
{
  // A completed call's report whose iterations were made with a larger step (dense clouds, or
  // neighborhoods the noise fills, without thin parts).
  CGAL::Nonlocal_denoising::Report r;
  r.completed = true;
  r.number_of_neighbors = 24;
  r.number_of_iterations = 2;
  r.similarity_bandwidth = {0.1, 0.1};
  r.step = 1.6;
  const auto np = params::choices_of(r);
  const auto s = CGAL::Nonlocal_denoising::internal::read_settings(np);
  CHECK(s.fixed.given);
  CHECK(s.fixed.step == 1.6);
  CHECK(s.fixed.iterations == 2u);
  // Past 2 the noisiest modes of an averaging filter grow instead of decaying.
  r.step = 2.5;
  shapes::Set set(shapes::sphere(100, 1.));
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                    set.range, params::point_map(set.point_map()).choices_of(r)),
                  std::invalid_argument);
}

TEST_CASE("tiles: a k-d partition owns every point once, and the halo reaches the neighbors")
{
  std::vector<PN> pn = shapes::sphere(20000, 1.);
  std::vector<ndi::Vec3> sample;
  for(const PN& p : pn) sample.emplace_back(p.first.x(), p.first.y(), p.first.z());
  ndi::Tile_tree tree;
  REQUIRE(ndi::cut_tiles(tree, sample, 1., 0.1, 4000., 6));
  CHECK(tree.size() >= 6);
  std::vector<std::size_t> load(tree.size(), 0);
  for(const ndi::Vec3& p : sample)
  {
    const int owner = tree.owner(p);
    int owners = 0;
    for(std::size_t t = 0; t < tree.size(); ++t) owners += tree.inside(int(t), p, 0) ? 1 : 0;
    CHECK(owners == 1);
    bool own_tile_listed = false;
    tree.within(p, 0.1, [&](int t) {
      ++load[std::size_t(t)];
      own_tile_listed = own_tile_listed || t == owner;
      CHECK(tree.inside(t, p, 0.1));
    });
    CHECK(own_tile_listed);
  }
  for(std::size_t l : load) CHECK(l <= 4000);
}

TEST_CASE("tiles: a halo wide for the first cuts is cut down to fit, and one whose cube about a point overflows is refused")
{
  // 40,000 points on a unit square (spacing 1/200), 4,000 a tile: a halo of 0.1 holds about
  // 4,000 points beside a half of the square, as much as a tile may hold, but 1,600 about one
  // point (a cube of side 0.2): smaller tiles fit. A halo of 0.2 holds 6,400 about any point
  // (0.4 x 0.4): no tile can, the cut is refused.
  std::vector<ndi::Vec3> sample;
  for(int a = 0; a < 200; ++a)
    for(int b = 0; b < 200; ++b) sample.emplace_back((a + 0.5) / 200, (b + 0.5) / 200, 0.);
  ndi::Tile_tree fits;
  REQUIRE(ndi::cut_tiles(fits, sample, 1., 0.1, 4000., 1));
  for(std::size_t t = 0; t < fits.size(); ++t)
  {
    std::size_t load = 0;
    for(const ndi::Vec3& p : sample) load += fits.inside(int(t), p, 0.1) ? 1 : 0;
    CHECK(load <= 4000);
  }
  ndi::Tile_tree too_wide;
  CHECK(!ndi::cut_tiles(too_wide, sample, 1., 0.2, 4000., 1));
}

TEST_CASE("tile orientation: the flips agree with the votes")
{
  ndi::Tile_orientation votes;
  // Tiles 0-1 agree, 1-2 disagree (2 is flipped), 2-3 agree, a weak wrong vote 0-3.
  for(int i = 0; i < 50; ++i) votes.vote(0, 1, true);
  for(int i = 0; i < 40; ++i) votes.vote(1, 2, false);
  for(int i = 0; i < 30; ++i) votes.vote(2, 3, true);
  for(int i = 0; i < 5; ++i) votes.vote(0, 3, true);
  const std::vector<char> flip = votes.flips(5);
  CHECK(flip == std::vector<char>{0, 0, 1, 1, 0});
}

TEST_CASE("a sphere in 8 tiles: every point written, the error of the whole call, normals of one side", "[slow]")
{
  std::vector<PN> pn = shapes::sphere(24000, 1.);
  shapes::add_noise(pn, 0.01, 3);
  const std::string in = temporary("sphere.xyz"), out = temporary("sphere_tiled.xyz");
  write_xyz(in, pn);
  shapes::Set whole(pn);
  CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(whole.range, params::point_map(whole.point_map()));
  std::vector<PN> w;
  for(const auto& p : whole.points) w.push_back({p, shapes::Vector(0, 0, 0)});

  CGAL::Nonlocal_denoising::Tiling_options o;
  o.min_tiles = 8;
  const auto report = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, out, o);
  CHECK(report.number_of_tiles >= 8);
  const std::vector<PN> tiled = read_xyz(out);
  REQUIRE(tiled.size() == pn.size());
  const double e_noisy = mean_squared_sphere_error(pn, 1.), e_whole = mean_squared_sphere_error(w, 1.),
               e_tiled = mean_squared_sphere_error(tiled, 1.);
  CHECK(e_whole < 0.5 * e_noisy);
  CHECK(e_tiled < 1.05 * e_whole);
  // One side for all (MST orients each tile; the tiles are then turned to agree).
  std::size_t outward = 0;
  for(const PN& p : tiled) outward += (p.first - CGAL::ORIGIN) * p.second > 0 ? 1 : 0;
  CHECK((outward == tiled.size() || outward == 0));
  CHECK(!std::filesystem::exists(out + ".tiles"));
}

TEST_CASE("a streamed range: the file call's output in the range's order, its temporary files removed", "[slow]")
{
  // 16,000 points of a noisy sphere, in 4 tiles: streamed from a range of points (and a last
  // point with a NaN coordinate, written as read), they come out as the file call on the same
  // points gives them, to the last bit, in their order; the call's directory is gone after.
  std::vector<PN> pn = shapes::sphere(16000, 1.);
  shapes::add_noise(pn, 0.01, 9);
  const std::string in = temporary("stream_in.xyz"), out = temporary("stream_out.xyz");
  write_xyz(in, pn);
  std::vector<shapes::Point> range;
  for(const PN& p : pn) range.push_back(p.first);
  range.push_back(shapes::Point(std::numeric_limits<double>::quiet_NaN(), 0., 0.));
  CGAL::Nonlocal_denoising::Tiling_options o;
  o.min_tiles = 4;
  o.temporary_directory = temporary("stream_tmp");
  std::filesystem::create_directories(o.temporary_directory);
  const auto by_file = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, out, o);
  const std::vector<PN> expected = read_xyz(out);
  std::vector<std::pair<shapes::Point, shapes::Vector>> streamed;
  const auto report = CGAL::nonlocal_denoise_point_stream<CGAL::Parallel_if_available_tag>(
    range.begin(), range.end(), std::back_inserter(streamed), o);
  CHECK(report.number_of_tiles == by_file.number_of_tiles);
  CHECK(report.number_of_tiles >= 4);
  REQUIRE(expected.size() == pn.size());
  REQUIRE(streamed.size() == range.size());
  std::size_t same = 0;
  for(std::size_t i = 0; i < expected.size(); ++i)
    same += streamed[i].first == expected[i].first && streamed[i].second == expected[i].second ? 1 : 0;
  CHECK(same == expected.size());
  CHECK(mean_squared_sphere_error(expected, 1.) < 0.5 * mean_squared_sphere_error(pn, 1.)); // it did denoise
  CHECK(std::isnan(streamed.back().first.x()));
  CHECK(std::filesystem::is_empty(o.temporary_directory));

  // A range of points with their normals, oriented (normals_are_oriented: they keep their side):
  // every output normal on the side of its input's.
  std::vector<PN> small(pn.begin(), pn.begin() + 3000);
  std::vector<PN> denoised;
  CGAL::nonlocal_denoise_point_stream<CGAL::Sequential_tag>(small.begin(), small.end(), std::back_inserter(denoised), o,
                                                            params::normals_are_oriented(true));
  REQUIRE(denoised.size() == small.size());
  std::size_t agree = 0;
  for(std::size_t i = 0; i < small.size(); ++i) agree += denoised[i].second * small[i].second > 0 ? 1 : 0;
  CHECK(agree == small.size());
  CHECK(std::filesystem::is_empty(o.temporary_directory));

  // A range whose source fails part-way (Failing_reader): its error comes out of the call,
  // nothing is written, the call's directory is gone.
  std::vector<PN> none;
  CHECK_THROWS_WITH(CGAL::nonlocal_denoise_point_stream<CGAL::Sequential_tag>(
                      Failing_reader{&range, 0}, Failing_reader{&range, range.size()}, std::back_inserter(none), o),
                    "bad record");
  CHECK(none.empty());
  CHECK(std::filesystem::is_empty(o.temporary_directory));
}

TEST_CASE("tiles dealt their points a few bucket files at a time: the same output, the same copies")
{
  // 8 tiles, their buckets written 3 at a time (three reads of the file) or all at once.
  std::vector<PN> pn = shapes::sphere(6000, 1.);
  shapes::add_noise(pn, 0.01, 5);
  const std::string in = temporary("rounds.xyz"), all = temporary("rounds_all.xyz"), few = temporary("rounds_few.xyz");
  write_xyz(in, pn);
  CGAL::Nonlocal_denoising::Tiling_options o;
  o.min_tiles = 8;
  const auto np = params::number_of_iterations(1);
  const auto a = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, all, o, np);
  o.bucket_files_at_once = 3;
  const auto b = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, few, o, np);
  REQUIRE(a.number_of_tiles >= 8);
  CHECK(b.number_of_tiles == a.number_of_tiles);
  CHECK(b.points_processed == a.points_processed);
  CHECK(a.points_processed > pn.size()); // the halos hold copies
  std::ifstream fa(all, std::ios::binary), fb(few, std::ios::binary);
  const std::string ta((std::istreambuf_iterator<char>(fa)), std::istreambuf_iterator<char>()),
    tb((std::istreambuf_iterator<char>(fb)), std::istreambuf_iterator<char>());
  CHECK(!ta.empty());
  CHECK(ta == tb);
  CHECK(!std::filesystem::exists(few + ".tiles"));
}

TEST_CASE("a small memory bound: the patches of the choices shrink to fit it, their noise still the whole call's", "[slow]")
{
  // 60,000 points of the unit sphere, 1% noise, with --max-memory 80: room for about 16,700
  // points in the call that makes the choices (Tiling_options,
  // constants::choosing_bytes_per_point: it may run SURE's twin), while 32 patches of a thousand
  // points with their margins (two radii of 384 points each) would cover the whole sphere. The
  // patches' cores shrink, then their number, until they fit, the cores still holding enough
  // points for the call's medians: the relative noise and k of the whole call.
  std::vector<PN> pn = shapes::sphere(60000, 1.);
  shapes::add_noise(pn, 0.01, 11);
  const std::string in = temporary("small_bound.xyz"), out = temporary("small_bound_out.xyz");
  write_xyz(in, pn);
  shapes::Set whole(pn);
  const auto w = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(whole.range,
                                                                                   params::point_map(whole.point_map()));
  CGAL::Nonlocal_denoising::Tiling_options o;
  o.max_memory_mb = 80;
  std::size_t measured = 0, with_margins = 0;
  o.log = [&](const std::string& line) {
    const std::string head = "choices from the data on ";
    if(line.compare(0, head.size(), head) != 0) return;
    measured = std::stoul(line.substr(head.size()));
    with_margins = std::stoul(line.substr(line.find('(') + 1));
  };
  const auto report = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, out, o);
  const double capacity = (80. * 1024 * 1024 - CGAL::Nonlocal_denoising::constants::tile_fixed_bytes)
                          / CGAL::Nonlocal_denoising::constants::choosing_bytes_per_point;
  INFO("choices on " << measured << " points, " << with_margins << " with their margins (room for " << capacity
                     << "); sigma-hat " << report.choices.noise_standard_deviation << " (whole call "
                     << w.noise_standard_deviation << "), relative noise " << report.choices.relative_noise << " ("
                     << w.relative_noise << "), k " << report.choices.number_of_neighbors << " ("
                     << w.number_of_neighbors << ")");
  CHECK(report.number_of_tiles >= 2);
  REQUIRE(measured > 0);
  CHECK(double(with_margins) <= capacity);
  // the cores still hold a noise sample's worth of points (the whole call measures that many)
  CHECK(double(measured) >= 0.9 * double(CGAL::Nonlocal_denoising::constants::noise_sample_points));
  CHECK(report.choices.noise_standard_deviation == Approx(w.noise_standard_deviation).epsilon(0.15));
  CHECK(report.choices.relative_noise == Approx(w.relative_noise).epsilon(0.1));
  const std::vector<PN> tiled = read_xyz(out);
  REQUIRE(tiled.size() == pn.size());
  CHECK(mean_squared_sphere_error(tiled, 1.) < 0.5 * mean_squared_sphere_error(pn, 1.));
}

TEST_CASE("a cloud that fits the memory bound only without SURE's twin: the twin run on the patches, one tile given the choices", "[slow]")
{
  // 30,000 points of the unit sphere with light noise (rho well below resolved_rho: SURE
  // chooses the count, with a twin of the cloud). Room for 1,500 bytes a point: one tile at
  // constants::tile_bytes_per_point, but not for the call that makes the choices
  // (constants::choosing_bytes_per_point, the twin's memory): the choices are made on patches,
  // and the cloud is one tile given them (no twin), not cut further.
  std::vector<PN> pn = shapes::sphere(30000, 1.);
  shapes::add_noise(pn, 0.002, 5);
  const std::string in = temporary("twin_bound.xyz"), out = temporary("twin_bound_out.xyz");
  write_xyz(in, pn);
  CGAL::Nonlocal_denoising::Tiling_options o;
  o.max_memory_mb = (CGAL::Nonlocal_denoising::constants::tile_fixed_bytes + 30000. * 1500.) / (1024. * 1024.);
  std::string plan_line;
  o.log = [&](const std::string& line) {
    const std::string head = "choices from the data on ";
    if(line.compare(0, head.size(), head) == 0) plan_line = line;
  };
  const auto report = CGAL::nonlocal_denoise_point_file<CGAL::Parallel_if_available_tag>(in, out, o);
  INFO("tiles " << report.number_of_tiles << ", relative noise " << report.choices.relative_noise << ", plan: " << plan_line);
  REQUIRE(report.choices.relative_noise < CGAL::Nonlocal_denoising::constants::resolved_rho);
  CHECK(!plan_line.empty()); // the choices on patches, not on the whole cloud
  CHECK(report.number_of_tiles == 1);
  CHECK(report.choices.number_of_points < pn.size()); // the choices are the patches' call's, not the tile's
  CHECK(!report.choices.estimated_risk.empty()); // SURE chose the count there
  const std::vector<PN> tiled = read_xyz(out);
  REQUIRE(tiled.size() == pn.size());
  CHECK(mean_squared_sphere_error(tiled, 1.) < 0.5 * mean_squared_sphere_error(pn, 1.));
}

TEST_CASE("a part of a dense noisy cloud, given the whole cloud's coarse sigma-hat, makes the whole call's noise choices", "[slow]")
{
  // 40,000 points of the unit sphere with 6% noise, dense for its noise (its 24-neighborhoods,
  // radius about 0.05, are smaller than the noise): the whole call measures sigma-hat at the
  // coarse scale, 64 neighbors among about 4096 points spread over the sphere (radius about
  // 0.25). A cap of it (z > 0.5, a quarter of the sphere) measured on its core (z > 0.6, away
  // from the cut: choice_points_map), as the tiled path's choices measure their patches: its
  // own noise sample covers the cap alone, at the cloud's density, so its coarse neighborhoods
  // are as small as the fine ones and the noise fills them. Given the coarse sigma-hat of a
  // uniform sample of the whole sphere (coarse_noise_deviation, what the tiled path passes), it
  // measures the whole call's sigma-hat and chooses its neighbor groups.
  std::vector<PN> pn = shapes::sphere(40000, 1.);
  shapes::add_noise(pn, 0.06, 7);
  shapes::Set whole(pn), cap;
  std::vector<char> core;
  for(const PN& p : pn)
    if(p.first.z() > 0.5)
    {
      cap.add(p.first, p.second);
      core.push_back(p.first.z() > 0.6 ? 1 : 0);
    }
  std::vector<ndi::Vec3> sample; // every 8th point: the points are spread evenly, in the order of z
  for(std::size_t i = 0; i < pn.size(); i += 8) sample.emplace_back(pn[i].first.x(), pn[i].first.y(), pn[i].first.z());
  const double coarse = ndi::sampled_coarse_sigma<CGAL::Parallel_if_available_tag>(sample);
  typedef CGAL::Parallel_if_available_tag Tag;
  const auto w = CGAL::nonlocal_denoise_point_set<Tag>(whole.range, params::point_map(whole.point_map()).number_of_iterations(1));
  shapes::Set cap2 = cap; // the same input for the second call
  const auto alone = CGAL::nonlocal_denoise_point_set<Tag>(
    cap.range, params::point_map(cap.point_map()).choice_points_map(CGAL::make_property_map(core)).number_of_iterations(1));
  const auto part = CGAL::nonlocal_denoise_point_set<Tag>(
    cap2.range, params::point_map(cap2.point_map()).choice_points_map(CGAL::make_property_map(core)).number_of_iterations(1)
                  .coarse_noise_deviation(coarse));
  INFO("whole: sigma-hat " << w.noise_standard_deviation << ", " << w.neighbor_groups << " groups; sample's coarse "
                           << coarse << "; the cap alone " << alone.noise_standard_deviation << ", "
                           << alone.neighbor_groups << " groups; given it " << part.noise_standard_deviation << ", "
                           << part.neighbor_groups << " groups");
  CHECK(w.noise_standard_deviation == Approx(0.06).epsilon(0.2)); // measured 0.0502, 3 groups; the cap alone 0.0284, 1 group
  CHECK(w.neighbor_groups >= 2u);
  CHECK(coarse == Approx(w.noise_standard_deviation).epsilon(0.05));
  CHECK(part.noise_standard_deviation == Approx(w.noise_standard_deviation).epsilon(0.05));
  CHECK(part.neighbor_groups == w.neighbor_groups);
  CHECK(alone.noise_standard_deviation < 0.8 * w.noise_standard_deviation);
}

TEST_CASE("binary PLY: the other properties and elements are kept, a truncated file is refused")
{
  std::vector<PN> pn = shapes::sphere(3000, 1.);
  shapes::add_noise(pn, 0.01, 5);
  const std::string in = temporary("colored.ply"), out = temporary("colored_out.ply");
  const std::uint32_t faces = 2;
  {
    std::ofstream f(in, std::ios::binary);
    f << "ply\nformat binary_little_endian 1.0\ncomment made by the test\nelement vertex " << pn.size()
      << "\nproperty float x\nproperty float y\nproperty float z\nproperty uchar red\nelement face " << faces
      << "\nproperty list uchar int vertex_indices\nend_header\n";
    for(std::size_t i = 0; i < pn.size(); ++i)
    {
      const float c[3] = {float(pn[i].first.x()), float(pn[i].first.y()), float(pn[i].first.z())};
      const unsigned char red = (unsigned char)(i % 251);
      f.write(reinterpret_cast<const char*>(c), sizeof c);
      f.write(reinterpret_cast<const char*>(&red), 1);
    }
    for(std::uint32_t t = 0; t < faces; ++t)
    {
      const unsigned char three = 3;
      const std::int32_t v[3] = {std::int32_t(t), std::int32_t(t + 1), std::int32_t(t + 2)};
      f.write(reinterpret_cast<const char*>(&three), 1);
      f.write(reinterpret_cast<const char*>(v), sizeof v);
    }
  }
  CGAL::Nonlocal_denoising::Tiling_options o;
  o.min_tiles = 2;
  const auto report = CGAL::nonlocal_denoise_point_file<CGAL::Sequential_tag>(in, out, o, params::number_of_iterations(1));
  CHECK(report.number_of_points == pn.size());
  ndi::Point_file_reader r(out, ndi::Point_format::ply);
  CHECK(r.has_normals());
  ndi::Vec3 p, n;
  std::size_t i = 0, moved = 0, reds = 0;
  int red = -1;
  for(std::size_t k = 0; k < r.ply().properties.size(); ++k)
    if(r.ply().properties[k].name == "red") red = int(k);
  REQUIRE(red >= 0);
  while(r.next(p, n))
  {
    reds += int(r.ply().properties[std::size_t(red)].get(r.record().data())) == int(i % 251) ? 1 : 0;
    moved += (p - ndi::Vec3(float(pn[i].first.x()), float(pn[i].first.y()), float(pn[i].first.z()))).norm() > 0 ? 1 : 0;
    CHECK(std::abs(n.norm() - 1) < 1e-5);
    ++i;
  }
  CHECK(i == pn.size());
  CHECK(reds == pn.size());
  CHECK(moved > pn.size() / 2);
  // The face element, byte for byte: 2 faces of 13 bytes after the vertices.
  std::ifstream a(in, std::ios::binary), b(out, std::ios::binary);
  std::string sa((std::istreambuf_iterator<char>(a)), {}), sb((std::istreambuf_iterator<char>(b)), {});
  CHECK(sa.substr(sa.size() - 26) == sb.substr(sb.size() - 26));

  // Truncated: the header announces more vertices than there are.
  const std::string cut = temporary("cut.ply"), cut_out = temporary("cut_out.ply");
  {
    std::ofstream f(cut, std::ios::binary);
    f << sa.substr(0, sa.size() - 26 - 1000);
  }
  CHECK_THROWS_WITH(CGAL::nonlocal_denoise_point_file<CGAL::Sequential_tag>(cut, cut_out, o),
                    Catch::Contains("truncated"));
  CHECK(!std::filesystem::exists(cut_out));
  CHECK(!std::filesystem::exists(cut_out + ".tiles"));
  CHECK(!std::filesystem::exists(cut_out + ".partial.ply"));
}
