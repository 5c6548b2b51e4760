// Tutorial 4: mean-shift clustering in R^7 (position, normal, mean curvature), Eq. 5-7:
// the clusters bound the non-local sum of the update.
//   ./tutorial_4_mean_shift_clustering [points.xyz]
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/IO/read_points.h>
#include <CGAL/jet_estimate_normals.h>
#include <CGAL/mean_shift_cluster_point_set.h>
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

  std::vector<std::size_t> cluster(points.size());
  const std::size_t count = CGAL::mean_shift_cluster_point_set<CGAL::Parallel_if_available_tag>(
    range, CGAL::make_property_map(cluster), np.mean_shift_neighbors(20));
  std::vector<std::size_t> size(count, 0);
  for(std::size_t c : cluster)
    if(c < count) ++size[c];
  std::sort(size.begin(), size.end());
  std::cout << count << " clusters; sizes: median " << size[size.size() / 2] << ", largest " << size.back() << "\n";
  return 0;
}
