#!/usr/bin/env bash
# Runs every test: the Rust suite, then (once the FMU exists) the packaged FMU through the Python importers.
set -euo pipefail
cd "$(dirname "$0")/.."
cargo test --workspace --release
