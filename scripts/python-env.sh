#!/usr/bin/env bash
# Creates .venv (once) and installs the pinned Python packages the FMU tests, the FMU example and the SciPy
# benchmark peer use.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check -r tests/python/requirements.txt
