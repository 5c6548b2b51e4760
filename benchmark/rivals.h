// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The paper's two rivals, implemented here for the comparison (not part of the package):
// - bilateral denoising of Fleishman, Drori and Cohen-Or (SIGGRAPH 2003), for points:
//   p' = p + n Σ w_c(|q-p|) w_s(<n,q-p>) <n,q-p> / Σ w_c w_s over the k nearest neighbors,
//   σ_c = r/2 (r: the k-neighborhood radius), σ_s = standard deviation of the offsets, as
//   Fleishman et al. set σ_s; normals re-estimated by jet fitting before each iteration.
// - mean-shift denoising in the manner of Hu, Peng and Ji (The Visual Computer 2006): each
//   point moves along its normal to the mode, found by mean shift from 0, of the density of
//   its neighbors' offsets along the normal, with the spatial Gaussian w_c and a range
//   Gaussian of width σ_s (our reading of their 3D mean-shift procedure; no code was public).
#ifndef NLD_BENCHMARK_RIVALS_H
#define NLD_BENCHMARK_RIVALS_H

#include <CGAL/Orthogonal_k_neighbor_search.h>
#include <CGAL/Search_traits_3.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/property_map.h>

#include <cmath>
#include <vector>

namespace rivals {

template <typename K>
struct Neighborhoods
{
  std::vector<std::vector<typename K::Point_3>> rows;
  Neighborhoods(const std::vector<typename K::Point_3>& pts, unsigned k)
  {
    typedef CGAL::Search_traits_3<K> Traits;
    typedef CGAL::Orthogonal_k_neighbor_search<Traits> Search;
    typename Search::Tree tree(pts.begin(), pts.end());
    tree.build();
    rows.resize(pts.size());
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      Search s(tree, pts[i], k + 1);
      bool self_skipped = false;
      for(auto it = s.begin(); it != s.end(); ++it)
      {
        if(!self_skipped && it->first == pts[i]) { self_skipped = true; continue; }
        rows[i].push_back(it->first);
      }
    }
  }
};

/// One call: `iterations` passes of normals + filter. `mean_shift` selects Hu et al.'s rule.
template <typename K>
void denoise(std::vector<typename K::Point_3>& pts, std::vector<typename K::Vector_3>& normals, unsigned k,
             unsigned iterations, bool mean_shift)
{
  typedef typename K::Point_3 P;
  typedef typename K::Vector_3 V;
  for(unsigned it = 0; it < iterations; ++it)
  {
    std::vector<std::pair<P, V>> pn(pts.size());
    for(std::size_t i = 0; i < pts.size(); ++i) pn[i].first = pts[i];
    CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(
      pn, 24, CGAL::parameters::point_map(CGAL::First_of_pair_property_map<std::pair<P, V>>())
                .normal_map(CGAL::Second_of_pair_property_map<std::pair<P, V>>()));
    for(std::size_t i = 0; i < pts.size(); ++i) normals[i] = pn[i].second;
    Neighborhoods<K> nb(pts, k);
    std::vector<P> next(pts);
    for(std::size_t i = 0; i < pts.size(); ++i)
    {
      const V& n = normals[i];
      double r = 0, m = 0, m2 = 0;
      std::vector<double> h, d2;
      for(const P& q : nb.rows[i])
      {
        const V d = q - pts[i];
        h.push_back(d * n);
        d2.push_back(d.squared_length());
        r = std::max(r, std::sqrt(d2.back()));
        m += h.back();
        m2 += h.back() * h.back();
      }
      if(r == 0) continue;
      m /= h.size();
      const double var = std::max(1e-30 * r * r, m2 / h.size() - m * m);
      const double sc2 = r * r / 4;
      double offset = 0;
      if(!mean_shift)
      {
        double num = 0, den = 0;
        for(std::size_t j = 0; j < h.size(); ++j)
        {
          const double w = std::exp(-d2[j] / (2 * sc2) - h[j] * h[j] / (2 * var));
          num += w * h[j];
          den += w;
        }
        offset = num / den;
      }
      else
      {
        double y = 0;
        for(int step = 0; step < 100; ++step)
        {
          double num = 0, den = 0;
          for(std::size_t j = 0; j < h.size(); ++j)
          {
            const double w = std::exp(-d2[j] / (2 * sc2) - (y - h[j]) * (y - h[j]) / (2 * var));
            num += w * h[j];
            den += w;
          }
          const double ny = den > 0 ? num / den : y;
          const bool done = std::abs(ny - y) < 1e-6 * r;
          y = ny;
          if(done) break;
        }
        offset = y;
      }
      next[i] = pts[i] + offset * n;
    }
    pts.swap(next);
  }
}

} // namespace rivals

#endif
