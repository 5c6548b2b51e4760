// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Inputs whose answer is known, for the tests.
#ifndef NLD_TEST_SHAPES_H
#define NLD_TEST_SHAPES_H

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/property_map.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace shapes {

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;
typedef K::Point_3 Point;
typedef K::Vector_3 Vector;
typedef std::pair<Point, Vector> PN;
typedef CGAL::First_of_pair_property_map<PN> Point_map;
typedef CGAL::Second_of_pair_property_map<PN> Normal_map;

/// Points and normals as arrays, the range being their indices: output property maps
/// keyed by index (`CGAL::make_property_map(std::vector<T>&)`) then apply.
struct Set
{
  std::vector<Point> points;
  std::vector<Vector> normals;
  std::vector<std::size_t> range;

  Set() = default;
  explicit Set(const std::vector<PN>& pn)
  {
    for(const PN& p : pn) add(p.first, p.second);
  }
  void add(const Point& p, const Vector& n)
  {
    range.push_back(points.size());
    points.push_back(p);
    normals.push_back(n);
  }
  std::size_t size() const { return points.size(); }
  auto point_map() { return CGAL::make_property_map(points); }
  auto normal_map() { return CGAL::make_property_map(normals); }
};

/// n points evenly spread on the sphere of radius r about the origin (Fibonacci), outward normals.
inline std::vector<PN> sphere(std::size_t n, double r)
{
  std::vector<PN> out;
  const double golden = M_PI * (3. - std::sqrt(5.));
  for(std::size_t i = 0; i < n; ++i)
  {
    const double z = 1 - 2 * (i + 0.5) / double(n), s = std::sqrt(1 - z * z), t = golden * double(i);
    const Vector u(s * std::cos(t), s * std::sin(t), z);
    out.push_back({CGAL::ORIGIN + r * u, u});
  }
  return out;
}

/// A regular m x m grid of spacing h on the plane z = 0, normals +z.
inline std::vector<PN> plane(std::size_t m, double h)
{
  std::vector<PN> out;
  for(std::size_t a = 0; a < m; ++a)
    for(std::size_t b = 0; b < m; ++b) out.push_back({Point(a * h, b * h, 0), Vector(0, 0, 1)});
  return out;
}

/// n points uniformly on the surface of the cube [-1,1]^3, exact outward normals.
inline std::vector<PN> cube(std::size_t n, unsigned seed)
{
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  std::vector<PN> out;
  for(std::size_t i = 0; i < n; ++i)
  {
    const int face = int(i % 6), axis = face / 2;
    const double side = face % 2 ? 1. : -1.;
    double c[3] = {u(rng), u(rng), u(rng)};
    c[axis] = side;
    double nrm[3] = {0, 0, 0};
    nrm[axis] = side;
    out.push_back({Point(c[0], c[1], c[2]), Vector(nrm[0], nrm[1], nrm[2])});
  }
  return out;
}

/// Distance to the surface of the cube [-1,1]^3.
inline double cube_distance(const Point& p)
{
  const double x = std::abs(p.x()), y = std::abs(p.y()), z = std::abs(p.z());
  const double m = (std::max)({x, y, z});
  if(m <= 1) return 1 - m; // inside: to the nearest face
  const double dx = (std::max)(x - 1, 0.), dy = (std::max)(y - 1, 0.), dz = (std::max)(z - 1, 0.);
  return std::sqrt(dx * dx + dy * dy + dz * dz);
}

/// Gaussian noise of standard deviation sigma on every coordinate.
inline void add_noise(std::vector<PN>& points, double sigma, unsigned seed)
{
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0, sigma);
  for(PN& p : points) p.first = p.first + Vector(g(rng), g(rng), g(rng));
}

} // namespace shapes

#endif
