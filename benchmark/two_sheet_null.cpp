// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The null distribution of the two-sheet test (internal/sheets.h): the ratio B/W of
// two_sheet_ratio() on neighborhoods of one noisy plane, and how often two sheets d sigma
// apart pass the test, by Monte Carlo.
//
//   two_sheet_null [TRIALS]
//
// A neighborhood is a point at the origin and m - 1 neighbors uniform in the unit disk, each
// with Gaussian noise of deviation sigma = 0.05 along z (the ratio does not depend on sigma nor
// on the radius); two sheets: each neighbor on the second, d sigma above, with probability w.
// Prints, for m = 25, 33, 49, 65, 97, the mean and the 0.99, 0.999 and 0.9999 quantiles of the
// ratio on one sheet (one_sheet_ratio_quantile() holds the 0.999 column), then the share of
// neighborhoods on two sheets that the test (same_sheet()) splits, and how many of those it
// splits exactly along the sheets; last, the 0.999 quantile of the ratio on the m - 1 nearest
// points in space of a point of a noisy plane, in bins of t = sigma / r (the table of
// one_sheet_ratio_quantile(m, t); `two_sheet_null 80000` made it, in about 5 minutes).
#include <CGAL/Nonlocal_denoising/internal/sheets.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <utility>
#include <vector>

namespace ndi = CGAL::Nonlocal_denoising::internal;

int main(int argc, char** argv)
{
  const int trials = argc > 1 ? std::atoi(argv[1]) : 20000;
  std::mt19937_64 rng(1);
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> uniform;
  const double sigma = 0.05;
  std::vector<ndi::Vec3> pos;
  std::vector<ndi::Index> nb;
  std::vector<char> upper, mine;
  auto neighborhood = [&](std::size_t m, double d, double w) {
    pos.assign(1, ndi::Vec3(0, 0, sigma * gauss(rng)));
    upper.assign(1, 0);
    nb.clear();
    for(std::size_t j = 1; j < m; ++j)
    {
      const double a = 2 * 3.14159265358979 * uniform(rng), r = std::sqrt(uniform(rng));
      const bool up = uniform(rng) < w;
      pos.emplace_back(r * std::cos(a), r * std::sin(a), sigma * (gauss(rng) + (up ? d : 0.)));
      upper.push_back(char(up));
      nb.push_back(ndi::Index(j));
    }
  };
  const ndi::Vec3 axis(0, 0, 1);
  std::printf("one sheet: the ratio B/W, %d trials per m\n  m     mean   q0.99  q0.999 q0.9999  one_sheet_ratio_quantile(m)\n", trials);
  for(std::size_t m : {25, 33, 49, 65, 97})
  {
    std::vector<double> ratio;
    for(int t = 0; t < trials; ++t)
    {
      neighborhood(m, 0, 0);
      ratio.push_back(ndi::two_sheet_ratio(pos[0], pos, nb.data(), nb.size(), axis, mine));
    }
    std::sort(ratio.begin(), ratio.end());
    double mean = 0;
    for(double x : ratio) mean += x / double(ratio.size());
    auto q = [&](double f) { return ratio[std::size_t(f * double(ratio.size() - 1))]; };
    std::printf("%3zu  %7.3f %7.3f %7.3f %7.3f  %7.3f\n", m, mean, q(0.99), q(0.999), q(0.9999), ndi::one_sheet_ratio_quantile(m));
  }
  std::printf("two sheets d sigma apart, a share w of the neighbors on the other: split by the test / split exactly\n"
              "  m    w    d=3          d=4          d=6          d=8\n");
  for(std::size_t m : {25, 49, 97})
    for(double w : {0.5, 0.2})
    {
      std::printf("%3zu  %.1f", m, w);
      for(double d : {3., 4., 6., 8.})
      {
        int split = 0, exact = 0, n = trials / 10;
        for(int t = 0; t < n; ++t)
        {
          neighborhood(m, d, w);
          std::vector<ndi::Index> row(nb);
          const std::size_t kept = ndi::same_sheet(pos[0], pos, row.data(), row.size(), axis);
          if(kept == row.size()) continue;
          ++split;
          bool ok = true;
          for(std::size_t j = 0; j < row.size(); ++j) ok = ok && (upper[row[j]] == 0) == (j < kept);
          exact += ok;
        }
        std::printf("  %5.3f/%5.3f", double(split) / n, double(exact) / n);
      }
      std::printf("\n");
    }
  // The neighborhoods the method tests: the m - 1 nearest in space of a point of a plane with
  // noise of deviation sigma, where the noise may be as thick as the neighborhood and clip the
  // heights. The 0.999 quantile of the ratio by t = sigma / r, r the distance of the farthest
  // of them (two_sheet_ratio()'s r; one_sheet_ratio_quantile(m, t) holds these).
  {
    const double edges[] = {0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8};
    const std::size_t bins = sizeof(edges) / sizeof(edges[0]) - 1;
    std::printf("one sheet, k nearest in space: the 0.999 quantile of B/W by t = sigma / r (bins of t)\n  m");
    for(std::size_t b = 0; b < bins; ++b) std::printf("  [%.1f,%.1f)", edges[b], edges[b + 1]);
    std::printf("\n");
    for(std::size_t m : {25, 33, 49, 65, 97})
    {
      std::vector<std::vector<double>> by_bin(bins);
      const std::size_t pool = 9 * m; // a disk of 3 neighborhood radii (R = 1 holds m points)
      std::vector<std::pair<double, std::size_t>> dist(pool);
      std::vector<ndi::Vec3> all(pool + 1);
      for(int level = 0; level <= 60; ++level)
      {
        const double s = 0.02 * level; // sigma over the clean neighborhood radius R = 1
        for(int t = 0; t < trials / 4; ++t)
        {
          all[0] = ndi::Vec3(0, 0, s * gauss(rng));
          for(std::size_t j = 1; j <= pool; ++j)
          {
            const double a = 2 * 3.14159265358979 * uniform(rng), r = 3 * std::sqrt(uniform(rng));
            all[j] = ndi::Vec3(r * std::cos(a), r * std::sin(a), s * gauss(rng));
            dist[j - 1] = std::make_pair((all[j] - all[0]).squaredNorm(), j);
          }
          std::partial_sort(dist.begin(), dist.begin() + (m - 1), dist.end());
          nb.clear();
          for(std::size_t j = 0; j + 1 < m; ++j) nb.push_back(ndi::Index(dist[j].second));
          const double r = std::sqrt(dist[m - 2].first);
          const double tt = s / r;
          std::size_t b = 0;
          while(b < bins && !(tt < edges[b + 1])) ++b;
          if(b == bins) continue;
          by_bin[b].push_back(ndi::two_sheet_ratio(all[0], all, nb.data(), nb.size(), axis, mine));
        }
      }
      std::printf("%3zu", m);
      for(std::size_t b = 0; b < bins; ++b)
      {
        std::vector<double>& v = by_bin[b];
        std::sort(v.begin(), v.end());
        if(v.size() < 2000) std::printf("     (%5zu)", v.size());
        else std::printf("  %6.3f/%zu", v[std::size_t(0.999 * double(v.size() - 1))], v.size() / 1000);
      }
      std::printf("\n");
    }
  }
  return 0;
}
