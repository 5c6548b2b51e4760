// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later

#ifndef CGAL_NONLOCAL_DENOISING_GEOMETRY_INTENSITY_GRIDS_H
#define CGAL_NONLOCAL_DENOISING_GEOMETRY_INTENSITY_GRIDS_H

#include <CGAL/Nonlocal_denoising/internal/grids.h>

#include <cmath>
#include <cstddef>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {

/**
   \ingroup PkgNonlocalDenoisingRef

   The M x M geometry-intensity grids of a point set, stored compactly (M² floats a point,
   in the order of the range). Node (a, b), 0 <= a, b < M, of the grid of point i lies at
   p_i + (a - (M-1)/2) s u_i + (b - (M-1)/2) s v_i, s the cell size and (u_i, v_i) the
   grid's in-plane axes. A node with no projected neighbor within one cell is empty.
   Built by `CGAL::compute_geometry_intensity_grids()`; compared by
   `CGAL::geometry_intensity_similarity()`.
*/
class Geometry_intensity_grids
{
public:
  /// grid size M
  int grid_size() const { return m_layout.M; }
  /// number of grids (points)
  std::size_t size() const { return m_valid.size(); }
  /// distance between nodes (input length unit)
  double cell_size() const { return m_cell; }
  /// false if no grid could be built at point i (non-finite data, degenerate neighborhood)
  /// \param i index of the point in the range, in [0, size())
  bool is_valid(std::size_t i) const { return m_valid[i] != 0; }
  /// whether node (a, b) of grid i received any neighbor
  /// \param i index of the point in the range, in [0, size())
  /// \param a, b the node, each in [0, grid_size())
  bool has_value(std::size_t i, int a, int b) const { const float v = node(i, a, b); return v == v; }
  /// interpolated intensity at node (a, b) of grid i, in input length units; NaN if the node is empty
  /// \param i index of the point in the range, in [0, size())
  /// \param a, b the node, each in [0, grid_size())
  double value(std::size_t i, int a, int b) const { return node(i, a, b); }

  /// \cond SKIP_IN_MANUAL
  Geometry_intensity_grids(const internal::Grid_layout& layout, double cell, std::vector<float>&& values,
                           std::vector<char>&& valid)
    : m_layout(layout), m_cell(cell), m_values(std::move(values)), m_valid(std::move(valid))
  {}
  const float* data(std::size_t i) const { return m_values.data() + i * std::size_t(m_layout.nodes()); }
  const internal::Grid_layout& layout() const { return m_layout; }
  /// \endcond

private:
  float node(std::size_t i, int a, int b) const { return data(i)[a * m_layout.M + b]; }
  internal::Grid_layout m_layout;
  double m_cell;
  std::vector<float> m_values;
  std::vector<char> m_valid;
};

} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
