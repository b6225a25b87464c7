#!/usr/bin/env bash
# The main job on the paper's default case, end to end on a fresh machine:
#   1. builds the `gearsim` CLI and reproduces the paper's figures with the library (results/paper/);
#   2. packages the FMU with its linux64 and win64 binaries (target/fmu/GearTrain.fmu);
#   3. runs the default paper case through the FMU with FMPy and draws its plots (results/fmu/).
# Needs crates.io, PyPI (the Python packages are pinned in tests/python/requirements.txt) and Debian's packages (the
# platforms' toolchains, scripts/toolchains.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results}

cargo build --release -p gearsim
target/release/gearsim reproduce --out "$out/paper"

scripts/python-env.sh
scripts/toolchains.sh
cargo xtask fmu
.venv/bin/python examples/run_fmu.py --out "$out/fmu"

echo "main job done: $out/paper (figures, CSV, comparison.md) and $out/fmu (FMU run)"
