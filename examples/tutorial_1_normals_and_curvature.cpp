// Tutorial 1: oriented normals (CGAL's jet fitting and MST) and the mean curvature H_i.
//   ./tutorial_1_normals_and_curvature [points.xyz]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/jet_estimate_mean_curvatures.h>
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

  // Points and normals in arrays; the range is their indices, so that any per-point
  // result can go to a plain std::vector through CGAL::make_property_map.
  std::vector<Kernel::Vector_3> normals(points.size());
  std::vector<std::size_t> range(points.size());
  std::iota(range.begin(), range.end(), 0);
  auto np = params::point_map(CGAL::make_property_map(points)).normal_map(CGAL::make_property_map(normals));

  CGAL::jet_estimate_normals<CGAL::Parallel_if_available_tag>(range, 24, np);
  CGAL::mst_orient_normals(range, 24, np);

  std::vector<double> H(points.size());
  const std::size_t failed =
    CGAL::jet_estimate_mean_curvatures<CGAL::Parallel_if_available_tag>(range, CGAL::make_property_map(H), np);

  std::vector<double> sorted = H;
  std::sort(sorted.begin(), sorted.end());
  std::cout << points.size() << " points, " << failed << " without a jet\n"
            << "mean curvature H: 5% " << sorted[sorted.size() / 20] << ", median " << sorted[sorted.size() / 2]
            << ", 95% " << sorted[sorted.size() * 19 / 20] << " (unit sphere: 1)\n";
  return 0;
}
