"""Layer 1, core: the SH conventions and the numerics, on arrays only (no files, no meshes).

conventions (the SH, frame and up-axis conventions, in one place), validate (argument checks shared
by every public function), rotor (the Rotor type), sh (SH evaluation), rotate (SH rotation by
rotors),
projection (functions onto SH), irradiance (the cosine lobe and windows).
Imports: the compiled extension cgaprt._core and cgaprt._meta only (layer order:
cgaprt/__init__.py).
"""
