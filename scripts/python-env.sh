#!/usr/bin/env bash
# Creates .venv (once), installs the pinned Python packages (the FMU tests, the FMU example, the SciPy benchmark
# peer: tests/python/requirements.txt; the geartrain package's studies and its build tool: python/requirements.txt),
# then builds the geartrain Python package (python/: PyO3 + maturin, an abi3 wheel in target/wheels/) and installs
# it. Everything after this runs offline.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check \
    -r tests/python/requirements.txt -r python/requirements.txt
rm -f target/wheels/geartrain-*.whl
.venv/bin/maturin build --quiet --release --manifest-path python/Cargo.toml --out target/wheels
.venv/bin/python -m pip install --quiet --disable-pip-version-check --no-deps --force-reinstall \
    target/wheels/geartrain-*.whl
