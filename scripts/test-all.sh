#!/usr/bin/env bash
# Runs every test: the Rust suite (with the ABI state-machine property test, the input bounds, the thread tests and
# the fuzz targets as proptest properties, tests/fuzz_inputs.rs), the memory check (valgrind over 100 lifecycles
# through the C ABI), then the packaged FMU through the Python importers (FMPy, fmu-manipulation-toolbox, libcosim) in
# a virtual environment with pinned versions (tests/python/requirements.txt). Needs only crates.io, PyPI and
# Debian's packages (valgrind). The long runs of the robustness checks, libFuzzer included: scripts/long-checks.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
scripts/memcheck.sh 100
cargo xtask fmu
scripts/python-env.sh
.venv/bin/python -m pytest tests/python
