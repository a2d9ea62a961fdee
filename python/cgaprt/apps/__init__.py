"""Layer 5, apps: what is built on the library: the demo, the paper's tables, the CGA pictures.

demo (`cgaprt demo`), reproduce (`cgaprt reproduce`), visualize (`cgaprt visualize`), assets (the
built-in meshes), lights (the built-in lights), paper_data (the paper's printed numbers), plotting
(matplotlib, the optional 'plots' extra).
Imports: render, prt, io, core and below; never the command line (cgaprt.cli, layer 6).
"""
