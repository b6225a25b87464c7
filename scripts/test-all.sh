#!/usr/bin/env bash
# Runs every test: the Rust suite, the FMU crate's tests built for win64 and run under wine, then the packaged FMU
# (linux64 and win64 binaries) through the Python importers (FMPy, fmu-manipulation-toolbox, libcosim) and the
# platform checks in a virtual environment with pinned versions (tests/python/requirements.txt). Needs crates.io,
# PyPI and Debian's packages (scripts/toolchains.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/python-env.sh
scripts/toolchains.sh
cargo test --workspace --release
scripts/test-win64.sh
cargo xtask fmu
.venv/bin/python -m pytest tests/python
