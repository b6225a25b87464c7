#!/usr/bin/env bash
# Runs every test: the Rust suite (with the ABI state-machine property test, the input bounds, the thread tests and
# the fuzz targets as proptest properties, tests/fuzz_inputs.rs), the memory check (valgrind over 100 lifecycles
# through the C ABI), the FMU crate's tests built for win64 and run under wine, then the packaged FMUs (linux64 and
# win64 binaries) through the Python importers (FMPy, fmu-manipulation-toolbox, libcosim), the platform checks and
# the Python package in a virtual environment with pinned versions (tests/python/requirements.txt,
# python/requirements.txt). Needs crates.io, PyPI and Debian's packages (scripts/toolchains.sh, valgrind). The long
# runs of the robustness checks, libFuzzer included: scripts/long-checks.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/python-env.sh
scripts/toolchains.sh
cargo test --workspace --release
scripts/memcheck.sh 100
scripts/test-win64.sh
cargo xtask fmu
.venv/bin/python -m pytest tests/python
