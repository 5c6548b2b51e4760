#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Every source, script and build file of the repository carries the package's SPDX license
# line in its first five lines (the CGAL convention; the license is LICENSE's GPL-3.0-or-later).
#   bash test/license_test.sh SOURCE_DIR
set -euo pipefail
cd "$1"
if ! git rev-parse --is-inside-work-tree > /dev/null 2>&1; then
  echo "license_test.sh: $1 is not a git work tree: the tracked files are not known" >&2
  exit 1
fi
missing=0
checked=0
while IFS= read -r f; do
  [ -f "$f" ] || continue
  checked=$((checked + 1))
  if ! head -n 5 "$f" | grep -q "SPDX-License-Identifier: GPL-3.0-or-later"; then
    echo "license_test.sh: no 'SPDX-License-Identifier: GPL-3.0-or-later' in the first lines of $f" >&2
    missing=$((missing + 1))
  fi
done < <(git ls-files | grep -E '\.(h|hpp|cpp|sh|py|cmake|in)$|(^|/)CMakeLists\.txt$|^\.ci/run$')
echo "license_test.sh: $checked files, $missing without the license line"
[ "$missing" -eq 0 ]
