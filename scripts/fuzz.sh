#!/usr/bin/env bash
# libFuzzer (cargo-fuzz) over the parsers and decoders that read what an importer or a user hands over
# (fuzz/fuzz_targets/): the serialized FMU state (fmi2DeSerializeFMUstate), parameter files (TOML and JSON),
# fmi2SetString values and the modelDescription checker of build.rs. Each target runs for SECONDS, with
# AddressSanitizer, debug assertions, a 20 s per-input timeout and a 2 GiB memory limit; the script prints the
# executions and crashes per target and fails on any crash (the input is kept in fuzz/artifacts/TARGET/).
#
#   scripts/fuzz.sh [SECONDS] [TARGET...]      # default 600 s per target, every target; test-all.sh runs 30 s
#
# cargo-fuzz needs nightly-only rustc flags (-Z sanitizer); RUSTC_BOOTSTRAP=1 lets the stable toolchain accept
# them. The corpus grows in fuzz/corpus/TARGET/ (not in git); fuzz/seeds/TARGET/ are the committed seeds.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-600}
shift || true
targets=("$@")
[ ${#targets[@]} -gt 0 ] || targets=(state_blob params_file set_string model_description)

CARGO_FUZZ_VERSION=0.13.1
if ! cargo fuzz --version 2>/dev/null | grep -q "$CARGO_FUZZ_VERSION"; then
    cargo install cargo-fuzz --version "$CARGO_FUZZ_VERSION" --locked
fi
export RUSTC_BOOTSTRAP=1
cd fuzz
flags=(-O --debug-assertions)
cargo fuzz build "${flags[@]}"

summary=()
failed=0
for target in "${targets[@]}"; do
    corpus="corpus/$target"
    mkdir -p "$corpus"
    [ "$target" = model_description ] && cp ../modelDescription/modelDescription.xml "$corpus/seed.xml"
    log=$(mktemp)
    status=0
    cargo fuzz run "${flags[@]}" "$target" "$corpus" "seeds/$target" -- \
        -max_total_time="$seconds" -timeout=20 -rss_limit_mb=2048 -max_len=65536 -print_final_stats=1 \
        >"$log" 2>&1 || status=$?
    runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
    crashes=0
    if [ "$status" -ne 0 ]; then
        crashes=1
        failed=1
        echo "=== $target failed (exit $status); the end of its log:" >&2
        tail -40 "$log" >&2
    fi
    summary+=("$(printf '%-18s %12s executions  %3s s  %d crashes  corpus %s files' \
        "$target" "${runs:-?}" "$seconds" "$crashes" "$(ls "$corpus" | wc -l)")")
    rm -f "$log"
done
echo "fuzz summary:"
printf '  %s\n' "${summary[@]}"
exit "$failed"
