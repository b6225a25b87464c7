#!/usr/bin/env bash
# The FMU crate's ABI tests and its unit tests (the Windows resource paths of src/fmi2/resources.rs among them)
# built for x86_64-pc-windows-gnu and run under wine (tests/wine/run.sh), with the win64 toolchain that
# scripts/toolchains.sh installs: Debian's rustc 1.96 building the standard library from its sources
# (-Z build-std, allowed on a stable rustc by RUSTC_BOOTSTRAP=1) and mingw-w64 gcc as the linker.
set -euo pipefail
cd "$(dirname "$0")/.."
export RUSTC=/usr/bin/rustc RUSTC_BOOTSTRAP=1
export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_LINKER=x86_64-w64-mingw32-gcc
export CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER="$PWD/tests/wine/run.sh"
unset RUSTUP_TOOLCHAIN
/usr/bin/cargo test --release -Z build-std=std,panic_unwind --target x86_64-pc-windows-gnu -p geartrain-fmu \
    --lib --test fmi2_lifecycle --test fmi2_values --test fmi2_fmu_state "$@"
