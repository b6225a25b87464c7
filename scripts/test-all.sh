#!/usr/bin/env bash
# Runs every test: the Rust suite, then the packaged FMU through the Python importers (FMPy, fmu-manipulation-toolbox,
# libcosim) in a virtual environment with pinned versions (tests/python/requirements.txt). Needs only crates.io and
# PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
cargo xtask fmu
scripts/python-env.sh
.venv/bin/python -m pytest tests/python
