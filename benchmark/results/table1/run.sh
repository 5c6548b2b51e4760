#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# The paper's Table 1 again (see benchmark/table1.sh), from the repository's root after
# bash scripts/setup.sh --all.
set -euo pipefail
cd "$(dirname "$0")/../../.."
bash benchmark/table1.sh benchmark/results/table1
