"""The one place where the command line, demo, visualisation and reproduction call cgaprt's
numerical API (projection, PRT bake, rotation, SH evaluation). Each wrapper normalises shapes and
conventions and gives a clear error if the call is not available in this build.

Conventions here: RGB light coefficients are (n^2, 3) float64 WITHOUT the Condon-Shortley phase
unless a cs_phase argument says otherwise; transfer matrices are (V, n^2) in cgaprt's default
convention (no CS phase); rotors are (w, x, y, z) quaternions, R = w - x e23 - y e31 - z e12,
rotating the function: g(s) = f(R^-1 s).
"""
from __future__ import annotations

import os
from typing import Any, Callable, Sequence

import numpy as np

from .assets import TriMesh
from .io_json import as_rgb


class MissingFeatureError(RuntimeError):
    """A part of cgaprt this command needs is not in this build."""


def _api(name: str) -> Any:
    import cgaprt

    fn = getattr(cgaprt, name, None)
    if fn is None:
        raise MissingFeatureError(f"cgaprt.{name} is not available in this build of cgaprt")
    return fn


# --- SH evaluation -------------------------------------------------------------------------------

def sh_eval(dirs: np.ndarray, bands: int, cs_phase: bool = False) -> np.ndarray:
    """(N, 3) unit directions -> (N, n^2) real orthonormal SH values."""
    return np.asarray(_api("sh_eval")(np.ascontiguousarray(dirs, dtype=np.float64), int(bands), cs_phase=bool(cs_phase)))


# --- projection ----------------------------------------------------------------------------------

def project_function(f: Callable[[np.ndarray], np.ndarray], bands: int, cs_phase: bool = False, **kw) -> np.ndarray:
    """SH coefficients (n^2, 3) of a light given as a function of (N, 3) unit directions
    (scalar (N,) or RGB (N, 3) values)."""
    return as_rgb(_api("project_function")(f, int(bands), cs_phase=bool(cs_phase), **kw), "projected coefficients")


# The paper's light has sharp edges: many quadrature directions keep its projection accurate to ~1e-5.
PAPER_LIGHT_SAMPLES = 200_000


def project_light(spec: str, bands: int, layout: str | None = None, cs_phase: bool = False) -> tuple[np.ndarray, str]:
    """(n^2, 3) coefficients and a source text of a light named on the command line: an
    environment image file, or builtin:paper (the paper's equation 29, corrected)."""
    if spec.startswith("builtin:"):
        name = spec.split(":", 1)[1]
        if name != "paper":
            raise ValueError(f"unknown built-in light {spec!r} (known: builtin:paper)")
        from . import lights

        return (project_function(lights.paper_light, bands, cs_phase=cs_phase, samples=PAPER_LIGHT_SAMPLES),
                "builtin:paper (the paper's equation 29, corrected)")
    return project_envmap(spec, bands, layout=layout, cs_phase=cs_phase), os.path.abspath(spec)


def project_envmap(path: str | os.PathLike, bands: int, layout: str | None = None, cs_phase: bool = False) -> np.ndarray:
    """SH coefficients (n^2, 3) of an environment image file (HDR, EXR, PNG...)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"environment map {p!r} does not exist")
    return as_rgb(_api("project_envmap")(p, int(bands), layout=layout, cs_phase=bool(cs_phase)), f"coefficients of {p!r}")


# --- meshes and transfer -------------------------------------------------------------------------

def to_z_up(mesh: TriMesh, up: str) -> TriMesh:
    """The mesh in cgaprt's z-up frame (the frame of the light's SH): a y-up mesh (OBJ, PLY and
    glTF files usually are) is rotated +90 degrees about x, (x, y, z) -> (x, -z, y)."""
    if up == "z":
        return mesh
    if up != "y":
        raise ValueError(f"up axis must be 'z' or 'y', got {up!r}")

    from .conventions import z_up_from_y_up

    def rot(a):
        return None if a is None else z_up_from_y_up(a)

    return mesh._replace(vertices=rot(np.asarray(mesh.vertices)), normals=rot(None if mesh.normals is None
                                                                             else np.asarray(mesh.normals)))


def check_mesh(vertices: Any, faces: Any, normals: Any = None, what: str = "mesh") -> TriMesh:
    """Validate and normalise a triangle mesh (finite vertices, in-range integer faces). Normals stay
    None when not given (the bake then computes them)."""
    v = np.asarray(vertices, dtype=np.float64)
    f = np.asarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] == 0:
        raise ValueError(f"{what}: vertices must have shape (V, 3) with V > 0, got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
        raise ValueError(f"{what}: faces must be triangles, shape (F, 3) with F > 0, got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        if not np.all(np.isfinite(f)) or np.any(f != np.round(f)):
            raise ValueError(f"{what}: face indices must be integers")
        f = f.astype(np.int64)
    if f.min() < 0 or f.max() >= len(v):
        raise ValueError(f"{what}: face indices out of range: found {int(f.min())}..{int(f.max())}, mesh has {len(v)} vertices")
    if not np.all(np.isfinite(v)):
        raise ValueError(f"{what}: vertices contain NaN or infinite coordinates")
    n = None
    if normals is not None:
        n = np.asarray(normals, dtype=np.float64)
        if n.shape != v.shape or not np.all(np.isfinite(n)):
            raise ValueError(f"{what}: normals must be finite with shape {v.shape}, got {n.shape}")
    return TriMesh(v, f.astype(np.int64), n)


def load_mesh(path: str | os.PathLike, with_parts: bool = False):
    """Read a mesh file (OBJ, PLY, PLY.gz, glTF, ...) through cgaprt.load_mesh and validate it; with
    ``with_parts`` also return the scene's cgaprt.MeshPart tuple (empty for a single mesh)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"mesh file {p!r} does not exist")
    m = _api("load_mesh")(p, up="z")  # as stored: the commands turn it z-up themselves (to_z_up)
    tri = check_mesh(m.vertices, m.faces, getattr(m, "normals", None), f"mesh {p!r}")
    return (tri, m.parts) if with_parts else tri


def load_mesh_spec(spec: str, with_parts: bool = False):
    """A mesh named on the command line or in a job file: a mesh file (see load_mesh), or
    builtin:demo / builtin:sphere."""
    from . import assets

    if spec.startswith("builtin:"):
        name = spec.split(":", 1)[1]
        if name == "demo":
            mesh = assets.demo_scene()
        elif name == "sphere":
            mesh = assets.unit_sphere()
        else:
            raise ValueError(f"unknown built-in mesh {spec!r} (known: builtin:demo, builtin:sphere)")
        return (mesh, ()) if with_parts else mesh
    return load_mesh(spec, with_parts=with_parts)


def bake(mesh: TriMesh, bands: int, mode: str, samples: int, bounces: int = 1, albedo: float = 1.0, seed: int = 0,
         progress: bool = True, return_info: bool = False, scheduler=None, chunk_size: int | None = None,
         repair: bool = True):
    """Transfer matrix (V, n^2) float32 (no CS phase) of `mesh`; with return_info the cgaprt.Transfer
    (array plus the metadata a transfer file records). scheduler, chunk_size, repair: see cgaprt.bake."""
    out = _api("bake")(mesh.vertices, mesh.faces, normals=mesh.normals, bands=int(bands), mode=mode,
                       samples=int(samples), bounces=int(bounces), albedo=albedo, seed=int(seed),
                       progress=bool(progress), return_info=return_info, scheduler=scheduler, chunk_size=chunk_size,
                       repair=repair)
    t = np.asarray(getattr(out, "coeffs", out), dtype=np.float32)
    if t.shape != (len(mesh.vertices), bands * bands):
        raise RuntimeError(f"bake returned shape {t.shape}, expected {(len(mesh.vertices), bands * bands)}")
    return out if return_info else t


def bake_mesh_file(spec: str, output: str | os.PathLike, bands: int, mode: str, samples: int, bounces: int = 1,
                   albedo: float = 1.0, seed: int = 0, up: str | None = None, progress: bool = True, scheduler=None,
                   chunk_size: int | None = None, repair: bool = True):
    """`cgaprt bake` (and each bake-many entry): load the mesh or glTF scene `spec`, bring it from its
    up axis (default y for glTF, z otherwise) into the z-up light frame, bake and save the transfer
    atomically at `output`. Returns (cgaprt.Transfer, the z-up mesh, its parts)."""
    from .mesh import default_up

    up = up or default_up(spec)  # the same default as cgaprt.load_mesh: y for glTF, else z
    file_mesh, parts = load_mesh_spec(spec, with_parts=True)
    mesh = to_z_up(file_mesh, up)
    t = bake(mesh, bands, mode, samples, bounces=bounces, albedo=albedo, seed=seed, progress=progress,
             return_info=True, scheduler=scheduler, chunk_size=chunk_size, repair=repair)
    t.info["mesh_up"] = up  # render and export re-apply it (the mesh hash is of the rotated mesh)
    if parts:
        t.info["parts"] = [p.to_dict() for p in parts]
    save_transfer(output, t)
    return t, mesh, parts


def save_transfer(path: str | os.PathLike, transfer: Any) -> None:
    """Write a cgaprt.Transfer (from bake(..., return_info=True)); cgaprt.save_transfer is atomic."""
    _api("save_transfer")(os.fspath(path), transfer)


def load_transfer(path: str | os.PathLike, mesh: TriMesh | None = None) -> tuple[np.ndarray, bool, dict]:
    """Read a transfer file -> ((V, n^2) float32, cs_phase, metadata). With `mesh`, cgaprt.load_transfer
    checks that the file was baked for it (vertex count and mesh hash)."""
    p = os.fspath(path)
    if not os.path.isfile(p):
        raise FileNotFoundError(f"transfer file {p!r} does not exist")
    out = _api("load_transfer")(p, mesh=None if mesh is None else (mesh.vertices, mesh.faces))
    t = np.asarray(getattr(out, "coeffs", out), dtype=np.float32)
    cs_phase = bool(getattr(out, "cs_phase", False))
    if t.ndim != 2:
        raise ValueError(f"transfer file {p!r}: expected a (V, n^2) matrix, got shape {t.shape}")
    from .conventions import bands_from_count

    bands_from_count(t.shape[1], f"transfer file {p!r}")
    if not np.all(np.isfinite(t)):
        raise ValueError(f"transfer file {p!r}: contains NaN or infinite values")
    if mesh is not None and t.shape[0] != len(mesh.vertices):
        raise ValueError(f"transfer file {p!r} has {t.shape[0]} vertices but the mesh has {len(mesh.vertices)}")
    return t, cs_phase, dict(getattr(out, "info", {}))


# --- rotors and rotation -------------------------------------------------------------------------

def rotor_from_axis_angle(axis: Sequence[float], degrees: float) -> np.ndarray:
    """The command line's axis-angle (degrees): cgaprt.Rotor.from_axis_angle(axis, degrees, degrees=True)."""
    from .rotor import Rotor

    return Rotor.from_axis_angle(axis, degrees, degrees=True).as_array()


def rotor_from_euler_xyz(a_deg: float, b_deg: float, c_deg: float) -> np.ndarray:
    """The command line's extrinsic x-y-z Euler angles (degrees): cgaprt.Rotor.from_euler_xyz with
    degrees=True (fixed x by a, then y by b, then z by c; the reading that reproduces the paper's
    printed Euler angles, docs/paper.md)."""
    from .rotor import Rotor

    return Rotor.from_euler_xyz(a_deg, b_deg, c_deg, degrees=True).as_array()


def normalise_rotor(q: Sequence[float]) -> np.ndarray:
    """Check 4 finite numbers, not all zero; return them divided by their norm (as cgaprt.Rotor)."""
    from .rotor import Rotor

    a = np.asarray(q, dtype=np.float64)
    if a.shape != (4,):
        raise ValueError(f"a rotor has 4 components w,x,y,z, got {a.size}")
    return Rotor(*a).as_array()  # the one normalisation: any non-zero finite rotor, tiny or huge


def rotor_matrix(q: Sequence[float]) -> np.ndarray:
    """3x3 matrix of v -> R v ~R for the unit rotor q = (w, x, y, z) (the quaternion rotation)."""
    w, x, y, z = normalise_rotor(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - w * z), 2 * (x * z + w * y)],
        [2 * (x * y + w * z), 1 - 2 * (x * x + z * z), 2 * (y * z - w * x)],
        [2 * (x * z - w * y), 2 * (y * z + w * x), 1 - 2 * (x * x + y * y)],
    ])


def rotate(coeffs: np.ndarray, q: Sequence[float], method: str = "exact", cs_phase: bool = False) -> np.ndarray:
    """Rotate (n^2, 3) coefficients by the unit rotor q (w, x, y, z) with cgaprt.rotate."""
    c = as_rgb(coeffs)
    out = _api("rotate")(c, normalise_rotor(q), method=method, cs_phase=bool(cs_phase))
    return as_rgb(out, f"rotated coefficients ({method})")


def shade(transfer: np.ndarray, light: np.ndarray) -> np.ndarray:
    """Per-vertex exit radiance (V, 3) = transfer (V, n^2) @ light (n^2, 3) (the CPU reference of
    the renderer's vertex shader)."""
    return np.asarray(transfer, dtype=np.float64) @ as_rgb(light)
