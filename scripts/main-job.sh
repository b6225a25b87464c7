#!/usr/bin/env bash
# The main job on the paper's default case, end to end on a fresh machine:
#   1. sets up, in the background, the Python packages of the examples (examples/requirements.txt, pinned) and the
#      linux64 toolchain (scripts/toolchains.sh --linux64), while it builds the `gearsim` CLI and the FMU packager;
#   2. packages the FMUs GearTrain, Motor and Load (target/fmu/; linux64, against glibc 2.17) and, at the same time,
#      reproduces the paper's figures with the library (results/paper/; the quick run: case sweeps at Omega_I step
#      0.05, no model variants);
#   3. runs the default paper case through the FMU with FMPy and draws its plots (results/fmu/);
#   4. runs the drive train Motor -> GearTrain -> Load with libcosim and FMPy, healthy and cracked (results/drivetrain/).
# Every line of progress, with the time since the start, also goes to results/main-job.log (the set-up's and the
# packaging's own output to results/setup.log and results/package.log); the job ends with a summary of what it
# wrote and the boundary errors of results/paper/comparison.md.
#
#   scripts/main-job.sh [--full] [--all-platforms] [OUT]
#     --full           the full fidelity study (`gearsim reproduce --full`: the paper's Omega step, every variant)
#     --all-platforms  the FMUs with their win64 binaries too (scripts/toolchains.sh: Debian's packages, apt-get)
#     OUT              the results folder (default results)
# Needs crates.io and PyPI (and Debian's packages with --all-platforms).
set -euo pipefail
cd "$(dirname "$0")/.."
reproduce_args=()
platforms=(--platform linux64)
toolchains=(--linux64)
out=results
for arg in "$@"; do
    case "$arg" in
        --full) reproduce_args=(--full) ;;
        --all-platforms) platforms=() toolchains=() ;;
        -*) echo "usage: scripts/main-job.sh [--full] [--all-platforms] [OUT]" >&2; exit 2 ;;
        *) out=$arg ;;
    esac
done
mkdir -p "$out"
log="$out/main-job.log"
: >"$log"
exec > >(tee -a "$log") 2>&1

started=$SECONDS
step() { printf '[main-job %4d s] %s\n' "$((SECONDS - started))" "$*"; }
# Waits for background job $1 (named $2, output in $3); on failure shows its output and stops.
wait_for() {
    if ! wait "$1"; then
        step "$2 failed; its output ($3):"
        cat "$3"
        exit 1
    fi
    step "$2 done"
}

step "set up the examples' Python packages and the FMU toolchain in the background ($out/setup.log)"
(scripts/python-env.sh --examples && scripts/toolchains.sh "${toolchains[@]}") >"$out/setup.log" 2>&1 &
setup=$!
step "build the gearsim CLI and the FMU packager (release)"
cargo build --release -p gearsim -p xtask
wait_for "$setup" "set-up" "$out/setup.log"

step "package the FMUs (${platforms[*]:-all platforms}) in the background ($out/package.log)"
cargo xtask fmu "${platforms[@]}" >"$out/package.log" 2>&1 &
package=$!
step "reproduce the paper case into $out/paper (${reproduce_args[*]:-quick run})"
target/release/gearsim reproduce "${reproduce_args[@]}" --out "$out/paper" | tee "$out/paper-summary.txt"
step "reproduction done"
wait_for "$package" "packaging" "$out/package.log"

step "run the paper case through the FMU into $out/fmu"
.venv/bin/python examples/run_fmu.py --out "$out/fmu"
step "run the drive train Motor -> GearTrain -> Load in libcosim and FMPy into $out/drivetrain (short run)"
.venv/bin/python examples/drivetrain/run.py --short --out "$out/drivetrain"

step "main job done in $((SECONDS - started)) s"
echo "summary:"
echo "  $out/paper: the paper's figures (PNG + CSV) and comparison.md; $out/fmu: the FMU run; $out/drivetrain: the drive train; log: $log"
if [ ${#platforms[@]} -gt 0 ]; then
    echo "  target/fmu/: GearTrain.fmu, Motor.fmu, Load.fmu with linux64 binaries; with win64 too: scripts/main-job.sh --all-platforms (or scripts/toolchains.sh && cargo xtask fmu)"
else
    echo "  target/fmu/: GearTrain.fmu, Motor.fmu, Load.fmu with linux64 and win64 binaries"
fi
sed 's/^/  /' "$out/paper-summary.txt"
