"""PRT precompute: per-vertex diffuse transfer vectors baked with Embree 3 (cgaprt/prt/prt.hpp).

Definition (the paper's equations 23-25; Sloan, Kautz and Snyder 2002), for vertex v with unit
normal N_v, albedo rho_v and visibility V_v::

    T_v[i] = (rho_v / pi) * integral V_v(w) max(N_v . w, 0) Y_i(w) dw   (+ interreflection terms)

so that ``cgaprt.shade(T, L)`` = sum_i T_v[i] L[i] is the exit radiance for a distant light with SH
coefficients L. A uniform unit radiance (L_0 = sqrt(4 pi), the rest 0) gives
rho_v * (1/pi) * integral V_v(w) max(N_v . w, 0) dw: rho_v for an unoccluded vertex. The albedo
and the Lambert 1/pi are inside T.

SH basis: real orthonormal, index l(l+1)+m, z-up, ``cs_phase=False`` (default) without the
Condon-Shortley phase, ``cs_phase=True`` with it. Use light coefficients of the same convention.

Sampling: one stratified sample set ``cgaprt.sphere_samples(samples, "montecarlo", seed)``
(equal-area strata in
(cos theta, phi), one jittered direction each, weights 4 pi / samples) shared by every vertex; a
vertex casts rays only for the samples with N . w > 0. The result is deterministic for a given seed
and does not depend on the thread count.

Modes:
- ``unshadowed``: V = 1 (no rays).
- ``shadowed``: V from Embree occlusion rays from p + ray_offset * E (tnear 0, tfar inf), E the
  area-weighted normal of the faces around the vertex's position (its welded seam copies included),
  moved in front of them at a fold (cgaprt/prt/mesh.hpp offset_normals); ray_offset defaults to 1e-4
  times the bounding-box diagonal.
- ``interreflected``: shadowed plus ``bounces`` diffuse bounces: a blocked ray gathers the previous
  bounce's transfer interpolated at its hit with the barycentrics, weighted by
  (rho_v / pi) max(N . w, 0) w_j, when it hits a triangle's front (winding normal facing the ray) or
  the back of a face of an open surface (two-sided: the front's transfer); the back of a closed
  surface is its unlit inside and gives nothing.

Before tracing, the mesh is checked and (``repair=True``, the default) repaired:
cgaprt.io.mesh_checks.
"""

from __future__ import annotations

import numpy as np

from .. import _core
from .._meta import __version__
from ..core import validate
from ..core.conventions import SH_BASIS
from ..io.mesh import Mesh, as_mesh_arrays, mesh_hash
from ..io.mesh_checks import prepare
from ..io.transfer import FORMAT, FORMAT_VERSION, Transfer, save_transfer
from . import colour
from .cluster import bake_on_cluster
from .progress import progress_bar

__all__ = ["bake", "BakeCancelled", "MODES", "DEFAULT_MODE", "DEFAULT_BANDS", "DEFAULT_SAMPLES"]

MODES = ("unshadowed", "shadowed", "interreflected")
DEFAULT_MODE = "shadowed"  # cgaprt.bake and `cgaprt bake` alike: PRT's point is the self-shadowing
# The bake's other defaults, for every command that bakes (bake, bake-many, demo, bake-probes,
# bake-texels) and for cgaprt.bake.
DEFAULT_BANDS = 3
DEFAULT_SAMPLES = 1024
DEFAULT_BOUNCES = 1
BakeCancelled = _core.BakeCancelled  # raised when a progress callback returns False (RuntimeError)
BakeCancelled.__doc__ = (
    "The bake was cancelled by its progress callback (a subclass of RuntimeError)."
)


def _check_progress(progress) -> None:
    if not (progress is None or isinstance(progress, bool) or callable(progress)):
        raise ValueError(
            "progress: expected True, False, None or a callable(done, total), got "
            f"{type(progress).__name__}"
        )


def _progress_callback(progress, mode: str):
    """(callback, bar or None). progress: True (tqdm bar), False/None, or callable(done, total)."""
    _check_progress(progress)
    if progress is None or progress is False:
        return None, None
    if callable(progress):
        return progress, None
    if progress is True:
        bar = progress_bar(
            total=None, desc=f"cgaprt bake ({mode})", unit="vtx", unit_scale=True, leave=False
        )

    def update(done, total):
        if bar.total != total:
            bar.total = total
        bar.update(done - bar.n)
        return True

    return update, bar


def bake(
    vertices,
    faces=None,
    normals=None,
    bands: int = DEFAULT_BANDS,
    mode: str = DEFAULT_MODE,
    samples: int = DEFAULT_SAMPLES,
    bounces: int = DEFAULT_BOUNCES,
    albedo=1.0,
    seed: int = 0,
    progress=True,
    *,
    cs_phase: bool = False,
    threads: int = 0,
    ray_offset: float | None = None,
    ray_query: str = "stream",
    output=None,
    progress_interval: int = 4096,
    return_info: bool = False,
    scheduler=None,
    chunk_size: int | None = None,
    repair: bool = True,
):
    """Bakes per-vertex transfer vectors (see the module docstring for the exact definition).

    vertices: (V, 3) float array, or a cgaprt.Mesh (then omit faces; its normals are used).
    faces: (F, 3) integer triangle indices. normals: optional (V, 3); area-weighted normals of the
    non-degenerate faces are computed when missing. Degenerate faces (repeated index, zero area)
    are skipped and counted in the metadata; a given normal that is zero or points against its faces
    is recomputed from them (repair=True); vertices no face uses get zero transfer.
    bands: SH bands (n^2 coefficients). mode: "unshadowed" | "shadowed" (default, as the CLI) |
    "interreflected".
    samples: stratified sphere samples (rays per vertex ~ samples / 2). bounces: interreflected
    only (0 = shadowed). albedo: a number or a (V,) array (>= 0; < 1 for convergence of bounces),
    or an RGB (3,) or (V, 3) array: unless grey (cgaprt.prt.colour) the transfer is then
    (V, n^2, 3), one transfer per channel.
    seed: the sample set's seed. progress: True for a tqdm bar (on a terminal only), False/None, or
    a callable
    ``f(done, total)`` whose False return cancels (raises BakeCancelled); Ctrl-C cancels too
    (KeyboardInterrupt). The GIL is released while baking; Python is called at most every
    ``progress_interval`` vertices. threads: 0 = all cores. ray_query: how rays go to Embree
    ("stream" default, rtcOccluded1M; "single", "packet4", "packet8", "packet16" for measurements).
    output: if given, the transfer is saved there (atomically) when, and only when, the bake
    completes.
    scheduler: None bakes here; "local" / "local:N" (a LocalCluster of N worker processes started
    for
    the bake), "tcp://HOST:PORT" (a running ``dask scheduler``) or a distributed.Client bake on a
    Dask
    cluster, bit-identical to the local bake (cgaprt.prt.cluster); the progress bar then counts the
    whole
    cluster's vertices and rays/s and is quiet when stderr is not a terminal. chunk_size: vertices
    per
    cluster task (None: automatic). threads on a cluster: C++ threads per task (0: a worker's cores
    over its task slots).
    repair: the mesh checks of cgaprt.io.mesh_checks run either way (their results are in
    ``info["mesh_checks"]``); True (default) bakes the repaired mesh (seams welded for normals and
    ray
    origins, winding fixed, zero or flipped normals recomputed), False the mesh as given.

    Returns the (V, n^2) (or RGB (V, n^2, 3)) float32 array, or with ``return_info=True`` a
    cgaprt.Transfer whose ``info`` dict holds the metadata written to transfer files
    (cgaprt.io.transfer).
    """
    parts = vertices.parts if isinstance(vertices, Mesh) else ()
    mesh_up = vertices.up if isinstance(vertices, Mesh) else "z"
    v, f, n = as_mesh_arrays(vertices, faces, normals)
    if mode not in MODES:
        raise ValueError(f"mode: {mode!r} is not one of {MODES}")
    # Every argument is checked before anything is allocated (bands=1000 used to allocate 12 GB
    # first).
    bands = validate.bands(bands)
    samples = validate.integer("samples", samples, 1, validate.MAX_SAMPLES)
    bounces = validate.integer("bounces", bounces, 0, validate.MAX_BOUNCES)
    seed = validate.integer("seed", seed, 0, 2**64 - 1)
    threads = validate.threads(threads)
    cs_phase = validate.flag("cs_phase", cs_phase)
    repair = validate.flag("repair", repair)
    albedo_arg, albedo_array, rgb = colour.albedo_argument(albedo, v.shape[0])
    buffers = 3 if mode == "interreflected" else 1  # the result, and two passes while bouncing
    buffers *= 1 if rgb is None else 3
    validate.memory(
        "bake",
        v.shape[0] * bands * bands * 4 * buffers + samples * (bands * bands + 4) * 4,
        f"the transfer of {v.shape[0]} vertices at {bands} bands with {samples} samples",
    )
    if rgb is not None and scheduler is not None:
        raise ValueError(
            "albedo: a coloured (RGB) albedo bakes locally only; give scheduler=None or a grey "
            "albedo"
        )
    offset = -1.0 if ray_offset is None else float(ray_offset)
    if ray_offset is not None and not (np.isfinite(offset) and offset >= 0):
        raise ValueError(f"ray_offset: must be finite and >= 0, got {ray_offset}")

    if chunk_size is not None and scheduler is None:
        raise ValueError("chunk_size: only for a bake on a cluster (give scheduler=...)")
    checks, prepared = prepare(v, f, n, repair=repair)
    if scheduler is not None:
        _check_progress(progress)
        coeffs, stats = bake_on_cluster(
            prepared,
            bands=bands,
            cs_phase=cs_phase,
            mode=mode,
            samples=samples,
            seed=seed,
            bounces=bounces,
            albedo=albedo_arg,
            ray_offset=offset,
            threads=threads,
            ray_query=ray_query,
            scheduler=scheduler,
            chunk_size=chunk_size,
            progress=progress,
        )
    elif rgb is not None:
        callback, bar = _progress_callback(progress, mode)
        try:
            coeffs, stats = colour.bake_rgb(
                prepared,
                rgb,
                bands=bands,
                cs_phase=bool(cs_phase),
                mode=mode,
                samples=samples,
                seed=seed,
                bounces=bounces,
                ray_offset=offset,
                threads=int(threads),
                ray_query=ray_query,
                progress=callback,
                progress_interval=int(progress_interval),
            )
        finally:
            if bar is not None:
                bar.close()
    else:
        callback, bar = _progress_callback(progress, mode)
        try:
            coeffs, stats = _core.prt_bake(
                prepared,
                bands,
                bool(cs_phase),
                mode,
                samples,
                seed,
                bounces,
                albedo_arg,
                offset,
                int(threads),
                ray_query,
                callback,
                int(progress_interval),
            )
        finally:
            if bar is not None:
                bar.close()
    if not np.all(np.isfinite(coeffs)):  # e.g. an albedo so large that the bounces overflow float32
        bad = int(np.count_nonzero(~np.isfinite(coeffs.reshape(len(coeffs), -1)).all(axis=1)))
        raise ValueError(
            f"bake: the transfer of {bad} vertices is not finite (NaN or infinite; "
            f"albedo={albedo_arg if albedo_array is None else 'per-vertex'}, "
            f"mode={mode}, bounces={bounces}): nothing written; an albedo above 1 makes "
            "interreflection diverge"
        )

    if not return_info and output is None:
        return coeffs
    info = {
        "format": FORMAT,
        "format_version": FORMAT_VERSION,
        "cgaprt_version": __version__,
        "bands": bands,
        "cs_phase": bool(cs_phase),
        "sh_basis": SH_BASIS,
        "normalization": "rgb_v = sum_i T_v[i] * L[i]; T includes the albedo and the Lambert 1/pi",
        "mode": mode,
        "samples": samples,
        "sampling": "stratified",
        "seed": seed,
        "bounces": bounces if mode == "interreflected" else 0,
        "albedo": "per-vertex" if albedo_array is not None else albedo_arg,
        "channels": 1 if rgb is None else 3,
        "mesh_hash": mesh_hash(v, f),
        "vertex_count": int(v.shape[0]),
        "face_count": int(f.shape[0]),
        "degenerate_faces": int(prepared.degenerate_faces),
        "vertices_without_normal": int(prepared.vertices_without_normal),
        "normals": "computed" if prepared.normals_computed else "given",
        "mesh_checks": {  # cgaprt.io.mesh_checks; report_lines() prints them
            "repaired": checks.repaired,
            "seam_vertices": checks.seam_vertices,
            "winding_consistent": checks.winding_consistent,
            "flipped_faces": checks.flipped_faces,
            "duplicate_faces": checks.duplicate_faces,
            "open_faces": checks.open_faces,
            "normals_recomputed": int(prepared.normals_recomputed),
            "folded_vertices": int(prepared.folded_vertices),
        },
        "ray_offset": float(stats["ray_offset"]),
        "ray_query": ray_query,
        "occlusion_rays": int(stats["occlusion_rays"]),
        "intersection_rays": int(stats["intersection_rays"]),
        "seconds": float(stats["seconds"]),
        "scene_build_seconds": float(stats["scene_build_seconds"]),
        "threads": int(stats["threads"]),
    }
    if rgb is not None:
        info["layout"] = colour.RGB_LAYOUT
    if "cluster" in stats:  # where it was baked: scheduler, workers, chunking (cgaprt.prt.cluster)
        info["cluster"] = stats["cluster"]
    info["mesh_up"] = (
        mesh_up  # load_mesh(up="y") turned the mesh z-up: render and export turn it back
    )
    if parts:  # a scene file: which rows belong to which mesh (cgaprt.MeshPart)
        info["parts"] = [p.to_dict() for p in parts]
    result = Transfer(coeffs=coeffs, info=info, albedo=albedo_array)
    if output is not None:
        save_transfer(output, result)
    return result if return_info else coeffs
