# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later

cmake_minimum_required(VERSION 3.16)
project(CGAL_Nonlocal_denoising VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()

option(NLD_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(NLD_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NLD_BUILD_TESTS "Build the tests" ON)
option(NLD_BUILD_EXAMPLES "Build the examples" ON)
option(NLD_BUILD_BENCHMARKS "Build the benchmarks" ON)
option(NLD_BUILD_FUZZER "Build the libFuzzer target test/fuzz (clang only)" OFF)

find_package(CGAL 5.5 REQUIRED)
find_package(Eigen3 3.3 REQUIRED)
include(CGAL_Eigen3_support)
find_package(TBB QUIET)
include(CGAL_TBB_support)

# The package: header-only, installed with a CMake config.
add_library(CGAL_Nonlocal_denoising INTERFACE)
add_library(CGAL::Nonlocal_denoising ALIAS CGAL_Nonlocal_denoising)
set_target_properties(CGAL_Nonlocal_denoising PROPERTIES EXPORT_NAME Nonlocal_denoising)
target_include_directories(CGAL_Nonlocal_denoising INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(CGAL_Nonlocal_denoising INTERFACE CGAL::CGAL CGAL::Eigen3_support)
target_compile_features(CGAL_Nonlocal_denoising INTERFACE cxx_std_17)
if(TARGET CGAL::TBB_support)
  target_link_libraries(CGAL_Nonlocal_denoising INTERFACE CGAL::TBB_support)
endif()

# Flags for the project's own programs.
add_library(nld_flags INTERFACE)
target_compile_options(nld_flags INTERFACE -Wall -Wextra)
if(NLD_WARNINGS_AS_ERRORS)
  target_compile_options(nld_flags INTERFACE -Werror)
endif()
if(NLD_SANITIZE)
  target_compile_options(nld_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  # GCC 12's -Wmaybe-uninitialized is unreliable under -fsanitize=address (false positives in
  # libstdc++'s <regex> and <functional> inlined into Catch2): the unsanitized builds keep it.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(nld_flags INTERFACE -Wno-maybe-uninitialized)
  endif()
  target_link_options(nld_flags INTERFACE -fsanitize=address,undefined)
endif()

if(NLD_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(NLD_BUILD_BENCHMARKS)
  add_subdirectory(benchmark)
endif()
if(NLD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
if(NLD_BUILD_FUZZER)
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    add_subdirectory(test/fuzz)
  else()
    message(WARNING "NLD_BUILD_FUZZER needs clang (libFuzzer), not ${CMAKE_CXX_COMPILER_ID}: the fuzzer is not built")
  endif()
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
install(DIRECTORY include/CGAL DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS CGAL_Nonlocal_denoising EXPORT CGAL_Nonlocal_denoising_targets)
install(EXPORT CGAL_Nonlocal_denoising_targets NAMESPACE CGAL::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Nonlocal_denoising)
configure_package_config_file(cmake/CGAL_Nonlocal_denoisingConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Nonlocal_denoisingConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Nonlocal_denoising)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/CGAL_Nonlocal_denoisingConfigVersion.cmake
  COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Nonlocal_denoisingConfig.cmake
              ${CMAKE_CURRENT_BINARY_DIR}/CGAL_Nonlocal_denoisingConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/CGAL_Nonlocal_denoising)
