#!/usr/bin/env bash
# The paper's Table 1 again (see benchmark/table1.sh), from the repository's root after
# bash scripts/setup.sh --all.
set -euo pipefail
cd "$(dirname "$0")/../../.."
bash benchmark/table1.sh benchmark/results/table1
