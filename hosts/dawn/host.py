#!/usr/bin/env python3
"""Runs one ssaogen variant on a G-buffer folder with Dawn, Chrome's WebGPU implementation
(PyPI's dawn-python), from the variant's WGSL and reflection.json alone.

    python hosts/dawn/host.py generated/<variant> <gbuffer folder> <out dir>
    python hosts/dawn/host.py --batch LIST    (one run per line: the three paths, tab-separated)

The G-buffer folder is one `ssaogen gbuffer --exr` writes: its gbuffer.json says which EXR file
and channels make each input texture and which values the uniform matrices take. Everything
else (textures, formats, sizes, bindings, uniform layout, passes, the draw) comes from
reflection.json; nothing here knows one variant from another. Writes, as `ssaogen render` does:
visibility.exr (1 - occlusion of results.ao), visibility_raw.exr (of results.ao_raw, at its
size), final.exr (results.final_color) or visibility_output.exr (results.visibility), and
bent_normal.exr / bleed.exr where the variant has them (the AO texture's rgb). Exit 0 on
success, 1 when Dawn refuses or fails, 2 on bad input."""
import ctypes
import json
import os
import sys
from pathlib import Path

import numpy as np
import OpenEXR
from pydawn import utils
from pydawn import webgpu as w

SCHEMA_VERSION = 10


class BadInput(Exception):
    pass


# WebGPU format name -> (Dawn's enum, bytes per texel).
FORMATS = {
    "r32float": (w.WGPUTextureFormat_R32Float, 4),
    "rg32float": (w.WGPUTextureFormat_RG32Float, 8),
    "r16float": (w.WGPUTextureFormat_R16Float, 2),
    "rgba32float": (w.WGPUTextureFormat_RGBA32Float, 16),
    "rgba16float": (w.WGPUTextureFormat_RGBA16Float, 8),
    "rgba8unorm": (w.WGPUTextureFormat_RGBA8Unorm, 4),
    "rgb10a2unorm": (w.WGPUTextureFormat_RGB10A2Unorm, 4),
    "rg16float": (w.WGPUTextureFormat_RG16Float, 4),
    "rg8unorm": (w.WGPUTextureFormat_RG8Unorm, 2),
    "rgba8snorm": (w.WGPUTextureFormat_RGBA8Snorm, 4),
}


def unorm(x, bits):
    """Round to nearest (half away from zero), as a GPU stores a float in a unorm texel."""
    m = float((1 << bits) - 1)
    return np.floor(np.clip(x.astype(np.float64), 0.0, 1.0) * m + 0.5).astype(np.uint32)


def encode(texels, fmt):
    """(h, w, 4) float32 texels as the bytes of a texture of `fmt`."""
    t = texels.astype(np.float32)
    if fmt == "r32float":
        return t[..., 0].tobytes()
    if fmt == "rg32float":
        return t[..., :2].tobytes()
    if fmt == "rgba32float":
        return t.tobytes()
    if fmt == "r16float":
        return t[..., 0].astype(np.float16).tobytes()
    if fmt == "rg16float":
        return t[..., :2].astype(np.float16).tobytes()
    if fmt == "rgba16float":
        return t.astype(np.float16).tobytes()
    if fmt == "rgba8unorm":
        return unorm(t, 8).astype(np.uint8).tobytes()
    if fmt == "rg8unorm":
        return unorm(t[..., :2], 8).astype(np.uint8).tobytes()
    if fmt == "rgba8snorm":
        v = np.clip(t.astype(np.float64), -1.0, 1.0) * 127.0
        return (np.sign(v) * np.floor(np.abs(v) + 0.5)).astype(np.int8).tobytes()
    if fmt == "rgb10a2unorm":
        c = [unorm(t[..., i], 10 if i < 3 else 2) for i in range(4)]
        return (c[0] | c[1] << 10 | c[2] << 20 | c[3] << 30).astype("<u4").tobytes()
    raise BadInput(f"texture format {fmt} is not one this host uploads")


def decode(data, fmt, width, height):
    """A target's bytes (unpadded rows) as (h, w, 4) float32; the channels a format lacks stay 0."""
    out = np.zeros((height, width, 4), np.float32)
    if fmt == "r32float":
        out[..., 0] = np.frombuffer(data, "<f4").reshape(height, width)
    elif fmt == "rg32float":
        out[..., :2] = np.frombuffer(data, "<f4").reshape(height, width, 2)
    elif fmt == "rgba32float":
        out[...] = np.frombuffer(data, "<f4").reshape(height, width, 4)
    else:
        raise BadInput(f"target format {fmt} is not one this host reads back")
    return out


class Keep:
    """Holds the ctypes objects a descriptor points into until Dawn has read it."""

    def __init__(self):
        self.objects = []

    def __call__(self, obj):
        self.objects.append(obj)
        return obj

    def str(self, s):
        buf = self(ctypes.create_string_buffer(s.encode("utf-8")))
        view = w.WGPUStringView()
        view.data = ctypes.cast(buf, ctypes.POINTER(ctypes.c_char))
        view.length = len(s.encode("utf-8"))
        return view

    def array(self, ctype, items):
        return self((ctype * len(items))(*items))


def checked(device, what, make):
    """`make()` inside a validation error scope: Dawn's message becomes an exception."""
    w.wgpuDevicePushErrorScope(device, w.WGPUErrorFilter_Validation)
    result = make()
    error = utils.pop_error(device)
    if error:
        raise RuntimeError(f"{what}: {error}")
    return result


def read_exr(path):
    """An EXR's channels by name, float32, image order (row 0 = top), as (h, w) arrays."""
    try:
        with OpenEXR.File(str(path), separate_channels=True) as f:
            return {name: np.asarray(c.pixels, dtype=np.float32) for name, c in f.channels().items()}
    except Exception as e:  # OpenEXR raises plain exceptions for unreadable files
        raise BadInput(f"{path}: not an OpenEXR file this host can read: {e}")


def write_exr(path, channels):
    header = {"compression": OpenEXR.ZIP_COMPRESSION, "type": OpenEXR.scanlineimage}
    data = {name: np.ascontiguousarray(v, dtype=np.float32) for name, v in channels.items()}
    with OpenEXR.File(header, data) as f:
        f.write(str(path))


def load_json(path, what):
    try:
        return json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, ValueError) as e:
        raise BadInput(f"{path}: cannot read the {what}: {e}")


def size_of(divisors, resolution, width, height):
    # reflection.json host.resolutions.divisors: G-buffer texels per texel along x and along y;
    # sizes round up.
    if resolution not in divisors:
        raise BadInput(f"resolution {resolution!r} is not in host.resolutions.divisors")
    dx, dy = divisors[resolution]
    return (-(-width // dx), -(-height // dy))


def input_texels(folder, gb, name, width, height):
    """The input texture `name` as gbuffer.json says: its file's channels in r, g, b, a."""
    entry = gb["textures"].get(name)
    if entry is None:
        raise BadInput(f"{folder}/gbuffer.json names no `{name}` texture, which the variant reads")
    path = folder / entry["file"]
    channels = read_exr(path)
    texels = np.empty((height, width, 4), np.float32)
    texels[...] = np.asarray(entry["fill"], np.float32)
    for i, c in enumerate(entry["channels"]):
        if c in channels:
            if channels[c].shape != (height, width):
                raise BadInput(f"{path}: is {channels[c].shape[1]}x{channels[c].shape[0]}, not {width}x{height}")
            texels[..., i] = channels[c]
    return texels


def uniform_bytes(block, values):
    """The uniform block: each field at its offset, f32 little-endian, matrices column-major."""
    data = bytearray(max(block["size"], 16))
    for f in block["fields"]:
        v = values.get(f["name"])
        if v is None:
            v = [f["default"]] if f["default"] is not None else None
        if v is None:
            raise BadInput(f"uniform `{f['name']}` has no default and gbuffer.json gives no value")
        count = {"f32": 1, "mat4x4<f32>": 16}.get(f["type"])
        if count is None or len(v) != count:
            raise BadInput(f"uniform `{f['name']}` ({f['type']}) cannot take {len(v)} values")
        data[f["offset"] : f["offset"] + 4 * count] = np.asarray(v, "<f4").tobytes()
    return bytes(data)


DEVICES = {}


def request_device(f16):
    # One device per feature set for a whole batch: adapter and device creation cost more than a run.
    if f16 not in DEVICES:
        DEVICES[f16] = new_device(f16)
    return DEVICES[f16]


def new_device(f16):
    adapter = utils.request_adapter_sync(w.WGPUPowerPreference_HighPerformance)
    info = w.WGPUAdapterInfo()
    w.wgpuAdapterGetInfo(adapter, info)
    name = utils.from_wgpu_str(info.device) or utils.from_wgpu_str(info.description)
    return utils.request_device_sync(adapter, [w.WGPUFeatureName_ShaderF16] if f16 else []), name


def run(variant_dir, folder, out):
    variant_dir, folder, out = Path(variant_dir), Path(folder), Path(out)
    r = load_json(variant_dir / "reflection.json", "reflection.json")
    if r.get("schema_version") != SCHEMA_VERSION:
        raise BadInput(f"{variant_dir}/reflection.json is schema {r.get('schema_version')}; this host reads {SCHEMA_VERSION}")
    gb = load_json(folder / "gbuffer.json", "resolved G-buffer descriptor (written by `ssaogen gbuffer --exr`)")
    host = r["host"]
    convention = {k: host["inputs"][k] for k in ("depth", "normals", "origin", "ndc_y")}
    if r["choices"].get("ao") != "Off" and convention != gb["inputs"]:
        raise BadInput(f"{folder} holds inputs {gb['inputs']} but {r['variant']} reads {convention}")
    width, height = gb["width"], gb["height"]
    bottom_first = host["inputs"]["origin"] == "BottomLeft"
    textures = {t["name"]: t for t in r["textures"]}

    f16 = r["precision"]["targets"]["wgsl"]["ao_math"] == "f16"
    device, adapter_name = request_device(f16)
    queue = w.wgpuDeviceGetQueue(device)
    keep = Keep()
    source = (variant_dir / r["files"]["wgsl"]).read_text(encoding="utf-8")
    module = utils.create_shader_module(device, source)

    def make_texture(name, fmt, tw, th, usage):
        desc = w.WGPUTextureDescriptor()
        desc.label = keep.str(name)
        desc.usage = usage
        desc.dimension = w.WGPUTextureDimension_2D
        desc.size = w.WGPUExtent3D(tw, th, 1)
        desc.format = FORMATS[fmt][0]
        desc.mipLevelCount = 1
        desc.sampleCount = 1
        return checked(device, f"texture {name} ({fmt})", lambda: w.wgpuDeviceCreateTexture(device, desc))

    def upload(texture, data, tw, th, texel):
        dst = w.WGPUImageCopyTexture()
        dst.texture = texture
        dst.aspect = w.WGPUTextureAspect_All
        layout = w.WGPUTextureDataLayout()
        layout.bytesPerRow = tw * texel
        layout.rowsPerImage = th
        buf = (ctypes.c_uint8 * len(data)).from_buffer_copy(data)
        w.wgpuQueueWriteTexture(queue, dst, buf, len(data), layout, w.WGPUExtent3D(tw, th, 1))

    # Inputs: uploaded in their reflection format; texture row 0 is the image's bottom for BottomLeft.
    gpu_textures, sizes = {}, {}
    for t in r["textures"]:
        if t["role"] != "input":
            continue
        texels = input_texels(folder, gb, t["name"], width, height)
        if bottom_first:
            texels = texels[::-1]
        tex = make_texture(t["name"], t["format"], width, height, w.WGPUTextureUsage_TextureBinding | w.WGPUTextureUsage_CopyDst)
        upload(tex, encode(texels, t["format"]), width, height, FORMATS[t["format"]][1])
        gpu_textures[t["name"]] = tex
        sizes[t["name"]] = (width, height)
    for p in r["passes"]:
        t = textures[p["writes"]]
        tw, th = size_of(host["resolutions"]["divisors"], p["target_size"], width, height)
        usage = w.WGPUTextureUsage_RenderAttachment | w.WGPUTextureUsage_TextureBinding | w.WGPUTextureUsage_CopySrc
        gpu_textures[p["writes"]] = make_texture(p["writes"], t["format"], tw, th, usage)
        sizes[p["writes"]] = (tw, th)
    unused_fmt = host["bind_group"]["unused_texture"]
    unused = make_texture("unused binding", unused_fmt, 1, 1, w.WGPUTextureUsage_TextureBinding)

    block = r["uniform_block"]
    uniforms = None
    if block is not None:
        data = uniform_bytes(block, gb["uniforms"])
        uniforms = utils.create_buffer(device, len(data), w.WGPUBufferUsage_Uniform | w.WGPUBufferUsage_CopyDst)
        utils.write_buffer(device, uniforms, 0, data)

    # One bind group layout with every binding, for every pass (host.bind_group).
    bindings = sorted(r["bindings"], key=lambda b: (b["wgsl"]["group"], b["wgsl"]["binding"]))
    entries = []
    for b in bindings:
        e = w.WGPUBindGroupLayoutEntry()
        e.binding = b["wgsl"]["binding"]
        e.visibility = w.WGPUShaderStage_Fragment if b["webgpu"]["visibility"] == ["fragment"] else 0
        if b["webgpu"]["type"] == "buffer":
            e.buffer.type = w.WGPUBufferBindingType_Uniform
            e.buffer.minBindingSize = b["webgpu"]["min_binding_size"]
        else:
            if (b["webgpu"]["sample_type"], b["webgpu"]["view_dimension"]) != ("unfilterable-float", "2d"):
                raise BadInput(f"binding {b['name']} has a type this host does not create: {b['webgpu']}")
            e.texture.sampleType = w.WGPUTextureSampleType_UnfilterableFloat
            e.texture.viewDimension = w.WGPUTextureViewDimension_2D
            e.texture.multisampled = int(b["webgpu"]["multisampled"])
        entries.append(e)
    bgl_desc = w.WGPUBindGroupLayoutDescriptor()
    bgl_desc.entryCount = len(entries)
    bgl_desc.entries = keep.array(w.WGPUBindGroupLayoutEntry, entries)
    bgl = checked(device, "bind group layout", lambda: w.wgpuDeviceCreateBindGroupLayout(device, bgl_desc))
    pl_desc = w.WGPUPipelineLayoutDescriptor()
    pl_desc.bindGroupLayoutCount = 1
    pl_desc.bindGroupLayouts = keep.array(w.WGPUBindGroupLayout, [bgl])
    pipeline_layout = checked(device, "pipeline layout", lambda: w.wgpuDeviceCreatePipelineLayout(device, pl_desc))

    def view(texture):
        return w.wgpuTextureCreateView(texture, None)

    draw = host["draw"]
    passes = []
    for p in r["passes"]:
        reads = {rd["binding"]: rd["texture"] for rd in p["reads"]}
        group_entries = []
        for b in bindings:
            e = w.WGPUBindGroupEntry()
            e.binding = b["wgsl"]["binding"]
            if b["webgpu"]["type"] == "buffer":
                e.buffer = uniforms
                e.offset = 0
                e.size = block["size"]
            else:
                e.textureView = view(gpu_textures[reads[b["name"]]] if b["name"] in reads else unused)
            group_entries.append(e)
        bg_desc = w.WGPUBindGroupDescriptor()
        bg_desc.layout = bgl
        bg_desc.entryCount = len(group_entries)
        bg_desc.entries = keep.array(w.WGPUBindGroupEntry, group_entries)
        bind_group = checked(device, f"pass {p['name']} bind group", lambda: w.wgpuDeviceCreateBindGroup(device, bg_desc))

        target = w.WGPUColorTargetState()
        target.format = FORMATS[textures[p["writes"]]["format"]][0]
        target.writeMask = w.WGPUColorWriteMask_All
        fragment = w.WGPUFragmentState()
        fragment.module = module
        fragment.entryPoint = keep.str(p["fragment"])
        fragment.targetCount = 1
        fragment.targets = keep.array(w.WGPUColorTargetState, [target])
        desc = w.WGPURenderPipelineDescriptor()
        desc.label = keep.str(p["name"])
        desc.layout = pipeline_layout
        desc.vertex.module = module
        desc.vertex.entryPoint = keep.str(p["vertex"])
        desc.vertex.bufferCount = draw["vertex_buffers"]
        desc.primitive.topology = w.WGPUPrimitiveTopology_TriangleList
        desc.primitive.frontFace = w.WGPUFrontFace_CCW
        desc.primitive.cullMode = w.WGPUCullMode_None
        desc.multisample.count = 1
        desc.multisample.mask = 0xFFFFFFFF
        desc.fragment = ctypes.pointer(keep(fragment))
        pipeline = checked(device, f"pass {p['name']} pipeline", lambda: w.wgpuDeviceCreateRenderPipeline(device, desc))
        passes.append((p, pipeline, bind_group))

    encoder = utils.create_command_encoder(device)
    load_ops = {"load": w.WGPULoadOp_Load}
    if host["targets"]["load_op"] not in load_ops:
        raise BadInput(f"host.targets.load_op {host['targets']['load_op']!r}: this host knows {sorted(load_ops)}")
    load_op = load_ops[host["targets"]["load_op"]]
    for p, pipeline, bind_group in passes:
        attachment = w.WGPURenderPassColorAttachment()
        attachment.view = view(gpu_textures[p["writes"]])
        attachment.depthSlice = 0xFFFFFFFF  # WGPU_DEPTH_SLICE_UNDEFINED: a 2D target
        attachment.loadOp = load_op
        attachment.storeOp = w.WGPUStoreOp_Store
        rp_desc = w.WGPURenderPassDescriptor()
        rp_desc.label = keep.str(p["name"])
        rp_desc.colorAttachmentCount = 1
        rp_desc.colorAttachments = keep.array(w.WGPURenderPassColorAttachment, [attachment])
        rp = w.wgpuCommandEncoderBeginRenderPass(encoder, rp_desc)
        w.wgpuRenderPassEncoderSetPipeline(rp, pipeline)
        w.wgpuRenderPassEncoderSetBindGroup(rp, 0, bind_group, 0, None)
        w.wgpuRenderPassEncoderDraw(rp, draw["vertex_count"], draw["instance_count"], 0, 0)
        w.wgpuRenderPassEncoderEnd(rp)

    # Read back every target that a result names (rows padded to 256 bytes for the copy).
    res = r["results"]
    wanted = sorted({v for v in res.values() if v is not None})
    readbacks = {}
    for name in wanted:
        fmt = textures[name]["format"]
        tw, th = sizes[name]
        row = (tw * FORMATS[fmt][1] + 255) // 256 * 256
        buf = utils.create_buffer(device, row * th, w.WGPUBufferUsage_MapRead | w.WGPUBufferUsage_CopyDst)
        src = w.WGPUImageCopyTexture()
        src.texture = gpu_textures[name]
        src.aspect = w.WGPUTextureAspect_All
        dst = w.WGPUImageCopyBuffer()
        dst.buffer = buf
        dst.layout.bytesPerRow = row
        dst.layout.rowsPerImage = th
        w.wgpuCommandEncoderCopyTextureToBuffer(encoder, src, dst, w.WGPUExtent3D(tw, th, 1))
        readbacks[name] = (buf, row, fmt, tw, th)
    commands = checked(device, "command encoder", lambda: utils.command_encoder_finish(encoder))
    checked(device, "submit", lambda: utils.submit(device, [commands]))
    utils.sync(device)
    images = {}
    for name, (buf, row, fmt, tw, th) in readbacks.items():
        size = row * th
        utils.map_buffer(buf, size)
        ptr = w.wgpuBufferGetConstMappedRange(buf, 0, size)
        raw = ctypes.string_at(ptr, size)
        w.wgpuBufferUnmap(buf)
        texel = FORMATS[fmt][1]
        data = b"".join(raw[y * row : y * row + tw * texel] for y in range(th))
        img = decode(data, fmt, tw, th)
        images[name] = img[::-1] if bottom_first else img  # image order again

    write_outputs(out, r, images)
    return adapter_name


def write_outputs(out, r, images):
    """The files `ssaogen render` writes (as EXR), from the textures reflection.json names."""
    out.mkdir(parents=True, exist_ok=True)
    res = r["results"]
    textures = {t["name"]: t for t in r["textures"]}

    def occlusion(name):
        # AO textures hold occlusion in r, or in a when they are rgba (bleed or the bent normal).
        img = images[name]
        return img[..., 3] if textures[name]["format"] == "rgba32float" else img[..., 0]

    one = np.float32(1.0)
    if res["ao"] is not None:
        write_exr(out / "visibility.exr", {"Y": one - occlusion(res["ao"])})
        write_exr(out / "visibility_raw.exr", {"Y": one - occlusion(res["ao_raw"])})
    if res["final_color"] is not None:
        final = images[res["final_color"]]
        write_exr(out / "final.exr", {c: final[..., i] for i, c in enumerate("RGBA")})
    if res["visibility"] is not None:
        v = images[res["visibility"]]
        write_exr(out / "visibility_output.exr", {c: v[..., i] for i, c in enumerate("RGBA")})
    for key, file in (("bent_normal", "bent_normal.exr"), ("bleed", "bleed.exr")):
        if res[key] is not None:
            rgb = images[res[key]]
            write_exr(out / file, {"R": rgb[..., 0], "G": rgb[..., 1], "B": rgb[..., 2], "A": np.ones_like(rgb[..., 0])})


def run_one(variant_dir, folder, out):
    """One run, reported on stdout; its exit status."""
    try:
        adapter = run(variant_dir, folder, out)
    except BadInput as e:
        print(f"error: {variant_dir}: {e}", file=sys.stderr)
        return 2
    except (RuntimeError, AssertionError) as e:
        print(f"error: {variant_dir}: Dawn: {e}", file=sys.stderr)
        return 1
    print(f"dawn: {Path(variant_dir).name} on {adapter} -> {out}", flush=True)
    return 0


def main(argv):
    if len(argv) == 2 and argv[0] == "--batch":
        try:
            lines = Path(argv[1]).read_text(encoding="utf-8").splitlines()
        except OSError as e:
            print(f"error: {argv[1]}: {e}", file=sys.stderr)
            return 2
        jobs = [line.split("\t") for line in lines if line.strip()]
        if any(len(j) != 3 for j in jobs):
            print(f"error: {argv[1]}: every line is VARIANT_DIR<tab>GBUFFER_FOLDER<tab>OUT_DIR", file=sys.stderr)
            return 2
        return max([run_one(*j) for j in jobs], default=0)
    if len(argv) != 3:
        print(__doc__, file=sys.stderr)
        return 2
    return run_one(*argv)


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
