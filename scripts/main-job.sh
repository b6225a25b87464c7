#!/usr/bin/env bash
# The main job on the paper's default case, end to end on a fresh machine:
#   1. builds the `gearsim` CLI and reproduces the paper's figures with the library (results/paper/; the quick
#      run: case sweeps at Omega_I step 0.05, no model variants — `gearsim reproduce --full` is the fidelity study);
#   2. packages the FMUs with their linux64 and win64 binaries (target/fmu/);
#   3. runs the default paper case through the FMU with FMPy and draws its plots (results/fmu/);
#   4. runs the drive train Motor -> GearTrain -> Load with libcosim and FMPy, healthy and cracked (results/drivetrain/).
# Every line of progress, with the time since the start, also goes to results/main-job.log; the job ends with a
# summary of what it wrote and the boundary errors of results/paper/comparison.md.
# Needs crates.io, PyPI (the Python packages are pinned in tests/python/requirements.txt) and Debian's packages (the
# platforms' toolchains, scripts/toolchains.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
out=${1:-results}
mkdir -p "$out"
log="$out/main-job.log"
: >"$log"
exec > >(tee -a "$log") 2>&1

started=$SECONDS
step() { printf '[main-job %4d s] %s\n' "$((SECONDS - started))" "$*"; }

step "build the gearsim CLI (release)"
cargo build --release -p gearsim
step "reproduce the paper case into $out/paper (quick run)"
target/release/gearsim reproduce --out "$out/paper" | tee "$out/paper-summary.txt"

step "Python environment and the platforms' toolchains"
scripts/python-env.sh
scripts/toolchains.sh
step "package the FMUs (linux64 + win64)"
cargo xtask fmu
step "run the paper case through the FMU into $out/fmu"
.venv/bin/python examples/run_fmu.py --out "$out/fmu"
step "run the drive train Motor -> GearTrain -> Load in libcosim and FMPy into $out/drivetrain (short run)"
.venv/bin/python examples/drivetrain/run.py --short --out "$out/drivetrain"

step "main job done in $((SECONDS - started)) s"
echo "summary:"
echo "  $out/paper: the paper's figures (PNG + CSV) and comparison.md; $out/fmu: the FMU run; $out/drivetrain: the drive train; log: $log"
sed 's/^/  /' "$out/paper-summary.txt"
