#!/usr/bin/env bash
# Memory checks of the FMU through its C ABI (examples/abi_lifecycles.rs):
#  1. valgrind memcheck over LIFECYCLES whole lifecycles (instantiate → initialise → steps → get/set → get, set,
#     serialize and deserialize the FMU state → free; default 100): fails unless valgrind reports 0 errors (invalid
#     reads and writes, uses of uninitialised values) and 0 bytes definitely lost;
#  2. with --soak: STEPS fmi2DoStep on one instance (default 1 000 000) with the resident memory sampled, printed
#     as step,rss_kib and the growth between the first and the last sample.
#
#   scripts/memcheck.sh [LIFECYCLES] [--soak [STEPS]]       # test-all.sh runs: scripts/memcheck.sh 100
#
# valgrind comes from Debian's package (installed here when missing; CI runs as root).
set -euo pipefail
cd "$(dirname "$0")/.."
lifecycles=${1:-100}
soak_steps=
if [ "${2:-}" = --soak ]; then soak_steps=${3:-1000000}; fi

if ! command -v valgrind >/dev/null; then
    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq valgrind
fi
cargo build --release --example abi_lifecycles
bin=target/release/examples/abi_lifecycles

log=$(mktemp)
start=$(date +%s)
status=0
valgrind --tool=memcheck --leak-check=full --show-leak-kinds=definite --errors-for-leak-kinds=definite \
    --error-exitcode=99 "$bin" lifecycles "$lifecycles" >"$log" 2>&1 || status=$?
echo "valgrind memcheck, $lifecycles lifecycles, $(( $(date +%s) - start )) s:"
grep -E "lifecycles completed|ERROR SUMMARY|definitely lost|indirectly lost|possibly lost|still reachable|All heap blocks" "$log" \
    | sed 's/^==[0-9]*== */  /'
if [ "$status" -ne 0 ] || ! grep -q "ERROR SUMMARY: 0 errors" "$log"; then
    echo "memcheck failed (exit $status):" >&2
    tail -60 "$log" >&2
    exit 1
fi
rm -f "$log"

if [ -n "$soak_steps" ]; then
    echo "soak: $soak_steps fmi2DoStep, resident memory sampled every $((soak_steps / 20)) steps"
    "$bin" soak "$soak_steps" $((soak_steps / 20))
fi
