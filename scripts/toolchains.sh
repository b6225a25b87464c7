#!/usr/bin/env bash
# Installs the toolchains of the FMU's three platforms on Debian 12 (bookworm); idempotent, and quick when all is
# there.
#   linux64 against glibc 2.17: cargo-zigbuild with zig (PyPI ziglang), pinned, into .venv
#   win64: Debian's rustc-web, cargo-web and rust-web-src (rustc 1.96 and its std sources, which
#          `-Z build-std` compiles for x86_64-pc-windows-gnu) with gcc-mingw-w64-x86-64 as the linker,
#          and wine 8.0 to run the win64 tests
#   aarch64-linux against glibc 2.17 (the FMI 3.0 archives): the same Debian rustc with `-Z build-std`, linked
#          by cargo-zigbuild, stripped by binutils-aarch64-linux-gnu; qemu-user-static and libc6-arm64-cross run
#          the aarch64 tests (tests/python/test_aarch64.py), `file` names the ELF's machine
#   the tests' masters: libtbb12 (oneTBB), which the libecosc.so of PyPI's ecospy (Ecos) links
# Debian's packages come from the distribution's archive; their upstream versions are checked below and a
# different one fails here, by name. Needs root or sudo for apt-get.
#   scripts/toolchains.sh            both platforms
#   scripts/toolchains.sh --linux64  linux64 only (no apt-get): the main job
set -euo pipefail
cd "$(dirname "$0")/.."
case "${1:-}" in
    --linux64) platforms=linux64 ;;
    "") platforms=all ;;
    *) echo "usage: scripts/toolchains.sh [--linux64]" >&2; exit 2 ;;
esac

ZIGLANG=0.17.0
CARGO_ZIGBUILD=0.24.0
APT_PACKAGES=(gcc-mingw-w64-x86-64 binutils-mingw-w64-x86-64 rustc-web cargo-web rust-web-src wine wine64 binutils
              binutils-aarch64-linux-gnu qemu-user-static libc6-arm64-cross file)
APT_PACKAGES+=(libtbb12) # Ecos (ecospy) in the tests

sudo_if_needed() {
    if [ "$(id -u)" -eq 0 ]; then "$@"; else sudo "$@"; fi
}

# apt-get, retried while another apt or dpkg holds the lock.
apt_get() {
    local try
    for try in $(seq 1 30); do
        if sudo_if_needed env DEBIAN_FRONTEND=noninteractive apt-get -o DPkg::Lock::Timeout=60 -q "$@"; then
            return 0
        fi
        echo "toolchains.sh: apt-get $* failed (try $try of 30; dpkg may be locked), retrying in 10 s" >&2
        sleep 10
    done
    return 1
}

if [ "$platforms" = all ]; then
    missing=()
    for package in "${APT_PACKAGES[@]}"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
            missing+=("$package")
        fi
    done
    if [ ${#missing[@]} -gt 0 ]; then
        echo "toolchains.sh: installing ${missing[*]}" >&2
        apt_get update
        apt_get install -y --no-install-recommends "${missing[@]}"
    fi

    check_version() { # what, command output, expected prefix
        case "$2" in
            "$3"*) ;;
            *) echo "toolchains.sh: $1 is \"$2\", the builds need $3" >&2; exit 1 ;;
        esac
    }
    check_version /usr/bin/rustc "$(/usr/bin/rustc --version)" "rustc 1.96."
    check_version /usr/bin/cargo "$(/usr/bin/cargo --version)" "cargo 1.96."
    check_version wine "$(wine --version 2>/dev/null)" "wine-8.0"
    [ -d /usr/lib/rustlib/src/rust/library/std ] || { echo "toolchains.sh: rust-web-src left no std sources" >&2; exit 1; }
fi

if [ ! -x .venv/bin/python ]; then
    python3 -m venv .venv
fi
.venv/bin/python -m pip install --quiet --disable-pip-version-check "ziglang==$ZIGLANG" "cargo-zigbuild==$CARGO_ZIGBUILD"
