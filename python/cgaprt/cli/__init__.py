"""The `cgaprt` command: generate kernels, project light, bake PRT transfer, rotate light, render,
visualise the CGA-SH construction, run the demo, reproduce the paper's tables.

Exit status: 0 success, 1 failure (a one-line message `cgaprt <sub>: error: ...` on stderr),
2 usage error (same one-line form). Every output file is written atomically (temporary file in
the same directory, then renamed), so a failing command leaves no output behind.
Set CGAPRT_DEBUG=1 to get Python tracebacks instead of one-line errors.

Conventions (see `cgaprt --help`): SH coefficients are real orthonormal, index l(l+1)+m, z-up;
coefficient files record whether they carry the Condon-Shortley phase; rotors are w,x,y,z with
R = w - x e23 - y e31 - z e12 (the quaternion), and rotations rotate the light: g(s) = f(R^-1 s).

The modules: app (main: dispatch and the one-line errors), parser (build_parser: every command in
the order of `cgaprt --help`), errors (the shared error formatting), args (argument types and the
options several commands share), inputs (what the command line names: builtin:demo / builtin:sphere
meshes, builtin:paper light, files, the bake of a mesh file), bake_many (the job file of
`cgaprt bake-many`), and one module per command group: cmd_light (project, rotate, convert),
cmd_bake (bake, bake-many), cmd_scene (render, export, view), cmd_apps (visualize, demo, reproduce).
"""

from .app import main
from .parser import build_parser

__all__ = ["main", "build_parser"]
