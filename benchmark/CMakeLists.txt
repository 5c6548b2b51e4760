# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
add_executable(sample_mesh sample_mesh.cpp)
target_link_libraries(sample_mesh PRIVATE CGAL::CGAL nld_flags)

add_executable(accuracy accuracy.cpp)
target_link_libraries(accuracy PRIVATE CGAL::Nonlocal_denoising nld_flags)

# PCL's MovingLeastSquares as a further rival, when PCL is there: in its own library so that
# PCL's headers never meet CGAL's (benchmark/pcl_mls.h declares it with standard types only).
# VTK is an optional dependency of PCL's surface module that MLS does not use (and Debian's
# VTK config fails to generate without MPI's C targets): not looked for.
set(CMAKE_DISABLE_FIND_PACKAGE_VTK TRUE)
find_package(PCL 1.13 QUIET COMPONENTS common kdtree search surface)
if(PCL_FOUND)
  message(STATUS "Benchmark: PCL ${PCL_VERSION} found, accuracy compares PCL MovingLeastSquares")
  add_library(nld_pcl_mls STATIC pcl_mls.cpp)
  target_include_directories(nld_pcl_mls PRIVATE ${PCL_INCLUDE_DIRS})
  target_compile_definitions(nld_pcl_mls PRIVATE ${PCL_DEFINITIONS})
  target_link_libraries(nld_pcl_mls PRIVATE pcl_surface pcl_search pcl_kdtree pcl_common nld_flags)
  target_link_libraries(accuracy PRIVATE nld_pcl_mls)
  target_compile_definitions(accuracy PRIVATE NLD_WITH_PCL)
else()
  message(STATUS "Benchmark: PCL not found, accuracy runs without PCL MovingLeastSquares")
endif()

add_executable(scaling scaling.cpp)
target_link_libraries(scaling PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(two_sheet_null two_sheet_null.cpp)
target_link_libraries(two_sheet_null PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(trace_iterations trace_iterations.cpp)
target_link_libraries(trace_iterations PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(noise_estimates noise_estimates.cpp)
target_link_libraries(noise_estimates PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(tile_seams tile_seams.cpp)
target_link_libraries(tile_seams PRIVATE CGAL::Nonlocal_denoising nld_flags)

add_executable(machine_peak machine_peak.cpp)
find_package(Threads REQUIRED)
target_link_libraries(machine_peak PRIVATE nld_flags Threads::Threads)
