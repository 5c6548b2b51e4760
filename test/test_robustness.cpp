// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Bad input, degenerate shapes and interruption: one test case per case. Every case also
// checks the properties that hold for any input (check_contract): the call completes, no
// point or normal that was finite becomes NaN or infinite, a skipped point stays exactly
// where it was (unless, as documented, it was skipped only in a later iteration), the
// outputs agree with the report, and the concurrency tag changes nothing.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "shapes.h"

#include <CGAL/nonlocal_denoise_point_set.h>

#include <cstring>
#include <limits>

using namespace shapes;
namespace params = CGAL::Nonlocal_denoising::parameters;
typedef CGAL::Nonlocal_denoising::Report Report;

namespace {

const double NaN = std::numeric_limits<double>::quiet_NaN();
const double Inf = std::numeric_limits<double>::infinity();

bool finite(const Point& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()); }
bool finite(const Vector& v) { return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z()); }
// Bit for bit, so that NaN equals NaN.
template <typename T>
bool same(const T& a, const T& b)
{
  const double x[3] = {a.x(), a.y(), a.z()}, y[3] = {b.x(), b.y(), b.z()};
  return std::memcmp(x, y, sizeof x) == 0;
}
template <typename T>
bool same_values(const std::vector<T>& a, const std::vector<T>& b)
{
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0);
}
double distance(const Point& a, const Point& b) { return std::sqrt(CGAL::squared_distance(a, b)); }
double unit_sphere_distance(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1; }

/// The output maps, filled with values the call never writes, to see what it wrote.
struct Outputs
{
  std::vector<char> skipped;
  std::vector<double> H, delta, moved;
  std::vector<std::size_t> cluster;
  explicit Outputs(std::size_t n) : skipped(n, 7), H(n, NaN), delta(n, NaN), moved(n, NaN), cluster(n, 12345) {}
};

struct Run
{
  Set set;
  Outputs out;
  Report report;
  std::vector<std::size_t> late_skips; // skipped, yet moved: skipped in a later iteration only
};

struct Options
{
  bool both_tags = true;  // also run with Parallel_if_available_tag and compare
  bool late_skips = false; // allow points skipped in a later iteration (they stay where it left them)
};

struct Same_parameters
{
  template <typename NP>
  NP operator()(const NP& np) const { return np; }
};

template <typename Tag, typename Extra>
Report call(Set& s, Outputs& o, const Extra& extra, bool clusters = false)
{
  return CGAL::nonlocal_denoise_point_set<Tag>(
    // Three iterations, as these cases were measured with (the default picks 1 or 3 from the
    // noise, tested in test_nonlocal_denoise_point_set.cpp).
    s.range, extra(params::point_map(s.point_map())
                     .normal_map(s.normal_map())
                     .number_of_iterations(3)
                     .skipped_map(CGAL::make_property_map(o.skipped))
                     .mean_curvature_map(CGAL::make_property_map(o.H))
                     .geometry_intensity_map(CGAL::make_property_map(o.delta))
                     .displacement_map(CGAL::make_property_map(o.moved))
                     .cluster_map(CGAL::make_property_map(o.cluster))
                     .nonlocal_clusters(clusters)));
}

/// What holds for any input, whatever was skipped.
void check_contract(const Set& in, Run& r, const Options& options)
{
  REQUIRE(r.report.completed);
  REQUIRE(r.report.number_of_points == in.size());
  std::size_t skipped = 0, bad_points = 0, bad_normals = 0, unwritten = 0, bad_maps = 0;
  const bool clustered = r.report.number_of_clusters > 0; // else no point is in a cluster
  for(std::size_t i = 0; i < in.size(); ++i)
  {
    const Point& p = r.set.points[i];
    if(r.out.skipped[i] != 0 && r.out.skipped[i] != 1) ++unwritten;
    if(r.out.skipped[i] == 1)
    {
      ++skipped;
      if(!same(p, in.points[i])) r.late_skips.push_back(i); // else it stays where it was
      if(r.out.cluster[i] != std::size_t(-1) && r.out.cluster[i] >= r.report.number_of_clusters) ++bad_maps;
    }
    else if(clustered ? r.out.cluster[i] >= r.report.number_of_clusters : r.out.cluster[i] != std::size_t(-1)) ++bad_maps;
    if(finite(in.points[i]))
    {
      if(!finite(p)) ++bad_points;
      if(finite(in.normals[i]) && !finite(r.set.normals[i])) ++bad_normals;
      if(!std::isfinite(r.out.H[i]) || !std::isfinite(r.out.delta[i]) || !std::isfinite(r.out.moved[i])) ++bad_maps;
      else if(std::abs(std::abs(r.out.moved[i]) - distance(p, in.points[i])) > 1e-9 * (1 + distance(p, in.points[i])))
        ++bad_maps;
    }
    else
    {
      // A non-finite point: untouched, skipped, in no cluster.
      if(!same(p, in.points[i]) || !same(r.set.normals[i], in.normals[i]) || r.out.skipped[i] != 1) ++bad_points;
      if(r.out.cluster[i] != std::size_t(-1)) ++bad_maps;
    }
  }
  CHECK(unwritten == 0);
  CHECK(bad_points == 0);
  CHECK(bad_normals == 0);
  if(!options.late_skips) CHECK(r.late_skips.empty());
  CHECK(bad_maps == 0);
  CHECK(skipped == r.report.number_of_skipped_points);
  CHECK(std::isfinite(r.report.average_spacing));
  CHECK(std::isfinite(r.report.grid_cell_size));
  for(double h : r.report.similarity_bandwidth) CHECK(std::isfinite(h));
}

/// Denoises a copy of `in` with each tag: the contract holds, the results are identical
/// bit for bit (the documented independence from the tag); returns the sequential run. The
/// contract also holds with the mean-shift clusters (`nonlocal_clusters`), made on `in` too.
template <typename Extra = Same_parameters>
Run denoise(const Set& in, const Extra& extra = Extra(), const Options& options = Options())
{
  Run seq{in, Outputs(in.size()), Report(), {}};
  seq.report = call<CGAL::Sequential_tag>(seq.set, seq.out, extra);
  check_contract(in, seq, options);
  {
    Run clustered{in, Outputs(in.size()), Report(), {}};
    clustered.report = call<CGAL::Sequential_tag>(clustered.set, clustered.out, extra, true);
    check_contract(in, clustered, options);
  }
  if(options.both_tags)
  {
    Run par{in, Outputs(in.size()), Report(), {}};
    par.report = call<CGAL::Parallel_if_available_tag>(par.set, par.out, extra);
    bool identical = par.report.number_of_skipped_points == seq.report.number_of_skipped_points
                     && par.report.number_of_clusters == seq.report.number_of_clusters
                     && same_values(par.out.skipped, seq.out.skipped) && same_values(par.out.H, seq.out.H)
                     && same_values(par.out.delta, seq.out.delta) && same_values(par.out.cluster, seq.out.cluster);
    for(std::size_t i = 0; i < in.size(); ++i)
      identical = identical && same(par.set.points[i], seq.set.points[i]) && same(par.set.normals[i], seq.set.normals[i]);
    CHECK(identical);
  }
  return seq;
}

/// RMS of `dist` over the indices i < n for which `pick(i)`, before and after.
template <typename Pick, typename Dist>
std::pair<double, double> rms(const Set& in, const Set& out, const Pick& pick, const Dist& dist)
{
  double b = 0, a = 0;
  std::size_t c = 0;
  for(std::size_t i = 0; i < in.size(); ++i)
    if(pick(i))
    {
      b += dist(in.points[i]) * dist(in.points[i]);
      a += dist(out.points[i]) * dist(out.points[i]);
      ++c;
    }
  REQUIRE(c > 0);
  return {std::sqrt(b / double(c)), std::sqrt(a / double(c))};
}

const auto all = [](std::size_t) { return true; };

Set noisy_sphere(std::size_t n, unsigned seed)
{
  std::vector<PN> pts = sphere(n, 1.);
  add_noise(pts, 0.01, seed);
  return Set(pts);
}

} // namespace

TEST_CASE("an empty range: completes, writes nothing, with either tag")
{
  Set none;
  const Run r = denoise(none);
  CHECK(r.report.number_of_points == 0);
  CHECK(r.report.number_of_skipped_points == 0);
  CHECK(r.report.number_of_clusters == 0);
  std::vector<PN> empty;
  CHECK(CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
          empty, params::point_map(Point_map()).normal_map(Normal_map())).completed);
}

TEST_CASE("fewer points than a neighborhood needs: std::invalid_argument, nothing written")
{
  auto untouched = [](const Set& a, const Set& b, const Outputs& o) {
    const Outputs fresh(a.size());
    return a.points == b.points && a.normals == b.normals && o.skipped == fresh.skipped && o.cluster == fresh.cluster
           && std::all_of(o.H.begin(), o.H.end(), [](double v) { return std::isnan(v); });
  };
  const Set few(sphere(24, 1.)); // number_of_neighbors 24 needs 25 points
  {
    Set s = few;
    Outputs o(s.size());
    CHECK_THROWS_AS(call<CGAL::Sequential_tag>(s, o, Same_parameters()), std::invalid_argument);
    CHECK(untouched(s, few, o));
    CHECK_THROWS_WITH(call<CGAL::Parallel_if_available_tag>(s, o, Same_parameters()), Catch::Contains("at least 25"));
    CHECK(untouched(s, few, o));
  }
  // The count is of the points with finite coordinates: 40 points, 20 of them NaN.
  Set half = Set(sphere(40, 1.));
  for(std::size_t i = 0; i < 40; i += 2) half.points[i] = Point(NaN, NaN, NaN);
  {
    Set s = half;
    Outputs o(s.size());
    CHECK_THROWS_AS(call<CGAL::Sequential_tag>(s, o, Same_parameters()), std::invalid_argument);
    CHECK(s.normals == half.normals);
    for(std::size_t i = 0; i < 40; ++i) CHECK(same(s.points[i], half.points[i]));
  }
  // With number_of_neighbors(6): 6 points throw, 7 are enough to run.
  auto k6 = [](const auto& np) { return np.number_of_neighbors(6); };
  const Set six(sphere(6, 1.)), seven(sphere(7, 1.));
  {
    Set s = six;
    Outputs o(s.size());
    CHECK_THROWS_AS(call<CGAL::Sequential_tag>(s, o, k6), std::invalid_argument);
    CHECK(untouched(s, six, o));
  }
  const Run r = denoise(seven, k6);
  CHECK(r.report.number_of_points == 7);
  // An invalid parameter, or oriented normals without a normal map, throw before anything is written.
  {
    Set s(sphere(500, 1.));
    const Set copy = s;
    Outputs o(s.size());
    CHECK_THROWS_AS(call<CGAL::Sequential_tag>(s, o, [](const auto& np) { return np.grid_size(4); }),
                    std::invalid_argument);
    CHECK(untouched(s, copy, o));
    std::vector<PN> pn = sphere(500, 1.);
    const std::vector<PN> pn_copy = pn;
    CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                      pn, params::point_map(Point_map()).normals_are_oriented(true)),
                    std::invalid_argument);
    CHECK(pn == pn_copy);
  }
}

TEST_CASE("all points equal: every point skipped and left as it was")
{
  Set same_points;
  for(int i = 0; i < 200; ++i) same_points.add(Point(1, 2, 3), Vector(0, 0, 1));
  const Run r = denoise(same_points);
  CHECK(r.report.number_of_skipped_points == 200);
  CHECK(r.report.number_of_clusters == 0);
  CHECK(r.set.points == same_points.points);
  CHECK(r.set.normals == same_points.normals); // no normal could be estimated: the given ones stay
  for(std::size_t i = 0; i < 200; ++i)
  {
    CHECK(r.out.cluster[i] == std::size_t(-1));
    CHECK(r.out.moved[i] == 0);
  }
  // The same with the caller's normals.
  const Run o = denoise(same_points, [](const auto& np) { return np.normals_are_oriented(true); });
  CHECK(o.report.number_of_skipped_points == 200);
  CHECK(o.set.points == same_points.points);
  CHECK(o.set.normals == same_points.normals);
}

TEST_CASE("every point of a noisy sphere three times: still denoised, copies stay together")
{
  const Set base = noisy_sphere(2000, 16);
  Set tripled;
  for(std::size_t i = 0; i < base.size(); ++i)
    for(int c = 0; c < 3; ++c) tripled.add(base.points[i], base.normals[i]);
  const Run r = denoise(tripled);
  CHECK(r.report.number_of_skipped_points == 0);
  CHECK(r.report.average_spacing > 0); // the distance to the nearest *distinct* neighbor
  double spread = 0;
  for(std::size_t i = 0; i < tripled.size(); i += 3)
    for(std::size_t c = 1; c < 3; ++c) spread = (std::max)(spread, distance(r.set.points[i], r.set.points[i + c]));
  CHECK(spread <= 1e-12);
  const auto e = rms(tripled, r.set, all, unit_sphere_distance);
  INFO("RMS distance to the sphere: before " << e.first << ", after " << e.second);
  // A 24-neighborhood now holds 8 distinct points: less smoothing than without copies (0.3 x).
  CHECK(e.second < 0.9 * e.first);
}

TEST_CASE("collinear points: all skipped, none moved, and a wire next to a surface does not spoil it")
{
  Set line;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> t(-5, 5);
  for(int i = 0; i < 100; ++i)
  {
    const double s = t(rng);
    line.add(Point(1 + s, 2 + 2 * s, 3 + 3 * s), Vector(0, 0, 1));
  }
  const Run r = denoise(line);
  CHECK(r.report.number_of_skipped_points == 100);
  CHECK(r.set.points == line.points);
  CHECK(r.set.normals == line.normals);

  // A noisy sphere and, far from it, a straight wire of 60 points.
  Set both = noisy_sphere(2000, 21);
  const std::size_t wire = both.size();
  for(int i = 0; i < 60; ++i) both.add(Point(10 + 0.05 * i, 10, 10), Vector(0, 0, 1));
  const Run w = denoise(both);
  CHECK(w.report.number_of_skipped_points == 60);
  for(std::size_t i = wire; i < both.size(); ++i)
  {
    CHECK(w.out.skipped[i] == 1);
    CHECK(w.set.points[i] == both.points[i]);
  }
  const auto e = rms(both, w.set, [&](std::size_t i) { return i < wire; }, unit_sphere_distance);
  INFO("sphere RMS before " << e.first << ", after " << e.second);
  CHECK(e.second < e.first / 2);
}

TEST_CASE("an exactly planar patch: nothing moves, zero curvature, zero variance of normal projections")
{
  // A regular grid on z = 0, and an irregular sampling of the plane y = 2.
  Set grid(plane(30, 0.1));
  Set irregular;
  std::mt19937 rng(8);
  std::uniform_real_distribution<double> u(0, 3);
  for(int i = 0; i < 900; ++i) irregular.add(Point(u(rng), 2, u(rng)), Vector(0, 1, 0));
  for(const Set* in : {&grid, &irregular})
    for(bool paper : {false, true})
    {
      INFO((in == &grid ? "grid" : "irregular") << (paper ? ", paper-faithful" : ""));
      const Run r = denoise(*in, [paper](const auto& np) { return np.paper_faithful(paper); });
      CHECK(r.report.number_of_skipped_points == 0);
      double moved = 0, H = 0, delta = 0, tilt = 0, variance = 0;
      const Vector axis = in == &grid ? Vector(0, 0, 1) : Vector(0, 1, 0);
      for(std::size_t i = 0; i < in->size(); ++i)
      {
        moved = (std::max)(moved, distance(r.set.points[i], in->points[i]));
        H = (std::max)(H, std::abs(r.out.H[i]));
        delta = (std::max)(delta, std::abs(r.out.delta[i]));
        const Vector& n = r.set.normals[i];
        tilt = (std::max)(tilt, std::sqrt(CGAL::cross_product(n, axis).squared_length()));
        // Variance of <n_i, p_j - p_i> over the whole patch (σ_s² of Eq. 3 over any neighborhood).
        double m = 0, m2 = 0;
        for(std::size_t j = 0; j < in->size(); ++j)
        {
          const double h = n * (r.set.points[j] - r.set.points[i]);
          m += h;
          m2 += h * h;
        }
        m /= double(in->size());
        variance = (std::max)(variance, m2 / double(in->size()) - m * m);
      }
      CHECK(moved <= 1e-12);
      CHECK(H <= 1e-9);
      CHECK(delta <= 1e-12);
      CHECK(tilt <= 1e-9);
      CHECK(variance <= 1e-24);
    }
}

TEST_CASE("NaN or infinite coordinates: those points untouched and reported, the others denoised")
{
  const Set clean = noisy_sphere(2000, 5);
  Set in = clean;
  const std::vector<Point> bad = {Point(NaN, 0.5, 0.5), Point(0.5, Inf, 0.5),  Point(0.5, 0.5, -Inf),
                                  Point(NaN, NaN, NaN), Point(Inf, -Inf, Inf), Point(-NaN, 1, 2)};
  std::vector<char> is_bad(in.size(), 0);
  for(std::size_t b = 0; b < bad.size(); ++b)
  {
    in.points[100 + 300 * b] = bad[b];
    is_bad[100 + 300 * b] = 1;
  }
  const Run r = denoise(in);
  CHECK(r.report.number_of_skipped_points == bad.size());
  for(std::size_t i = 0; i < in.size(); ++i)
  {
    CHECK(r.out.skipped[i] == is_bad[i]);
    if(is_bad[i])
    {
      CHECK(same(r.set.points[i], in.points[i]));
      CHECK(same(r.set.normals[i], in.normals[i]));
      CHECK(r.out.cluster[i] == std::size_t(-1));
    }
  }
  const auto e = rms(in, r.set, [&](std::size_t i) { return !is_bad[i]; }, unit_sphere_distance);
  INFO("RMS of the finite points before " << e.first << ", after " << e.second);
  CHECK(e.second < e.first / 2);
}

TEST_CASE("far outliers: nothing breaks, the rest is still denoised, the outliers stay finite", "[slow]")
{
  Set in = noisy_sphere(3000, 11);
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  std::vector<char> outlier(in.size(), 0);
  for(int o = 0; o < 5; ++o)
  {
    Vector u(g(rng), g(rng), g(rng));
    in.points[o * 600] = CGAL::ORIGIN + 100 * u / std::sqrt(u.squared_length()); // 100 radii away
    outlier[o * 600] = 1;
  }
  for(bool paper : {false, true})
  {
    INFO((paper ? "paper-faithful" : "default"));
    // The paper's update moves a point that has no similar point by its filter, an outlier
    // too; the fit can then fail at its new position in a later iteration.
    const Run r = denoise(in, [paper](const auto& np) { return np.paper_faithful(paper); }, Options{true, paper});
    for(std::size_t i = 0; i < in.size(); ++i)
      if(outlier[i]) CHECK(finite(r.set.points[i]));
    for(std::size_t i : r.late_skips) CHECK(outlier[i]);
    const auto e = rms(in, r.set, [&](std::size_t i) { return !outlier[i]; }, unit_sphere_distance);
    INFO("RMS of the sphere's points before " << e.first << ", after " << e.second);
    if(!paper) CHECK(e.second < e.first / 2);
    // The paper's update does not denoise a sphere (README); it must not be thrown off either.
    else CHECK(e.second < 2 * e.first);
  }
}

TEST_CASE("density varying by two orders of magnitude: the dense half denoised, the sparse half not damaged")
{
  // The upper half of a sphere sampled 100 times more densely than the lower half.
  std::vector<PN> pts;
  for(const PN& p : sphere(20000, 1.))
    if(p.first.z() > 0) pts.push_back(p);
  const std::size_t dense = pts.size();
  for(const PN& p : sphere(200, 1.))
    if(p.first.z() <= 0) pts.push_back(p);
  add_noise(pts, 0.01, 12);
  const Set in(pts);
  const Run r = denoise(in);
  CHECK(r.report.number_of_skipped_points == 0);
  const auto d = rms(in, r.set, [&](std::size_t i) { return i < dense; }, unit_sphere_distance);
  const auto s = rms(in, r.set, [&](std::size_t i) { return i >= dense; }, unit_sphere_distance);
  INFO("RMS dense half: " << d.first << " -> " << d.second << "; sparse half: " << s.first << " -> " << s.second);
  CHECK(d.second < d.first / 2);
  // The sparse points find no similar point at the grid cell the dense half sets; moved by the
  // filter alone they would shrink towards the center (RMS 0.11 = 10 x the noise).
  CHECK(s.second < 1.25 * s.first);
}

TEST_CASE("two parallel sheets closer than a neighborhood: no NaN, moves bounded by the separation")
{
  // Noisy planes z = 0 and z = d, d = 2 spacings: every 24-neighborhood holds both.
  const double h = 0.05, d = 2 * h, sigma = 0.005;
  std::vector<PN> pts = plane(40, h);
  for(const PN& p : plane(40, h)) pts.push_back({p.first + Vector(0, 0, d), p.second});
  add_noise(pts, sigma, 13);
  const Set in(pts);
  double zlo = Inf, zhi = -Inf;
  for(const Point& p : in.points) { zlo = (std::min)(zlo, p.z()); zhi = (std::max)(zhi, p.z()); }
  for(bool paper : {false, true})
  {
    INFO((paper ? "paper-faithful" : "default"));
    const Run r = denoise(in, [paper](const auto& np) { return np.paper_faithful(paper); });
    CHECK(r.report.number_of_skipped_points == 0);
    // The method cannot tell the sheets apart (each neighborhood holds both, Eq. 3 averages
    // across them): it pulls them together, as far as onto each other (d/2 each). The bounds:
    // (1) Eq. 3 is a weighted mean of offsets along the normal (about z) to neighbors inside
    // the slab of the two sheets, and the update is a mean of such means (or a difference of
    // two): no point leaves the slab by more than half the separation; (2) meeting halfway is a
    // move of d/2, meeting on the other sheet a move of d, and half a separation more for the
    // noise and the update's overshoot gives 1.5 d; a point moving farther would have been
    // carried past the other sheet. (Measured, seeds 1-3 and 13: at most 1.2 d, 0.3 d out of
    // the slab.)
    double moved = 0, out_lo = Inf, out_hi = -Inf;
    for(std::size_t i = 0; i < in.size(); ++i)
    {
      moved = (std::max)(moved, distance(r.set.points[i], in.points[i]));
      out_lo = (std::min)(out_lo, r.set.points[i].z());
      out_hi = (std::max)(out_hi, r.set.points[i].z());
    }
    INFO("largest move " << moved << ", z in [" << out_lo << ", " << out_hi << "], input [" << zlo << ", " << zhi << "]");
    CHECK(moved < 1.5 * d);
    CHECK(out_lo > zlo - d / 2);
    CHECK(out_hi < zhi + d / 2);
  }
}

TEST_CASE("open boundaries: the border of a noisy square stays finite and near the plane")
{
  const std::size_t m = 40;
  const double sigma = 0.005;
  std::vector<PN> pts = plane(m, 0.05);
  add_noise(pts, sigma, 14);
  const Set in(pts);
  auto border = [m](std::size_t i) { return i / m == 0 || i % m == 0 || i / m == m - 1 || i % m == m - 1; };
  auto z = [](const Point& p) { return p.z(); };
  for(bool paper : {false, true})
  {
    INFO((paper ? "paper-faithful" : "default"));
    const Run r = denoise(in, [paper](const auto& np) { return np.paper_faithful(paper); });
    CHECK(r.report.number_of_skipped_points == 0);
    double worst = 0;
    for(std::size_t i = 0; i < in.size(); ++i)
      if(border(i)) worst = (std::max)(worst, std::abs(r.set.points[i].z()));
    const auto e = rms(in, r.set, border, z);
    INFO("border: RMS |z| " << e.first << " -> " << e.second << ", largest |z| " << worst);
    CHECK(worst < 3 * sigma);
    CHECK(e.second <= e.first);
    if(!paper) CHECK(e.second < 0.75 * e.first);
  }
}

TEST_CASE("normals_are_oriented(true) with unoriented normals: used as given, each keeps its side")
{
  const Set clean = noisy_sphere(3000, 15);
  Set in = clean;
  for(std::size_t i = 0; i < in.size(); ++i) in.normals[i] = (in.points[i] - CGAL::ORIGIN) / std::sqrt((in.points[i] - CGAL::ORIGIN).squared_length());
  Set flipped = in;
  std::mt19937 rng(5);
  for(Vector& n : flipped.normals)
    if(rng() % 2) n = -n;
  auto oriented = [](const auto& np) { return np.normals_are_oriented(true); };
  const Run r = denoise(flipped, oriented);
  CHECK(r.report.number_of_skipped_points == 0);
  std::size_t kept_side = 0;
  for(std::size_t i = 0; i < in.size(); ++i)
  {
    CHECK(r.set.normals[i].squared_length() == Approx(1).epsilon(1e-9));
    kept_side += r.set.normals[i] * flipped.normals[i] > 0;
  }
  CHECK(kept_side == in.size()); // the output normals are oriented as given, not re-oriented
  // The signs feed the curvature sign, the mean-shift features and the grids: random signs
  // cost most of the denoising, but do not make it worse than the input.
  const Run good = denoise(in, oriented, Options{false});
  const auto e_flipped = rms(in, r.set, all, unit_sphere_distance);
  const auto e_good = rms(in, good.set, all, unit_sphere_distance);
  INFO("RMS before " << e_flipped.first << ", random signs " << e_flipped.second << ", oriented " << e_good.second);
  CHECK(e_flipped.second <= e_flipped.first);
  CHECK(e_good.second < e_flipped.second);
}

TEST_CASE("zero-length or non-finite given normals: with normals_are_oriented(true) those points are skipped")
{
  Set in = noisy_sphere(2000, 17);
  for(std::size_t i = 0; i < in.size(); ++i) in.normals[i] = (in.points[i] - CGAL::ORIGIN) / std::sqrt((in.points[i] - CGAL::ORIGIN).squared_length());
  std::vector<char> bad(in.size(), 0);
  for(std::size_t i = 0; i < in.size(); i += 40)
  {
    in.normals[i] = Vector(0, 0, 0);
    bad[i] = 1;
  }
  in.normals[7] = Vector(NaN, 0, 1);
  in.normals[9] = Vector(Inf, 0, 0);
  bad[7] = bad[9] = 1;
  const std::size_t n_bad = std::size_t(std::count(bad.begin(), bad.end(), char(1)));

  const Run r = denoise(in, [](const auto& np) { return np.normals_are_oriented(true); });
  CHECK(r.report.number_of_skipped_points == n_bad);
  for(std::size_t i = 0; i < in.size(); ++i)
  {
    CHECK(r.out.skipped[i] == bad[i]);
    if(bad[i])
    {
      CHECK(r.set.points[i] == in.points[i]);      // left where it was
      CHECK(same(r.set.normals[i], in.normals[i])); // its normal is not written
    }
    else CHECK(r.set.normals[i].squared_length() == Approx(1).epsilon(1e-9));
  }
  const auto e = rms(in, r.set, [&](std::size_t i) { return !bad[i]; }, unit_sphere_distance);
  INFO("RMS of the others before " << e.first << ", after " << e.second);
  CHECK(e.second < e.first / 2);

  // Without normals_are_oriented the given normals are not read: every point is processed
  // and gets an estimated unit normal.
  const Run est = denoise(in, Same_parameters(), Options{false});
  CHECK(est.report.number_of_skipped_points == 0);
  for(const Vector& n : est.set.normals) CHECK(n.squared_length() == Approx(1).epsilon(1e-9));
}

namespace {

// `set` with every coordinate times 2^e.
Set scaled(const Set& set, int e)
{
  Set out = set;
  for(Point& p : out.points) p = Point(std::ldexp(p.x(), e), std::ldexp(p.y(), e), std::ldexp(p.z(), e));
  return out;
}

// The largest distance between the points of `scaled_points`, scaled back by 2^-e, and those of `ref`.
double largest_unscaled_distance(const std::vector<Point>& scaled_points, const std::vector<Point>& ref, int e)
{
  double worst = 0;
  for(std::size_t i = 0; i < ref.size(); ++i)
  {
    const Point& p = scaled_points[i];
    worst = (std::max)(worst, distance(Point(std::ldexp(p.x(), -e), std::ldexp(p.y(), -e), std::ldexp(p.z(), -e)), ref[i]));
  }
  return worst;
}

} // namespace

TEST_CASE("extreme magnitudes: coordinates near 1e-271 or 1e301 give the unit result, scaled")
{
  const Set unit = noisy_sphere(2000, 3);
  const Run ref = denoise(unit, Same_parameters(), Options{false});
  for(int e : {-900, -200, 200, 1000})
  {
    INFO("scale 2^" << e);
    const Run r = denoise(scaled(unit, e), Same_parameters(), Options{false});
    CHECK(r.report.number_of_skipped_points == ref.report.number_of_skipped_points);
    CHECK(largest_unscaled_distance(r.set.points, ref.set.points, e) < 1e-6);
    CHECK(std::ldexp(r.report.average_spacing, -e) == Approx(ref.report.average_spacing).epsilon(1e-9));
    CHECK(std::ldexp(r.report.grid_cell_size, -e) == Approx(ref.report.grid_cell_size).epsilon(1e-9));
    CHECK(std::ldexp(r.out.H[10], e) == Approx(ref.out.H[10]).epsilon(1e-6));
  }
}

TEST_CASE("extreme magnitudes: a given sigma, the estimated sigma and the displacements scale with the points")
{
  // Without number_of_iterations the iterations stop by SURE or by the discrepancy rule, which
  // weigh the points' moves against sigma: a given sigma must be scaled with the points (at
  // 2^1000 an unscaled one stopped the loop after one iteration).
  const Set unit = noisy_sphere(2000, 3);
  auto run = [](Set& s, double sigma) {
    return CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
      s.range, params::point_map(s.point_map()).normal_map(s.normal_map()).noise_standard_deviation(sigma));
  };
  Set ref_set = unit;
  const Report ref = run(ref_set, 0.01);
  REQUIRE(ref.number_of_iterations > 1);
  // SURE decided here (2,000 points, 1%: rho < 0.19): one risk per iteration, and one for an undone one.
  REQUIRE(ref.estimated_risk.size() >= ref.number_of_iterations);
  REQUIRE(ref.mean_displacement.empty());
  for(int e : {-900, -200, 200, 1000})
  {
    INFO("scale 2^" << e);
    Set in = scaled(unit, e);
    const Report r = run(in, std::ldexp(0.01, e));
    CHECK(r.number_of_iterations == ref.number_of_iterations);
    CHECK(largest_unscaled_distance(in.points, ref_set.points, e) < 1e-6);
    CHECK(std::ldexp(r.noise_standard_deviation, -e) == Approx(ref.noise_standard_deviation).epsilon(1e-9));
    REQUIRE(r.mean_displacement.size() == ref.mean_displacement.size());
    for(std::size_t t = 0; t < r.mean_displacement.size(); ++t)
      CHECK(std::ldexp(r.mean_displacement[t], -e) == Approx(ref.mean_displacement[t]).epsilon(1e-9));
    REQUIRE(r.estimated_risk.size() == ref.estimated_risk.size());
    for(std::size_t t = 0; t < r.estimated_risk.size(); ++t) // a squared length: 2^(2e), where a double holds it (|e| = 200)
      if(std::isnormal(r.estimated_risk[t]))
        CHECK(std::ldexp(r.estimated_risk[t], -2 * e) == Approx(ref.estimated_risk[t]).epsilon(1e-9));
  }
}

TEST_CASE("extreme magnitudes: a given coarse sigma-hat (coarse_noise_deviation) scales with the points")
{
  // The tiled path passes the coarse sigma-hat of its sample of the whole cloud; like a given
  // sigma it is a length, and what is chosen from it must not depend on the units.
  const Set unit = noisy_sphere(2000, 3);
  auto run = [](Set& s, double coarse) {
    return CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
      s.range, params::point_map(s.point_map()).normal_map(s.normal_map()).coarse_noise_deviation(coarse));
  };
  Set plain_set = unit, ref_set = unit;
  const Report plain = run(plain_set, 0.);
  // A coarse candidate 5 % above the call's own sigma-hat: consistent with the fine estimate,
  // so the call takes it (the value shows that the parameter reached the estimate).
  const double coarse = 1.05 * plain.noise_standard_deviation;
  const Report ref = run(ref_set, coarse);
  REQUIRE(ref.noise_standard_deviation == Approx(coarse).epsilon(1e-12));
  for(int e : {-900, 1000})
  {
    INFO("scale 2^" << e);
    Set in = scaled(unit, e);
    const Report r = run(in, std::ldexp(coarse, e));
    CHECK(r.number_of_iterations == ref.number_of_iterations);
    CHECK(std::ldexp(r.noise_standard_deviation, -e) == Approx(ref.noise_standard_deviation).epsilon(1e-9));
    CHECK(largest_unscaled_distance(in.points, ref_set.points, e) < 1e-6);
  }
}

TEST_CASE("interruption: no point, normal or output map written")
{
  const Set in = noisy_sphere(2000, 19);
  for(double stop : {0.0, 0.2, 0.5, 0.99})
  {
    INFO("interrupted at " << stop);
    Set s = in;
    Outputs o(s.size());
    const Report report = call<CGAL::Parallel_if_available_tag>(s, o, [stop](const auto& np) {
      return np.callback(std::function<bool(double)>([stop](double f) { return f < stop; }));
    });
    CHECK_FALSE(report.completed);
    CHECK(s.points == in.points);
    CHECK(s.normals == in.normals);
    const Outputs fresh(s.size());
    CHECK(o.skipped == fresh.skipped);
    CHECK(o.cluster == fresh.cluster);
    CHECK(std::all_of(o.H.begin(), o.H.end(), [](double v) { return std::isnan(v); }));
    CHECK(std::all_of(o.moved.begin(), o.moved.end(), [](double v) { return std::isnan(v); }));
  }
}
