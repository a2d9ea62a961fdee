"""Hostile clients and hostile scenes for `cgaprt view` (issue S): the server answers only requests
naming the loopback address it serves (DNS rebinding gets 403), sends no CORS headers, closes idle
and trickling connections within READ_TIMEOUT, serves at most MAX_CONNECTIONS connections at once,
and says nothing when a client goes away mid-download; a scene whose extras or positions are bad is
refused in one line naming the file and the field."""

import json
import socket
import struct
import subprocess
import sys
import threading
import time

import cgaprt
import numpy as np
import pytest
from cgaprt.io.mesh import Mesh
from cgaprt.render import viewer
from cgaprt.render.viewer import ViewerServer
from conftest import cli_process

TETRA_V = np.array([(0, 0, 0), (1, 0, 0), (0, 1, 0), (0, 0, 1)], np.float32)
TETRA_F = np.array([(0, 2, 1), (0, 1, 3), (0, 3, 2), (1, 2, 3)], np.int64)


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    path = tmp_path_factory.mktemp("viewer-hostile") / "scene.glb"
    t = cgaprt.bake(TETRA_V, TETRA_F, bands=2, samples=16, progress=False, return_info=True)
    t.info["mesh_up"] = "z"
    light = cgaprt.Coefficients(np.linspace(0.1, 1, 12).reshape(4, 3), source="test")
    cgaprt.export_gltf(path, Mesh(TETRA_V, TETRA_F, None, "tetra"), t, light)
    return path


@pytest.fixture
def server(scene):
    s = ViewerServer(scene, port=0).start()
    yield s
    s.stop()


def _request(port: int, raw: bytes, timeout: float = 10) -> bytes:
    with socket.create_connection(("127.0.0.1", port), timeout=timeout) as c:
        c.sendall(raw)
        chunks = []
        while True:
            b = c.recv(65536)
            if not b:
                return b"".join(chunks)
            chunks.append(b)


def _get(port: int, path: str, host: str | None) -> tuple[int, bytes, bytes]:
    head = f"GET {path} HTTP/1.1\r\n" + (f"Host: {host}\r\n" if host is not None else "") + "\r\n"
    response = _request(port, head.encode())
    status_line, _, rest = response.partition(b"\r\n")
    headers, _, body = rest.partition(b"\r\n\r\n")
    return int(status_line.split()[1]), headers.lower(), body


@pytest.mark.parametrize(
    "host",
    [
        "evil.example.com",
        "evil.example.com:{port}",
        "127.0.0.1",
        "127.0.0.1:1",
        "localhost.evil.example.com:{port}",
        "0.0.0.0:{port}",
        "[::1]:{port}",
        "",
        None,
    ],
)
@pytest.mark.parametrize("path", ["/scene.glb", "/config.json", "/"])
def test_a_foreign_host_gets_403_and_nothing_else(server, host, path):
    host = None if host is None else host.format(port=server.port)
    status, headers, body = _get(server.port, path, host)
    assert status == 403 and body == b""
    assert b"access-control-" not in headers


@pytest.mark.parametrize("host", ["127.0.0.1:{port}", "localhost:{port}", "LocalHost:{port}"])
def test_the_served_address_gets_the_scene_without_cors_headers(server, scene, host):
    status, headers, body = _get(server.port, "/scene.glb", host.format(port=server.port))
    assert status == 200 and body == scene.read_bytes()
    assert b"access-control-" not in headers
    status, headers, body = _get(server.port, "/config.json", f"127.0.0.1:{server.port}")
    assert status == 200 and json.loads(body)["bands"] == 2
    assert b"access-control-" not in headers


def test_the_read_timeout_default_is_at_most_30_seconds():
    assert 0 < viewer.READ_TIMEOUT <= 30
    assert 1 <= viewer.MAX_CONNECTIONS <= 256


def test_idle_and_trickling_connections_are_closed(scene, monkeypatch):
    monkeypatch.setattr(viewer, "READ_TIMEOUT", 0.5)
    s = ViewerServer(scene, port=0).start()
    try:
        idle = socket.create_connection(("127.0.0.1", s.port), timeout=10)
        trickle = socket.create_connection(("127.0.0.1", s.port), timeout=10)
        t0 = time.monotonic()
        trickle.sendall(b"GET / HTTP/1.1\r\n")
        closed = False
        while time.monotonic() - t0 < 5:  # one header byte every 0.1 s: never a complete head
            try:
                trickle.sendall(b"X")
            except OSError:
                closed = True
                break
            trickle.settimeout(0.1)
            try:
                if trickle.recv(1024) == b"":
                    closed = True
                    break
            except socket.timeout:
                pass
            except OSError:
                closed = True
                break
        assert closed and time.monotonic() - t0 < 3
        idle.settimeout(5)
        assert idle.recv(1024) == b""  # closed by the server, not by this timeout
        assert time.monotonic() - t0 < 3
        idle.close()
        trickle.close()
        assert _get(s.port, "/config.json", f"localhost:{s.port}")[0] == 200
    finally:
        s.stop()


def test_connections_beyond_the_cap_are_closed_not_given_threads(scene, monkeypatch):
    monkeypatch.setattr(viewer, "MAX_CONNECTIONS", 4)
    monkeypatch.setattr(viewer, "READ_TIMEOUT", 10.0)
    s = ViewerServer(scene, port=0).start()
    held = []
    try:
        before = threading.active_count()
        held = [socket.create_connection(("127.0.0.1", s.port), timeout=5) for _ in range(40)]
        time.sleep(0.5)
        # the server's threads: at most one per served connection plus one timer each
        assert threading.active_count() - before <= 2 * 4
        refused = 0
        for c in held[4:]:
            c.settimeout(5)
            try:
                refused += c.recv(1) == b""
            except OSError:
                refused += 1
        assert refused == len(held) - 4
    finally:
        for c in held:
            c.close()
    time.sleep(0.3)
    try:
        assert _get(s.port, "/", f"127.0.0.1:{s.port}")[0] == 200  # slots come back
    finally:
        s.stop()


def test_clients_that_disconnect_mid_download_print_no_traceback(scene):
    proc = subprocess.Popen(
        [sys.executable, "-m", "cgaprt.cli", "view", str(scene), "--no-browser", "--port", "0"],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        line = proc.stdout.readline()
        port = int(line.split("http://127.0.0.1:", 1)[1].split("/", 1)[0])
        for k in range(30):
            c = socket.create_connection(("127.0.0.1", port), timeout=5)
            path = "/glsl/sh_rotate_paper.glsl" if k % 2 else "/scene.glb"
            c.sendall(f"GET {path} HTTP/1.1\r\nHost: 127.0.0.1:{port}\r\n\r\n".encode())
            c.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack("ii", 1, 0))
            c.close()  # a reset, before the answer
        time.sleep(0.5)
        assert _get(port, "/config.json", f"127.0.0.1:{port}")[0] == 200
    finally:
        proc.terminate()
        _, err = proc.communicate(timeout=20)
    assert "Traceback" not in err and "BrokenPipe" not in err, err
    assert len(err.strip().splitlines()) <= 1, err


def _glb_parts(path):
    data = path.read_bytes()
    (n,) = struct.unpack_from("<I", data, 12)
    doc = json.loads(data[20 : 20 + n])
    (m,) = struct.unpack_from("<I", data, 20 + n)
    return doc, bytearray(data[28 + n : 28 + n + m])


def _write_glb(path, doc, blob):
    js = json.dumps(doc).encode()
    js += b" " * (-len(js) % 4)
    blob = bytes(blob) + b"\0" * (-len(blob) % 4)
    total = 28 + len(js) + len(blob)
    path.write_bytes(
        struct.pack("<III", 0x46546C67, 2, total)
        + struct.pack("<II", len(js), 0x4E4F534A)
        + js
        + struct.pack("<II", len(blob), 0x004E4942)
        + blob
    )


def _refused(path, *words):
    t0 = time.monotonic()
    r = cli_process("view", path, "--no-browser", "--port", "0")
    assert time.monotonic() - t0 < 30
    assert r.returncode != 0 and r.stdout == "", (r.stdout, r.stderr)
    lines = r.stderr.strip().splitlines()
    assert len(lines) == 1 and lines[0].startswith("cgaprt view: error: "), r.stderr
    assert "Traceback" not in r.stderr and path.name in lines[0]
    for w in words:
        assert w.lower() in lines[0].lower(), lines[0]


@pytest.mark.parametrize("bands", [4000, 0, -1, 3, 2.5, True, "2", None])
def test_bands_in_the_extras_are_checked_against_the_transfer(scene, tmp_path, bands):
    doc, blob = _glb_parts(scene)
    doc["meshes"][0]["extras"]["cgaprt"]["bands"] = bands
    bad = tmp_path / "bands.glb"
    _write_glb(bad, doc, blob)
    _refused(bad, "bands")


def test_nan_positions_are_refused_not_served(scene, tmp_path):
    doc, blob = _glb_parts(scene)
    acc = doc["accessors"][doc["meshes"][0]["primitives"][0]["attributes"]["POSITION"]]
    view = doc["bufferViews"][acc["bufferView"]]
    start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
    blob[start : start + 4] = struct.pack("<f", float("nan"))
    acc.pop("min", None), acc.pop("max", None)
    bad = tmp_path / "nan.glb"
    _write_glb(bad, doc, blob)
    t0 = time.monotonic()
    r = cli_process("view", bad, "--no-browser", "--port", "0")
    assert time.monotonic() - t0 < 30
    lines = r.stderr.strip().splitlines()
    assert r.returncode != 0 and len(lines) == 1 and "Traceback" not in r.stderr, r.stderr
    assert bad.name in lines[0] and ("nan" in lines[0].lower() or "finite" in lines[0].lower())


def test_config_json_never_holds_nan(scene):
    s = ViewerServer(scene, port=0)
    try:
        text = s.app.route("/config.json")[2].decode()
        json.loads(text, parse_constant=lambda name: pytest.fail(f"config.json holds {name}"))
    finally:
        s.stop()
