"""`cgaprt view`: a local web page that shows a cgaprt glTF export lit in real time (WebGL2, or
WebGPU with ``gpu="webgpu"`` or the page's ``?gpu=webgpu``).

The server binds 127.0.0.1 only (there is no option to bind another address) and serves, all from
the installed package and the given file (no CDN; works offline): the page (web/index.html,
web/viewer.js and web/webgpu.js beside this module), ``scene.glb``, ``config.json`` (band count,
camera, light, exposure, default GPU API) and the generated shader snippets exactly as the
package ships them (``glsl/sh_rotate.glsl``, ``sh_rotate_paper.glsl``, ``sh_eval.glsl`` and the
same three under ``wgsl/`` with ``.wgsl``), and the generated probe sampler
``glsl/probe_irradiance.glsl``. A .glb with a CGAPRT_probe_volume extension gets moving objects lit
by its probes (config.json's ``probes``: viewer_probes.py; drawn by web/probes.js); objects whose
primitive carries CGAPRT_texel_transfer are shaded per pixel from its texture with
``glsl/texel_transfer.glsl`` (generated from specs/texel_transfer.cga; config.json's ``texels``:
viewer_texels.py; drawn by web/texels.js, WebGL2 only: WebGPU shades them per vertex). The camera is
cgaprt render's (renderer.frame_mesh on the glTF world positions, y up), the display transform
its too (exposure, clamp or Reinhard, sRGB, flat background), so a frame of the page and
`render_prt` of the same scene, light and rotors agree.

What the server takes from the network (docs/bad-input.md, "The viewer's server"): only requests
whose Host header names the address it serves (``127.0.0.1:PORT`` or ``localhost:PORT``; anything
else, a DNS-rebinding page included, gets 403), no CORS headers, at most MAX_CONNECTIONS
connections at once (more are closed at once), READ_TIMEOUT seconds to send a request head, and a
client that goes away mid-download is not reported.
"""

from __future__ import annotations

import http.server
import io
import json
import os
import socket
import sys
import threading
import webbrowser
from importlib import resources
from pathlib import Path
from typing import Callable

import numpy as np

from .._meta import MAX_BANDS
from ..io.engine_formats import to_y_up
from ..io.gltf import read_gltf
from ..prt import shading
from . import renderer
from .viewer_probes import probe_config
from .viewer_texels import texel_config

__all__ = [
    "ViewerApp",
    "ViewerServer",
    "view_config",
    "allowed_host",
    "DEFAULT_SIZE",
    "DEFAULT_VIEW",
    "GPU_APIS",
    "READ_TIMEOUT",
    "MAX_CONNECTIONS",
]

DEFAULT_SIZE = (960, 640)
DEFAULT_VIEW = (-60.0, 25.0)  # azimuth, elevation in degrees: cgaprt render's default
HOST = "127.0.0.1"  # the only address the viewer binds
READ_TIMEOUT = 20.0  # s a connection may take to send its request head (read at each connection)
MAX_CONNECTIONS = 32  # connections served at once; more are closed as they arrive
_SNIPPETS = ("sh_rotate", "sh_rotate_paper", "sh_eval")  # served as glsl/NAME.glsl, wgsl/NAME.wgsl
_LANGS = ("glsl", "wgsl")
GPU_APIS = ("webgl2", "webgpu")  # the page's renderers; webgpu falls back to webgl2 on the page
_PAGE = {
    "/": ("index.html", "text/html; charset=utf-8"),
    "/index.html": ("index.html", "text/html; charset=utf-8"),
    "/viewer.js": ("viewer.js", "text/javascript; charset=utf-8"),
    "/webgpu.js": ("webgpu.js", "text/javascript; charset=utf-8"),
    "/probes.js": ("probes.js", "text/javascript; charset=utf-8"),
    "/texels.js": ("texels.js", "text/javascript; charset=utf-8"),
}
_DISCONNECTS = (ConnectionError, TimeoutError, socket.timeout)


def allowed_host(host: str | None, port: int) -> bool:
    """Whether a request's Host header names the loopback address the viewer serves on ``port``
    (``127.0.0.1:PORT`` or ``localhost:PORT``, case-insensitive; a missing header is refused)."""
    if host is None:
        return False
    h = host.strip(" \t").lower()
    return h in (f"{HOST}:{port}", f"localhost:{port}")


def _check_scene(scene: dict, path: Path) -> int:
    """The scene's band count, checked: an integer from 1 to this build's MAX_BANDS that matches
    the transfer's columns in every mesh; finite positions and transfer. ValueError naming the file
    and the field."""
    for k, m in enumerate(scene["meshes"]):
        info = m["info"]
        bands = info.get("bands") if isinstance(info, dict) else None
        where = f"{path}: meshes[{k}].extras.cgaprt.bands"
        if m["transfer"].ndim != 2:  # (V, n^2, 3): the page's shaders read one channel
            raise ValueError(
                f"{path}: meshes[{k}]: an RGB transfer (3 channels); the viewer shows one-channel "
                "transfer only (shade this one with cgaprt render)"
            )
        if not isinstance(bands, int) or isinstance(bands, bool):
            raise ValueError(f"{where}: expected an integer, got {bands!r}")
        if not 1 <= bands <= MAX_BANDS:
            raise ValueError(f"{where}: must be between 1 and {MAX_BANDS}, got {bands}")
        if bands * bands != m["transfer"].shape[1]:
            raise ValueError(
                f"{where}: {bands} bands need {bands * bands} transfer columns, the mesh has "
                f"{m['transfer'].shape[1]}"
            )
        if k and bands != scene["meshes"][0]["info"]["bands"]:
            first = scene["meshes"][0]["info"]["bands"]
            raise ValueError(f"{where}: {bands}, but meshes[0] has {first}")
    for key in ("positions", "transfer"):
        if not np.all(np.isfinite(scene[key])):
            raise ValueError(f"{path}: {key}: contains NaN or infinite values")
    return int(scene["meshes"][0]["info"]["bands"])


def view_config(
    scene: dict,
    light: np.ndarray,
    size=DEFAULT_SIZE,
    view=DEFAULT_VIEW,
    exposure: float | None = None,
    tonemap: str = "clamp",
    background: str = "env",
    gpu: str = "webgl2",
) -> dict:
    """The page's config.json for a read_gltf() scene and a (n^2, 3) light in the glTF frame; gpu:
    the API the page draws with unless its URL says ``?gpu=``."""
    if gpu not in GPU_APIS:
        raise ValueError(f"--gpu must be one of {', '.join(GPU_APIS)}, got {gpu!r}")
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
        "gpu": gpu,
    }


def _light_of(
    scene: dict, light: Callable[[int], np.ndarray] | None, path: Path, bands: int
) -> np.ndarray:
    """(n^2, 3) light in the glTF frame: light(bands) (z-up, turned y-up here), else the file's
    cgaprt_light."""
    if light is not None:
        return to_y_up(light(bands))
    doc = scene["light"]
    if doc is None:
        raise ValueError(
            f"{path}: holds no light (export it with --coeffs or --env), and no --env was given"
        )
    where = f"{path}: scenes[].extras.cgaprt_light.coefficients"
    rows = doc.get("coefficients") if isinstance(doc, dict) else None
    if not isinstance(rows, list) or not all(
        isinstance(r, list)
        and len(r) == 3
        and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in r)
        for r in rows[: bands * bands]
    ):
        raise ValueError(f"{where}: expected a list of [r, g, b] number triples")
    try:
        c = np.array(rows[: bands * bands], dtype=np.float64).reshape(-1, 3)
    except (OverflowError, ValueError):
        raise ValueError(f"{where}: numbers out of range") from None
    if not np.all(np.isfinite(c)):
        raise ValueError(f"{where}: contains NaN or infinite values")
    out = np.zeros((bands * bands, 3))
    out[: len(c)] = c
    return out


class ViewerApp:
    """What the viewer serves, without a socket: the files, the config and the request handling
    (``handler_class(port)``; ``respond_bytes`` runs one raw request through it in memory).

    light: None shows the light stored in the .glb; otherwise a function of the scene's band count
    giving (n^2, 3) radiance coefficients in cgaprt's z-up frame without the Condon-Shortley phase
    (`cgaprt view --env` passes the projection of its environment). gpu: "webgl2" or "webgpu",
    the page's default API (config.json)."""

    def __init__(
        self,
        glb,
        light: Callable[[int], np.ndarray] | None = None,
        size=DEFAULT_SIZE,
        view=DEFAULT_VIEW,
        exposure: float | None = None,
        tonemap: str = "clamp",
        background: str = "env",
        gpu: str = "webgl2",
    ):
        path = Path(os.fspath(glb))
        if path.suffix.lower() != ".glb":
            raise ValueError(
                f"{path}: the viewer reads .glb files (write one with cgaprt export -o SCENE.glb)"
            )
        scene = read_gltf(path)  # ValueError naming the file if it is not a cgaprt export
        bands = _check_scene(scene, path)
        self._glb = path.read_bytes()
        rgb = _light_of(scene, light, path, bands)
        self.config = view_config(scene, rgb, size, view, exposure, tonemap, background, gpu)
        self.config["probes"] = probe_config(path, bands)
        self.config["texels"] = texel_config(path, bands)
        try:
            self._config_json = json.dumps(self.config, allow_nan=False).encode()
        except ValueError:
            raise ValueError(
                f"{path}: the viewer's config.json would hold NaN or infinity (camera or exposure "
                "of this scene)"
            ) from None
        self._files = {
            name: resources.files(__package__).joinpath("web", name).read_bytes()
            for name, _ in _PAGE.values()
        }
        package = resources.files("cgaprt")
        self._snippets = {
            f"/{lang}/{n}.{lang}": package.joinpath(lang, f"{n}.{lang}").read_bytes()
            for lang in _LANGS
            for n in _SNIPPETS
        }
        sampler = package.joinpath("glsl", "probe_irradiance.glsl").read_bytes()
        self._snippets["/glsl/probe_irradiance.glsl"] = sampler
        texel = package.joinpath("glsl", "texel_transfer.glsl").read_bytes()
        self._snippets["/glsl/texel_transfer.glsl"] = texel

    def route(self, path: str) -> tuple[int, str, bytes]:
        """(status, content type, body) of a GET for ``path`` (a request target)."""
        route = path.split("?", 1)[0]
        if route in _PAGE:
            name, kind = _PAGE[route]
            return 200, kind, self._files[name]
        if route == "/scene.glb":
            return 200, "model/gltf-binary", self._glb
        if route == "/config.json":
            return 200, "application/json", self._config_json
        if route in self._snippets:
            return 200, "text/plain; charset=utf-8", self._snippets[route]
        return 404, "", b""

    def handler_class(self, port: int):
        """The http.server handler class for a server on 127.0.0.1:``port``."""
        app = self

        class Handler(http.server.BaseHTTPRequestHandler):
            server_version = "cgaprt-view"
            sys_version = ""
            default_request_version = "HTTP/1.0"  # every answer has a status line, none is 0.9

            def setup(self):
                self.timeout = READ_TIMEOUT  # the module's value now (tests shorten it)
                super().setup()
                # The whole request head within READ_TIMEOUT, however slowly it trickles in.
                self._deadline = threading.Timer(READ_TIMEOUT, self._expire)
                self._deadline.daemon = True
                self._deadline.start()

            def _expire(self):
                try:
                    self.connection.shutdown(socket.SHUT_RDWR)
                except OSError:
                    pass

            def parse_request(self):  # reads the headers: the head is complete after it
                ok = super().parse_request()
                deadline = getattr(self, "_deadline", None)
                if deadline is not None:
                    deadline.cancel()
                return ok

            def finish(self):
                deadline = getattr(self, "_deadline", None)
                if deadline is not None:
                    deadline.cancel()
                super().finish()

            def log_message(self, *args):  # quiet: the command prints the URL once
                pass

            def do_GET(self):  # noqa: N802 (http.server's name)
                self._answer(send_body=True)

            def do_HEAD(self):  # noqa: N802
                self._answer(send_body=False)

            def _answer(self, send_body: bool):
                if not allowed_host(self.headers.get("Host"), port):
                    return self._send_error(403)
                status, kind, body = app.route(self.path)
                if status != 200:
                    return self._send_error(status)
                self.send_response(200)
                self.send_header("Content-Type", kind)
                self.send_header("Content-Length", str(len(body)))
                self.send_header("Cache-Control", "no-store")
                self.end_headers()
                if send_body:
                    self.wfile.write(body)

            def _send_error(self, status: int):
                self.send_response(status)
                self.send_header("Content-Length", "0")
                self.send_header("Connection", "close")
                self.end_headers()
                self.close_connection = True

            def handle(self):
                try:
                    super().handle()
                except _DISCONNECTS:  # the client went away or was too slow: nothing to report
                    self.close_connection = True

        return Handler

    def respond_bytes(self, request: bytes, port: int = 8123) -> bytes:
        """The response to one raw HTTP request, handled in memory exactly as over a socket (the
        request parsing and the Host check; fuzz target)."""
        out = io.BytesIO()
        base = self.handler_class(port)

        class InMemory(base):  # type: ignore[misc, valid-type]
            def setup(self):
                self.rfile, self.wfile = io.BytesIO(request), out

            def finish(self):
                pass

        InMemory(None, ("127.0.0.1", 0), None)
        return out.getvalue()


class _Server(http.server.ThreadingHTTPServer):
    # No SO_REUSEADDR / SO_REUSEPORT: a port another server holds is an error, not shared.
    allow_reuse_address = False
    allow_reuse_port = False
    daemon_threads = True
    request_queue_size = 16  # the listen backlog

    def __init__(self, *args, **kwargs):
        self._slots = threading.BoundedSemaphore(MAX_CONNECTIONS)
        super().__init__(*args, **kwargs)

    def process_request(self, request, client_address):
        if not self._slots.acquire(blocking=False):  # too many at once: this one is closed
            self.shutdown_request(request)
            return
        try:
            super().process_request(request, client_address)
        except BaseException:
            self._slots.release()
            raise

    def process_request_thread(self, request, client_address):
        try:
            super().process_request_thread(request, client_address)
        finally:
            self._slots.release()

    def handle_error(self, request, client_address):
        exc = sys.exc_info()[1]
        if isinstance(exc, _DISCONNECTS):
            return
        sys.stderr.write(
            f"cgaprt view: error answering {client_address[0]}: {type(exc).__name__}: "
            f"{' '.join(str(exc).split())}\n"
        )


class ViewerServer:
    """The viewer's HTTP server on 127.0.0.1 (``port=0``: any free port). ``url`` once started.
    Arguments as ViewerApp, plus the port."""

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
        gpu: str = "webgl2",
    ):
        self.app = ViewerApp(glb, light, size, view, exposure, tonemap, background, gpu)
        self.config = self.app.config
        port = int(port)
        if not 0 <= port <= 65535:
            raise ValueError(f"--port must be between 0 and 65535, got {port}")
        # The handler needs the port the Host header must name: bind first, then set it.
        try:
            self._httpd = _Server((HOST, port), http.server.BaseHTTPRequestHandler)
        except OSError as exc:
            raise OSError(
                f"cannot listen on {HOST}:{port} ({exc.strerror}); choose another --port"
            ) from None
        self.port = int(self._httpd.server_address[1])
        self._httpd.RequestHandlerClass = self.app.handler_class(self.port)
        self.url = f"http://{HOST}:{self.port}/"
        self._thread: threading.Thread | None = None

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
        # shutdown() waits for a serve_forever loop: only when one runs
        if self._thread is not None:
            self._httpd.shutdown()
            self._thread = None
        self._httpd.server_close()
