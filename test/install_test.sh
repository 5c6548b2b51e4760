#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks that the README's consumer CMakeLists.txt (section "Use it from your own CMake
# project") is test/consumer/CMakeLists.txt verbatim, installs the package from BUILD_DIR into a
# temporary prefix, then configures, builds and runs test/consumer against it, as written, with
# find_package(CGAL_Nonlocal_denoising); the consumer must find the CGAL of BUILD_DIR.
#   bash test/install_test.sh BUILD_DIR
set -euo pipefail
build=$(realpath "$1")
here=$(cd "$(dirname "$0")" && pwd)
readme="$here/../README.md"
consumer="$here/consumer/CMakeLists.txt"
block=$(awk '/^## Use it from your own CMake project$/ { section = 1; next }
             section && /^## / { exit }
             section && /^```cmake$/ { inside = 1; next }
             inside && /^```$/ { exit }
             inside { print }' "$readme")
if [ -z "$block" ]; then
  echo "install_test: README.md has no \`\`\`cmake block in the section 'Use it from your own CMake project'" >&2
  exit 1
fi
if [ "$block" != "$(cat "$consumer")" ]; then
  echo "install_test: the README's CMakeLists.txt is not test/consumer/CMakeLists.txt:" >&2
  diff <(printf '%s\n' "$block") "$consumer" >&2 || true
  exit 1
fi

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cmake --install "$build" --prefix "$work/prefix" > /dev/null
cmake -S "$here/consumer" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/prefix" -DCMAKE_BUILD_TYPE=Release > /dev/null
cgal_of() { realpath -m "$(sed -n 's/^CGAL_DIR:[A-Z]*=//p' "$1/CMakeCache.txt")"; }
if [ "$(cgal_of "$build")" != "$(cgal_of "$work/build")" ]; then
  echo "install_test: the consumer found CGAL in $(cgal_of "$work/build"), the package was built with $(cgal_of "$build")" >&2
  exit 1
fi
cmake --build "$work/build" > /dev/null
"$work/build/consumer"
