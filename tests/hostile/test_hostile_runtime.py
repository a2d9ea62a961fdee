"""Hostile input against the C++ runtime: thread pools that cannot start, OpenEXR headers that
declare
huge allocations, and argument checks before any allocation (issue J). Memory bounds are checked in
a
child process under an address-space limit (RLIMIT_AS), as `ulimit -v` would."""

import struct
import subprocess
import sys
import textwrap

import cgaprt
import numpy as np
import pytest
from cli_fixtures import requires_gl

# The child raises its own address-space limit to what it uses after the imports plus this margin.
MARGIN = 768 << 20


def run_limited(body: str) -> subprocess.CompletedProcess:
    """Runs `body` in a fresh Python under RLIMIT_AS = (address space after importing cgaprt) +
    MARGIN."""
    script = textwrap.dedent(f"""
        import resource, sys
        import numpy as np
        import cgaprt
        def vm_size():
            for line in open("/proc/self/status"):
                if line.startswith("VmSize:"):
                    return int(line.split()[1]) * 1024
        limit = vm_size() + {MARGIN}
        resource.setrlimit(resource.RLIMIT_AS, (limit, limit))
    """) + textwrap.dedent(body)
    return subprocess.run(
        [sys.executable, "-c", script], capture_output=True, text=True, timeout=120
    )


def test_thread_pool_that_cannot_start_its_threads_still_returns_the_same_result():
    # 600 threads reserve ~4.8 GB of stacks: most cannot start under the limit. The process used to
    # abort ("terminate called without an active exception"); now the chunks run on the caller.
    r = run_limited("""
        rng = np.random.default_rng(1)
        d = rng.normal(size=(1 << 17, 3))
        want = cgaprt.sh_eval(d, 4, threads=1)
        got = cgaprt.sh_eval(d, 4, threads=600)
        assert np.array_equal(got, want)
        c = rng.normal(size=(1 << 15, 16, 3))
        q = rng.normal(size=(1 << 15, 4))
        assert np.array_equal(cgaprt.rotate(c, q, threads=600), cgaprt.rotate(c, q, threads=1))
        print("ok")
    """)
    assert r.returncode == 0, r.stderr
    assert r.stdout.strip() == "ok"


def _attr(name: str, typ: str, value: bytes) -> bytes:
    return name.encode() + b"\0" + typ.encode() + b"\0" + struct.pack("<i", len(value)) + value


def exr_bytes(w: int = 2, h: int = 2, after_window: bytes = b"", tiled: bool = False) -> bytes:
    """A small uncompressed float RGB scanline OpenEXR file, written byte by byte, with extra
    attributes after the dataWindow (where the loader's old check stopped)."""
    channels = (
        b"".join(c.encode() + b"\0" + struct.pack("<iBBBBii", 2, 0, 0, 0, 0, 1, 1) for c in "BGR")
        + b"\0"
    )
    box = struct.pack("<iiii", 0, 0, w - 1, h - 1)
    header = (
        _attr("channels", "chlist", channels)
        + _attr("compression", "compression", b"\0")
        + _attr("dataWindow", "box2i", box)
        + after_window
        + _attr("displayWindow", "box2i", box)
        + _attr("lineOrder", "lineOrder", b"\0")
        + _attr("pixelAspectRatio", "float", struct.pack("<f", 1))
        + _attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0))
        + _attr("screenWindowWidth", "float", struct.pack("<f", 1))
        + b"\0"
    )
    head = struct.pack("<ii", 20000630, 2 | (0x200 if tiled else 0)) + header
    row = struct.pack("<f", 0.5) * (3 * w)
    chunks = [struct.pack("<ii", y, len(row)) + row for y in range(h)]
    start = len(head) + 8 * h
    offsets = b"".join(struct.pack("<Q", start + y * len(chunks[0])) for y in range(h))
    return head + offsets + b"".join(chunks)


def test_handmade_exr_reads(tmp_path):
    p = tmp_path / "ok.exr"
    p.write_bytes(exr_bytes())
    np.testing.assert_array_equal(cgaprt.load_envmap(p).data, np.full((2, 2, 3), 0.5, np.float32))


@pytest.mark.parametrize(
    "name, extra, tiled, message",
    [
        # An unknown attribute after the dataWindow declaring 1.6 GB: OpenEXR allocated it before
        # reading.
        (
            "attr.exr",
            b"foo\0opaqueT\0" + struct.pack("<i", 1_600_000_000) + b"xxxx",
            False,
            r"attribute 'foo' declares 1600000000 bytes",
        ),
        # Tiles of 32768 x 32768 texels for a 2 x 2 image: the tile buffers alone are gigabytes.
        (
            "tiles.exr",
            _attr("tiles", "tiledesc", struct.pack("<IIB", 1 << 15, 1 << 15, 0)),
            True,
            r"tiles of 1073741824 texels for an image of 4 texels",
        ),
    ],
)
def test_hostile_exr_header_is_refused_without_allocating(tmp_path, name, extra, tiled, message):
    p = tmp_path / name
    p.write_bytes(exr_bytes(after_window=extra, tiled=tiled))
    assert p.stat().st_size < 2048
    r = run_limited(f"""
        try:
            cgaprt.load_envmap({str(p)!r})
        except ValueError as e:
            print(e)
    """)
    assert r.returncode == 0, r.stderr
    assert name in r.stdout
    assert __import__("re").search(message, r.stdout), r.stdout


@pytest.mark.parametrize(
    "call, message",
    [
        (
            lambda: cgaprt.project_envmap(np.ones((8, 16, 3)), 2.5),
            r"bands must be an integer, got 2\.5",
        ),
        (
            lambda: cgaprt.project_envmap(np.ones((8, 16, 3)), 3, threads=-1),
            r"threads must be in \[0, 1024\].*got -1",
        ),
        (
            lambda: cgaprt.project_envmap(np.ones((8, 16, 3)), 3, cs_phase="no"),
            r"cs_phase must be True or False, got 'no'",
        ),
        (
            lambda: cgaprt.project_envmap(np.ones((8, 16, 3)), 3, subsamples=9),
            r"subsamples must be in \[1, 8\]",
        ),
        (lambda: cgaprt.project_function(lambda d: d[:, 0], 1000), r"bands must be in \[1, \d+\]"),
        (
            lambda: cgaprt.irradiance_at([0, 0, 1], np.ones(9), cs_phase="yes"),
            r"cs_phase must be True or False",
        ),
        (
            lambda: cgaprt.irradiance_at([0, 0, 1], np.ones(9), threads=2.0),
            r"threads must be an integer, got 2\.0",
        ),
    ],
)
def test_arguments_are_checked_before_any_work(call, message):
    with pytest.raises(ValueError, match=message):
        call()


@pytest.mark.gl
@requires_gl
def test_render_size_the_renderer_cannot_allocate_is_a_clean_error():
    r = run_limited("""
        from cgaprt.render import renderer as render
        v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
        try:
            render.render_colors(v, np.array([[0, 1, 2]]), np.ones((3, 3)), size=(8192, 8192))
        except ValueError as e:
            print(e)
    """)
    assert r.returncode == 0, r.stderr
    assert r.stdout.startswith(
        "image size 8192x8192: the OpenGL renderer could not allocate its framebuffer"
    ), r.stdout


def test_image_header_bytes_outside_utf8_are_escaped_and_the_file_named(tmp_path):
    # The quoted pixel format holds the bytes 0xff 0xfe: the message used to be undecodable in
    # Python
    # (UnicodeDecodeError, naming no file).
    p = tmp_path / "odd.hdr"
    p.write_bytes(b"#?RADIANCE\nFORMAT=\xff\xfe\n\n-Y 1 +X 1\n\0\0\0\0")
    with pytest.raises(
        ValueError, match=r"odd\.hdr: unsupported Radiance pixel format '\\xff\\xfe'"
    ):
        cgaprt.load_envmap(p)


@pytest.mark.parametrize(
    "kw, message",
    [
        ({"bands": 1000}, r"bands must be in \[1, \d+\]"),
        ({"bands": 2.5}, r"bands must be an integer, got 2\.5"),
        ({"samples": 10**8}, r"samples must be in \[1, 1048576\]"),
        ({"threads": -1}, r"threads must be in \[0, 1024\]"),
        ({"cs_phase": "no"}, r"cs_phase must be True or False"),
        ({"seed": -3}, r"seed must be in \[0, "),
    ],
)
def test_bake_arguments_are_checked_before_allocating(kw, message):
    v = np.array([[0, 0, 0], [1, 0, 0], [0, 1, 0]], float)
    f = np.array([[0, 1, 2]])
    r = run_limited(f"""
        v = np.array({v.tolist()}); f = np.array({f.tolist()})
        try:
            cgaprt.bake(v, f, progress=False, **{kw!r})
        except ValueError as e:
            print(e)
    """)
    assert r.returncode == 0, r.stderr
    assert __import__("re").search(message, r.stdout), r.stdout


@pytest.mark.parametrize(
    "transfer, light, message",
    [
        (
            np.array([[1.0, np.nan, 0, 0]]),
            np.ones(4),
            r"transfer: 1 of 1 vertices have non-finite coefficients",
        ),
        (np.ones((2, 4)), np.array([1.0, np.inf, 0, 0]), r"light_coeffs: not finite"),
    ],
)
def test_shade_refuses_non_finite_input(transfer, light, message):
    with pytest.raises(ValueError, match=message):
        cgaprt.shade(transfer, light)


def _transfer_file_with(tmp_path, **meta_changes):
    import json

    t = cgaprt.bake(
        np.eye(3), [[0, 1, 2]], mode="unshadowed", samples=16, progress=False, return_info=True
    )
    good = tmp_path / "t.npz"
    cgaprt.save_transfer(good, t)
    arrays = dict(np.load(good, allow_pickle=False))
    meta = json.loads(str(arrays["metadata"]))
    meta.update(meta_changes)
    arrays["metadata"] = np.array(json.dumps(meta))
    bad = tmp_path / "bad.npz"
    np.savez(bad, **arrays)
    return bad


@pytest.mark.parametrize(
    "changes, message",
    [
        ({"cs_phase": "yes"}, r"bad\.npz: metadata cs_phase must be true or false, got 'yes'"),
        ({"bands": 2.5}, r"bad\.npz: metadata bands must be a non-negative integer"),
    ],
)
def test_transfer_metadata_values_are_typed(tmp_path, changes, message):
    with pytest.raises(ValueError, match=message):
        cgaprt.load_transfer(_transfer_file_with(tmp_path, **changes))


@pytest.mark.parametrize(
    "call",
    [
        lambda: cgaprt.sh_eval(np.array([[0, 0, 1.0]]), 3, cs_phase="no"),
        lambda: cgaprt.rotate(np.ones(9), [1, 0, 0, 0], cs_phase="no"),
        lambda: cgaprt.sh_rotation_matrix([1, 0, 0, 0], 3, cs_phase="no"),
    ],
)
def test_cs_phase_must_be_a_bool(call):
    with pytest.raises(ValueError, match=r"cs_phase must be True or False, got 'no'"):
        call()


def test_tiny_and_huge_rotors_are_one_rule_in_python_and_the_cli(tmp_path):
    import argparse

    from cgaprt.cli.args import rotor_arg

    for q in ([1e-320, 0, 0, 0], [1e308, 1e308, 0, 0]):
        np.testing.assert_allclose(rotor_arg(",".join(map(repr, q))), cgaprt.Rotor(*q).as_array())
    with pytest.raises(argparse.ArgumentTypeError, match="zero"):
        rotor_arg("0,0,0,0")


def test_cli_rotor_of_huge_components_leaks_no_numpy_warning(tmp_path):
    from conftest import cli_process

    coeffs = tmp_path / "c.json"
    r = cli_process("project", "builtin:paper", "--bands", "2", "-o", coeffs)
    assert r.returncode == 0, r.stderr
    r = cli_process("rotate", coeffs, "--rotor", "1e308,1e308,0,0", "-o", tmp_path / "r.json")
    assert r.returncode == 0 and r.stderr == "", r.stderr


def test_obj_that_is_not_utf8_is_read_or_refused_naming_the_file(tmp_path):
    # trimesh guessed the encoding with charset_normalizer, which is not installed: "No module named
    # ..."
    latin = tmp_path / "latin.obj"
    latin.write_bytes(b"# caf\xe9\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")
    assert cgaprt.load_mesh(latin).faces.tolist() == [[0, 1, 2]]
    garbage = tmp_path / "garbage.obj"
    garbage.write_bytes(bytes(range(256)) * 20)
    with pytest.raises(ValueError, match=r"garbage\.obj: ") as err:
        cgaprt.load_mesh(garbage)
    assert "charset_normalizer" not in str(err.value)
