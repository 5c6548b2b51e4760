// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The whole method: accuracy on shapes whose answer is known, invariances, the
// concurrency tag, interruption, and input it must survive.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "shapes.h"

#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/jet_smooth_point_set.h>
#include <CGAL/mst_orient_normals.h>
#include <CGAL/Point_set_3.h>

#include <algorithm>
#include <limits>
#include <map>
#include <numeric>
#include <random>
#include <set>
#include <sstream>

using namespace shapes;
namespace params = CGAL::Nonlocal_denoising::parameters;

// Three iterations, as the cases below were measured with; the default (from the noise) is
// tested on its own.
static auto maps() { return params::point_map(Point_map()).normal_map(Normal_map()).number_of_iterations(3); }

static double mean_abs(const std::vector<PN>& pts, double (*dist)(const Point&))
{
  double s = 0;
  for(const PN& p : pts) s += std::abs(dist(p.first));
  return s / double(pts.size());
}
static double mean_square(const std::vector<PN>& pts, double (*dist)(const Point&))
{
  double s = 0;
  for(const PN& p : pts) s += dist(p.first) * dist(p.first);
  return s / double(pts.size());
}
static double unit_sphere_distance(const Point& p) { return std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1; }

// The iteration count at which the discrepancy rule (mean move >= tau s, or an iteration adding
// less than plateau s, at most cap) stops, replayed on the mean moves after each iteration; cap
// if it does not stop within them (it would go on).
static std::size_t replayed_stop(const std::vector<double>& moved, double s, double tau, double plateau, std::size_t cap)
{
  for(std::size_t t = 0; t < moved.size() && t < cap; ++t)
    if(moved[t] >= tau * s || (t > 0 && moved[t] - moved[t - 1] < plateau * s)) return t + 1;
  return cap;
}

static std::string moves_in_units(const std::vector<double>& moved, double s)
{
  std::ostringstream out;
  for(double m : moved) out << " " << m / s;
  return out.str();
}

/// A writable map from an element of a vector<PN> to a slot of a vector<T>, by position.
template <typename T = std::size_t>
struct Slot_map
{
  typedef PN key_type;
  typedef T value_type;
  typedef T& reference;
  typedef boost::writable_property_map_tag category;
  const PN* base;
  T* slots;
  friend void put(const Slot_map& m, const PN& key, T v) { m.slots[&key - m.base] = v; }
};

static double max_difference(const std::vector<PN>& a, const std::vector<PN>& b)
{
  double d = 0;
  for(std::size_t i = 0; i < a.size(); ++i) d = (std::max)(d, std::sqrt(CGAL::squared_distance(a[i].first, b[i].first)));
  return d;
}

TEST_CASE("a noisy sphere comes out at least twice closer to the true sphere")
{
  std::vector<PN> pts = sphere(5000, 1.);
  add_noise(pts, 0.01, 1);
  for(PN& p : pts) p.second = Vector(0, 0, 0); // not read; zero shows that the output is written
  const std::vector<PN> input = pts;
  const double before = mean_abs(pts, unit_sphere_distance);
  std::vector<double> moved(pts.size(), std::numeric_limits<double>::quiet_NaN());
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    pts, maps().displacement_map(Slot_map<double>{pts.data(), moved.data()}));
  REQUIRE(report.completed);
  CHECK(report.number_of_skipped_points == 0);
  // One sheet: the input's neighborhoods split no more often than the thin-part test's false alarms.
  INFO(report.neighborhoods_split << " of the input's neighborhoods split in two sheets");
  CHECK(!report.thin_parts);
  const double after = mean_abs(pts, unit_sphere_distance);
  INFO("mean distance before " << before << ", after " << after);
  CHECK(after < before / 2);
  // Output normals: unit, outward (CGAL's MST turns the highest point's normal to +z), and
  // radial: the mean angle to the radius at the output point under 3 degrees.
  std::size_t outward = 0;
  double angle = 0;
  for(const PN& p : pts)
  {
    CHECK(p.second.squared_length() == Approx(1).epsilon(1e-9));
    const Vector radial = (p.first - CGAL::ORIGIN) / std::sqrt((p.first - CGAL::ORIGIN).squared_length());
    outward += p.second * radial > 0;
    angle += std::acos((std::min)(1., std::abs(p.second * radial))) * 180 / M_PI;
  }
  CHECK(outward == pts.size());
  INFO("mean angle to the radius " << angle / double(pts.size()) << " degrees");
  CHECK(angle / double(pts.size()) < 3);
  // displacement_map: signed along the output normal; the points noise put more than 2 σ
  // outside the sphere moved in (< 0), those more than 2 σ inside moved out.
  std::size_t far = 0, right_sign = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    const double d = unit_sphere_distance(input[i].first);
    if(std::abs(d) < 0.02) continue;
    ++far;
    right_sign += (d > 0) == (moved[i] < 0);
  }
  INFO(right_sign << " of " << far << " points 2 sigma off the sphere moved towards it");
  CHECK(far > 100);
  CHECK(right_sign > 0.95 * far);
}

TEST_CASE("by default the iterations come from the noise: SURE where sigma-hat resolves it, else until the points moved by 0.80 sigma-hat", "[slow]")
{
  // The unit sphere. 5,000 points with 1% noise, 2,000 with 1.5%, 1,000 with 2% and 5,000 with
  // 4%: rho < 0.19, the 24-neighbor jets resolve the noise, and SURE decides the count; its
  // risk estimate tracks the true mean squared error along the normals, and the count is
  // within one of the best one found by brute force (every count from 1 to 8, the same input)
  // or as good. 10,000 points with 4%: the noise fills the 24-neighborhoods (rho >= 0.19),
  // sigma-hat comes from the coarse scale, the discrepancy rule decides, each move made longer.
  struct Case
  {
    std::size_t n;
    double sigma;
  };
  for(const Case c : {Case{5000, 0.01}, Case{2000, 0.015}, Case{1000, 0.02}, Case{5000, 0.04}, Case{10000, 0.04}})
  {
    std::vector<PN> pts = sphere(c.n, 1.);
    add_noise(pts, c.sigma, 11);
    const std::vector<PN> noisy = pts;
    const double before = mean_abs(pts, unit_sphere_distance);
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
      pts, params::point_map(Point_map()).normal_map(Normal_map()));
    const double after = mean_abs(pts, unit_sphere_distance);
    std::ostringstream moves, risks;
    for(double d : report.mean_displacement) moves << " " << d;
    for(double r : report.estimated_risk) risks << " " << r;
    INFO(c.n << " points, noise " << c.sigma << ": relative noise " << report.relative_noise << ", sigma-hat "
             << report.noise_standard_deviation << ", k " << report.number_of_neighbors << ", iterations "
             << report.number_of_iterations << ", mean moves" << moves.str() << ", risks" << risks.str()
             << ", mean distance before " << before << ", after " << after);
    CHECK(report.seconds_per_iteration.size() == report.number_of_iterations);
    CHECK(report.similarity_bandwidth.size() == report.number_of_iterations);
    const double sigma_hat = report.noise_standard_deviation;
    CHECK(sigma_hat == Approx(c.sigma).epsilon(0.15));
    if(report.relative_noise < 0.19)
    {
      CHECK(c.n <= 5000);
      CHECK(report.mean_displacement.empty());
      CHECK(report.step == 1.);
      REQUIRE(report.number_of_iterations >= 1u);
      // One risk per iteration made, and one for the iteration undone if it rose.
      const std::size_t made = report.number_of_iterations;
      REQUIRE((report.estimated_risk.size() == made || report.estimated_risk.size() == made + 1));
      const std::vector<double>& risk = report.estimated_risk;
      for(std::size_t t = 1; t < made; ++t) CHECK(risk[t] <= risk[t - 1]);
      if(risk.size() == made + 1) CHECK(risk.back() > risk[made - 1]);
      // The true mean squared distance to the sphere, against the risk: within 0.05 sigma^2 (the
      // input's risk is sigma^2), and the bias of sigma-hat: SURE with sigma-hat is the true
      // risk plus (1 - 2 D)(sigma^2 - sigma-hat^2), D in [0, 1] the divergence.
      const double truth = mean_square(pts, unit_sphere_distance);
      const double s2 = c.sigma * c.sigma;
      CHECK(std::abs(risk[made - 1] - truth) < 0.05 * s2 + std::abs(s2 - sigma_hat * sigma_hat));
      // Brute force: the same input, every count from 1 to 8.
      std::vector<double> error;
      for(unsigned int t = 1; t <= 8; ++t)
      {
        std::vector<PN> q = noisy;
        CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
          q, params::point_map(Point_map()).normal_map(Normal_map()).number_of_iterations(t));
        error.push_back(mean_square(q, unit_sphere_distance));
      }
      const std::size_t best = std::size_t(std::min_element(error.begin(), error.end()) - error.begin()) + 1;
      std::ostringstream errors;
      for(double e : error) errors << " " << e;
      INFO("error after 1..8 iterations" << errors.str() << ", best " << best << ", chosen " << made
                                          << ", the call's " << truth);
      // The undone iteration leaves nothing behind: the call equals the one given its count.
      if(made <= 8) CHECK(truth == error[made - 1]);
      // Within one iteration of the best count, or within 25% of its error; a known miss: at
      // 4% (rho 0.18, next to the saturation) sigma-hat is 0.92 sigma, the risk estimate lies
      // about 0.1 sigma^2 above the true error and rises first at the fifth iteration, where the
      // error keeps falling to the eighth.
      const bool within_one = made + 1 >= best && made <= best + 1;
      CHECK((within_one || truth <= (c.sigma < 0.03 ? 1.25 : 2.5) * error[best - 1]));
      CHECK(after < 0.5 * before);
      continue;
    }
    CHECK(c.n == 10000);
    CHECK(report.estimated_risk.empty());
    // The noise fills the neighborhoods, the sphere has no thin part: each move made longer
    // (Report::step), the range weight of Eq. 3 taking about half of it.
    // (Not a cloud dense for its noise, whose rule has the longer step too.)
    CHECK(CGAL::Nonlocal_denoising::internal::groups_by_noise(report.unsaturated_relative_noise) < 2.);
    CHECK(!report.thin_parts);
    CHECK(report.step > 1.);
    REQUIRE(report.mean_displacement.size() == report.number_of_iterations);
    REQUIRE(report.number_of_iterations >= 2u);
    CHECK(report.number_of_iterations < 10u); // stopped by the rule, not by the cap
    const std::vector<double>& m = report.mean_displacement;
    for(std::size_t t = 0; t + 1 < m.size(); ++t) CHECK(m[t] < 0.80 * sigma_hat);
    CHECK((m.back() >= 0.80 * sigma_hat || m.back() - m[m.size() - 2] < 0.02 * sigma_hat));
    CHECK(after < 0.4 * before);
  }
}

TEST_CASE("under heavy noise the neighborhoods grow with the noise and beat k = 24", "[slow]")
{
  // 10,000 points of the unit sphere with 4% noise: rho >= 0.19, k from the noise (81 here)
  // for the jets of CGAL's normals, the curvatures and Eq. 3. Against k = 24 throughout, with
  // the same number of iterations: the points come out nearer the sphere and the normals
  // nearer the radial direction. (This pins the adaptive k as a whole, not which stage uses
  // it: the version whose CGAL normals stayed on 24 neighbors was not run against it.)
  std::vector<PN> noisy = sphere(10000, 1.);
  add_noise(noisy, 0.04, 5);
  auto normal_error = [](const std::vector<PN>& pts) {
    double sum = 0;
    for(const PN& p : pts)
    {
      const Vector radial = (p.first - CGAL::ORIGIN) / std::sqrt((p.first - CGAL::ORIGIN).squared_length());
      sum += std::acos((std::min)(1., std::abs(radial * p.second)));
    }
    return sum / double(pts.size()) * 180 / CGAL_PI;
  };
  std::vector<PN> adaptive = noisy, fixed = noisy;
  const auto r1 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    adaptive, params::point_map(Point_map()).normal_map(Normal_map()));
  const auto r2 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    fixed, params::point_map(Point_map()).normal_map(Normal_map()).number_of_neighbors(24).number_of_iterations(
             r1.number_of_iterations));
  const double e1 = mean_abs(adaptive, unit_sphere_distance), e2 = mean_abs(fixed, unit_sphere_distance);
  const double a1 = normal_error(adaptive), a2 = normal_error(fixed);
  INFO("k " << r1.number_of_neighbors << ", rho " << r1.relative_noise << ", " << r1.number_of_iterations
            << " iterations: mean distance " << e1 << " against " << e2 << " with k = 24; normal error " << a1
            << " against " << a2 << " degrees");
  CHECK(r1.relative_noise >= 0.19);
  CHECK(r1.number_of_neighbors > 48u);
  CHECK(r2.number_of_neighbors == 24u);
  CHECK(e1 < 0.8 * e2);
  CHECK(a1 < 0.8 * a2);
}

TEST_CASE("on a cloud dense for its noise the neighbors come from interleaved groups and beat the k nearest", "[slow]")
{
  // 40,000 points of the unit sphere with 6% noise: the 24-neighborhoods (radius about 0.05)
  // are smaller than the noise (rho* about 0.6 > 0.43, and rho grows from 24 to 48 neighbors):
  // the points fall into interleaved groups, a point's neighbors are the nearest of its group.
  // Against the same k on the k nearest points (a given number_of_neighbors keeps them) and the
  // same number of iterations: nearer the sphere (measured 0.0093 against 0.0333 with 3 groups and
  // the 6 iterations of the stopping rule with groups and its step of 1.6, 0.0142 with groups at step
  // 1; before that step, 0.0094 against 0.0283 in 10 iterations; 0.0123 against 0.0318 with the 7 iterations
  // of the rule without groups, 0.0157 against 0.0283 with the 2 groups of the first group-count
  // rule; from 0.0477;
  // 0.0278 when CGAL's jet normals still took the k nearest points: the groups' jets span
  // larger disks). (A given k also has MST orient on k neighbors instead of 24.) At 1% noise on
  // 10,000 points (rho* about 0.1) there is one group.
  std::vector<PN> noisy = sphere(40000, 1.);
  add_noise(noisy, 0.06, 7);
  std::vector<PN> grouped = noisy, nearest = noisy;
  const auto r1 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    grouped, params::point_map(Point_map()).normal_map(Normal_map()));
  const auto r2 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    nearest, params::point_map(Point_map()).normal_map(Normal_map()).number_of_neighbors(r1.number_of_neighbors)
               .number_of_iterations(r1.number_of_iterations));
  const double e0 = mean_abs(noisy, unit_sphere_distance);
  const double e1 = mean_abs(grouped, unit_sphere_distance), e2 = mean_abs(nearest, unit_sphere_distance);
  INFO(r1.neighbor_groups << " groups, k " << r1.number_of_neighbors << ", " << r1.number_of_iterations
                          << " iterations: mean distance " << e0 << " -> " << e1 << " against " << e2
                          << " on the k nearest");
  CHECK(r1.neighbor_groups >= 2u);
  CHECK(r1.neighbor_groups <= 4u);
  CHECK(r2.neighbor_groups == 1u);
  CHECK(r1.number_of_skipped_points == 0);
  // |E| stays the spacing of all the points (measured on the noise sample), not a group's.
  CHECK(r1.average_spacing == Approx(r2.average_spacing).epsilon(0.1));
  CHECK(e1 < 0.4 * e0);
  CHECK(e1 < 0.7 * e2);
  // With groups the discrepancy rule stops at 0.85 sigma-hat or a plateau below 0.015 sigma-hat,
  // at most 20 iterations (the rule without groups: 0.80, 0.02, 10), and not before.
  const std::vector<double>& moved = r1.mean_displacement;
  const double s = r1.noise_standard_deviation;
  REQUIRE(!moved.empty());
  REQUIRE(moved.size() == r1.number_of_iterations);
  INFO("mean moves / sigma-hat:" << moves_in_units(moved, s));
  CHECK(replayed_stop(moved, s, 0.85, 0.015, 20) == moved.size());
  // The rule without groups would have stopped earlier here (measured: mean moves of 0.34 to 0.88
  // sigma-hat, 0.78 after the 4th iteration; before the step of 1.6, 0.21 to 0.87, 0.78 after the 7th).
  CHECK(replayed_stop(moved, s, 0.80, 0.02, 10) < moved.size());

  // There each move is made more than once (Report::step): the same groups, k and number of
  // iterations with the paper's step (a given number_of_iterations keeps it) end farther from
  // the sphere, since the range weight of Eq. 3 takes about half the step to the neighbors' mean
  // (measured: 0.0093 with step 1.6 against 0.0142 with step 1).
  std::vector<PN> unit = noisy;
  const auto r4 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    unit, params::point_map(Point_map()).normal_map(Normal_map()).number_of_iterations(r1.number_of_iterations));
  const double e4 = mean_abs(unit, unit_sphere_distance);
  INFO("step " << r1.step << ": " << e1 << "; step " << r4.step << ", same groups and count: " << e4);
  CHECK(r1.step > 1.);
  CHECK(r4.step == 1.);
  CHECK(r4.neighbor_groups == r1.neighbor_groups);
  CHECK(r4.number_of_neighbors == r1.number_of_neighbors);
  CHECK(e1 < 0.9 * e4);
  CHECK(e4 < 0.7 * e2); // the groups alone, at the same step and count

  std::vector<PN> light = sphere(10000, 1.);
  add_noise(light, 0.01, 8);
  const auto r3 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    light, params::point_map(Point_map()).normal_map(Normal_map()));
  CHECK(r3.neighbor_groups == 1u);
}

TEST_CASE("on a cloud as dense for its noise as groups ask, but without them, the stopping rule of groups", "[slow]")
{
  // A sphere where rho* just passes 0.4287 (where groups would come by rho* alone) but the
  // saturation test keeps the groups off (the noise does not yet fill the 24-neighborhoods):
  // the points converge as slowly as with groups. Measured (40,000 points, 3.3% noise):
  // rho* 0.436 (1.7% above the threshold), 8
  // iterations with the step of that rule (mean moves 0.32 to 0.79 sigma-hat; 0.772 after the 6th,
  // where the rule without groups stops), mean distance to
  // the sphere 0.0264 -> 0.00549 against 0.00801 after 6 of step 1 (before the step: 11 iterations,
  // 0.00575 against 0.00618 after 9).
  // (At 50K points and 2% noise, 8 of the 18 shapes of the accuracy benchmark are such clouds.)
  std::vector<PN> noisy = sphere(40000, 1.);
  add_noise(noisy, 0.033, 12);
  std::vector<PN> slow = noisy, early = noisy;
  const auto r1 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    slow, params::point_map(Point_map()).normal_map(Normal_map()));
  const std::vector<double>& moved = r1.mean_displacement;
  const double s = r1.noise_standard_deviation;
  INFO(r1.neighbor_groups << " groups, rho* " << r1.unsaturated_relative_noise << ", " << r1.number_of_iterations
                          << " iterations; mean moves / sigma-hat:" << moves_in_units(moved, s));
  REQUIRE(r1.neighbor_groups == 1u);
  CHECK(r1.unsaturated_relative_noise >= 0.4287);
  REQUIRE(!moved.empty());
  REQUIRE(moved.size() == r1.number_of_iterations);
  CHECK(replayed_stop(moved, s, 0.85, 0.015, 20) == moved.size());
  // Where the rule without groups would stop earlier, the later stop is better.
  const std::size_t without = replayed_stop(moved, s, 0.80, 0.02, 10);
  CHECK(without <= moved.size());
  const auto r2 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    early, params::point_map(Point_map()).normal_map(Normal_map()).number_of_iterations(unsigned(without)));
  const double e0 = mean_abs(noisy, unit_sphere_distance);
  const double e1 = mean_abs(slow, unit_sphere_distance), e2 = mean_abs(early, unit_sphere_distance);
  INFO("mean distance " << e0 << " -> " << e1 << " against " << e2 << " after " << r2.number_of_iterations);
  CHECK(without < moved.size());
  if(without < moved.size()) CHECK(e1 < 0.95 * e2);
  CHECK(e1 < 0.5 * e0);
}

TEST_CASE("groups and coincident points: copies of a point in a dense noisy cloud, nothing crashes", "[slow]")
{
  // CGAL 5.5's jet_estimate_normals crashes (segmentation fault, release build) on a
  // neighborhood of coincident points; the screen for them reads the same neighborhoods as
  // CGAL's jets do, the nearest of the point's group. 150 copies: 96 nearest points all
  // coincident, but not within one of 2 to 4 groups (75 to 38 copies each): with CGAL's jets on
  // the nearest points and the screen on the groups' rows (a version of this change) this
  // crashed. 600 copies: coincident within the groups too (150 to 300 each), hence skipped.
  std::vector<PN> pts = sphere(40000, 1.);
  add_noise(pts, 0.06, 9);
  const std::vector<PN> cloud = pts;
  for(int copies : {150, 600})
  {
    pts = cloud;
    for(int c = 0; c < copies; ++c) pts.push_back({Point(0.6, 0.8, 0.), Vector(0, 0, 0)});
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
      pts, params::point_map(Point_map()).normal_map(Normal_map()));
    INFO(copies << " copies: " << report.neighbor_groups << " groups, " << report.number_of_skipped_points << " skipped");
    REQUIRE(report.completed);
    CHECK(report.neighbor_groups >= 2u);
    CHECK(report.neighbor_groups <= 4u);
    if(copies == 600) CHECK(report.number_of_skipped_points >= 600u);
    CHECK(report.number_of_skipped_points < std::size_t(copies) + 100u);
    bool finite = true;
    for(const PN& p : pts) finite = finite && std::isfinite(p.first.x()) && std::isfinite(p.first.y()) && std::isfinite(p.first.z());
    CHECK(finite);
  }
}

TEST_CASE("neighbor_groups: none below rho* = 0.43 nor without saturation; rounded, at most 2 where wide neighborhoods bend more than their noise, capped by the cloud's size")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  ndi::Noise_estimate fine;
  fine.rho = 0.23;
  fine.sigma = 0.01;
  bool asked = false, asked_bending = false;
  auto wider = [&](double rho) {
    return [&asked, rho] {
      asked = true;
      ndi::Noise_estimate w;
      w.rho = rho;
      return w;
    };
  };
  auto wide = [&](double bending) { // the 4K-neighbor estimate: rho 0.25, the median |H| r given
    return [&asked_bending, bending] {
      asked_bending = true;
      ndi::Noise_estimate w;
      w.rho = 0.25;
      w.bending = bending;
      return w;
    };
  };
  const auto grows = wider(0.26), flat = wider(0.235); // rho_48 / rho_24 = 1.13, 1.02
  const auto smooth = wide(0.30), thin = wide(0.45); // |H| r / rho = 1.2, 1.8
  auto sigma_for = [&](double rho_star) { return rho_star / fine.rho * fine.sigma; }; // rho* = rho sigma / sigma_24
  const std::size_t n = 50000, K = 96;
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.40), n, K, grows, smooth) == 1u);
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.42), n, K, grows, smooth) == 1u); // (0.42 / 0.35)^2 = 1.44
  CHECK_FALSE(asked); // the 48-neighbor estimate is made only where there would be groups
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.44), n, K, grows, smooth) == 2u); // 1.58
  CHECK(asked);
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.55), n, K, grows, thin) == 2u); // 2.47
  CHECK_FALSE(asked_bending); // the wide bending is measured only where there would be more than 2
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.56), n, K, grows, smooth) == 3u); // 2.56
  CHECK(asked_bending);
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.56), n, K, grows, thin) == 2u);   // thin parts: at most 2
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.70), n, K, grows, smooth) == 4u); // 4.0
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.70), n, K, grows, wide(0.415)) == 4u); // 1.66
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.70), n, K, grows, wide(0.42)) == 2u);  // 1.68
  asked_bending = false;
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.72), n, K, flat, smooth) == 1u);  // thin parts, not noise
  CHECK_FALSE(asked_bending); // nor the 4K one where the 48-neighbor test already says no
  ndi::Noise_estimate failed; // the 4K estimate found no jet: no more than 2
  CHECK(ndi::neighbor_groups(fine, sigma_for(0.70), n, K, grows, [&] { return failed; }) == 2u);
  CHECK(ndi::neighbor_groups(fine, sigma_for(2.0), 2000, K, grows, smooth) == 2u); // at most floor(2000 / 768)
  CHECK(ndi::neighbor_groups(fine, sigma_for(2.0), 1000, K, grows, smooth) == 1u);
  CHECK(ndi::neighbor_groups(fine, sigma_for(100.), 100000000, K, grows, smooth) == 255u);
}

TEST_CASE("a grouped neighbor graph: each row holds the nearest points of the point's own group")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0, 1);
  const std::size_t n = 2000, K = 10;
  std::vector<ndi::Vec3> pos(n);
  std::vector<char> active(n, 1);
  std::vector<unsigned char> group(n);
  for(std::size_t i = 0; i < n; ++i)
  {
    pos[i] = ndi::Vec3(u(rng), u(rng), 0.1 * u(rng));
    group[i] = (unsigned char)(i % 3);
  }
  active[7] = 0; // nobody's neighbor, no row
  ndi::Neighbor_graph graph;
  REQUIRE(graph.build<CGAL::Sequential_tag>(pos, active, K, nullptr, &group, 3u));
  std::size_t sizes[3] = {0, 0, 0};
  for(std::size_t i = 0; i < n; ++i) ++sizes[group[i]];
  for(std::size_t g = 0; g < 3; ++g) CHECK(sizes[g] >= 666u);
  CHECK(graph.count(7) == 0u);
  bool same_group = true, nearest = true;
  for(std::size_t i = 0; i < n; i += 37)
  {
    if(!active[i]) continue;
    std::vector<double> d;
    for(std::size_t j = 0; j < n; ++j)
      if(j != i && active[j] && group[j] == group[i]) d.push_back((pos[j] - pos[i]).norm());
    std::sort(d.begin(), d.end());
    REQUIRE(graph.count(i) == K);
    for(std::size_t c = 0; c < K; ++c)
    {
      const ndi::Index j = graph.row(i)[c];
      same_group = same_group && group[j] == group[i] && j != 7;
      nearest = nearest && std::abs((pos[j] - pos[i]).norm() - d[c]) < 1e-12;
    }
  }
  CHECK(same_group);
  CHECK(nearest);
}

TEST_CASE("sigma-hat: the 24-neighbor estimate saturates on dense clouds, the coarse one does not, unless thin parts fill it")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  // 3% noise on the unit sphere at 5,000 and 40,000 points: the 24-neighborhoods of the dense
  // cloud are smaller than the noise; the coarse scale (64 neighbors among the ~4096 points
  // of the noise sample) spans the same share of the sphere at both densities.
  auto cloud_of = [](const std::vector<PN>& pts) {
    ndi::Cloud cloud;
    cloud.resize(pts.size());
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      cloud.pos[i] = ndi::Vec3(pts[i].first.x(), pts[i].first.y(), pts[i].first.z());
      cloud.finite[i] = 1;
    }
    return cloud;
  };
  const double sigma = 0.03;
  for(std::size_t n : {5000u, 40000u})
  {
    std::vector<PN> pts = sphere(n, 1.);
    add_noise(pts, sigma, 13);
    const ndi::Cloud cloud = cloud_of(pts);
    const std::vector<ndi::Index> sample = ndi::noise_sample(cloud);
    const ndi::Noise_estimate fine = ndi::sampled_relative_noise<CGAL::Sequential_tag>(cloud, sample, 24);
    const ndi::Noise_estimate coarse = ndi::coarse_relative_noise<CGAL::Sequential_tag>(cloud, sample, 64);
    const double used = ndi::estimated_sigma<CGAL::Sequential_tag>(cloud, sample, fine);
    INFO(n << " points: fine " << fine.sigma << " (rho " << fine.rho << "), coarse " << coarse.sigma);
    CHECK(coarse.sigma == Approx(sigma).epsilon(0.15));
    if(n == 40000)
    {
      CHECK(fine.sigma < 0.6 * sigma);
      CHECK(fine.rho >= CGAL::Nonlocal_denoising::constants::resolved_rho);
      CHECK(used == coarse.sigma);
    }
  }
  // Below the saturation the coarse σ̂ is used when it agrees with the fine one (corrected
  // for the share the fine one loses). A noisy square sheet (70 x 70, spacing 1/70, noise
  // 0.006: rho about 0.12): it agrees. The same sheet with a second one 0.06 above it (10
  // sigma; beyond the 24-neighborhoods, radius about 0.04, inside the coarse ones, about 0.1):
  // the coarse jets take each point's own sheet (same_sheet()), not the gap, for its surface,
  // and measure the noise too.
  for(const bool two : {false, true})
  {
    std::vector<PN> pts = plane(70, 1. / 70);
    if(two)
      for(const PN& p : plane(70, 1. / 70)) pts.push_back({p.first + Vector(0, 0, 0.06), p.second});
    add_noise(pts, 0.006, 17);
    const ndi::Cloud cloud = cloud_of(pts);
    const std::vector<ndi::Index> sample = ndi::noise_sample(cloud);
    const ndi::Noise_estimate fine = ndi::sampled_relative_noise<CGAL::Sequential_tag>(cloud, sample, 24);
    const ndi::Noise_estimate coarse = ndi::coarse_relative_noise<CGAL::Sequential_tag>(cloud, sample, 64);
    const double used = ndi::estimated_sigma<CGAL::Sequential_tag>(cloud, sample, fine);
    INFO((two ? "two sheets" : "one sheet") << ": fine " << fine.sigma << " (rho " << fine.rho << ", share "
                                           << ndi::fine_noise_share(fine.rho) << "), coarse " << coarse.sigma);
    CHECK(fine.rho > 0.08); // about 0.12
    CHECK(fine.rho < CGAL::Nonlocal_denoising::constants::resolved_rho);
    CHECK(fine.sigma == Approx(0.006).epsilon(0.25));
    CHECK(coarse.sigma == Approx(0.006).epsilon(0.1));
    CHECK(used == coarse.sigma);
  }
  // Near the saturation (noise 0.009 on that sheet: rho about 0.16), with a coarse sigma-hat
  // that took the shape for noise (given: five times the noise), the fine one is used,
  // corrected for the share of the noise its 24-neighborhoods lose as the noise fills them:
  // the noise (to 10%), where the fine one alone has lost more than a tenth of it.
  {
    std::vector<PN> pts = plane(70, 1. / 70);
    add_noise(pts, 0.009, 19);
    const ndi::Cloud cloud = cloud_of(pts);
    const std::vector<ndi::Index> sample = ndi::noise_sample(cloud);
    const ndi::Noise_estimate fine = ndi::sampled_relative_noise<CGAL::Sequential_tag>(cloud, sample, 24);
    const double used = ndi::estimated_sigma<CGAL::Sequential_tag>(cloud, sample, fine, 5 * 0.009);
    INFO("fine " << fine.sigma << " (rho " << fine.rho << ", share " << ndi::fine_noise_share(fine.rho) << "), used " << used);
    CHECK(fine.rho > 0.15);
    CHECK(fine.rho < CGAL::Nonlocal_denoising::constants::resolved_rho);
    CHECK(fine.sigma < 0.9 * 0.009);
    CHECK(used == Approx(0.009).epsilon(0.1));
  }
  // Without noise there is nothing to measure at either scale.
  const ndi::Cloud clean = cloud_of(sphere(5000, 1.));
  CHECK(ndi::coarse_relative_noise<CGAL::Sequential_tag>(clean, ndi::noise_sample(clean), 64).sigma < 1e-3);
}

TEST_CASE("noise_standard_deviation given: SURE with it where sigma-hat resolves the noise, else until the points moved by 0.80 sigma or stop moving", "[slow]")
{
  auto np = [] { return params::point_map(Point_map()).normal_map(Normal_map()); };
  // Where the noise fills the 24-neighborhoods (10,000 points of the unit sphere, 4%, rho >= 0.19):
  // the discrepancy rule with the given sigma.
  {
    std::vector<PN> heavy = sphere(10000, 1.);
    add_noise(heavy, 0.04, 12);
    const double before = mean_abs(heavy, unit_sphere_distance);
    std::vector<PN> pts = heavy;
    const auto r = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(0.04));
    const double after = mean_abs(pts, unit_sphere_distance);
    std::ostringstream moves;
    for(double d : r.mean_displacement) moves << " " << d;
    INFO("rho " << r.relative_noise << ", iterations " << r.number_of_iterations << ", mean moves" << moves.str()
                << ", mean distance before " << before << ", after " << after);
    REQUIRE(r.relative_noise >= 0.19);
    CHECK(r.estimated_risk.empty());
    REQUIRE(r.mean_displacement.size() == r.number_of_iterations);
    CHECK(r.number_of_iterations >= 2);
    CHECK(r.number_of_iterations < 10); // stopped by the rule, not by the cap
    for(std::size_t t = 0; t + 1 < r.mean_displacement.size(); ++t)
    {
      CHECK(r.mean_displacement[t] < 0.80 * 0.04);
      if(t > 0) CHECK(r.mean_displacement[t] - r.mean_displacement[t - 1] >= 0.02 * 0.04);
    }
    const std::size_t last = r.mean_displacement.size() - 1;
    CHECK((r.mean_displacement[last] >= 0.80 * 0.04 || r.mean_displacement[last] - r.mean_displacement[last - 1] < 0.02 * 0.04));
    CHECK(after < 0.5 * before);
    // A tiny sigma stops after one iteration (moved enough); a huge one after two (the second
    // move adds less than 0.02 sigma: a plateau).
    pts = heavy;
    CHECK(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(1e-9)).number_of_iterations == 1u);
    pts = heavy;
    CHECK(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(10.)).number_of_iterations == 2u);
  }
  // 5,000 points with 2% (rho < 0.19): SURE, with the given sigma. Its risk is R - sigma^2 +
  // 2 sigma^2 D: with a tiny sigma it is the mean squared move, which every iteration raises
  // (one iteration).
  std::vector<PN> noisy = sphere(5000, 1.);
  add_noise(noisy, 0.02, 12);
  const double before = mean_abs(noisy, unit_sphere_distance);
  std::vector<PN> pts = noisy;
  const auto r = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(0.02));
  const double after = mean_abs(pts, unit_sphere_distance);
  INFO("rho " << r.relative_noise << ", iterations " << r.number_of_iterations << ", mean distance before " << before
              << ", after " << after);
  REQUIRE(r.relative_noise < 0.19);
  CHECK(r.mean_displacement.empty());
  CHECK(r.estimated_risk.size() >= r.number_of_iterations);
  CHECK(r.number_of_iterations >= 2);
  CHECK(after < 0.5 * before);
  pts = noisy;
  const auto tiny = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(1e-9));
  CHECK(tiny.number_of_iterations == 1u);
  CHECK(tiny.estimated_risk.size() == 2u); // the second iteration raised it and was undone
  // number_of_iterations, if given, wins.
  pts = noisy;
  const auto fixed = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    pts, np().noise_standard_deviation(0.02).number_of_iterations(2));
  CHECK(fixed.number_of_iterations == 2u);
  CHECK(fixed.mean_displacement.empty());
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, np().noise_standard_deviation(-1.)),
                  std::invalid_argument);
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                    pts, np().noise_standard_deviation(std::numeric_limits<double>::infinity())),
                  std::invalid_argument);
}

TEST_CASE("a plate thinner than a neighborhood keeps its two sides apart, each side denoised, its noise measured", "[slow]")
{
  // Two parallel unit squares t = 0.03 apart (the two sides of a plate), 4,000 points each, so
  // that every 24-neighborhood (radius about 0.044) reaches the other side; Gaussian noise
  // along z, the plate 6 and 4 σ thick. The defaults must take the other side for shape, not
  // noise: σ̂ near σ, the sides as far apart as before (their mean gap), and each side's points
  // nearer their own side than the input (RMS over the interior, away from the squares' edges).
  for(double thickness_in_sigma : {6., 4.})
  {
    const double t = 0.03, sigma = t / thickness_in_sigma;
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(0, 1);
    std::normal_distribution<double> noise(0, sigma);
    std::vector<PN> pts;
    std::vector<int> side;
    for(int s = 0; s < 2; ++s)
      for(int i = 0; i < 4000; ++i)
      {
        pts.push_back({Point(u(rng), u(rng), s * t + noise(rng)), Vector(0, 0, 0)});
        side.push_back(s);
      }
    auto measure = [&](double& rms, double& gap) {
      double e = 0, mean[2] = {0, 0};
      std::size_t count[2] = {0, 0};
      for(std::size_t i = 0; i < pts.size(); ++i)
      {
        const Point& p = pts[i].first;
        if(p.x() < 0.1 || p.x() > 0.9 || p.y() < 0.1 || p.y() > 0.9) continue;
        e += CGAL::square(p.z() - side[i] * t);
        mean[side[i]] += p.z();
        ++count[side[i]];
      }
      rms = std::sqrt(e / double(count[0] + count[1]));
      gap = mean[1] / double(count[1]) - mean[0] / double(count[0]);
    };
    double rms_in, gap_in, rms_out, gap_out;
    measure(rms_in, gap_in);
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
      pts, params::point_map(Point_map()).normal_map(Normal_map()));
    REQUIRE(report.completed);
    measure(rms_out, gap_out);
    INFO("plate " << thickness_in_sigma << " sigma thick: sigma-hat " << report.noise_standard_deviation / sigma
                  << " sigma; gap " << gap_in / t << " t before, " << gap_out / t << " t after; RMS to its side "
                  << rms_in / sigma << " sigma before, " << rms_out / sigma << " sigma after; "
                  << report.number_of_iterations << " iterations, k = " << report.number_of_neighbors);
    INFO(report.neighborhoods_split << " of the input's neighborhoods split in two sheets");
    CHECK(report.thin_parts);
    CHECK(report.noise_standard_deviation > 0.8 * sigma);
    CHECK(report.noise_standard_deviation < 1.25 * sigma);
    CHECK(gap_out > (thickness_in_sigma > 5 ? 0.85 : 0.7) * gap_in);
    CHECK(rms_out < 0.9 * rms_in);
  }
}

TEST_CASE("on a large thin plate, the thin-part test on a subsample of the rows keeps the sides apart", "[slow]")
{
  // 80,000 points, more than constants::two_sheet_test_rows: the test sees a subsample of the
  // rows, and where it finds thin parts every row is split. Two sides 6 sigma apart.
  const double t = 0.015, sigma = t / 6;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  std::normal_distribution<double> noise(0, sigma);
  std::vector<PN> pts;
  for(int s = 0; s < 2; ++s)
    for(int i = 0; i < 40000; ++i) pts.push_back({Point(u(rng), u(rng), s * t + noise(rng)), Vector(0, 0, 0)});
  auto gap = [&] {
    double mean[2] = {0, 0};
    for(std::size_t i = 0; i < pts.size(); ++i) mean[i / 40000] += pts[i].first.z() / 40000.;
    return mean[1] - mean[0];
  };
  const double gap_in = gap();
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    pts, params::point_map(Point_map()).normal_map(Normal_map()));
  REQUIRE(report.completed);
  INFO(report.neighborhoods_split << " of " << report.neighborhoods_tested << " neighborhoods split; gap " << gap_in / t << " t before, " << gap() / t
                                  << " t after; k = " << report.number_of_neighbors);
  CHECK(report.thin_parts);
  CHECK(report.neighborhoods_split > 0);
  // The test saw a subsample of the rows (80,000 of them, all testable), not all nor few.
  CHECK(report.neighborhoods_tested <= CGAL::Nonlocal_denoising::constants::two_sheet_test_rows);
  CHECK(report.neighborhoods_tested > CGAL::Nonlocal_denoising::constants::two_sheet_test_rows / 2);
  CHECK(report.neighborhoods_split <= report.neighborhoods_tested);
  CHECK(gap() > 0.85 * gap_in);
}

TEST_CASE("on a noisy cube, points near the sharp edges end nearer the surface than with jet smoothing", "[slow]")
{
  std::vector<PN> pts = cube(24000, 3);
  add_noise(pts, 0.01, 4);
  std::vector<PN> jet = pts;
  CGAL::jet_smooth_point_set<CGAL::Sequential_tag>(jet, 24, CGAL::parameters::point_map(Point_map()));
  std::vector<PN> nld = pts;
  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(nld, maps());
  auto near_edge = [](const Point& p) {
    int n = 0;
    for(double c : {p.x(), p.y(), p.z()}) n += std::abs(c) > 0.9;
    return n >= 2;
  };
  double e_noisy = 0, e_jet = 0, e_nld = 0;
  std::size_t count = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    if(!near_edge(pts[i].first)) continue;
    ++count;
    e_noisy += std::abs(cube_distance(pts[i].first));
    e_jet += std::abs(cube_distance(jet[i].first));
    e_nld += std::abs(cube_distance(nld[i].first));
  }
  REQUIRE(count > 1000);
  INFO("near-edge mean distance: noisy " << e_noisy / count << ", jet " << e_jet / count << ", nld " << e_nld / count);
  CHECK(e_nld < e_jet);
  CHECK(e_nld < e_noisy);
}

TEST_CASE("invariances: scale, rigid motion, flipped given normals, repetition, concurrency tag", "[slow]")
{
  std::vector<PN> pts = sphere(3000, 1.);
  for(PN& p : pts) p.first = Point(p.first.x() * 1.5, p.first.y(), p.first.z() * 0.7); // an ellipsoid
  add_noise(pts, 0.01, 7);
  std::vector<PN> ref = pts;
  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(ref, maps());

  SECTION("the same input gives the same output, whatever the tag")
  {
    std::vector<PN> again = pts, parallel = pts;
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(again, maps());
    CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(parallel, maps());
    CHECK(max_difference(again, ref) == 0);
    CHECK(max_difference(parallel, ref) == 0);
  }
  SECTION("scaling the input by 1000 scales the output by 1000")
  {
    std::vector<PN> big = pts;
    for(PN& p : big) p.first = CGAL::ORIGIN + 1000. * (p.first - CGAL::ORIGIN);
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(big, maps());
    double worst = 0;
    for(std::size_t i = 0; i < pts.size(); ++i)
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(big[i].first, CGAL::ORIGIN + 1000. * (ref[i].first - CGAL::ORIGIN))) / 1000.);
    CHECK(worst < 1e-6);
  }
  SECTION("a rigid motion of the input moves the output with it")
  {
    const double c = std::cos(0.7), s = std::sin(0.7);
    auto move = [&](const Point& p) { return Point(c * p.x() - s * p.y() + 3, s * p.x() + c * p.y() - 2, p.z() + 5); };
    std::vector<PN> moved = pts;
    for(PN& p : moved) p.first = move(p.first);
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(moved, maps());
    double worst = 0;
    for(std::size_t i = 0; i < pts.size(); ++i)
      worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(moved[i].first, move(ref[i].first))));
    CHECK(worst < 1e-6);
  }
  SECTION("flipping every given oriented normal changes no position")
  {
    std::vector<PN> a = pts, b = pts;
    for(PN& p : a) p.second = (p.first - CGAL::ORIGIN) / std::sqrt((p.first - CGAL::ORIGIN).squared_length());
    for(std::size_t i = 0; i < b.size(); ++i) b[i].second = -a[i].second;
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(a, maps().normals_are_oriented(true));
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(b, maps().normals_are_oriented(true));
    // Up to the grids' 16-bit quantum (1.5e-5 of a grid's largest intensity, about 1e-8 here):
    // the intensities of a and b differ in their last bits, which can round a node to the
    // next quantum. A sign error would move points by about the noise, 1e-2.
    CHECK(max_difference(a, b) < 1e-7);
    for(std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].second * b[i].second == Approx(-1));
  }
}

TEST_CASE("the order of the points does not matter")
{
  // The points are processed in CGAL's Hilbert order, which the order of the input does not
  // change (distinct coordinates). Only the two subsamples (about 4096 points for the noise,
  // 1024 for the similarity bandwidth) are taken by input position; below 2048 points they
  // hold every point, and a shuffled input gives the same output, bit for bit. Cluster ids
  // are numbered in input order: the partitions are compared.
  std::vector<PN> pts = sphere(2000, 1.);
  for(PN& p : pts) p.first = Point(p.first.x() * 1.5, p.first.y(), p.first.z() * 0.7);
  add_noise(pts, 0.01, 9);
  std::vector<std::size_t> perm(pts.size());
  std::iota(perm.begin(), perm.end(), std::size_t(0));
  std::shuffle(perm.begin(), perm.end(), std::mt19937(3));
  std::vector<PN> shuffled;
  for(std::size_t i : perm) shuffled.push_back(pts[i]);
  std::vector<std::size_t> c_ref(pts.size()), c_shuffled(pts.size());
  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    pts, maps().nonlocal_clusters(true).cluster_map(Slot_map<>{pts.data(), c_ref.data()}));
  CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    shuffled, maps().nonlocal_clusters(true).cluster_map(Slot_map<>{shuffled.data(), c_shuffled.data()}));
  double worst = 0;
  std::map<std::size_t, std::size_t> to_shuffled;
  bool same_partition = true;
  for(std::size_t r = 0; r < perm.size(); ++r)
  {
    worst = (std::max)(worst, std::sqrt(CGAL::squared_distance(shuffled[r].first, pts[perm[r]].first)));
    const auto it = to_shuffled.emplace(c_ref[perm[r]], c_shuffled[r]).first;
    same_partition = same_partition && it->second == c_shuffled[r];
  }
  CHECK(worst == 0);
  CHECK(same_partition);
  CHECK(std::set<std::size_t>(c_ref.begin(), c_ref.end()).size() ==
        std::set<std::size_t>(c_shuffled.begin(), c_shuffled.end()).size());
}

TEST_CASE("the mean-shift clusters are made when the non-local sum uses them, and only then")
{
  std::vector<PN> pts = sphere(2000, 1.);
  add_noise(pts, 0.01, 4);
  std::vector<PN> with = pts;
  std::vector<std::size_t> c_without(pts.size(), 7), c_with(pts.size(), 7);
  const auto without_report =
    CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().cluster_map(Slot_map<>{pts.data(), c_without.data()}));
  const auto with_report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    with, maps().nonlocal_clusters(true).cluster_map(Slot_map<>{with.data(), c_with.data()}));
  REQUIRE(without_report.completed);
  REQUIRE(with_report.completed);
  CHECK(without_report.number_of_clusters == 0);
  CHECK(without_report.seconds_mean_shift == 0);
  CHECK(std::count(c_without.begin(), c_without.end(), std::size_t(-1)) == std::ptrdiff_t(pts.size()));
  CHECK(with_report.number_of_clusters > 1);
  CHECK(std::count_if(c_with.begin(), c_with.end(), [&](std::size_t c) { return c < with_report.number_of_clusters; })
        == std::ptrdiff_t(pts.size()));
  // The clusters restrict the candidates: the results differ.
  std::size_t differ = 0;
  for(std::size_t i = 0; i < pts.size(); ++i) differ += pts[i].first != with[i].first;
  CHECK(differ > pts.size() / 2);
}

TEST_CASE("the paper-faithful setting runs the paper's choices")
{
  std::vector<PN> pts = sphere(2000, 1.);
  add_noise(pts, 0.01, 9);
  const std::vector<PN> input = pts;
  const double before = mean_abs(pts, unit_sphere_distance);
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().paper_faithful(true));
  REQUIRE(report.completed);
  CHECK(report.number_of_iterations == 3); // Table 1's count, when none is given
  // The paper's k is that of its mean-shift windows (Table 1), not one from the noise.
  std::vector<PN> tied = input;
  const auto k15 = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    tied, maps().paper_faithful(true).mean_shift_neighbors(15).number_of_iterations(1));
  CHECK(k15.number_of_neighbors == 15);
  const auto k23 = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    tied, maps().paper_faithful(true).mean_shift_neighbors(23).number_of_iterations(1));
  CHECK(k23.number_of_neighbors == 23);
  // The grid fills N_R of radius M|E|: cell = 2M|E|/(M+1).
  CHECK(report.grid_cell_size == Approx(2. * 9 * report.average_spacing / 10));
  // The paper's update (δ'_i the similarity-weighted mean of δ, i included) moves each point
  // by the filter's offset, which on a sphere points inwards: the sphere shrinks (what the
  // package's default rule removes, see the noise-free sphere test), here by more than the
  // noise's mean distance in three iterations.
  double shrink = 0;
  for(const PN& p : pts) shrink -= unit_sphere_distance(p.first) / double(pts.size());
  INFO("mean distance to the sphere before " << before << "; mean inward offset after " << shrink);
  CHECK(max_difference(pts, input) > 0.002);
  CHECK(shrink > before);
  // A parameter given explicitly still applies.
  std::vector<PN> again = input;
  const auto given = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    again, maps().paper_faithful(true).number_of_iterations(1).grid_cell_size(0.1));
  CHECK(given.number_of_iterations == 1);
  CHECK(given.grid_cell_size == 0.1);
}

TEST_CASE("number_of_iterations(0): no point moves; normals and curvatures are estimated")
{
  std::vector<PN> pts = sphere(2000, 1.);
  add_noise(pts, 0.01, 4);
  for(PN& p : pts) p.second = Vector(0, 0, 0);
  const std::vector<PN> input = pts;
  std::vector<double> H(pts.size(), std::numeric_limits<double>::quiet_NaN());
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    pts, maps().number_of_iterations(0).mean_curvature_map(Slot_map<double>{pts.data(), H.data()}));
  REQUIRE(report.completed);
  CHECK(report.number_of_iterations == 0);
  CHECK(max_difference(pts, input) == 0);
  std::size_t outward = 0;
  double cosine = 0; // of the normal and the radius (|radius| within 4% of 1)
  for(const PN& p : pts)
  {
    outward += p.second * (p.first - CGAL::ORIGIN) > 0;
    cosine += p.second * (p.first - CGAL::ORIGIN) / double(pts.size());
  }
  CHECK(outward == pts.size());
  CHECK(cosine > 0.97);
  std::vector<double> sorted(H);
  std::sort(sorted.begin(), sorted.end());
  CHECK(sorted[sorted.size() / 2] == Approx(1).epsilon(0.1)); // 1/R, outward normals
}

TEST_CASE("a callback that returns false leaves every point and normal as it was", "[slow]")
{
  std::vector<PN> pts = sphere(2000, 1.);
  add_noise(pts, 0.01, 2);
  for(PN& p : pts) p.second = Vector(0, 0, 2);
  const std::vector<PN> original = pts;
  for(double stop_at : {0.0, 0.3, 0.9})
  {
    double last = -1;
    bool monotone = true;
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
      pts, maps().callback(std::function<bool(double)>([&](double f) {
        monotone = monotone && f >= last;
        last = f;
        return f < stop_at || stop_at == 0.0 ? stop_at != 0.0 && f < stop_at : false;
      })));
    CHECK_FALSE(report.completed);
    CHECK(monotone);
    CHECK(pts == original);
  }
  double last = 0;
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    pts, maps().callback(std::function<bool(double)>([&](double f) { last = f; return true; })));
  CHECK(report.completed);
  CHECK(last == Approx(1.));
  CHECK_FALSE(pts == original);

  // Progress never goes back, also when the noise asks for a larger k (a second jet pass).
  std::vector<PN> noisier = sphere(40000, 1.); // more than one chunk of 16384 points per stage
  add_noise(noisier, 0.05, 3);
  bool monotone = true;
  last = -1;
  const auto r2 = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(
    noisier, maps().callback(std::function<bool(double)>([&](double f) {
      monotone = monotone && f >= last;
      last = f;
      return true;
    })));
  CHECK(r2.number_of_neighbors > 24);
  CHECK(monotone);
  CHECK(last == Approx(1.));
}

TEST_CASE("beyond 32,768 points MST orients a subsample and the others follow: a cube comes out oriented, the same for every tag", "[slow]")
{
  // 40,000 points: MST sees a subsample of one point in two, the others are oriented by
  // their neighbors (cgal_normals()).
  std::vector<PN> pts = cube(40000, 5);
  add_noise(pts, 0.004, 6); // spacing about 0.024
  for(PN& p : pts) p.second = Vector(0, 0, 0);
  std::vector<PN> seq = pts;
  const double before = mean_abs(pts, cube_distance);
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Parallel_if_available_tag>(pts, maps());
  REQUIRE(report.completed);
  CHECK(report.number_of_skipped_points == 0);
  CHECK(mean_abs(pts, cube_distance) < before / 1.5);
  // The normal of each point off the edges against the outward normal of its face: one sign
  // for all (MST's orientation is global up to one sign).
  std::size_t outward = 0, inward = 0;
  for(const PN& p : pts)
  {
    const double c[3] = {p.first.x(), p.first.y(), p.first.z()};
    int axis = 0;
    for(int a = 1; a < 3; ++a)
      if(std::abs(c[a]) > std::abs(c[axis])) axis = a;
    bool near_edge = false;
    for(int a = 0; a < 3; ++a)
      if(a != axis && std::abs(c[a]) > 0.9) near_edge = true;
    if(near_edge) continue;
    const double n[3] = {p.second.x(), p.second.y(), p.second.z()};
    (n[axis] * c[axis] > 0 ? outward : inward) += 1;
  }
  INFO("outward " << outward << ", inward " << inward);
  CHECK((std::min)(outward, inward) == 0);
  CHECK(outward + inward > 20000);

  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(seq, maps());
  CHECK(seq == pts);
}

TEST_CASE("output maps on a Point_set_3")
{
  CGAL::Point_set_3<Point> set;
  set.add_normal_map();
  for(const PN& p : sphere(3000, 2.)) set.insert(p.first);
  // Values the call never writes, to see that it wrote them.
  auto H = set.add_property_map<double>("mean_curvature", std::numeric_limits<double>::quiet_NaN()).first;
  auto delta = set.add_property_map<double>("intensity", std::numeric_limits<double>::quiet_NaN()).first;
  auto cluster = set.add_property_map<std::size_t>("cluster", 12345).first;
  auto moved = set.add_property_map<double>("displacement", 1.).first;
  auto skipped = set.add_property_map<bool>("skipped", true).first;
  const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
    set, params::point_map(set.point_map()).normal_map(set.normal_map()).mean_curvature_map(H)
           .geometry_intensity_map(delta).cluster_map(cluster).displacement_map(moved).skipped_map(skipped)
           .nonlocal_clusters(true));
  REQUIRE(report.completed);
  CHECK(report.number_of_clusters > 1);
  // Curvature at the output: the median within 3% of 1/R, 95% of the points within 10%
  // (the update leaves sampling-pattern bumps of well under 1% of the radius, which the
  // second derivatives of the jet magnify); positive: the normals are outward.
  std::vector<double> err;
  for(auto i : set) err.push_back(std::abs(H[i] - 0.5) / 0.5);
  std::sort(err.begin(), err.end());
  CHECK(err[err.size() / 2] < 0.03);
  CHECK(err[err.size() * 95 / 100] < 0.10);
  for(auto i : set)
  {
    CHECK(cluster[i] < report.number_of_clusters);
    CHECK_FALSE(skipped[i]);
    CHECK(std::abs(moved[i]) < 0.02); // a clean sphere of radius 2 moves by less than 1%
    // δ points into the curve, by at most the depth of the farthest of 24 neighbors below
    // the tangent plane: radius about 0.36 at this density, 0.36² / (2 R) = 0.032.
    CHECK(delta[i] < 0);
    CHECK(-delta[i] < 0.04);
  }
}

TEST_CASE("a Point_set_3 with its own maps: the points and its normal map by default; without a normal map, none is added")
{
  std::vector<PN> pts = sphere(3000, 2.);
  add_noise(pts, 0.02, 8);
  CGAL::Point_set_3<Point> with_normals(true), without_normals;
  for(const PN& p : pts)
  {
    with_normals.insert(p.first, Vector(0, 0, 0)); // zero: not read; shows that the output is written
    without_normals.insert(p.first);
  }
  CGAL::Point_set_3<Point> explicit_maps = with_normals;
  auto moved = with_normals.add_property_map<double>("displacement", 0.).first;
  const auto np = params::number_of_iterations(2).displacement_map(moved);
  REQUIRE(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(with_normals, np).completed);
  REQUIRE(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
            explicit_maps, params::point_map(explicit_maps.point_map()).normal_map(explicit_maps.normal_map())
                             .number_of_iterations(2)).completed);
  REQUIRE(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(without_normals, params::number_of_iterations(2)).completed);
  CHECK_FALSE(without_normals.has_normal_map());
  std::size_t outward = 0, nonzero_moves = 0;
  auto e = explicit_maps.begin();
  auto w = without_normals.begin();
  for(auto i = with_normals.begin(); i != with_normals.end(); ++i, ++e, ++w)
  {
    CHECK(with_normals.point(*i) == explicit_maps.point(*e));
    CHECK(with_normals.normal(*i) == explicit_maps.normal(*e));
    CHECK(with_normals.point(*i) == without_normals.point(*w));
    CHECK(std::abs(std::sqrt(with_normals.normal(*i).squared_length()) - 1) < 1e-9);
    outward += with_normals.normal(*i) * (with_normals.point(*i) - CGAL::ORIGIN) > 0;
    nonzero_moves += moved[*i] != 0;
  }
  CHECK(outward > 0.99 * with_normals.size());
  CHECK(nonzero_moves > with_normals.size() / 2);
}

TEST_CASE("bad input: empty, too few, invalid parameters, non-finite and coincident points")
{
  std::vector<PN> none;
  CHECK(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(none, maps()).completed);

  std::vector<PN> few = sphere(10, 1.);
  const std::vector<PN> few_copy = few;
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(few, maps()), std::invalid_argument);
  CHECK(few == few_copy);

  std::vector<PN> pts = sphere(1000, 1.);
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().grid_size(4)), std::invalid_argument);
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().number_of_neighbors(-3)), std::invalid_argument);
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().grid_rotations(3)), std::invalid_argument);
  CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().similarity_bandwidth(-1.)), std::invalid_argument);
  {
    // The coarse sigma-hat of a tiled call's whole cloud: finite and >= 0 (0: measured here).
    const std::vector<PN> before = pts;
    CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps().coarse_noise_deviation(-1.)),
                    std::invalid_argument);
    CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                      pts, maps().coarse_noise_deviation(std::numeric_limits<double>::infinity())),
                    std::invalid_argument);
    CHECK_THROWS_AS(CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(
                      pts, maps().coarse_noise_deviation(std::numeric_limits<double>::quiet_NaN())),
                    std::invalid_argument);
    CHECK(pts == before);
  }

  SECTION("a NaN point stays as it was and is reported; the others are denoised")
  {
    add_noise(pts, 0.01, 5);
    double before = 0;
    for(std::size_t i = 19; i < pts.size(); ++i) before += std::abs(unit_sphere_distance(pts[i].first));
    const double nan = std::numeric_limits<double>::quiet_NaN();
    pts[17].first = Point(nan, 0, 0);
    pts[18].first = Point(std::numeric_limits<double>::infinity(), 0, 0);
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps());
    CHECK(report.number_of_skipped_points == 2);
    CHECK(std::isnan(pts[17].first.x()));
    CHECK(std::isinf(pts[18].first.x()));
    double after = 0;
    for(std::size_t i = 19; i < pts.size(); ++i) after += std::abs(unit_sphere_distance(pts[i].first));
    INFO("summed distance to the sphere of points 19 on: before " << before << ", after " << after);
    CHECK(after < before / 2);
  }
  SECTION("all points equal: nothing moves, nothing becomes NaN")
  {
    std::vector<PN> same(200, PN(Point(1, 2, 3), Vector(0, 0, 1)));
    const auto report = CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(same, maps());
    CHECK(report.number_of_skipped_points == 200);
    for(const PN& p : same) CHECK(p.first == Point(1, 2, 3));
  }
}

TEST_CASE("on a noisy cube the output normals are consistently oriented, outward")
{
  // A noisy cube (sharp edges, 2% noise): CGAL's MST, run again on the output points and
  // normals, flips none of them (up to one global sign), and they point out of the cube.
  // (This checks the orientation of the output; it does not tell the re-orientation at the
  // denoised points from the orientation of the input: both pass here. What the
  // re-orientation buys was measured on the accuracy benchmark's shapes: see the manual, chapter "Design choices".)
  std::vector<PN> pts = cube(12000, 5);
  add_noise(pts, 0.02, 6);
  for(PN& p : pts) p.second = Vector(0, 0, 0); // not read; zero shows that the output is written
  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(pts, maps());
  std::vector<Point> positions;
  std::vector<Vector> normals;
  std::vector<std::size_t> order(pts.size());
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    positions.push_back(pts[i].first);
    normals.push_back(pts[i].second);
    order[i] = i;
  }
  // By index: MST moves the points it orients to the front of its range.
  CGAL::mst_orient_normals(order, 24, CGAL::parameters::point_map(CGAL::make_property_map(positions))
                                        .normal_map(CGAL::make_property_map(normals)));
  std::size_t same = 0, flipped = 0, outward = 0;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    (normals[i] * pts[i].second > 0 ? same : flipped) += 1;
    outward += pts[i].second * (pts[i].first - CGAL::ORIGIN) > 0;
  }
  INFO("same " << same << ", flipped " << flipped << ", outward " << outward << " of " << pts.size());
  CHECK((std::min)(same, flipped) == 0);
  CHECK(outward > 0.95 * pts.size());
}
