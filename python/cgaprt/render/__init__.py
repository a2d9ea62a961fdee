"""Layer 4, render: pictures of baked scenes.

renderer (offscreen OpenGL 4.5 rendering and the display transform), shaders (the GLSL programs),
viewer (`cgaprt view`'s local web server; its page is web/index.html and web/viewer.js).
Imports: prt, io, core and below.
"""
