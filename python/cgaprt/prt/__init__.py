"""Layer 3, prt: precomputed radiance transfer: the bake and its use.

bake (cgaprt.bake: per-vertex transfer, locally or on a cluster), cluster (the Dask cluster bake),
shading (cgaprt.shade: transfer times light), progress (progress bars).
Imports: io, core and below.
"""
