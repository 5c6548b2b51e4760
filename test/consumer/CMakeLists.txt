# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# A project of a user's: finds the installed package and links its target.
cmake_minimum_required(VERSION 3.16)
project(nld_consumer CXX)
find_package(CGAL_Nonlocal_denoising REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE CGAL::Nonlocal_denoising)
