#!/usr/bin/env bash
# The long runs of the robustness checks whose short forms test-all.sh runs (README "Limits, errors and robustness
# checks"): 10^6 random ABI calls with every refused call fingerprinted, 600 s of libFuzzer per target, valgrind
# memcheck over 100 lifecycles and a soak of 10^6 fmi2DoStep with resident memory sampled. Takes about an hour.
set -euo pipefail
cd "$(dirname "$0")/.."
GEARTRAIN_PROPERTY_CALLS=1000000 GEARTRAIN_PROPERTY_CHECK_EVERY=1 \
    cargo test --release --test fmi2_state_machine_property -- --nocapture
scripts/fuzz.sh "${FUZZ_SECONDS:-600}"
scripts/memcheck.sh 100 --soak 1000000
