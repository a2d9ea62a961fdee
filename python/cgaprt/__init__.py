"""cgaprt: spherical-harmonic PRT lighting with Conformal Geometric Algebra kernels.

Conventions used by every function unless an argument says otherwise (see cgaprt/conventions.py):
real orthonormal SH, flat index l(l+1)+m, z-up, no Condon-Shortley phase (cs_phase=False);
rotors as (w, x, y, z) meaning R = w - x e23 - y e31 - z e12; rotations rotate the function,
g(s) = f(R^-1 s).
"""
from . import _core  # noqa: F401  (private extension; public names are re-exported below)

__version__ = "0.1.0"
MAX_BANDS = _core.max_bands  # band counts of the committed kernels: 1..MAX_BANDS
ISA_LEVEL = _core.ISA_LEVEL  # the instruction-set level of the loaded extension (cgaprt/_core.py)
from .conventions import cs_phase_signs, num_coeffs, sh_index  # noqa: E402
from .sh import convert_convention, sh_eval  # noqa: E402
from .mesh import Mesh, MeshPart, load_mesh, mesh_hash  # noqa: E402,F401
from .transfer import Transfer, load_transfer, save_transfer  # noqa: E402,F401
from .bake import BakeCancelled, bake  # noqa: E402,F401
from .shading import shade  # noqa: E402,F401
from .envmap import EnvMap, envmap_texel_directions, load_envmap, project_envmap, read_image  # noqa: E402,F401
from .projection import project_function, sphere_samples  # noqa: E402,F401
from .irradiance import cosine_lobe, irradiance_at, irradiance_coeffs, sh_window  # noqa: E402,F401
from .io_json import Coefficients, read_coefficients, write_coefficients  # noqa: E402,F401
from .render import render_colors, render_prt, save_png, to_display  # noqa: E402,F401
from .rotor import Rotor  # noqa: E402,F401
from .rotate import ROTATION_METHODS, rotate, sh_rotation_matrix  # noqa: E402,F401
from .gltf import export_gltf, read_gltf  # noqa: E402,F401
from .engine_formats import from_format, to_format  # noqa: E402,F401
