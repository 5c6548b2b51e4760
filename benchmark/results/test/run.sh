#!/usr/bin/env bash
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
# Regenerates this directory (the test set at N = 10K): see benchmark/tuned_tables.sh.
cd "$(dirname "$0")/../../.." && bash benchmark/tuned_tables.sh test "$@"
