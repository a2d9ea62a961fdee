"""`cgaprt view`: a local web page that shows a cgaprt glTF export lit in real time (WebGL2).

The server binds 127.0.0.1 only and serves five things, all from the installed package and the
given file (no CDN; works offline): the page (web/index.html, web/viewer.js beside this module),
``scene.glb``,
``config.json`` (band count, camera, light, exposure) and the generated GLSL snippets
(``glsl/sh_rotate.glsl``, ``sh_rotate_paper.glsl``, ``sh_eval.glsl``) exactly as the package ships
them. The camera is cgaprt render's (renderer.frame_mesh on the glTF world positions, y up), the
display transform its too (exposure, clamp or Reinhard, sRGB, flat background), so a frame of the
page and `render_prt` of the same scene, light and rotors agree.
"""

from __future__ import annotations

import http.server
import json
import os
import threading
import webbrowser
from importlib import resources
from pathlib import Path
from typing import Callable

import numpy as np

from ..io.engine_formats import to_y_up
from ..io.gltf import read_gltf
from ..prt import shading
from . import renderer

__all__ = ["ViewerServer", "view_config", "DEFAULT_SIZE", "DEFAULT_VIEW"]

DEFAULT_SIZE = (960, 640)
DEFAULT_VIEW = (-60.0, 25.0)  # azimuth, elevation in degrees: cgaprt render's default
_GLSL = ("sh_rotate", "sh_rotate_paper", "sh_eval")
_PAGE = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/viewer.js": ("viewer.js", "text/javascript; charset=utf-8"),
}


def view_config(
    scene: dict,
    light: np.ndarray,
    size=DEFAULT_SIZE,
    view=DEFAULT_VIEW,
    exposure: float | None = None,
    tonemap: str = "clamp",
    background: str = "env",
) -> dict:
    """The page's config.json for a read_gltf() scene and a (n^2, 3) light in the glTF frame."""
    bands = int(scene["info"]["bands"])
    cam = renderer.frame_mesh(
        scene["positions"], size, azimuth_deg=view[0], elevation_deg=view[1], up="y"
    )
    vp = cam.mvp()
    if exposure is None:  # cgaprt render's "auto", over the vertices instead of the pixels
        rgb = shading.shade(scene["transfer"], light)
        lum = renderer.luminance(np.maximum(rgb, 0))
        p = float(np.percentile(lum, 99)) if lum.size else 0.0
        exposure = 0.8 / p if p > 1e-12 else 1.0
    return {
        "bands": bands,
        "size": [int(size[0]), int(size[1])],
        "view_proj": [float(v) for v in vp.T.reshape(-1)],  # column-major for WebGL
        "inv_view_proj": [float(v) for v in np.linalg.inv(vp).T.reshape(-1)],
        "view_rotation": [float(v) for v in cam.view()[:3, :3].reshape(-1)],
        "light": [[float(v) for v in row] for row in np.asarray(light, dtype=np.float64)],
        "exposure": float(exposure),
        "tonemap": tonemap,
        "background": background,
        "flat_background": [0.18, 0.18, 0.2],  # renderer.to_display's default, display-referred
    }


def _light_of(scene: dict, light: Callable[[int], np.ndarray] | None, path: Path) -> np.ndarray:
    """(n^2, 3) light in the glTF frame: light(bands) (z-up, turned y-up here), else the file's
    cgaprt_light."""
    bands = int(scene["info"]["bands"])
    if light is not None:
        return to_y_up(light(bands))
    doc = scene["light"]
    if doc is None:
        raise ValueError(
            f"{path}: holds no light (export it with --coeffs or --env), and no --env was given"
        )
    c = np.array(doc["coefficients"], dtype=np.float64)
    out = np.zeros((bands * bands, 3))
    k = min(len(c), bands * bands)
    out[:k] = c[:k]
    return out


class _Server(http.server.ThreadingHTTPServer):
    # No SO_REUSEADDR / SO_REUSEPORT: a port another server holds is an error, not shared.
    allow_reuse_address = False
    allow_reuse_port = False
    daemon_threads = True


class ViewerServer:
    """The viewer's HTTP server on 127.0.0.1 (``port=0``: any free port). ``url`` once started.

    light: None shows the light stored in the .glb; otherwise a function of the scene's band count
    giving (n^2, 3) radiance coefficients in cgaprt's z-up frame without the Condon-Shortley phase
    (`cgaprt view --env` passes the projection of its environment)."""

    def __init__(
        self,
        glb,
        light: Callable[[int], np.ndarray] | None = None,
        port: int = 8123,
        size=DEFAULT_SIZE,
        view=DEFAULT_VIEW,
        exposure: float | None = None,
        tonemap: str = "clamp",
        background: str = "env",
    ):
        path = Path(os.fspath(glb))
        if path.suffix.lower() != ".glb":
            raise ValueError(
                f"{path}: the viewer reads .glb files (write one with cgaprt export -o SCENE.glb)"
            )
        scene = read_gltf(path)  # ValueError naming the file if it is not a cgaprt export
        self._glb = path.read_bytes()
        rgb = _light_of(scene, light, path)
        self.config = view_config(scene, rgb, size, view, exposure, tonemap, background)
        self._files = {
            name: resources.files(__package__).joinpath("web", name).read_bytes()
            for name, _ in _PAGE.values()
        }
        self._glsl = {
            n: resources.files("cgaprt").joinpath("glsl", f"{n}.glsl").read_bytes() for n in _GLSL
        }
        handler = self._handler()
        try:
            self._httpd = _Server(("127.0.0.1", int(port)), handler)
        except OSError as exc:
            raise OSError(
                f"cannot listen on 127.0.0.1:{port} ({exc.strerror}); choose another --port"
            ) from None
        self.url = f"http://127.0.0.1:{self._httpd.server_address[1]}/"
        self._thread: threading.Thread | None = None

    def _handler(self):
        server = self

        class Handler(http.server.BaseHTTPRequestHandler):
            def log_message(self, *args):  # quiet: the command prints the URL once
                pass

            def do_GET(self):  # noqa: N802 (http.server's name)
                route = self.path.split("?", 1)[0]
                if route in _PAGE:
                    name, kind = _PAGE[route]
                    return self._send(server._files[name], kind)
                if route == "/scene.glb":
                    return self._send(server._glb, "model/gltf-binary")
                if route == "/config.json":
                    return self._send(json.dumps(server.config).encode(), "application/json")
                if route.startswith("/glsl/") and route[6:].removesuffix(".glsl") in server._glsl:
                    return self._send(
                        server._glsl[route[6:].removesuffix(".glsl")], "text/plain; charset=utf-8"
                    )
                self.send_error(404)

            def _send(self, body: bytes, kind: str):
                self.send_response(200)
                self.send_header("Content-Type", kind)
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Cache-Control", "no-store")
                self.end_headers()
                self.wfile.write(body)

        return Handler

    def start(self) -> "ViewerServer":
        """Serve in a background thread (tests); returns self."""
        self._thread = threading.Thread(target=self._httpd.serve_forever, daemon=True)
        self._thread.start()
        return self

    def serve_forever(self, open_browser: bool = True) -> None:
        """Serve until Ctrl-C (KeyboardInterrupt propagates after the socket is closed)."""
        if open_browser:
            webbrowser.open(self.url)
        try:
            self._httpd.serve_forever()
        finally:
            self._httpd.server_close()

    def stop(self) -> None:
        if (
            self._thread is not None
        ):  # shutdown() waits for a serve_forever loop: only when one runs
            self._httpd.shutdown()
            self._thread = None
        self._httpd.server_close()
