"""cgaprt: spherical-harmonic PRT lighting with Conformal Geometric Algebra kernels.

Conventions used by every function unless an argument says otherwise (see cgaprt/conventions.py):
real orthonormal SH, flat index l(l+1)+m, z-up, no Condon-Shortley phase (cs_phase=False);
rotors as (w, x, y, z) meaning R = w - x e23 - y e31 - z e12; rotations rotate the function,
g(s) = f(R^-1 s).

This module only re-exports the public API (``__all__``); no module of the package imports from it.
"""
from ._meta import ISA_LEVEL, MAX_BANDS, __version__
from .conventions import cs_phase_signs, num_coeffs, sh_index
from .sh import convert_convention, sh_eval
from .mesh import Mesh, MeshPart, load_mesh, mesh_hash
from .transfer import Transfer, load_transfer, save_transfer
from .bake import BakeCancelled, bake
from .shading import shade
from .envmap import EnvMap, envmap_texel_directions, load_envmap, project_envmap, read_image
from .projection import project_function, sphere_samples
from .irradiance import cosine_lobe, irradiance_at, irradiance_coeffs, sh_window
from .io_json import Coefficients, read_coefficients, write_coefficients
from .render import render_colors, render_prt, save_png, to_display
from .rotor import Rotor
from .rotate import ROTATION_METHODS, rotate, sh_rotation_matrix
from .gltf import export_gltf, read_gltf
from .engine_formats import from_format, to_format

__all__ = [
    "__version__", "MAX_BANDS", "ISA_LEVEL",
    "cs_phase_signs", "num_coeffs", "sh_index",
    "convert_convention", "sh_eval",
    "Mesh", "MeshPart", "load_mesh", "mesh_hash",
    "Transfer", "load_transfer", "save_transfer",
    "BakeCancelled", "bake",
    "shade",
    "EnvMap", "envmap_texel_directions", "load_envmap", "project_envmap", "read_image",
    "project_function", "sphere_samples",
    "cosine_lobe", "irradiance_at", "irradiance_coeffs", "sh_window",
    "Coefficients", "read_coefficients", "write_coefficients",
    "render_colors", "render_prt", "save_png", "to_display",
    "Rotor",
    "ROTATION_METHODS", "rotate", "sh_rotation_matrix",
    "export_gltf", "read_gltf",
    "from_format", "to_format",
]
