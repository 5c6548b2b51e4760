# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
#
# libFuzzer target (clang only): cmake -DNLD_BUILD_FUZZER=ON, or scripts/fuzz.sh.
add_executable(fuzz_nonlocal_denoise fuzz_nonlocal_denoise.cpp)
target_link_libraries(fuzz_nonlocal_denoise PRIVATE CGAL::Nonlocal_denoising)
target_compile_options(fuzz_nonlocal_denoise PRIVATE -Wall -Wextra -g -fno-omit-frame-pointer
                       -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined)
target_link_options(fuzz_nonlocal_denoise PRIVATE -fsanitize=fuzzer,address,undefined)
