#!/usr/bin/env bash
# Installs everything the build, the tests and the demo need, on a fresh Debian machine, as root.
# Idempotent: what is already installed is skipped. Quiet when all goes well, loud when not.
set -euo pipefail

ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cd "$ROOT"

say() { printf 'setup.sh: %s\n' "$*" >&2; }
trap 'say "FAILED at line $LINENO: $BASH_COMMAND"' ERR

# --- Debian packages -------------------------------------------------------------------------
#   libclang-dev          bindgen (fmi-sys) needs libclang
#   gcc-mingw-w64-x86-64  linker of the win64 DLL; brings binutils-mingw-w64 (objdump for the tests)
#   chromium              headless browser for looking at generated pages and plots
#   binutils              nm and objdump, for the export and glibc checks of the linux64 library
#   wine64                runs the win64 DLL in the tests (tests/python/test_win64_dll.py)
APT_PACKAGES=(libclang-dev gcc-mingw-w64-x86-64 chromium binutils wine64)
python3 -c 'import ensurepip, venv' 2>/dev/null || APT_PACKAGES+=(python3-venv)

missing=()
for p in "${APT_PACKAGES[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        missing+=("$p")
    fi
done
if ((${#missing[@]})); then
    SUDO=""
    [[ $(id -u) -eq 0 ]] || SUDO="sudo"
    say "installing Debian packages: ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}" </dev/null >/dev/null
fi

# --- Rust target of the win64 DLL -------------------------------------------------------------
if ! command -v rustup >/dev/null 2>&1; then
    say "rustup is not on PATH: the Rust toolchain must be installed by rustup"
    exit 1
fi
if ! rustup target list --installed | grep -qx 'x86_64-pc-windows-gnu'; then
    say "adding the Rust target x86_64-pc-windows-gnu"
    rustup target add x86_64-pc-windows-gnu >/dev/null
fi

# --- Python virtual environment ---------------------------------------------------------------
if [[ ! -x .venv/bin/python ]]; then
    say "creating .venv"
    python3 -m venv .venv
fi
.venv/bin/python -m pip install -q --disable-pip-version-check -r requirements.txt
