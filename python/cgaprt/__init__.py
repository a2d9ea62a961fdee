"""cgaprt: spherical-harmonic PRT lighting with Conformal Geometric Algebra kernels.

Conventions used by every function unless an argument says otherwise (see
cgaprt/core/conventions.py):
real orthonormal SH, flat index l(l+1)+m, z-up, no Condon-Shortley phase (cs_phase=False);
rotors as (w, x, y, z) meaning R = w - x e23 - y e31 - z e12; rotations rotate the function,
g(s) = f(R^-1 s).

This module only re-exports the public API (``__all__``); no module of the package imports from it.

The package, in layers; a module imports only from its own layer and the ones below
(tests/project/test_import_graph.py checks it, and that there is no import cycle):

0. _meta (version, band counts, instruction-set level), _core (the compiled extension)
1. core: conventions, validate, rotor, sh, rotate, projection, irradiance
2. io: atomic, coefficients, mesh, mesh_checks, transfer, envmap, engine_formats, gltf
3. prt: bake, cluster, shading, progress
4. render: renderer, shaders, viewer (and its web page)
5. apps: demo, reproduce, visualize, assets, lights, paper_data, plotting
6. cli: the `cgaprt` command (cgaprt.cli:main; `python -m cgaprt.cli`)
"""

from ._meta import ISA_LEVEL, MAX_BANDS, __version__
from .core.conventions import cs_phase_signs, num_coeffs, sh_index
from .core.irradiance import cosine_lobe, irradiance_at, irradiance_coeffs, sh_window
from .core.projection import project_function, sphere_samples
from .core.rotate import ROTATION_METHODS, rotate, sh_rotation_matrix
from .core.rotor import Rotor
from .core.sh import convert_convention, sh_eval
from .io.coefficients import Coefficients, read_coefficients, write_coefficients
from .io.engine_formats import from_format, to_format
from .io.envmap import EnvMap, envmap_texel_directions, load_envmap, project_envmap, read_image
from .io.gltf import export_gltf, read_gltf
from .io.mesh import Mesh, MeshPart, load_mesh, mesh_hash
from .io.transfer import Transfer, load_transfer, save_transfer
from .prt.bake import BakeCancelled, bake
from .prt.shading import shade
from .render.renderer import render_colors, render_prt, save_png, to_display

__all__ = [
    "__version__",
    "MAX_BANDS",
    "ISA_LEVEL",
    "cs_phase_signs",
    "num_coeffs",
    "sh_index",
    "convert_convention",
    "sh_eval",
    "Mesh",
    "MeshPart",
    "load_mesh",
    "mesh_hash",
    "Transfer",
    "load_transfer",
    "save_transfer",
    "BakeCancelled",
    "bake",
    "shade",
    "EnvMap",
    "envmap_texel_directions",
    "load_envmap",
    "project_envmap",
    "read_image",
    "project_function",
    "sphere_samples",
    "cosine_lobe",
    "irradiance_at",
    "irradiance_coeffs",
    "sh_window",
    "Coefficients",
    "read_coefficients",
    "write_coefficients",
    "render_colors",
    "render_prt",
    "save_png",
    "to_display",
    "Rotor",
    "ROTATION_METHODS",
    "rotate",
    "sh_rotation_matrix",
    "export_gltf",
    "read_gltf",
    "from_format",
    "to_format",
]
