// Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The package's own named parameters, as CGAL's list
// <CGAL/STL_Extension/internal/parameters_interface.h> declares CGAL's:
// NLD_add_named_parameter(tag type, tag value, member and free function name).
// No include guard: this file is included once per expansion of the macro.

NLD_add_named_parameter(number_of_neighbors_t, number_of_neighbors, number_of_neighbors)
NLD_add_named_parameter(mean_shift_neighbors_t, mean_shift_neighbors, mean_shift_neighbors)
NLD_add_named_parameter(mean_shift_max_iterations_t, mean_shift_max_iterations, mean_shift_max_iterations)
NLD_add_named_parameter(nonlocal_neighbors_t, nonlocal_neighbors, nonlocal_neighbors)
NLD_add_named_parameter(nonlocal_clusters_t, nonlocal_clusters, nonlocal_clusters)
NLD_add_named_parameter(grid_size_t, grid_size, grid_size)
NLD_add_named_parameter(grid_cell_size_t, grid_cell_size, grid_cell_size)
NLD_add_named_parameter(grid_kernel_width_t, grid_kernel_width, grid_kernel_width)
NLD_add_named_parameter(grid_rotations_t, grid_rotations, grid_rotations)
NLD_add_named_parameter(similarity_bandwidth_t, similarity_bandwidth, similarity_bandwidth)
NLD_add_named_parameter(noise_standard_deviation_t, noise_standard_deviation, noise_standard_deviation)
NLD_add_named_parameter(normals_are_oriented_t, normals_are_oriented, normals_are_oriented)
NLD_add_named_parameter(paper_faithful_t, paper_faithful, paper_faithful)
NLD_add_named_parameter(mean_curvature_t, mean_curvature_map, mean_curvature_map)
NLD_add_named_parameter(geometry_intensity_t, geometry_intensity_map, geometry_intensity_map)
NLD_add_named_parameter(cluster_t, cluster_map, cluster_map)
NLD_add_named_parameter(displacement_t, displacement_map, displacement_map)
NLD_add_named_parameter(skipped_t, skipped_map, skipped_map)
NLD_add_named_parameter(choices_of_t, choices_of, choices_of)
NLD_add_named_parameter(choice_points_t, choice_points_map, choice_points_map)
NLD_add_named_parameter(coarse_noise_deviation_t, coarse_noise_deviation, coarse_noise_deviation)
