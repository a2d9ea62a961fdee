"""Digests of every kind of kernel output, for comparing instruction-set levels and CPUs (issue N).

Run as a script (`python tests/support/isa_digest.py [SAVE.npz]`, with CGAPRT_ISA set or not,
natively or
under qemu-x86_64 -cpu ...): prints one JSON object {"level": ..., output name: sha256 of its
bytes};
with SAVE.npz, also writes the rotation outputs there (they may differ between levels within a
bound: ``FUSED`` below). Inputs are fixed and small: a second natively, about 15 s of CPU under
qemu.
"""

import hashlib
import json
import sys

import cgaprt
import numpy as np
from cgaprt.apps import assets


def _digest(a) -> str:
    return hashlib.sha256(np.ascontiguousarray(a).tobytes()).hexdigest()[:24]


# The rounding rule (docs/portability.md): the generated rotation kernels fuse multiply-adds at the
# levels that have FMA, so rotation outputs agree bit for bit among those levels and differ from
# baseline within ROTATION_BOUND; every other output is bit-identical at every level.
FUSED = {"baseline": False, "avx2": True, "avx512": True}


def is_rotation(name: str) -> bool:
    return name.startswith("rotate_")


def digests(saved=None) -> dict:
    """{"level": ..., name: digest}; rotation outputs also go into ``saved`` (a dict) when given."""
    rng = np.random.default_rng(7)
    out = {"level": cgaprt.ISA_LEVEL}
    d = rng.normal(size=(1000, 3))
    d /= np.linalg.norm(d, axis=1, keepdims=True)
    for bands in (3, 5, 8):
        out[f"sh_eval_{bands}"] = _digest(cgaprt.sh_eval(d, bands))
    q = rng.normal(size=(257, 4))
    for dtype in (np.float32, np.float64):
        for bands in (3, 4, 5, 6, 8):
            c = rng.normal(size=(257, bands * bands, 3)).astype(dtype)
            for method in ("exact", "paper"):
                name = f"rotate_{method}_{bands}_{np.dtype(dtype).name}"
                for suffix, coeffs, rotor in (
                    ("_batch", c, q),
                    ("_one", c[0, :, 0], q[0]),
                    ("_one_rgb", c[0], q[0]),
                ):
                    rotated = cgaprt.rotate(coeffs, rotor.astype(dtype), method=method)
                    out[name + suffix] = _digest(rotated)
                    if saved is not None:
                        saved[name + suffix] = rotated
                        saved[name + suffix + "_input"] = coeffs
    image = rng.random((32, 64, 3)).astype(np.float32)
    light = cgaprt.project_envmap(image, 3, layout="latlong")
    out["project_envmap"] = _digest(light)
    # A small scene (a sphere on a plane, 753 vertices): the demo scene's 15,313 took most of a
    # two-minute run under qemu.
    v, f = assets._merge([assets.plane(1.5, 21), assets.uv_sphere((0, 0, 0.6), 0.5, 24, 13)])
    for mode, bounces in (("unshadowed", 1), ("shadowed", 1), ("interreflected", 1)):
        t = cgaprt.bake(
            v,
            f,
            bands=3,
            mode=mode,
            samples=64,
            bounces=bounces,
            progress=False,
            threads=2,
        )
        out[f"bake_{mode}"] = _digest(t)
        out[f"shade_{mode}"] = _digest(cgaprt.shade(t, light))
    return out


if __name__ == "__main__":
    arrays = {} if len(sys.argv) > 1 else None
    print(json.dumps(digests(arrays)))
    if arrays is not None:
        np.savez(sys.argv[1], **arrays)
