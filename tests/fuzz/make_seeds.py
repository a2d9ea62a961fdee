"""Writes the fuzz seed corpus into tests/fuzz/seeds/<target>/ (small valid files of every format,
plus a few near-misses). Run from anywhere: `.venv/bin/python tests/fuzz/make_seeds.py`."""

from __future__ import annotations

import gzip
import json
import shutil
import struct
import tempfile
from pathlib import Path

import numpy as np

SEEDS = Path(__file__).resolve().parent / "seeds"
REPO = Path(__file__).resolve().parents[2]

TETRA_V = [(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)]
TETRA_F = [(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)]


def obj(normals: bool) -> bytes:
    lines = ["# tetrahedron"] + [f"v {x} {y} {z}" for x, y, z in TETRA_V]
    if normals:
        lines += [f"vn {x} {y} {z}" for x, y, z in [(0, 0, -1), (1, 0, 0), (0, 1, 0), (0, 0, 1)]]
        lines += ["f " + " ".join(f"{i + 1}//{i + 1}" for i in f) for f in TETRA_F]
    else:
        lines += ["o part", "f " + " ".join(str(i + 1) for i in TETRA_F[0])] + [
            "f " + " ".join(str(i + 1) for i in f) for f in TETRA_F[1:]
        ]
    return ("\n".join(lines) + "\n").encode()


def ply_ascii() -> bytes:
    head = [
        "ply",
        "format ascii 1.0",
        f"element vertex {len(TETRA_V)}",
        "property float x",
        "property float y",
        "property float z",
        f"element face {len(TETRA_F)}",
        "property list uchar int vertex_indices",
        "end_header",
    ]
    body = [f"{x} {y} {z}" for x, y, z in TETRA_V] + [f"3 {a} {b} {c}" for a, b, c in TETRA_F]
    return ("\n".join(head + body) + "\n").encode()


def ply_binary() -> bytes:
    head = (
        "ply\nformat binary_little_endian 1.0\n"
        f"element vertex {len(TETRA_V)}\nproperty float x\nproperty float y\nproperty float z\n"
        "property float nx\nproperty float ny\nproperty float nz\n"
        f"element face {len(TETRA_F)}\nproperty list uchar int vertex_indices\nend_header\n"
    ).encode()
    body = b"".join(struct.pack("<6f", *v, 0, 0, 1) for v in TETRA_V)
    body += b"".join(struct.pack("<B3i", 3, *f) for f in TETRA_F)
    return head + body


def hdr(width=4, height=2) -> bytes:
    head = f"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y {height} +X {width}\n".encode()
    return head + bytes([128, 64, 32, 129] * (width * height))


def pfm(width=4, height=2, channels=3) -> bytes:
    tag = b"PF" if channels == 3 else b"Pf"
    data = np.linspace(0, 1, width * height * channels, dtype="<f4")
    return tag + f"\n{width} {height}\n-1.0\n".encode() + data.tobytes()


def exr(path: Path, width=4, height=2, compression="NO_COMPRESSION", half=False) -> None:
    import OpenEXR

    rgb = np.linspace(0, 1, width * height * 3, dtype=np.float16 if half else np.float32).reshape(
        height, width, 3
    )
    header = {"compression": getattr(OpenEXR, compression), "type": OpenEXR.scanlineimage}
    with OpenEXR.File(header, {"RGB": rgb}) as f:
        f.write(str(path))


def write(target: str, name: str, data: bytes) -> None:
    (SEEDS / target).mkdir(parents=True, exist_ok=True)
    (SEEDS / target / name).write_bytes(data)


def glb_seeds() -> None:
    """cgaprt export's own .glb files of the tetrahedron (2 bands): with and without a light. The
    one with the light, scene.glb, is also the viewer target's scene."""
    import cgaprt
    from cgaprt.io.mesh import Mesh

    v, f = np.array(TETRA_V, dtype=np.float32), np.array(TETRA_F, dtype=np.int64)
    t = cgaprt.bake(v, f, bands=2, samples=16, seed=0, progress=False, return_info=True)
    t.info["mesh_up"] = "z"
    mesh = Mesh(vertices=v, faces=f, normals=None, source="tetra")
    light = cgaprt.Coefficients(np.linspace(0.1, 1, 12).reshape(4, 3), source="seed")
    with tempfile.TemporaryDirectory() as tmp:
        cgaprt.export_gltf(Path(tmp) / "a.glb", mesh, t, light)
        cgaprt.export_gltf(Path(tmp) / "b.glb", mesh, t)
        write("glb", "scene.glb", (Path(tmp) / "a.glb").read_bytes())
        write("glb", "no_light.glb", (Path(tmp) / "b.glb").read_bytes())


def job_seeds() -> None:
    """bake-many job files in the documented form (cgaprt/cli/bake_many.py) and near-misses."""
    write(
        "jobs",
        "documented.toml",
        b'[defaults]\nmode = "interreflected"\nsamples = 1024\n\n[[asset]]\nname = "bunny"\n'
        b'mesh = "bunny.ply"\nbounces = 2\n\n[[asset]]\nmesh = "builtin:demo"\nup = "y"\n'
        b"albedo = 0.5\nseed = 3\nrepair = false\nbands = 4\n",
    )
    write("jobs", "date.toml", b'[[asset]]\nmesh = "builtin:sphere"\nsamples = 1979-05-27\n')
    write("jobs", "empty_mesh.toml", b'[[asset]]\nmesh = ""\n[[asset]]\nmesh = "a.obj"\n')
    write(
        "jobs",
        "duplicates.toml",
        b'[[asset]]\nmesh = "a.ply"\n[[asset]]\nmesh = "b/a.ply"\n[[asset]]\nname = "c"\n'
        b'mesh = "x.glb"\nalbedo = nan\nmode = "shadowed"\n',
    )


def viewer_seeds() -> None:
    """Requests a browser sends the viewer (target port 8123) and what a rebinding page sends."""
    for name, target, host in [
        ("page", "/", "127.0.0.1:8123"),
        ("config", "/config.json", "localhost:8123"),
        ("glsl", "/glsl/sh_eval.glsl?v=1", "127.0.0.1:8123"),
        ("scene", "/scene.glb", "127.0.0.1:8123"),
        ("rebinding", "/scene.glb", "evil.example.com:8123"),
        ("missing", "/nothing", "127.0.0.1:8123"),
    ]:
        write(
            "viewer",
            f"{name}.http",
            f"GET {target} HTTP/1.1\r\nHost: {host}\r\nUser-Agent: seed\r\n"
            "Accept: */*\r\nConnection: keep-alive\r\n\r\n".encode(),
        )
    write("viewer", "head.http", b"HEAD /viewer.js HTTP/1.0\r\nHost: localhost:8123\r\n\r\n")
    write("viewer", "no_host.http", b"GET / HTTP/1.0\r\n\r\n")


def main() -> None:
    shutil.rmtree(SEEDS, ignore_errors=True)
    for name in ("sh_eval", "sh_rotate", "sh_rotate_paper"):
        write("spec", f"{name}.cga", (REPO / "specs" / f"{name}.cga").read_bytes())
    write(
        "spec",
        "macro.cga",
        b"input x : scalar;\nconstant c = 1/2;\nf = { t = _P(1) * c; t + _P(2) }\n"
        b"?y = f(x, 3) ^ e1;\n?z = *~(e1 ^ e2) . e3;\n",
    )
    write(
        "spec",
        "vector.cga",
        b"input s : unit vector;\ninput R : rotor;\n?v = R * s * ~R;\n?n = sqrt(abs(s . s));\n",
    )
    write("obj", "tetra.obj", obj(False))
    write("obj", "tetra_normals.obj", obj(True))
    write("ply", "tetra_ascii.ply", ply_ascii())
    write("ply", "tetra_binary.ply", ply_binary())
    write("ply_gz", "tetra_ascii.ply.gz", gzip.compress(ply_ascii(), mtime=0))
    write("ply_gz", "tetra_binary.ply.gz", gzip.compress(ply_binary(), mtime=0))
    write("hdr", "flat.hdr", hdr())
    write("pfm", "rgb.pfm", pfm())
    write("pfm", "grey.pfm", pfm(channels=1))
    from cgaprt.io.coefficients import Coefficients, write_coefficients
    from cgaprt.io.transfer import save_transfer

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        exr(tmp / "a.exr")
        exr(tmp / "b.exr", compression="ZIP_COMPRESSION", half=True)
        write("exr", "float_none.exr", (tmp / "a.exr").read_bytes())
        write("exr", "half_zip.exr", (tmp / "b.exr").read_bytes())
        c = Coefficients(np.linspace(-1, 1, 27).reshape(9, 3), cs_phase=False, source="seed")
        write_coefficients(tmp / "c.json", c)
        write("coefficients", "bands3.json", (tmp / "c.json").read_bytes())
        write(
            "coefficients",
            "bands1.json",
            json.dumps(
                {
                    "format": "cgaprt-sh-coefficients",
                    "version": 1,
                    "bands": 1,
                    "coefficients": [[1, 1, 1]],
                }
            ).encode(),
        )
        from cgaprt.io.mesh import mesh_hash

        v, f = np.array(TETRA_V, dtype=np.float32), np.array(TETRA_F, dtype=np.int64)
        info = {
            "mode": "unshadowed",
            "cs_phase": False,
            "mesh_hash": mesh_hash(v, f),
            "samples": 0,
            "seed": 0,
            "bounces": 0,
            "albedo": 1.0,
        }
        save_transfer(tmp / "t.npz", np.linspace(0, 1, 4 * 4, dtype=np.float32).reshape(4, 4), info)
        write("transfer", "bands2.npz", (tmp / "t.npz").read_bytes())
    glb_seeds()
    job_seeds()
    viewer_seeds()
    (SEEDS.parent / "crashes").mkdir(exist_ok=True)
    total = sum(p.stat().st_size for p in SEEDS.rglob("*") if p.is_file())
    print(
        f"wrote {sum(1 for p in SEEDS.rglob('*') if p.is_file())} seeds, {total} bytes, into "
        f"{SEEDS}"
    )


if __name__ == "__main__":
    main()
