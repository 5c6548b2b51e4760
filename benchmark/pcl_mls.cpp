// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
// The PCL side of benchmark/pcl_mls.h: PCL's headers only, no CGAL.
#include "pcl_mls.h"

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/surface/mls.h>

std::vector<std::array<double, 3>> pcl_mls(const std::vector<std::array<double, 3>>& points, double radius,
                                           int order, unsigned threads)
{
  pcl::PointCloud<pcl::PointXYZ>::Ptr cloud(new pcl::PointCloud<pcl::PointXYZ>);
  cloud->reserve(points.size());
  for(const auto& p : points) cloud->push_back(pcl::PointXYZ(float(p[0]), float(p[1]), float(p[2])));
  pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ> mls;
  mls.setInputCloud(cloud);
  mls.setSearchMethod(pcl::search::KdTree<pcl::PointXYZ>::Ptr(new pcl::search::KdTree<pcl::PointXYZ>));
  mls.setComputeNormals(false);
  mls.setPolynomialOrder(order);
  mls.setSearchRadius(radius);
  mls.setUpsamplingMethod(pcl::MovingLeastSquares<pcl::PointXYZ, pcl::PointXYZ>::NONE);
  mls.setNumberOfThreads(threads);
  pcl::PointCloud<pcl::PointXYZ> out;
  mls.process(out);
  // The output is in the threads' order, without the dropped points: put each projected
  // point back at its input's index.
  std::vector<std::array<double, 3>> result(points);
  const pcl::PointIndicesPtr index = mls.getCorrespondingIndices();
  for(std::size_t i = 0; i < out.size() && i < index->indices.size(); ++i)
    result[std::size_t(index->indices[i])] = {double(out[i].x), double(out[i].y), double(out[i].z)};
  return result;
}
