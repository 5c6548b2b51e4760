// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// One test case per public stage function, on inputs whose answer is known.
#define CATCH_CONFIG_MAIN
#include <catch2/catch.hpp>

#include "shapes.h"

#include <CGAL/compute_geometry_intensity.h>
#include <CGAL/compute_geometry_intensity_grids.h>
#include <CGAL/covariance_local_frame.h>
#include <CGAL/geometry_intensity_similarity.h>
#include <CGAL/jet_estimate_mean_curvatures.h>
#include <CGAL/mean_shift_cluster_point_set.h>
#include <CGAL/Point_set_3.h>
#include <CGAL/Nonlocal_denoising/internal/sheets.h>
#include <CGAL/Nonlocal_denoising/internal/stopping_rule.h>

#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <stdexcept>
#include <string>

using namespace shapes;
namespace params = CGAL::Nonlocal_denoising::parameters;

static auto maps(Set& s) { return params::point_map(s.point_map()).normal_map(s.normal_map()); }

TEST_CASE("jet_estimate_mean_curvatures: plane H = 0, sphere |H| = 1/r with the normal's sign")
{
  Set pl(plane(30, 0.1));
  std::vector<double> H(pl.size(), 1.);
  REQUIRE(CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(pl.range, CGAL::make_property_map(H), maps(pl)) == 0);
  for(double h : H) CHECK(std::abs(h) < 1e-9);

  const double r = 2.;
  Set sp(sphere(4000, r));
  H.assign(sp.size(), 0.);
  REQUIRE(CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(H), maps(sp)) == 0);
  for(double h : H) CHECK(h == Approx(1 / r).epsilon(0.02));

  for(Vector& v : sp.normals) v = -v;
  CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(H), maps(sp));
  for(double h : H) CHECK(h == Approx(-1 / r).epsilon(0.02));
}

TEST_CASE("compute_geometry_intensity (Eq. 3): zero on a plane, the inward offset on a sphere")
{
  Set pl(plane(30, 0.1));
  std::vector<double> delta(pl.size(), 1.);
  REQUIRE(CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(pl.range, CGAL::make_property_map(delta), maps(pl)) == 0);
  for(double d : delta) CHECK(std::abs(d) < 1e-12);

  // A noise-free sphere: every neighbor lies below the tangent plane by about d²/(2r),
  // so δ < 0 and of the order of (spacing)²/r; flipping the normals flips δ.
  const double r = 1.;
  Set sp(sphere(3000, r));
  delta.assign(sp.size(), 0.);
  CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(delta), maps(sp));
  const double spacing = std::sqrt(4 * M_PI / 3000);
  for(double d : delta)
  {
    CHECK(d < 0);
    CHECK(-d < 8 * spacing * spacing / r);
  }
  std::vector<double> flipped(sp.size());
  for(Vector& v : sp.normals) v = -v;
  CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(flipped), maps(sp));
  for(std::size_t i = 0; i < sp.size(); ++i) CHECK(flipped[i] == Approx(-delta[i]).epsilon(1e-9));

  // A point raised above a plane: its intensity brings it back down.
  pl.points[15 * 30 + 15] = Point(1.5, 1.5, 0.05);
  CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(pl.range, CGAL::make_property_map(delta), maps(pl));
  CHECK(delta[15 * 30 + 15] < -0.02);
}

TEST_CASE("covariance_local_frame: axes of an elongated planar patch, surface variation (Eq. 4)")
{
  std::vector<Point> pts;
  for(int a = -10; a <= 10; ++a)
    for(int b = -3; b <= 3; ++b) pts.push_back(Point(a * 0.1, b * 0.1, 0));
  const auto f = CGAL::covariance_local_frame(pts, Vector(0, 0, 1));
  REQUIRE(f.valid);
  CHECK(std::abs(f.v2.x()) == Approx(1).epsilon(1e-9));
  CHECK(f.v0.z() == Approx(1).epsilon(1e-9));
  CHECK(CGAL::cross_product(f.v2, f.v1) * f.v0 == Approx(1).epsilon(1e-9)); // right-handed
  CHECK(f.lambda2 > f.lambda1);
  CHECK(f.surface_variation() == Approx(0).margin(1e-12));
  const auto g = CGAL::covariance_local_frame(pts, Vector(0, 0, -1));
  CHECK(g.v0.z() == Approx(-1).epsilon(1e-9));

  std::vector<Point> line;
  for(int a = 0; a < 10; ++a) line.push_back(Point(a, 2 * a, 3 * a));
  CHECK_FALSE(CGAL::covariance_local_frame(line).valid);

  // The cap z > 0.8 of the evenly sampled unit sphere: z is uniform on [0.8, 1], so
  // Var z = 0.2² / 12 = 0.00333 and Var x = Var y = (1 - E z²) / 2 = 0.0933 (E z² = 0.8133):
  // σ = 0.00333 / 0.19 = 0.0175.
  std::vector<Point> cap;
  for(const PN& p : sphere(2000, 1.))
    if(p.first.z() > 0.8) cap.push_back(p.first);
  const auto c = CGAL::covariance_local_frame(cap, Vector(0, 0, 1));
  CHECK(c.surface_variation() == Approx(0.0175).epsilon(0.03));
  CHECK(c.v0.z() == Approx(1).epsilon(1e-4));
}

TEST_CASE("grids and similarity (Eq. 2): identical, symmetric, a linear field, distinct shapes")
{
  // On a plane with the intensity field δ = 0.01 x, the nodes hold the field at their
  // positions (Gaussian interpolation is exact on a linear field up to the asymmetry of a
  // node's neighborhood, bounded by a cell's worth of field): opposite nodes average to the
  // center's value, and the grid's gradient is the field's, 0.01 per unit length, whatever
  // the in-plane turn of the frame.
  const double h = 0.05;
  Set pl(plane(40, h));
  std::vector<double> delta;
  for(const Point& p : pl.points) delta.push_back(0.01 * p.x());
  const auto grids = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(
    pl.range, CGAL::make_property_map(delta), maps(pl).grid_size(5));
  REQUIRE(grids.size() == pl.size());
  REQUIRE(grids.grid_size() == 5);
  const std::size_t mid = 20 * 40 + 20;
  REQUIRE(grids.is_valid(mid));
  int filled = 0;
  for(int a = 0; a < 5; ++a)
    for(int b = 0; b < 5; ++b)
      if(grids.has_value(mid, a, b))
      {
        ++filled;
        CHECK(std::abs(grids.value(mid, a, b)) < 0.01 * (1.5 + 2 * grids.cell_size()) + 1e-9);
      }
  CHECK(filled == 25);
  // The center node interpolates the field at the point itself.
  CHECK(grids.value(mid, 2, 2) == Approx(delta[mid]).margin(0.01 * grids.cell_size()));
  for(int a = 0; a < 5; ++a)
    for(int b = 0; b < 5; ++b)
      CHECK(grids.value(mid, a, b) + grids.value(mid, 4 - a, 4 - b)
            == Approx(2 * delta[mid]).margin(0.01 * grids.cell_size()));
  const double ga = (grids.value(mid, 4, 2) - grids.value(mid, 0, 2)) / (4 * grids.cell_size());
  const double gb = (grids.value(mid, 2, 4) - grids.value(mid, 2, 0)) / (4 * grids.cell_size());
  CHECK(std::sqrt(ga * ga + gb * gb) == Approx(0.01).epsilon(0.1));

  for(std::size_t i = 0; i < pl.size(); i += 97)
  {
    CHECK(CGAL::geometry_intensity_similarity(grids, i, i) == 0);
    for(std::size_t j = 0; j < pl.size(); j += 131)
    {
      const double s = CGAL::geometry_intensity_similarity(grids, i, j);
      CHECK(s >= 0);
      CHECK(s == CGAL::geometry_intensity_similarity(grids, j, i));
    }
  }

  // A constant field: all interior grids are identical.
  std::vector<double> flat(pl.size(), 0.003);
  const auto g2 = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(pl.range, CGAL::make_property_map(flat), maps(pl));
  CHECK(CGAL::geometry_intensity_similarity(g2, mid, mid + 1) == Approx(0).margin(1e-12));

  // Sphere cap versus saddle-free plane: intensities of different shapes differ.
  Set sp(sphere(3000, 1.));
  std::vector<double> ds(sp.size());
  CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(ds), maps(sp));
  Set both = sp;
  std::vector<double> dboth = ds;
  for(std::size_t i = 0; i < pl.size(); ++i)
  {
    both.add(pl.points[i] + Vector(5, 5, 5), pl.normals[i]);
    dboth.push_back(0.);
  }
  const auto g3 = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(both.range, CGAL::make_property_map(dboth), maps(both));
  const double same = CGAL::geometry_intensity_similarity(g3, 0 + 1500, 1501);
  const double different = CGAL::geometry_intensity_similarity(g3, 1500, sp.size() + mid);
  CHECK(different > 10 * same);
}

TEST_CASE("Stopping_rule (discrepancy principle): a filter that halves the noise each iteration stops at the derived count")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  // A plane with Gaussian noise of σ along its normal, and a filter that halves every point's
  // offset each iteration: after t iterations the points have moved by m (1 - 2^-t) on average,
  // m the sample's mean |z| (0.798 σ for a Gaussian). The target 0.75 σ is first reached at the
  // t where m (1 - 2^-t) >= 0.75 σ: 4 or 5 (0.798 σ x 15/16 = 0.748 σ sits at the boundary);
  // the plateau 0.02 σ cannot stop it before (the increments m 2^-t are >= 0.025 σ up to t = 5).
  // Scale-free: the same count at σ = 1e-6, 1 and 1e6.
  for(double sigma : {1e-6, 1., 1e6})
  {
    std::mt19937 rng(3);
    std::normal_distribution<double> noise(0., sigma);
    ndi::Cloud cloud;
    cloud.resize(4096);
    std::vector<ndi::Index> all;
    double mean_abs_z = 0;
    for(std::size_t i = 0; i < cloud.size(); ++i)
    {
      cloud.pos[i] = ndi::Vec3(double(i % 64), double(i / 64), noise(rng));
      cloud.processed[i] = 1;
      mean_abs_z += std::abs(cloud.pos[i].z()) / double(cloud.size());
      all.push_back(ndi::Index(i));
    }
    const ndi::Watched_points watched(cloud, all);
    ndi::Stopping_rule rule(0.75, 0.02, sigma);
    unsigned int t = 0, expected = 0;
    for(unsigned int u = 1; u <= 20 && expected == 0; ++u)
      if(mean_abs_z * (1 - std::pow(0.5, u)) >= 0.75 * sigma) expected = u;
    bool stopped = false;
    while(!stopped && t < 20)
    {
      for(std::size_t i = 0; i < cloud.size(); ++i) cloud.pos[i].z() *= 0.5;
      ++t;
      std::size_t count = 0;
      const double moved = watched.mean_move(cloud, count);
      CHECK(count == cloud.size());
      CHECK(moved == Approx(mean_abs_z * (1 - std::pow(0.5, t))).epsilon(1e-12));
      stopped = rule.stop_after(moved, count);
    }
    INFO("sigma " << sigma << ", mean |z| " << mean_abs_z / sigma << " sigma");
    CHECK((expected == 4 || expected == 5));
    CHECK(t == expected);
  }

  // The plateau: moves that stall below the target stop at the first increment under 0.02 σ,
  // never at the first iteration, whatever its move.
  ndi::Stopping_rule stall(0.75, 0.02, 2.);
  CHECK_FALSE(stall.stop_after(0., 10)); // first: no increment to judge
  CHECK_FALSE(stall.stop_after(0.5, 10));
  CHECK_FALSE(stall.stop_after(0.8, 10));  // +0.3 = 0.15 σ
  CHECK(stall.stop_after(0.83, 10));       // +0.03 = 0.015 σ < 0.02 σ
  // The target itself, and no point left to watch.
  ndi::Stopping_rule target(0.75, 0.02, 2.);
  CHECK(target.stop_after(1.5, 10)); // 0.75 σ at once
  ndi::Stopping_rule none(0.75, 0.02, 2.);
  CHECK(none.stop_after(0.1, 0));
  // Watched points no longer processed are left out of the mean.
  ndi::Cloud three;
  three.resize(3);
  for(std::size_t i = 0; i < 3; ++i) three.processed[i] = 1;
  const ndi::Watched_points w3(three, {0, 1, 2});
  three.pos[0] = ndi::Vec3(3, 4, 0);
  three.pos[1] = ndi::Vec3(0, 0, 1);
  three.processed[2] = 0;
  std::size_t count = 0;
  CHECK(w3.mean_move(three, count) == Approx(3.));
  CHECK(count == 2);
}

TEST_CASE("same_sheet: across a part thinner than the neighborhood, the neighbors on the point's own sheet; on one sheet, all")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  // Two parallel sheets t apart, noise σ = t / 8, 2,500 points each in the unit square: the 48
  // nearest neighbors of a point (radius about 0.055) reach across (t = 0.04). The split must
  // keep the point's own sheet and drop the other; on one sheet, flat or curved, it must keep
  // all but about one neighborhood in a thousand (the test's false-alarm rate).
  const double t = 0.04, sigma = t / 8;
  std::function<bool(const ndi::Vec3&)> interior = [](const ndi::Vec3& p) {
    return p.x() > 0.1 && p.x() < 0.9 && p.y() > 0.1 && p.y() < 0.9;
  };
  auto split_rows = [&](const std::vector<ndi::Vec3>& pos, const std::vector<int>& sheet, const std::vector<ndi::Vec3>& axis,
                        std::size_t queries, std::size_t& split, std::size_t& wrong_kept, std::size_t& right_dropped,
                        std::size_t& other, std::size_t& own) {
    split = wrong_kept = right_dropped = other = own = 0;
    for(std::size_t q = 0, i = 0; q < queries && i < pos.size(); ++i)
    {
      if(!interior(pos[i])) continue;
      ++q;
      std::vector<ndi::Index> row;
      for(std::size_t j = 0; j < pos.size(); ++j)
        if(j != i) row.push_back(ndi::Index(j));
      std::partial_sort(row.begin(), row.begin() + 48, row.end(), [&](ndi::Index a, ndi::Index b) {
        return (pos[a] - pos[i]).squaredNorm() < (pos[b] - pos[i]).squaredNorm();
      });
      row.resize(48);
      const std::size_t kept = ndi::same_sheet(pos[i], pos, row.data(), row.size(), axis[i]);
      if(kept == row.size()) continue;
      ++split; // the sheets among the split rows
      for(std::size_t j = 0; j < row.size(); ++j)
      {
        const bool same = sheet[row[j]] == sheet[i];
        (same ? own : other) += 1;
        if(!same && j < kept) ++wrong_kept;
        if(same && j >= kept) ++right_dropped;
      }
    }
  };
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0., 1.);
  std::normal_distribution<double> noise(0., sigma);
  std::vector<ndi::Vec3> pos, axis;
  std::vector<int> sheet;
  for(int s = 0; s < 2; ++s)
    for(int k = 0; k < 2500; ++k)
    {
      pos.emplace_back(u(rng), u(rng), s * t + noise(rng));
      axis.emplace_back(0, 0, 1);
      sheet.push_back(s);
    }
  std::size_t split, wrong_kept, right_dropped, other, own;
  split_rows(pos, sheet, axis, 400, split, wrong_kept, right_dropped, other, own);
  INFO("two sheets: " << split << " of 400 split; there, other sheet kept " << wrong_kept << " of " << other
                      << ", own sheet dropped " << right_dropped << " of " << own);
  CHECK(split >= 320); // most rows that reach across are split
  CHECK(double(other) >= 0.3 * double(other + own)); // (they do reach across)
  CHECK(double(wrong_kept) <= 0.05 * double(other));
  CHECK(double(right_dropped) <= 0.05 * double(own));

  // One sheet (the points of both on one plane), then a noisy sphere of radius 0.5.
  for(ndi::Vec3& p : pos) p.z() = noise(rng);
  std::fill(sheet.begin(), sheet.end(), 0);
  split_rows(pos, sheet, axis, 2000, split, wrong_kept, right_dropped, other, own);
  CHECK(split <= 20);
  pos.clear();
  axis.clear();
  const std::vector<PN> sp = sphere(5000, 0.5);
  interior = [](const ndi::Vec3&) { return true; };
  for(const PN& p : sp)
  {
    const ndi::Vec3 n(p.second.x(), p.second.y(), p.second.z());
    pos.push_back(ndi::Vec3(p.first.x(), p.first.y(), p.first.z()) + noise(rng) * n);
    axis.push_back(n);
  }
  split_rows(pos, sheet, axis, 2000, split, wrong_kept, right_dropped, other, own);
  CHECK(split <= 20);

  // A crease (a right angle along x = 0.5): one sheet, which a quadratic jet fits poorly.
  pos.clear();
  axis.clear();
  for(int k = 0; k < 5000; ++k)
  {
    const double x = u(rng), y = u(rng);
    pos.emplace_back(x, y, std::abs(x - 0.5) + noise(rng));
    axis.emplace_back(0, 0, 1);
  }
  interior = [](const ndi::Vec3& p) { return std::abs(p.x() - 0.5) < 0.03; };
  split_rows(pos, sheet, axis, 300, split, wrong_kept, right_dropped, other, own);
  CHECK(split <= 3);
}

TEST_CASE("on_two_sheets: a plane whose noise is as thick as its neighborhoods splits at the test's level once sigma is known")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  // A point of a plane and its 96 nearest in space, the noise 0.6 of the radius that holds
  // them without noise: the ball clips the heights, whose split is then likelier than a
  // Gaussian's. Known sigma, the test must keep its level (one in a thousand: a binomial
  // count within its 0.999 quantile); not known, it splits more often.
  const std::size_t m = 97, pool = 9 * m, trials = 20000;
  const double sigma = 0.6; // the m points' radius is 1 (pool points in a disk of radius 3)
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0., 1.);
  std::normal_distribution<double> noise(0., sigma);
  std::vector<ndi::Vec3> pos(pool + 1);
  std::vector<ndi::Index> row(pool);
  std::vector<char> mine;
  std::size_t split_known = 0, split_unknown = 0;
  for(std::size_t t = 0; t < trials; ++t)
  {
    pos[0] = ndi::Vec3(0, 0, noise(rng));
    for(std::size_t j = 1; j <= pool; ++j)
    {
      const double a = 2 * 3.14159265358979 * u(rng), r = 3 * std::sqrt(u(rng));
      pos[j] = ndi::Vec3(r * std::cos(a), r * std::sin(a), noise(rng));
      row[j - 1] = ndi::Index(j);
    }
    std::partial_sort(row.begin(), row.begin() + (m - 1), row.end(), [&](ndi::Index a, ndi::Index b) {
      return (pos[a] - pos[0]).squaredNorm() < (pos[b] - pos[0]).squaredNorm();
    });
    split_known += ndi::on_two_sheets(pos[0], pos, row.data(), m - 1, ndi::Vec3(0, 0, 1), mine, sigma);
    split_unknown += ndi::on_two_sheets(pos[0], pos, row.data(), m - 1, ndi::Vec3(0, 0, 1), mine);
  }
  const double n = double(trials), p = 0.001;
  const double bound = n * p + 3.09 * std::sqrt(n * p * (1 - p));
  INFO(split_known << " of " << trials << " split with sigma known, " << split_unknown << " not known; bound " << bound);
  CHECK(double(split_known) <= bound);
  CHECK(double(split_unknown) > bound);
}

TEST_CASE("paper_faithful grids: N_R of radius M|E|, empty nodes 0 and compared (Eq. 2 unmasked)")
{
  // A constant field on a square: inside, every grid holds it at every node, in both settings.
  // At a corner, a quarter of the grid's nodes lie outside the square. The default leaves them
  // empty and compares only the nodes both grids hold (so the corner is like the middle); the
  // paper's grid holds 0 there (no point of N_R near them) and Eq. 2 sums over every node.
  const double h = 0.05;
  Set pl(plane(40, h));
  std::vector<double> flat(pl.size(), 0.003);
  const std::size_t corner = 0, mid = 20 * 40 + 20;
  const auto ours = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(pl.range, CGAL::make_property_map(flat), maps(pl));
  const auto paper = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(
    pl.range, CGAL::make_property_map(flat), maps(pl).paper_faithful(true));
  // The paper's grid fills N_R, radius M|E| (|E| = h on this square): cell 2 M |E| / (M + 1).
  CHECK(paper.cell_size() == Approx(2. * 9 * h / 10));
  int empty_ours = 0, empty_mid = 0, zero_paper = 0;
  for(int a = 0; a < 9; ++a)
    for(int b = 0; b < 9; ++b)
    {
      // (the default grid's corner nodes reach past the neighborhood it spans: empty inside too)
      if(ours.has_value(mid, a, b)) CHECK(ours.value(mid, a, b) == Approx(0.003));
      empty_mid += !ours.has_value(mid, a, b);
      CHECK(paper.value(mid, a, b) == Approx(0.003));
      REQUIRE(paper.has_value(corner, a, b));
      empty_ours += !ours.has_value(corner, a, b);
      zero_paper += paper.value(corner, a, b) == 0;
      if(ours.has_value(corner, a, b)) CHECK(ours.value(corner, a, b) == Approx(0.003));
    }
  INFO("corner nodes: " << empty_ours << " empty by default (" << empty_mid << " in the middle), " << zero_paper << " at 0 in the paper's grid");
  CHECK(empty_ours >= empty_mid + 9);
  CHECK(zero_paper >= 9);
  CHECK(CGAL::geometry_intensity_similarity(ours, corner, mid) == Approx(0).margin(1e-12));
  CHECK(CGAL::geometry_intensity_similarity(paper, corner, mid) > 0);
  CHECK(CGAL::geometry_intensity_similarity(paper, mid, mid + 1) == Approx(0).margin(1e-12));
}

TEST_CASE("grid nodes: the Gaussian interpolation of the node's neighborhood, each node evaluated on its own")
{
  // build_grid() finds each projection's nodes once; here every node is evaluated directly
  // from the definition: N(g_m) = the projections within one cell of g_m, r the radius of the
  // circle about g_m that holds them, w = exp(-d^2 / (2 (r/2)^2)), the node the w-weighted mean
  // of the values (NaN where N(g_m) is empty). Random points and values, several M.
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for(int M : {3, 5, 9})
  {
    const ndi::Grid_layout L(M, (M - 1) / 4., 2);
    const int N = L.nodes();
    const double c = (M - 1) / 2., cell = 0.3;
    std::vector<ndi::Vec3> pos(200);
    std::vector<double> value(pos.size());
    for(std::size_t i = 0; i < pos.size(); ++i)
    {
      pos[i] = ndi::Vec3(u(rng), u(rng), 0.1 * u(rng)) * (c + 1) * cell;
      value[i] = u(rng);
    }
    pos[0] = ndi::Vec3::Zero(); // the grid's point, at the origin of the frame
    std::vector<ndi::Index> nb;
    for(std::size_t i = 1; i < pos.size(); ++i) nb.push_back(ndi::Index(i));
    const ndi::Vec3 axis_u(1, 0, 0), axis_v(0, 1, 0);
    std::vector<float> grid(N);
    ndi::Grid_scratch scratch;
    ndi::build_grid(pos[0], axis_u, axis_v, 0, nb.data(), nb.size(), pos, [&](std::size_t q) { return value[q]; }, cell, L,
                    grid.data(), scratch);
    int filled = 0;
    for(int m = 0; m < N; ++m)
    {
      const double gx = m / M - c, gy = m % M - c; // the node, in cells
      double r2 = 0;
      for(const ndi::Vec3& p : pos)
      {
        const double d2 = (p.x() / cell - gx) * (p.x() / cell - gx) + (p.y() / cell - gy) * (p.y() / cell - gy);
        if(d2 <= 1) r2 = (std::max)(r2, d2);
      }
      double num = 0, den = 0;
      for(std::size_t i = 0; i < pos.size(); ++i)
      {
        const double d2 = (pos[i].x() / cell - gx) * (pos[i].x() / cell - gx) + (pos[i].y() / cell - gy) * (pos[i].y() / cell - gy);
        if(d2 > 1) continue;
        const double w = r2 > 0 ? std::exp(-d2 / (2 * (r2 / 4))) : 1.;
        num += w * value[i];
        den += w;
      }
      INFO("M " << M << " node " << m);
      if(den == 0) CHECK(std::isnan(grid[m]));
      else
      {
        ++filled;
        CHECK(grid[m] == Approx(num / den).margin(1e-6));
      }
    }
    CHECK(filled > N / 2);
  }
}

TEST_CASE("grid similarity: symmetric to the last bit; the SSE2 sums are the scalar sums, bit for bit")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.f, 1.f);
  std::bernoulli_distribution empty(0.3);
  for(int M : {3, 5, 7, 9, 11})
  {
    const ndi::Grid_layout L(M, (M - 1) / 4., 2);
    const int N = L.nodes();
    const float* w = L.node_weight.data();
    std::vector<float> a(N), b(N);
    for(int trial = 0; trial < 200; ++trial)
    {
      for(int m = 0; m < N; ++m)
      {
        a[m] = empty(rng) ? std::numeric_limits<float>::quiet_NaN() : u(rng);
        b[m] = empty(rng) ? std::numeric_limits<float>::quiet_NaN() : u(rng);
      }
      float s1, w1, s2, w2;
      ndi::half_turn_sums(a.data(), b.data(), w, N, s1, w1);
      ndi::half_turn_sums(b.data(), a.data(), w, N, s2, w2);
      REQUIRE(s1 == s2);
      REQUIRE(w1 == w2);
      REQUIRE(ndi::grid_similarity(a.data(), b.data(), L) == ndi::grid_similarity(b.data(), a.data(), L));
#if defined(__SSE2__)
      ndi::half_turn_sums_sse2(a.data(), b.data(), w, N, s2, w2);
      REQUIRE(s1 == s2);
      REQUIRE(w1 == w2);
      ndi::masked_sums(a.data(), b.data(), w, N, [](int m) { return m; }, s1, w1);
      ndi::identity_sums_sse2(a.data(), b.data(), w, N, s2, w2);
      REQUIRE(s1 == s2);
      REQUIRE(w1 == w2);
#endif
    }
  }
}

TEST_CASE("compact grids: 16 bits a node within 1.5e-5 of the grid's largest value, empty nodes kept, S_ij == S_ji")
{
  namespace ndi = CGAL::Nonlocal_denoising::internal;
  std::mt19937 rng(7);
  std::bernoulli_distribution empty(0.3);
  for(int M : {3, 5, 9, 11})
  {
    const ndi::Grid_layout L(M, (M - 1) / 4., 2);
    const int N = L.nodes();
    for(float magnitude : {1e-30f, 1e-3f, 1.f, 1e30f})
    {
      std::uniform_real_distribution<float> u(-magnitude, magnitude);
      ndi::Compact_grids grids;
      grids.assign(3, N);
      std::vector<std::vector<float>> g(3, std::vector<float>(N));
      for(int i = 0; i < 3; ++i)
      {
        for(int m = 0; m < N; ++m) g[i][m] = empty(rng) ? std::numeric_limits<float>::quiet_NaN() : u(rng);
        if(i == 2) std::fill(g[i].begin(), g[i].end(), std::numeric_limits<float>::quiet_NaN()); // all empty
        grids.store(std::size_t(i), g[i].data());
      }
      std::vector<float> out(N);
      for(int i = 0; i < 3; ++i)
      {
        grids.load(std::size_t(i), out.data());
        float largest = 0;
        for(float x : g[i])
          if(x == x) largest = (std::max)(largest, std::abs(x));
        for(int m = 0; m < N; ++m)
        {
          REQUIRE((out[m] == out[m]) == (g[i][m] == g[i][m]));
          if(g[i][m] == g[i][m]) REQUIRE(std::abs(out[m] - g[i][m]) <= 1.6e-5f * largest);
        }
      }
      std::vector<float> g0(N), g1(N);
      grids.load(0, g0.data());
      grids.load(1, g1.data());
      const double s01 = ndi::pair_similarity(grids, g0.data(), 0, 1, L);
      REQUIRE(s01 == ndi::pair_similarity(grids, g1.data(), 1, 0, L));
      REQUIRE(s01 == ndi::grid_similarity(g0.data(), g1.data(), L));
    }
  }
}

TEST_CASE("mean_shift_cluster_point_set (Eq. 5-7): two patches with different normals never share a cluster")
{
  Set pts(plane(25, 0.04)); // z = 0, normal +z
  const std::size_t first = pts.size();
  for(const PN& p : plane(25, 0.04)) // x = 3, normal +x
    pts.add(Point(3, p.first.x(), p.first.y()), Vector(1, 0, 0));
  std::vector<std::size_t> cluster(pts.size(), 7);
  const std::size_t nc =
    CGAL::mean_shift_cluster_point_set<CGAL::Sequential_tag>(pts.range, CGAL::make_property_map(cluster), maps(pts));
  REQUIRE(nc >= 2);
  REQUIRE(nc < pts.size() / 4);
  std::set<std::size_t> a, b;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    REQUIRE(cluster[i] < nc);
    (i < first ? a : b).insert(cluster[i]);
  }
  for(std::size_t c : a) CHECK(b.count(c) == 0);

  // Deterministic and independent of the concurrency tag.
  std::vector<std::size_t> again(pts.size());
  CGAL::mean_shift_cluster_point_set<CGAL::Parallel_if_available_tag>(pts.range, CGAL::make_property_map(again), maps(pts));
  CHECK(again == cluster);
}

TEST_CASE("mean_shift_cluster_point_set: two patches meeting at a sharp edge are told apart by their normals")
{
  // An L: z = 0 (normal +z) and x = 0 (normal +x), sharing the edge x = z = 0, spacing 0.04.
  // Away from the edge the positions alone would let the modes drift across it; the normal
  // part of x_i keeps each patch's points in clusters of their own.
  const double h = 0.04;
  Set pts;
  for(const PN& p : plane(25, h)) pts.add(p.first, Vector(0, 0, 1));
  const std::size_t first = pts.size();
  for(const PN& p : plane(25, h))
    if(p.first.x() > 0) pts.add(Point(0, p.first.y(), p.first.x()), Vector(1, 0, 0));
  std::vector<std::size_t> cluster(pts.size(), 7);
  const std::size_t nc =
    CGAL::mean_shift_cluster_point_set<CGAL::Sequential_tag>(pts.range, CGAL::make_property_map(cluster), maps(pts));
  REQUIRE(nc >= 2);
  // The clusters of the points more than 4 spacings from the edge, per patch: disjoint.
  std::set<std::size_t> a, b;
  for(std::size_t i = 0; i < pts.size(); ++i)
  {
    REQUIRE(cluster[i] < nc);
    const Point& p = pts.points[i];
    if((std::max)(p.x(), p.z()) > 4 * h + 1e-9) (i < first ? a : b).insert(cluster[i]);
  }
  REQUIRE(!a.empty());
  REQUIRE(!b.empty());
  std::size_t shared = 0;
  for(std::size_t c : a) shared += b.count(c);
  CHECK(shared == 0);
}

// The first words of the message of the std::invalid_argument that `call` throws.
template <typename Call>
static std::string thrown_by(Call call)
{
  try
  {
    call();
  }
  catch(const std::invalid_argument& e)
  {
    const std::string what = e.what();
    return what.substr(0, what.find(':'));
  }
  return "(nothing thrown)";
}

TEST_CASE("an out-of-range parameter of a stage function is reported by that function's name")
{
  Set sp(sphere(500, 1.));
  std::vector<double> values(sp.size());
  std::vector<std::size_t> ids(sp.size());
  auto out = CGAL::make_property_map(values);
  CHECK(thrown_by([&] {
          CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(sp.range, out, maps(sp).number_of_neighbors(3));
        }) == "jet_estimate_mean_curvatures");
  CHECK(thrown_by([&] {
          CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(sp.range, out, maps(sp).grid_cell_size(-1.));
        }) == "compute_geometry_intensity");
  CHECK(thrown_by([&] {
          CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(sp.range, out, maps(sp).grid_size(4));
        }) == "compute_geometry_intensity_grids");
  CHECK(thrown_by([&] {
          CGAL::mean_shift_cluster_point_set<CGAL::Sequential_tag>(sp.range, CGAL::make_property_map(ids),
                                                                   maps(sp).mean_shift_max_iterations(0));
        }) == "mean_shift_cluster_point_set");
  // Too few points, checked after the parameters: the stage's name too.
  Set few(sphere(10, 1.));
  CHECK(thrown_by([&] {
          CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(few.range, out, maps(few));
        }) == "jet_estimate_mean_curvatures");
  // Nothing was written.
  for(double v : values) CHECK(v == 0.);
  for(std::size_t c : ids) CHECK(c == 0);
}

TEST_CASE("the stages on a CGAL::Point_set_3: its own maps by default, the outputs as its properties")
{
  typedef CGAL::Point_set_3<Point> Point_set;
  Point_set set(true); // with a normal map
  const double r = 2.;
  for(const PN& p : sphere(3000, r)) set.insert(p.first, p.second);
  auto H = set.add_property_map<double>("mean_curvature", -1.).first;
  auto delta = set.add_property_map<double>("intensity", 1.).first;
  auto cluster = set.add_property_map<std::size_t>("cluster", 12345).first;
  // No point_map nor normal_map: CGAL's defaults for a Point_set_3, its point and normal maps.
  REQUIRE(CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(set, H) == 0);
  REQUIRE(CGAL::compute_geometry_intensity<CGAL::Sequential_tag>(set, delta, params::mean_curvature_map(H)) == 0);
  const std::size_t nc = CGAL::mean_shift_cluster_point_set<CGAL::Sequential_tag>(set, cluster);
  const auto grids = CGAL::compute_geometry_intensity_grids<CGAL::Sequential_tag>(set, delta);
  REQUIRE(grids.size() == set.size());
  REQUIRE(nc >= 1);
  for(auto i : set)
  {
    CHECK(H[i] == Approx(1 / r).epsilon(0.02));
    CHECK(delta[i] < 0);
    CHECK(cluster[i] < nc);
  }
  // The same as through explicit maps.
  std::vector<double> H2(set.size());
  CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(set, CGAL::make_property_map(H2),
                                                           params::point_map(set.point_map()).normal_map(set.normal_map()));
  std::size_t j = 0;
  for(auto i : set) CHECK(H[i] == H2[j++]);

  // A Point_set_3 without a normal map: the stage says it needs normals, and adds none.
  Point_set bare;
  for(const PN& p : sphere(100, 1.)) bare.insert(p.first);
  auto bare_H = bare.add_property_map<double>("mean_curvature", 0.).first;
  CHECK(thrown_by([&] { CGAL::jet_estimate_mean_curvatures<CGAL::Sequential_tag>(bare, bare_H); }) ==
        "jet_estimate_mean_curvatures");
  CHECK_FALSE(bare.has_normal_map());
}
