#!/usr/bin/env bash
# Runs every test: the Rust suite (with the ABI state-machine property test, the input bounds and the thread tests),
# the memory check (valgrind over 100 lifecycles through the C ABI) and a short fuzzing run (30 s per target, see
# scripts/fuzz.sh), then the packaged FMU through the Python importers (FMPy, fmu-manipulation-toolbox, libcosim) in
# a virtual environment with pinned versions (tests/python/requirements.txt). Needs only crates.io, PyPI and
# Debian's packages (valgrind). The long runs of the robustness checks: scripts/long-checks.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
scripts/memcheck.sh 100
scripts/fuzz.sh "${FUZZ_SECONDS:-30}"
cargo xtask fmu
scripts/python-env.sh
.venv/bin/python -m pytest tests/python
