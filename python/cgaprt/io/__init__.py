"""Layer 2, io: what cgaprt reads and writes, each file format with its checks.

atomic (atomic writes), coefficients (the SH light JSON and the Coefficients type), mesh (the one
Mesh type: loading, checked_mesh, to_z_up, mesh_hash), gltf_read (the strict, bounded glTF 2.0 / GLB
reader load_mesh uses), mesh_checks (the surface checks and repairs a
bake runs), transfer (the Transfer type and its .npz format), envmap (environment images and their
projection), engine_formats (three.js / WebXR light), gltf (glTF 2.0 export and read-back).
Imports: core and below.
"""
