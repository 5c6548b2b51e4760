# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# The tutorial path: the stages one by one, then the whole call (minimal; point_set_3 on a
# CGAL::Point_set_3 with the outputs as its properties), then the command line.
foreach(name tutorial_1_normals_and_curvature tutorial_2_geometry_intensity tutorial_3_grids_and_similarity
             tutorial_4_mean_shift_clustering minimal point_set_3)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Nonlocal_denoising nld_flags)
  target_compile_definitions(${name} PRIVATE CGAL_NLD_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
endforeach()

add_executable(nonlocal_denoise nonlocal_denoise.cpp)
target_link_libraries(nonlocal_denoise PRIVATE CGAL::Nonlocal_denoising nld_flags)

# The tiled path across machines (issue "Clouds larger than memory"): the same program built
# with MPI, when CMake finds it (Debian: libopenmpi-dev).
# Not in a sanitized build: Open MPI's own allocations that it never frees read as leaks there.
if(NOT NLD_SANITIZE)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
if(MPI_CXX_FOUND AND NOT NLD_SANITIZE)
  add_executable(nonlocal_denoise_mpi nonlocal_denoise.cpp)
  target_link_libraries(nonlocal_denoise_mpi PRIVATE CGAL::Nonlocal_denoising nld_flags MPI::MPI_CXX)
  target_compile_definitions(nonlocal_denoise_mpi PRIVATE NLD_MPI)
endif()
