#!/usr/bin/env python3
# Copyright (c) 2026 The CGAL Nonlocal_denoising authors.
# SPDX-License-Identifier: GPL-3.0-or-later
"""The manual's benchmark table from a results directory of benchmark/run_accuracy.sh.

    doc_table.py RESULTS_DIR OUT.md

Copies the "Averaged over shapes" part of RESULTS_DIR/tables.md, each noise level as a bold
line (the manual's sections are doxygen's), with a heading that names the directory.
"""
import re
import sys

src, out = sys.argv[1], sys.argv[2]
lines = open(src + "/tables.md").read().split("\n")
start = next(i for i, l in enumerate(lines) if l.startswith("## Averaged over shapes"))
end = next((i for i in range(start + 1, len(lines)) if lines[i].startswith("## ")), len(lines))
n = re.search(r"N = (\d+)", lines[start]).group(1)
body = []
for l in lines[start + 1:end]:
    m = re.match(r"### noise (.*) \((\d+) shapes\)", l)
    if m:
        shapes = m.group(2)
        body.append("**noise %s**" % m.group(1))
    else:
        body.append(l)
with open(out, "w") as f:
    f.write("## Averaged over %s shapes, N = %s (%s)\n" % (shapes, "{:,}".format(int(n)), src))
    f.write("\n".join(body).rstrip() + "\n")
