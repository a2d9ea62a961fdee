"""Run WGSL and HLSL compute shaders for real through wgpu-py on Mesa lavapipe (Vulkan on the CPU;
Debian mesa-vulkan-drivers) without a window or a GPU. HLSL goes through glslang's HLSL front end
to SPIR-V (glslangValidator -D -V), which wgpu-py takes as a shader module (naga's SPIR-V front end
reads it). Creating a shader module validates it: naga's WGSL (or SPIR-V) front end and validator
raise on any error, so a module that builds is valid WGSL."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import numpy as np
import pytest

WORKGROUP = 64


def wgpu_device():
    """A wgpu device on a Vulkan adapter (lavapipe here; a GPU where there is one), else a skip."""
    wgpu = pytest.importorskip("wgpu")
    try:
        adapter = wgpu.gpu.request_adapter_sync(power_preference="high-performance")
    except Exception as exc:  # no adapter at all (no Vulkan ICD, no GL)
        pytest.skip(f"no WebGPU adapter through wgpu-native: {exc}")
    if adapter is None or adapter.info["backend_type"] != "Vulkan":
        found = None if adapter is None else adapter.info["backend_type"]
        pytest.skip(f"no Vulkan adapter for wgpu (found {found}); install mesa-vulkan-drivers")
    return adapter.request_device_sync()


def wgsl_module(device, source: str):
    """device.create_shader_module(code=WGSL): raises on invalid WGSL (naga's validation)."""
    return device.create_shader_module(code=source)


def hlsl_to_spirv(
    source: str, tmp: Path, entry: str = "main", stage: str = "comp", include_dirs=()
) -> bytes:
    """HLSL -> SPIR-V with glslang's HLSL front end (the command docs/shaders.md gives);
    include_dirs: folders #include "..." searches (-I)."""
    exe = shutil.which("glslangValidator")
    if exe is None:
        pytest.skip("glslangValidator not found (Debian glslang-tools)")
    src, out = tmp / f"kernel.{stage}.hlsl", tmp / f"kernel.{stage}.spv"
    src.write_text(source)
    cmd = [exe, "-D", "-V", "-e", entry, "-S", stage, *[f"-I{d}" for d in include_dirs]]
    cmd += ["-o", str(out), str(src)]
    run = subprocess.run(cmd, capture_output=True, text=True)
    if run.returncode != 0:
        raise AssertionError(f"glslangValidator failed:\n{run.stdout}{run.stderr}")
    return out.read_bytes()


def wgsl_compute_source(snippet: str, body: str, n_items: int) -> str:
    """A compute module: `body` (WGSL statements using i: u32, inp, outp) once per item."""
    return f"""@group(0) @binding(0) var<storage, read> inp: array<f32>;
@group(0) @binding(1) var<storage, read_write> outp: array<f32>;
{snippet}
@compute @workgroup_size({WORKGROUP})
fn main(@builtin(global_invocation_id) gid: vec3<u32>) {{
  let i = gid.x;
  if (i >= {n_items}u) {{
    return;
  }}
  {body}
}}
"""


def hlsl_compute_source(snippet: str, body: str, n_items: int) -> str:
    """A compute shader: `body` (HLSL statements using uint i, inp[], outp[]) once per item."""
    return f"""StructuredBuffer<float> inp : register(t0);
RWStructuredBuffer<float> outp : register(u1);
{snippet}
[numthreads({WORKGROUP}, 1, 1)]
void main(uint3 gid : SV_DispatchThreadID) {{
  uint i = gid.x;
  if (i >= {n_items}u) return;
  {body}
}}
"""


def dispatch(device, module, inputs: np.ndarray, n_items: int, n_out: int) -> np.ndarray:
    """Run `module`'s entry point main with inp at binding 0 and outp (n_items x n_out floats) at
    binding 1 of group 0; returns outp."""
    import wgpu

    data = np.ascontiguousarray(inputs, dtype=np.float32)
    buf_in = device.create_buffer_with_data(data=data, usage=wgpu.BufferUsage.STORAGE)
    size = n_items * n_out * 4
    buf_out = device.create_buffer(
        size=size, usage=wgpu.BufferUsage.STORAGE | wgpu.BufferUsage.COPY_SRC
    )
    # An explicit layout: "auto" drops a binding the compiler removed as unused (glslang does
    # for inputs a kernel ignores: cgaprt_sh1 is a constant).
    compute, storage = wgpu.ShaderStage.COMPUTE, wgpu.BufferBindingType
    layout = device.create_bind_group_layout(
        entries=[
            {"binding": 0, "visibility": compute, "buffer": {"type": storage.read_only_storage}},
            {"binding": 1, "visibility": compute, "buffer": {"type": storage.storage}},
        ]
    )
    pipeline = device.create_compute_pipeline(
        layout=device.create_pipeline_layout(bind_group_layouts=[layout]),
        compute={"module": module, "entry_point": "main"},
    )
    bind = device.create_bind_group(
        layout=layout,
        entries=[
            {"binding": 0, "resource": {"buffer": buf_in, "offset": 0, "size": data.nbytes}},
            {"binding": 1, "resource": {"buffer": buf_out, "offset": 0, "size": size}},
        ],
    )
    encoder = device.create_command_encoder()
    cpass = encoder.begin_compute_pass()
    cpass.set_pipeline(pipeline)
    cpass.set_bind_group(0, bind)
    cpass.dispatch_workgroups((n_items + WORKGROUP - 1) // WORKGROUP, 1, 1)
    cpass.end()
    device.queue.submit([encoder.finish()])
    out = device.queue.read_buffer(buf_out)
    return np.frombuffer(out, dtype=np.float32).reshape(n_items, n_out).copy()
