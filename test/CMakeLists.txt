# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later

find_package(Catch2 2 REQUIRED)
include(Catch)

# nld_tests: the tests and the program that cli_test runs, as one target, so that
# `cmake --build DIR -j2 --target nld_tests` builds them in parallel (CMake's top-level Makefile
# is .NOTPARALLEL: a list of --target names is built one name after the other).
add_custom_target(nld_tests)
foreach(name test_stages test_nonlocal_denoise_point_set test_robustness test_parameters test_nonlocal_denoise_point_file)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE CGAL::Nonlocal_denoising Catch2::Catch2 nld_flags)
  if(NLD_SANITIZE)
    # The cases tagged [slow] (whole clouds of 10K-40K points, seconds each in Release) take
    # minutes each under the sanitizers: a sanitized build runs the others (scripts/sanitize.sh).
    catch_discover_tests(${name} TEST_PREFIX "${name}: " TEST_SPEC "~[slow]")
  else()
    catch_discover_tests(${name} TEST_PREFIX "${name}: ")
  endif()
  add_dependencies(nld_tests ${name})
endforeach()

# The command line: clear one-line errors, INPUT never replaced without --force, no partial output.
if(TARGET nonlocal_denoise)
  add_dependencies(nld_tests nonlocal_denoise)
  add_test(NAME cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_test.sh $<TARGET_FILE:nonlocal_denoise>)
endif()

# The tiled path of the command line, and the MPI program when it is built (test/tiled_cli_test.sh).
if(TARGET nonlocal_denoise)
  if(TARGET nonlocal_denoise_mpi)
    add_dependencies(nld_tests nonlocal_denoise_mpi)
    add_test(NAME tiled_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiled_cli_test.sh $<TARGET_FILE:nonlocal_denoise>
             ${PROJECT_SOURCE_DIR}/examples/data/fandisk_noisy.xyz $<TARGET_FILE:nonlocal_denoise_mpi>)
  else()
    add_test(NAME tiled_cli_test COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tiled_cli_test.sh $<TARGET_FILE:nonlocal_denoise>
             ${PROJECT_SOURCE_DIR}/examples/data/fandisk_noisy.xyz)
  endif()
endif()

# Another project finds the installed package and links CGAL::Nonlocal_denoising.
add_test(NAME install_and_find_package COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_BINARY_DIR})

# Every tracked source, script and build file carries the SPDX license line.
add_test(NAME license_headers COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/license_test.sh ${PROJECT_SOURCE_DIR})
