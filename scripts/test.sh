#!/usr/bin/env bash
# The whole test suite, on a fresh Debian 12 machine too: installs lavapipe (Mesa's software
# Vulkan), llvmpipe's EGL/GL and the validators with apt when they are missing, then runs
# every test in release mode (the renders and the reference ray tracer are too slow unoptimised).
set -euo pipefail
cd "$(dirname "$0")/.."

need=()
# rustc links with the system C compiler, which a fresh Debian does not have
command -v cc >/dev/null || need+=(gcc libc6-dev)
# nv-flip (the FLIP metric of `ssaogen snapshot`) builds NVIDIA's C++ library
command -v c++ >/dev/null || need+=(g++)
command -v glslangValidator >/dev/null || need+=(glslang-tools)
# shaderc's glslc: the same glslang HLSL front end, many files per process (tests/validators.rs)
command -v glslc >/dev/null || need+=(glslc)
command -v spirv-val >/dev/null || need+=(spirv-tools)
# Mono's C# compiler: the Unity renderer features compile against tests/engine_ports/unity_api
command -v mcs >/dev/null || need+=(mono-mcs)
# the Python virtual environment below (Debian's python3 lacks ensurepip without python3-venv)
command -v python3 >/dev/null || need+=(python3)
command -v python3 >/dev/null && python3 -c "import ensurepip, venv" 2>/dev/null || need+=(python3-venv)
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
# (libglx-mesa0 ships libGLX_mesa, not libGL.so.1: checking for the latter reinstalled it on every run)
grep -q 'libGLX_mesa.so' <<<"$libs" || need+=(libglx-mesa0)
# llvmpipe, the GL and GLES driver the GLSL and GLSL ES tests run on
[ -e "/usr/lib/$(uname -m)-linux-gnu/dri/swrast_dri.so" ] || need+=(libgl1-mesa-dri)
if [ ${#need[@]} -gt 0 ]; then
    echo "installing: ${need[*]}"
    sudo=""; [ "$(id -u)" -ne 0 ] && sudo="sudo"
    $sudo apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq "${need[@]}"
fi
# One Python virtual environment, always: the Dawn host (hosts/dawn/host.py, which
# tests/dawn_host.rs runs) needs dawn-python (Dawn, Chrome's WebGPU implementation), OpenEXR and
# numpy at the versions hosts/dawn/requirements.txt pins. It is remade only when that file
# changes. The tests find it through SSAOGEN_PYTHON_VENV (default: target/python-venv).
venv="target/python-venv"
requirements="hosts/dawn/requirements.txt"
if ! cmp -s "$requirements" "$venv/requirements.txt"; then
    echo "installing the Python environment $venv ($requirements)"
    rm -rf "$venv"
    python3 -m venv "$venv"
    "$venv/bin/pip" install --quiet --disable-pip-version-check -r "$requirements"
    cp "$requirements" "$venv/requirements.txt"
fi
export SSAOGEN_PYTHON_VENV="$PWD/$venv"
# tint (Dawn's WGSL compiler) has no Debian package. Without a tint on PATH, the same compiler
# comes from that environment's Dawn, with scripts/tint_dawn.py as `tint`.
if ! command -v tint >/dev/null; then
    mkdir -p "$venv/tint"
    printf '#!/bin/sh\nexec "%s/bin/python" "%s/scripts/tint_dawn.py" "$@"\n' "$PWD/$venv" "$PWD" > "$venv/tint/tint"
    chmod +x "$venv/tint/tint"
    export PATH="$PWD/$venv/tint:$PATH"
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
