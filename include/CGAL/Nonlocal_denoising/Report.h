// What a call of `CGAL::nonlocal_denoise_point_set()` did.

#ifndef CGAL_NONLOCAL_DENOISING_REPORT_H
#define CGAL_NONLOCAL_DENOISING_REPORT_H

#include <cstddef>
#include <vector>

namespace CGAL {
namespace Nonlocal_denoising {

/// \ingroup PkgNonlocalDenoisingRef
/// The outcome of `CGAL::nonlocal_denoise_point_set()`: what was done, with which
/// data-derived settings, and how long each stage took.
struct Report
{
  /// false if the callback interrupted the call; then no point, normal or output map was written.
  bool completed = false;
  /// points in the range.
  std::size_t number_of_points = 0;
  /// points left where they were: non-finite coordinates, or a neighborhood on which
  /// no normal, curvature or intensity could be fitted (coincident or collinear points).
  std::size_t number_of_skipped_points = 0;
  /// clusters found by the mean shift (Eq. 5-7).
  std::size_t number_of_clusters = 0;
  /// |E| of the paper: mean distance of a point to its nearest distinct neighbor.
  double average_spacing = 0;
  /// the grid cell used (input length units).
  double grid_cell_size = 0;
  /// h of Φ = exp(-S/h²) used in each iteration.
  std::vector<double> similarity_bandwidth;
  /// seconds: the neighbor graph (k-d tree and k-NN queries).
  double seconds_neighbors = 0;
  /// seconds: `jet_estimate_normals()` and `mst_orient_normals()`.
  double seconds_normals = 0;
  /// seconds: mean-shift clustering (T_MS of the paper).
  double seconds_mean_shift = 0;
  /// seconds of each iteration: curvature, intensity, grids, similarity, update (T_D of the paper).
  std::vector<double> seconds_per_iteration;
  /// seconds: final normals and curvatures at the denoised positions.
  double seconds_final_normals = 0;
};

} // namespace Nonlocal_denoising
} // namespace CGAL

#endif
