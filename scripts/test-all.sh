#!/usr/bin/env bash
# Runs every test: the Rust suite, then the packaged FMU through the Python importers (FMPy, fmu-manipulation-toolbox,
# libcosim) in a virtual environment with pinned versions (tests/python/requirements.txt). Needs only crates.io and
# PyPI.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
cargo xtask fmu
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
.venv/bin/python -m pytest tests/python
