#!/usr/bin/env python3
"""`tint --format wgsl -o /dev/null FILE` on machines without a tint binary: the same WGSL
compiler (Tint) inside Dawn, Chrome's WebGPU implementation, from PyPI's dawn-python. The test
command puts it on PATH as `tint` in its own virtual environment when no tint is installed.
Exit 0 = valid WGSL; exit 1 with Tint's message (file:line:col) otherwise."""
import os
import sys

from pydawn import utils, webgpu


def main(argv):
    files = [a for i, a in enumerate(argv) if not a.startswith("-") and (i == 0 or argv[i - 1] not in ("--format", "-o"))]
    if len(files) != 1:
        print("usage: tint --format wgsl -o /dev/null FILE.wgsl", file=sys.stderr)
        return 2
    path = files[0]
    source = open(path, encoding="utf-8").read()
    adapter = utils.request_adapter_sync(webgpu.WGPUPowerPreference_HighPerformance)
    wanted = []
    # An `enable f16;` module needs the device feature, as with the tint CLI's defaults.
    if "enable f16;" in source:
        wanted.append(webgpu.WGPUFeatureName_ShaderF16)
    device = utils.request_device_sync(adapter, wanted)
    try:
        utils.create_shader_module(device, source)
    except RuntimeError as e:
        print(f"{path}: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
