// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Denoises a noisy sphere through the installed package; fails if it does not get closer.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/nonlocal_denoise_point_set.h>
#include <CGAL/version.h>

#include <cmath>
#include <iostream>
#include <random>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel K;

int main()
{
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0, 1);
  std::vector<K::Point_3> points;
  for(int i = 0; i < 3000; ++i)
  {
    K::Vector_3 v(g(rng), g(rng), g(rng));
    v = v / std::sqrt(v.squared_length());
    points.push_back(CGAL::ORIGIN + v * (1 + 0.01 * g(rng)));
  }
  auto error = [&] {
    double s = 0;
    for(const K::Point_3& p : points) s += std::abs(std::sqrt((p - CGAL::ORIGIN).squared_length()) - 1);
    return s / points.size();
  };
  const double before = error();
  CGAL::nonlocal_denoise_point_set<CGAL::Sequential_tag>(points);
  const double after = error();
  std::cout << "CGAL_VERSION_NR " << CGAL_VERSION_NR << ": mean distance to the sphere: " << before << " -> " << after << "\n";
  // Light noise: the iterations chosen by SURE (one brought it from 0.0080 to 0.0045 when the
  // light-noise rule chose one).
  return after < 0.7 * before ? 0 : 1;
}
