// Tutorial 3: the local frame by covariance analysis (Eq. 4), the M x M geometry-intensity
// grids, and the similarity of two grids (Eq. 2).
//   ./tutorial_3_grids_and_similarity [points.xyz]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/compute_geometry_intensity.h>
#include <CGAL/compute_geometry_intensity_grids.h>
#include <CGAL/covariance_local_frame.h>
#include <CGAL/geometry_intensity_similarity.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mst_orient_normals.h>

#include <algorithm>
#include <iostream>
#include <numeric>
#include <vector>

typedef CGAL::Exact_predicates_inexact_constructions_kernel Kernel;
namespace params = CGAL::Nonlocal_denoising::parameters;

int main(int argc, char** argv)
{
  const std::string input = argc > 1 ? argv[1] : CGAL_NLD_DATA_DIR "/fandisk_noisy.xyz";
  std::vector<Kernel::Point_3> points;
  if(!CGAL::IO::read_points(input, std::back_inserter(points))) { std::cerr << "cannot read " << input << "\n"; return 1; }
  std::vector<Kernel::Vector_3> normals(points.size());
  std::vector<std::size_t> range(points.size());
  std::iota(range.begin(), range.end(), 0);
  auto np = params::point_map(CGAL::make_property_map(points)).normal_map(CGAL::make_property_map(normals));
  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(range, 24, np);
  CGAL::mst_orient_normals(range, 24, np);
  std::vector<double> delta(points.size());
  CGAL::compute_geometry_intensity<CGAL::Parallel_if_available_tag>(range, CGAL::make_property_map(delta), np);

  // The frame of the 30 points nearest to point 0 (a brute-force neighborhood, for the example).
  std::vector<std::size_t> order(range);
  std::partial_sort(order.begin(), order.begin() + 30, order.end(), [&](std::size_t a, std::size_t b) {
    return CGAL::squared_distance(points[a], points[0]) < CGAL::squared_distance(points[b], points[0]);
  });
  std::vector<Kernel::Point_3> neighborhood;
  for(std::size_t j = 0; j < 30; ++j) neighborhood.push_back(points[order[j]]);
  const auto frame = CGAL::covariance_local_frame(neighborhood, normals[0]);
  std::cout << "frame at point 0: v0 = " << frame.v0 << " (normal " << normals[0] << "), surface variation "
            << frame.surface_variation() << "\n";

  const auto grids = CGAL::compute_geometry_intensity_grids<CGAL::Parallel_if_available_tag>(
    range, CGAL::make_property_map(delta), np.grid_size(9));
  std::cout << grids.size() << " grids of " << grids.grid_size() << " x " << grids.grid_size() << ", cell "
            << grids.cell_size() << "\n";
  std::cout << "similarity of point 0 to itself " << CGAL::geometry_intensity_similarity(grids, 0, 0)
            << ", to its nearest neighbor " << CGAL::geometry_intensity_similarity(grids, 0, order[1])
            << ", to a far point " << CGAL::geometry_intensity_similarity(grids, 0, order.back()) << "\n";
  return 0;
}
