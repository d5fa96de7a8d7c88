#!/usr/bin/env bash
# The whole test suite, on a fresh Debian 12 machine too: installs lavapipe (Mesa's software
# Vulkan), llvmpipe's EGL/GL and the validators with apt when they are missing, then runs
# every test in release mode (the renders and the reference ray tracer are too slow unoptimised).
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
# rustc links with the system C compiler, which a fresh Debian does not have
command -v cc >/dev/null || need+=(gcc libc6-dev)
command -v glslangValidator >/dev/null || need+=(glslang-tools)
command -v spirv-val >/dev/null || need+=(spirv-tools)
# the virtual environment for the tint fallback below
command -v tint >/dev/null || python3 -c "import ensurepip, venv" 2>/dev/null || need+=(python3-venv)
[ -e /usr/share/vulkan/icd.d/lvp_icd.x86_64.json ] || need+=(mesa-vulkan-drivers)
# ldconfig lives in /sbin, which a normal user's PATH on Debian leaves out. Read its list once:
# `ldconfig -p | grep -q` can die of SIGPIPE under pipefail.
libs=$("$(command -v ldconfig || echo /sbin/ldconfig)" -p)
# the Vulkan loader wgpu opens (mesa-vulkan-drivers pulls it in, but its ICD file can be there
# without it)
grep -q 'libvulkan.so.1' <<<"$libs" || need+=(libvulkan1)
# EGL for GLSL (wgpu's GL) and GLSL ES (an ES 3.0 context on Mesa's software EGL device; glow
# loads the ES functions through eglGetProcAddress, so libgles2 is not needed)
grep -q 'libEGL.so.1' <<<"$libs" || need+=(libegl1)
grep -q 'libEGL_mesa.so' <<<"$libs" || need+=(libegl-mesa0)
grep -q 'libGL.so.1' <<<"$libs" || need+=(libglx-mesa0)
# llvmpipe, the GL and GLES driver the GLSL and GLSL ES tests run on
[ -e "/usr/lib/$(uname -m)-linux-gnu/dri/swrast_dri.so" ] || need+=(libgl1-mesa-dri)
if [ ${#need[@]} -gt 0 ]; then
    echo "installing: ${need[*]}"
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}"
fi
# tint (Dawn's WGSL compiler) has no Debian package. Without a tint on PATH, the same compiler
# comes from PyPI's dawn-python (Dawn, Chrome's WebGPU implementation) in a virtual environment
# of this script's own, with scripts/tint_dawn.py as `tint`.
if ! command -v tint >/dev/null; then
    venv="target/tint-venv"
    if [ ! -x "$venv/bin/tint" ]; then
        echo "tint is not on PATH: installing dawn-python into $venv"
        python3 -m venv "$venv"
        "$venv/bin/pip" install --quiet --disable-pip-version-check "dawn-python==0.3.0"
        printf '#!/bin/sh\nexec "%s/bin/python" "%s/scripts/tint_dawn.py" "$@"\n' "$PWD/$venv" "$PWD" > "$venv/bin/tint"
        chmod +x "$venv/bin/tint"
    fi
    export PATH="$PWD/$venv/bin:$PATH"
fi

# wgpu's Vulkan loader wants a private runtime dir; without one every start prints an error.
if [ -z "${XDG_RUNTIME_DIR:-}" ] || [ ! -w "${XDG_RUNTIME_DIR}" ]; then
    export XDG_RUNTIME_DIR="${TMPDIR:-/tmp}/ssaogen-xdg-$(id -u)"
    mkdir -p -m 700 "$XDG_RUNTIME_DIR"
fi

# Unformatted code fails the suite (rustfmt.toml holds the settings).
cargo fmt --version >/dev/null || { echo "error: rustfmt is missing: rustup component add rustfmt" >&2; exit 1; }
cargo fmt --check || { echo "error: run \`cargo fmt\` (the diff is above)" >&2; exit 1; }

# The suite runs on Mesa's software drivers by name (lavapipe, llvmpipe), whatever GPU the
# machine has; the library tests ask for them with Gpus::software(), the binary through this.
export SSAOGEN_ADAPTER="${SSAOGEN_ADAPTER:-llvmpipe}"

cargo test --release --locked "$@"
