"""The scene commands: render (offscreen OpenGL), export (glTF 2.0), view (the browser viewer)."""

from __future__ import annotations

import numpy as np

from ..core.conventions import bands_from_count
from ..io import gltf, gltf_extensions
from ..io.coefficients import Coefficients, read_coefficients
from ..io.mesh import Mesh, mesh_hash, to_z_up
from ..io.transfer import load_transfer
from ..render import renderer
from ..render.viewer import GPU_APIS, ViewerServer
from .args import (
    EPILOG,
    UP_CHOICES,
    add_rotation,
    check_output,
    exposure_arg,
    rotor_of,
    size_arg,
    view_arg,
)
from .inputs import (
    load_mesh_spec,
    project_light,
    rotate_light,
)
from .inputs import load_transfer as load_checked_transfer


def _render_source(args):
    """(n^2, cs_phase, draw(light) -> linear image) of the --transfer or --texels file."""
    if args.texels is not None:
        tex = gltf_extensions.load_texel_textures(args.texels)
        baked_up, what = tex.info.get("mesh_up", "z"), f"texel file {args.texels!r}"
    else:
        baked_up = load_checked_transfer(args.transfer).info.get("mesh_up", "z")
        what = f"transfer file {args.transfer!r}"
    if args.up is not None and args.up != baked_up:
        raise ValueError(
            f"{what} was baked with --up {baked_up}; render it with the same (or without --up), "
            f"not --up {args.up}"
        )
    mesh = to_z_up(load_mesh_spec(args.mesh), baked_up)
    az, el = args.view
    frame = dict(size=args.size, azimuth_deg=az, elevation_deg=el, up="z")
    if args.texels is not None:
        gltf_extensions.check_same_bake(
            tex, tex.bands, mesh_hash(mesh.vertices, mesh.faces), len(mesh.faces)
        )
        values = tex.stored.astype(np.float32)
        if tex.scale is not None:  # value = q * scale + bias (docs/texels.md, "The file")
            values = (tex.stored * tex.scale.astype(np.float64) + tex.bias).astype(np.float32)

        def draw(light):
            return renderer.render_texels(
                mesh.vertices, mesh.faces, tex.uvs, values, light, **frame
            )

        return values.shape[2], False, draw
    transfer = load_checked_transfer(args.transfer, mesh)

    def draw(light):
        return renderer.render_prt(mesh.vertices, mesh.faces, transfer.coeffs, light, **frame)

    return transfer.coeffs.shape[1], transfer.cs_phase, draw


def cmd_render(args) -> None:
    out = check_output(args.output, [".png"])
    n2, cs_phase, draw = _render_source(args)
    bands = bands_from_count(n2)
    # The light is brought into the transfer's convention: shading is sum_i T_i L_i, which only
    # means anything when both carry (or both lack) the Condon-Shortley phase.
    if args.coeffs:
        c = read_coefficients(args.coeffs)
        if c.bands < bands:
            raise ValueError(
                f"coefficient file {args.coeffs!r} has {c.bands} bands but the transfer needs "
                f"{bands}"
            )
        light = c.in_convention(cs_phase=cs_phase)[: bands * bands]
    else:
        light, _ = project_light(args.env, bands, args.layout, cs_phase=cs_phase)
    q = rotor_of(args)
    if q is not None:
        light = rotate_light(light, q, method=args.method, cs_phase=cs_phase)
    img = draw(light)
    renderer.save_png(out, renderer.to_display(img, exposure=args.exposure, tonemap=args.tonemap))
    print(f"wrote {out} ({args.size[0]}x{args.size[1]})")


def cmd_export(args) -> None:
    out = check_output(args.output, [".glb", ".gltf"])
    m = load_mesh_spec(args.mesh)
    mesh = Mesh(
        vertices=np.asarray(m.vertices, np.float32),
        faces=np.asarray(m.faces, np.int64),
        normals=None if m.normals is None else np.asarray(m.normals, np.float32),
        source=args.mesh,
    )
    transfer = load_transfer(args.transfer)
    light = None
    if args.coeffs:
        light = read_coefficients(args.coeffs)
    elif args.env:
        coeffs, source = project_light(args.env, transfer.bands, args.layout, cs_phase=False)
        light = Coefficients(coeffs, cs_phase=False, source=source)
    probes = None if args.probes is None else gltf_extensions.load_probe_volume(args.probes)
    texels = None if args.texels is None else gltf_extensions.load_texel_textures(args.texels)
    gltf.export_gltf(out, mesh, transfer, light, probes=probes, texels=texels)
    extra = f" + {out.with_suffix('.bin').name}" if out.suffix.lower() == ".gltf" else ""
    withs = [] if light is None else ["light"]
    if probes is not None:
        withs.append("probe volume " + "x".join(str(n) for n in probes.transfer.shape[:3]))
    if texels is not None:
        h, w = texels.stored.shape[:2]
        withs.append(f"texel transfer {w}x{h} {texels.encoding}")
    print(
        f"wrote {out}{extra} ({transfer.vertex_count} vertices, {transfer.bands} bands, y-up"
        f"{''.join(', with ' + x for x in withs)})"
    )


def cmd_view(args) -> None:
    light = None if args.env is None else (lambda bands: project_light(args.env, bands)[0])
    server = ViewerServer(
        args.scene, light=light, port=args.port, size=args.size, exposure=None, gpu=args.gpu
    )
    print(f"cgaprt viewer at {server.url} (Ctrl-C to stop)", flush=True)
    try:
        server.serve_forever(open_browser=not args.no_browser)
    except KeyboardInterrupt:
        print("stopped")


def add_render(sub) -> None:
    p = sub.add_parser(
        "render",
        help="render a baked mesh under a light (PNG)",
        epilog=EPILOG,
        description="Render PRT exit radiance offscreen with OpenGL 4.5 (EGL): per vertex "
        "(--transfer: transfer . light, interpolated) or per pixel (--texels: the bilinear lookup "
        "of the texel transfer at the pixel's lightmap UV, . light). "
        "Display = sRGB(tonemap(exposure * radiance)).",
    )
    p.add_argument("mesh", metavar="MESH")
    src = p.add_mutually_exclusive_group(required=True)
    src.add_argument("--transfer", metavar="TRANSFER.npz", help="per-vertex transfer (cgaprt bake)")
    src.add_argument(
        "--texels", metavar="TEXELS.npz", help="per-texel transfer (cgaprt bake-texels)"
    )
    g = p.add_mutually_exclusive_group(required=True)
    g.add_argument(
        "--env",
        metavar="ENV",
        help="environment image (projected at the transfer's band count), or builtin:paper",
    )
    g.add_argument(
        "--coeffs",
        metavar="COEFFS.json",
        help="coefficient file (extra bands are dropped; CS phase converted)",
    )
    p.add_argument("--layout", default=None, help="layout of --env (default: guessed)")
    add_rotation(p, required=False)
    p.add_argument("--size", type=size_arg, default=(640, 480), metavar="WxH")
    p.add_argument(
        "--exposure",
        type=exposure_arg,
        default="auto",
        help="'auto' (99th-percentile luminance -> 0.8) or a scale factor",
    )
    p.add_argument("--tonemap", choices=["clamp", "reinhard"], default="clamp")
    p.add_argument(
        "--view",
        type=view_arg,
        default=(-60.0, 25.0),
        metavar="AZ,EL",
        help="camera azimuth and elevation in degrees",
    )
    p.add_argument(
        "--up",
        choices=UP_CHOICES,
        default=None,
        help="the mesh file's up axis; default and only allowed value: the one the transfer was "
        "baked with",
    )
    p.add_argument("-o", "--output", required=True, metavar="OUT.png")
    p.set_defaults(func=cmd_render)


def add_export(sub) -> None:
    p = sub.add_parser(
        "export",
        help="write a baked mesh, its transfer and a light as glTF 2.0 (.glb or .gltf + .bin)",
        epilog=EPILOG,
        description="glTF 2.0 for engines and viewers: positions, normals, indices, the transfer "
        "as custom "
        "vertex attributes _PRT_T0, _PRT_T1, ... (4 coefficients each), conventions in extras; "
        "converted to glTF's y-up frame exactly (layout: cgaprt/io/gltf.py and the README); "
        "--probes and --texels add the vendor extensions CGAPRT_probe_volume and "
        "CGAPRT_texel_transfer (docs/engines.md, docs/schema/).",
    )
    p.add_argument(
        "mesh", metavar="MESH", help="the mesh file the transfer was baked from (or builtin:demo)"
    )
    p.add_argument("--transfer", required=True, metavar="TRANSFER.npz")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--coeffs", metavar="COEFFS.json", help="light coefficient file to include")
    g.add_argument(
        "--env",
        metavar="ENV",
        help="environment image (projected at the transfer's band count), or builtin:paper",
    )
    p.add_argument("--layout", default=None, help="layout of --env (default: guessed)")
    p.add_argument(
        "--probes",
        metavar="PROBES.npz",
        help="a probe volume of the same scene (cgaprt bake-probes): the CGAPRT_probe_volume "
        "extension",
    )
    p.add_argument(
        "--texels",
        metavar="TEXELS.npz",
        help="a texel bake of the same mesh (cgaprt bake-texels): lightmap UVs as TEXCOORD_0 and "
        "the CGAPRT_texel_transfer extension",
    )
    p.add_argument("-o", "--output", required=True, metavar="SCENE.glb")
    p.set_defaults(func=cmd_export)


def add_view(sub) -> None:
    p = sub.add_parser(
        "view",
        help="show a cgaprt .glb lit in real time in the browser (WebGL2 or WebGPU, local server)",
        epilog=EPILOG,
        description="Serve a viewer page on 127.0.0.1 for a .glb written by cgaprt export (or "
        "cgaprt demo's scene.glb): "
        "drag to rotate the light, turntable, exact vs paper rotation, exposure and tone map as "
        "cgaprt render; a .glb with a CGAPRT_probe_volume (export --probes) adds objects moving "
        "through it, lit by the probes (WebGL2), and a toggle that draws the probes. The server "
        "binds the loopback address only (there is no --host) and "
        "answers only requests addressed to 127.0.0.1:PORT or localhost:PORT (403 otherwise).",
    )
    p.add_argument("scene", metavar="SCENE.glb")
    p.add_argument(
        "--env",
        metavar="ENV",
        default=None,
        help="environment image or builtin:paper (default: the light stored in the .glb)",
    )
    p.add_argument(
        "--port",
        type=int,
        default=8123,
        help="port on 127.0.0.1, the only address served (default 8123; 0 = any free port)",
    )
    p.add_argument(
        "--size",
        type=size_arg,
        default=(960, 640),
        metavar="WxH",
        help="canvas size (default 960x640)",
    )
    p.add_argument(
        "--gpu",
        choices=GPU_APIS,
        default="webgl2",
        help="the page's graphics API (default webgl2; the page's ?gpu= overrides it; webgpu "
        "falls back to webgl2, saying so on the page, where the browser has none)",
    )
    p.add_argument("--no-browser", action="store_true", help="only print the URL")
    p.set_defaults(func=cmd_view)
