"""What the command line (and a bake-many job file) names, read and checked: meshes (a file, or
builtin:demo / builtin:sphere), lights (an environment image, or builtin:paper), transfer files, and
the bake of a mesh file. Each gives a one-line error naming the file or the name.

Conventions here: RGB light coefficients are (n^2, 3) float64 WITHOUT the Condon-Shortley phase
unless a cs_phase argument says otherwise; rotors are (w, x, y, z) quaternions,
R = w - x e23 - y e31 - z e12, rotating the function: g(s) = f(R^-1 s).
"""

from __future__ import annotations

import dataclasses
import os
from typing import Sequence

import numpy as np

from ..apps import assets, lights
from ..core.conventions import bands_from_count
from ..core.projection import project_function
from ..core.rotate import rotate
from ..core.rotor import Rotor
from ..io.coefficients import as_rgb
from ..io.envmap import project_envmap as _project_envmap
from ..io.mesh import Mesh, checked_mesh, default_up, to_z_up
from ..io.mesh import load_mesh as _load_mesh
from ..io.transfer import Transfer, save_transfer
from ..io.transfer import load_transfer as _load_transfer
from ..prt.bake import bake

BUILTIN_MESHES = {"demo": assets.demo_scene, "sphere": assets.unit_sphere}
ALBEDO_FROM_FILE = "file"  # `cgaprt bake --albedo file`: the mesh file's vertex colours


def project_light(
    spec: str, bands: int, layout: str | None = None, cs_phase: bool = False
) -> tuple[np.ndarray, str]:
    """(n^2, 3) coefficients and a source text of a light named on the command line: an
    environment image file, or builtin:paper (the paper's equation 29, corrected)."""
    if spec.startswith("builtin:"):
        name = spec.split(":", 1)[1]
        if name != "paper":
            raise ValueError(f"unknown built-in light {spec!r} (known: builtin:paper)")
        coeffs = project_function(
            lights.paper_light,
            int(bands),
            cs_phase=bool(cs_phase),
            samples=lights.PAPER_LIGHT_SAMPLES,
        )
        return as_rgb(
            coeffs, "projected coefficients"
        ), "builtin:paper (the paper's equation 29, corrected)"
    return project_envmap(spec, bands, layout=layout, cs_phase=cs_phase), os.path.abspath(spec)


def project_envmap(
    path: str | os.PathLike, bands: int, layout: str | None = None, cs_phase: bool = False
) -> np.ndarray:
    """SH coefficients (n^2, 3) of an environment image file (HDR, EXR, PNG...)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"environment map {p!r} does not exist")
    return as_rgb(
        _project_envmap(p, int(bands), layout=layout, cs_phase=bool(cs_phase)),
        f"coefficients of {p!r}",
    )


def load_mesh(path: str | os.PathLike, with_parts: bool = False):
    """Read a mesh file (OBJ, PLY, PLY.gz, glTF, ...) as stored (the commands turn it z-up
    themselves, cgaprt.io.mesh.to_z_up) and check every value (cgaprt.io.mesh.checked_mesh; the
    file's colours, when it has some, are kept as Mesh.colours); with ``with_parts`` also return
    the scene's cgaprt.MeshPart tuple (empty for a single mesh)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"mesh file {p!r} does not exist")
    m = _load_mesh(p, up="z")
    mesh = checked_mesh(m.vertices, m.faces, m.normals, f"mesh {p!r}")
    if m.colours is not None:
        c = np.asarray(m.colours, dtype=np.float32)
        if c.shape != m.vertices.shape or not np.all((c >= 0) & (c <= 1)):
            raise ValueError(f"mesh {p!r}: colours must be (V, 3), finite, in [0, 1]")
        mesh = dataclasses.replace(mesh, colours=c)
    return (mesh, m.parts) if with_parts else mesh


def load_mesh_spec(spec: str, with_parts: bool = False):
    """A mesh named on the command line or in a job file: a mesh file (see load_mesh), or
    builtin:demo / builtin:sphere."""
    if spec.startswith("builtin:"):
        name = spec.split(":", 1)[1]
        if name not in BUILTIN_MESHES:
            raise ValueError(
                f"unknown built-in mesh {spec!r} (known: builtin:demo, builtin:sphere)"
            )
        mesh = BUILTIN_MESHES[name]()
        return (mesh, ()) if with_parts else mesh
    return load_mesh(spec, with_parts=with_parts)


def load_transfer(path: str | os.PathLike, mesh: Mesh | None = None) -> Transfer:
    """Read a transfer file (cgaprt.load_transfer) and check it: finite, (V, n^2) or RGB
    (V, n^2, 3); with `mesh`, baked for it (vertex count and mesh hash)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"transfer file {p!r} does not exist")
    t = _load_transfer(p, mesh=None if mesh is None else (mesh.vertices, mesh.faces))
    if not (t.coeffs.ndim == 2 or (t.coeffs.ndim == 3 and t.coeffs.shape[2] == 3)):
        raise ValueError(
            f"transfer file {p!r}: expected shape (V, n^2) or RGB (V, n^2, 3), got {t.coeffs.shape}"
        )
    bands_from_count(t.coeffs.shape[1], f"transfer file {p!r}")
    if not np.all(np.isfinite(t.coeffs)):
        raise ValueError(f"transfer file {p!r}: contains NaN or infinite values")
    if mesh is not None and t.coeffs.shape[0] != len(mesh.vertices):
        raise ValueError(
            f"transfer file {p!r} has {t.coeffs.shape[0]} vertices but the mesh has "
            f"{len(mesh.vertices)}"
        )
    return t


def bake_mesh_file(
    spec: str,
    output: str | os.PathLike,
    bands: int,
    mode: str,
    samples: int,
    bounces: int = 1,
    albedo: float | Sequence[float] | str = 1.0,
    seed: int = 0,
    up: str | None = None,
    progress: bool = True,
    scheduler=None,
    chunk_size: int | None = None,
    repair: bool = True,
):
    """`cgaprt bake` (and each bake-many entry): load the mesh or glTF scene `spec`, bring it from
    its up axis (default y for glTF, z otherwise) into the z-up light frame, bake and save the
    transfer atomically at `output`. albedo: a number, an (R, G, B) triple, or ALBEDO_FROM_FILE
    for the file's vertex colours (Mesh.colours); a colour that is not grey gives the RGB
    transfer (V, n^2, 3) (cgaprt.prt.colour). Returns (cgaprt.Transfer, the z-up mesh, its
    parts)."""
    up = up or default_up(spec)  # the same default as cgaprt.load_mesh: y for glTF, else z
    file_mesh, parts = load_mesh_spec(spec, with_parts=True)
    mesh = to_z_up(file_mesh, up)
    if isinstance(albedo, str):
        if albedo != ALBEDO_FROM_FILE:
            raise ValueError(
                f"albedo: expected a number, R,G,B or {ALBEDO_FROM_FILE!r}, got {albedo!r}"
            )
        if mesh.colours is None:
            raise ValueError(
                f"--albedo {ALBEDO_FROM_FILE}: mesh {spec!r} has no vertex colours (glTF "
                "COLOR_0 or a material baseColorFactor, OBJ/PLY vertex colours)"
            )
        albedo = mesh.colours
    t = bake(
        mesh.vertices,
        mesh.faces,
        normals=mesh.normals,
        bands=int(bands),
        mode=mode,
        samples=int(samples),
        bounces=int(bounces),
        albedo=albedo,
        seed=int(seed),
        progress=bool(progress),
        return_info=True,
        scheduler=scheduler,
        chunk_size=chunk_size,
        repair=repair,
    )
    expected = (len(mesh.vertices), bands * bands) + ((3,) if t.coeffs.ndim == 3 else ())
    if t.coeffs.shape != expected:
        raise RuntimeError(f"bake returned shape {t.coeffs.shape}, expected {expected}")
    t.info["mesh_up"] = up  # render and export re-apply it (the mesh hash is of the rotated mesh)
    if parts:
        t.info["parts"] = [p.to_dict() for p in parts]
    save_transfer(output, t)
    return t, mesh, parts


def rotate_light(
    coeffs: np.ndarray, q: Sequence[float], method: str = "exact", cs_phase: bool = False
) -> np.ndarray:
    """Rotate (n^2, 3) coefficients by the rotor q (w, x, y, z; normalised as cgaprt.Rotor) with
    cgaprt.rotate."""
    out = rotate(as_rgb(coeffs), Rotor.from_array(q), method=method, cs_phase=bool(cs_phase))
    return as_rgb(out, f"rotated coefficients ({method})")
