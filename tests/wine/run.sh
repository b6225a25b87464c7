#!/usr/bin/env bash
# Runs a Windows executable (a win64 test binary, or the FMI call-sequence driver) under wine:
#   tests/wine/run.sh PROGRAM.exe [ARGS...]
# Cargo uses it as the runner of x86_64-pc-windows-gnu tests (CARGO_TARGET_X86_64_PC_WINDOWS_GNU_RUNNER). Wine 8.0
# lacks ProcessPrng, which Rust's standard library imports from bcryptprimitives.dll: the test-only stand-in of
# tests/wine/bcryptprimitives.c is built once and put beside the executable, where Windows looks for a DLL first.
# The wine prefix lives under target/wine, apart from the user's.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(dirname "$(dirname "$here")")"
program="$1"
shift
standin="$root/target/wine/bcryptprimitives.dll"
if [ ! -f "$standin" ] || [ "$here/bcryptprimitives.c" -nt "$standin" ]; then
    mkdir -p "$(dirname "$standin")"
    x86_64-w64-mingw32-gcc -shared -O2 -o "$standin" "$here/bcryptprimitives.c" -ladvapi32
fi
cp -p "$standin" "$(dirname "$program")/bcryptprimitives.dll"
export WINEPREFIX="$root/target/wine/prefix"
export WINEDEBUG="${WINEDEBUG:--all}"
# No Mono or Gecko installer dialogs on the first start of the prefix.
export WINEDLLOVERRIDES="mscoree,mshtml="
exec wine "$program" "$@"
