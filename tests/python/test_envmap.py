"""Image input (.hdr / .exr / .pfm), environment-map layouts and their projection.

References are independent of the C++ code: files are written here byte by byte (PFM, RGBE) or by
the
OpenEXR PyPI package; directions follow the documented formulas re-implemented in numpy; SH values
come from scipy.
"""

from __future__ import annotations

import glob
import os
import struct

import cgaprt
import numpy as np
import pytest
from cgaprt.core.conventions import cs_phase_signs
from conftest import NO_DATA_REASON, SHARED_DATA
from sh_reference import real_sh_scipy

SHARED_ENV = str(SHARED_DATA / "env") if (SHARED_DATA / "env").is_dir() else None
LAYOUT_SHAPES = {  # (width, height) of small test maps
    "latlong": (64, 32),
    "angular_probe": (64, 64),
    "cube_faces": (16, 96),
    "cube_cross_horizontal": (64, 48),
    "cube_cross_vertical": (48, 64),
}


# ------------------------------------------------------------------------------------------ helpers


def latlong_dirs(w: int, h: int) -> np.ndarray:
    u = (np.arange(w) + 0.5) / w
    v = (np.arange(h) + 0.5) / h
    theta = np.pi * v[:, None] * np.ones((1, w))
    phi = np.pi - 2 * np.pi * u[None, :] * np.ones((h, 1))
    return np.stack([np.sin(theta) * np.cos(phi), np.sin(theta) * np.sin(phi), np.cos(theta)], -1)


def probe_dirs(n: int) -> tuple[np.ndarray, np.ndarray]:
    """Debevec's angular map with the view axis along +x, image up +z, image right -y; and a mask of
    texel centres inside the disc."""
    c = (np.arange(n) + 0.5) / n
    a = (2 * c - 1)[None, :] * np.ones((n, 1))
    b = (1 - 2 * c)[:, None] * np.ones((1, n))
    r = np.hypot(a, b)
    psi = np.pi * r
    with np.errstate(invalid="ignore", divide="ignore"):
        s = np.where(r > 0, np.sin(psi) / r, np.pi)
    return np.stack([np.cos(psi), -s * a, s * b], -1), r < 1


def cube_face_dirs(s: int) -> np.ndarray:
    """(6, S, S, 3): the OpenGL cube-map table, faces +x, -x, +y, -y, +z, -z, row 0 at t = 0."""
    c = 2 * (np.arange(s) + 0.5) / s - 1
    tc, sc = np.meshgrid(c, c, indexing="ij")
    one = np.ones_like(sc)
    faces = [
        (one, -tc, -sc),
        (-one, -tc, sc),
        (sc, one, tc),
        (sc, -one, -tc),
        (sc, -tc, one),
        (-sc, -tc, -one),
    ]
    d = np.stack([np.stack(f, -1) for f in faces])
    return d / np.linalg.norm(d, axis=-1, keepdims=True)


def faces_to_cross(faces: np.ndarray, vertical: bool) -> np.ndarray:
    s = faces.shape[1]
    blocks = {
        0: (2, 1),
        1: (0, 1),
        2: (1, 0),
        3: (1, 2),
        4: (1, 1),
        5: (1, 3) if vertical else (3, 1),
    }
    shape = (4 * s, 3 * s) if vertical else (3 * s, 4 * s)
    out = np.zeros(shape + faces.shape[3:], faces.dtype)
    for f, (col, row) in blocks.items():
        face = faces[f][::-1, ::-1] if (vertical and f == 5) else faces[f]
        out[row * s : (row + 1) * s, col * s : (col + 1) * s] = face
    return out


def smooth_light(d: np.ndarray) -> np.ndarray:
    """A smooth, not band-limited RGB light: a broad exponential lobe plus a polynomial."""
    a = np.array([0.3, -0.5, 0.81])
    a /= np.linalg.norm(a)
    lobe = np.exp(2.0 * (d @ a))
    return np.stack([lobe, 0.5 * lobe + d[..., 0] ** 2, 1.0 + d[..., 1] * d[..., 2]], -1)


def write_pfm(path, img: np.ndarray, little: bool = True) -> None:
    img = np.asarray(img, np.float32)
    grey = img.ndim == 2
    h, w = img.shape[:2]
    data = img[::-1].astype("<f4" if little else ">f4").tobytes()  # bottom row first
    with open(path, "wb") as f:
        f.write(f"{'Pf' if grey else 'PF'}\n{w} {h}\n{-1.0 if little else 1.0}\n".encode())
        f.write(data)


def rgbe_bytes(img: np.ndarray) -> np.ndarray:
    """(H, W, 4) uint8 RGBE (Ward): mantissas scaled by 256 / 2^e of the largest channel."""
    v = img.max(axis=-1)
    m, e = np.frexp(v)
    scale = np.where(v > 1e-32, m * 256.0 / np.where(v > 1e-32, v, 1), 0)
    out = np.zeros(img.shape[:2] + (4,), np.uint8)
    out[..., :3] = np.clip(np.floor(img * scale[..., None]), 0, 255).astype(np.uint8)
    out[..., 3] = np.where(v > 1e-32, e + 128, 0).astype(np.uint8)
    return out


def rgbe_decode(b: np.ndarray) -> np.ndarray:
    f = np.where(b[..., 3] > 0, np.ldexp(1.0, b[..., 3].astype(int) - 136), 0.0)
    return (b[..., :3] * f[..., None]).astype(np.float32)


def rle_channel(values: np.ndarray) -> bytes:
    out, i, n = bytearray(), 0, len(values)
    while i < n:
        run = 1
        while i + run < n and run < 127 and values[i + run] == values[i]:
            run += 1
        if run >= 3:
            out += bytes([128 + run, values[i]])
            i += run
            continue
        j = i  # literal dump up to the next run of 3
        while (
            j < n
            and j - i < 128
            and not (j + 2 < n and values[j] == values[j + 1] == values[j + 2])
        ):
            j += 1
        out += bytes([j - i]) + bytes(values[i:j])
        i = j
    return bytes(out)


def write_hdr(path, img: np.ndarray, rle: bool = True) -> np.ndarray:
    """Writes RGBE; returns what a correct reader must decode."""
    b = rgbe_bytes(np.asarray(img, np.float64))
    h, w = b.shape[:2]
    with open(path, "wb") as f:
        f.write(
            (
                f"#?RADIANCE\n# written by cgaprt tests\nFORMAT=32-bit_rle_rgbe\n\n-Y {h} +X {w}\n"
            ).encode()
        )
        for row in b:
            if rle:
                f.write(bytes([2, 2, w >> 8, w & 255]))
                for k in range(4):
                    f.write(rle_channel(row[:, k]))
            else:
                f.write(row.tobytes())
    return rgbe_decode(b)


def write_exr(path, img: np.ndarray, compression: str = "ZIP", half: bool = False) -> np.ndarray:
    openexr = pytest.importorskip("OpenEXR")
    data = np.ascontiguousarray(img, np.float16 if half else np.float32)
    header = {
        "compression": getattr(openexr, f"{compression}_COMPRESSION"),
        "type": openexr.scanlineimage,
    }
    channels = {"RGB": data} if data.ndim == 3 else {"Y": data}
    with openexr.File(header, channels) as f:
        f.write(str(path))
    return data.astype(np.float32)


def sample_image(h=12, w=24, seed=1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    img = rng.uniform(0.0, 4.0, (h, w, 3)) ** 3
    img[0, 0] = 0.0
    img[1, :] = [1.5, 0.25, 0.125]  # constant row: exercises RLE runs
    return img.astype(np.float32)


# -------------------------------------------------------------------------------------- image input


@pytest.mark.parametrize("little", [True, False])
def test_pfm_roundtrip_rgb_and_orientation(tmp_path, little):
    img = sample_image()
    p = tmp_path / "a.pfm"
    write_pfm(p, img, little)
    got = cgaprt.read_image(p)
    assert got.dtype == np.float32 and got.shape == img.shape
    np.testing.assert_array_equal(got, img)  # top row first, whatever PFM's bottom-up storage


def test_pfm_grey_is_replicated(tmp_path):
    g = sample_image()[..., 0]
    p = tmp_path / "g.pfm"
    write_pfm(p, g)
    got = cgaprt.read_image(p)
    for c in range(3):
        np.testing.assert_array_equal(got[..., c], g)


@pytest.mark.parametrize("rle,w", [(True, 24), (False, 24), (True, 8), (False, 5), (True, 300)])
def test_hdr_roundtrip(tmp_path, rle, w):
    img = sample_image(w=w)
    p = tmp_path / "a.hdr"
    expected = write_hdr(p, img, rle)
    got = cgaprt.read_image(p)
    assert got.shape == img.shape
    np.testing.assert_array_equal(got, expected)
    # RGBE keeps 8 bits of mantissa relative to each texel's largest channel
    assert np.all(np.abs(got - img) <= img.max(axis=-1, keepdims=True) / 128 + 1e-30)


@pytest.mark.parametrize(
    "compression,half",
    [
        ("NO", False),
        ("ZIP", False),
        ("PIZ", True),
        ("DWAB", True),
        ("DWAB", False),
        ("DWAA", True),
        ("RLE", True),
        ("B44", True),
    ],
)
def test_exr_roundtrip(tmp_path, compression, half):
    img = sample_image(h=40, w=80)
    p = tmp_path / f"a_{compression}.exr"
    expected = write_exr(p, img, compression, half)
    got = cgaprt.read_image(p)
    assert got.shape == img.shape and got.dtype == np.float32
    if compression in ("DWAB", "DWAA", "B44"):  # lossy codecs: compare with OpenEXR's own decode
        import OpenEXR

        with OpenEXR.File(str(p)) as f:
            ref = f.channels()["RGB"].pixels.astype(np.float32)
        np.testing.assert_allclose(got, ref, rtol=1e-3, atol=1e-3)
        assert np.mean(np.abs(got - expected)) < 0.1 * np.mean(np.abs(expected))
    else:
        np.testing.assert_array_equal(got, expected)


def test_exr_luminance_only(tmp_path):
    y = sample_image()[..., 1]
    p = tmp_path / "y.exr"
    write_exr(p, y)
    got = cgaprt.read_image(p)
    for c in range(3):
        np.testing.assert_array_equal(got[..., c], y)


def test_exr_luminance_chroma_and_unknown_channels_are_refused(tmp_path):
    openexr = pytest.importorskip("OpenEXR")
    y = sample_image()[..., 1]
    header = {"compression": openexr.ZIP_COMPRESSION, "type": openexr.scanlineimage}
    yc = tmp_path / "yc.exr"
    with openexr.File(header, {"Y": y, "RY": 0.1 * y, "BY": -0.1 * y}) as f:
        f.write(str(yc))
    with pytest.raises(ValueError, match=r"yc\.exr.*chroma"):
        cgaprt.read_image(yc)
    depth = tmp_path / "depth.exr"
    with openexr.File(header, {"Z": y}) as f:
        f.write(str(depth))
    with pytest.raises(ValueError, match=r"depth\.exr.*no R, G, B or Y channel.*Z"):
        cgaprt.read_image(depth)


def test_format_is_chosen_by_content_not_extension(tmp_path):
    img = sample_image()
    p = tmp_path / "really_a_pfm.exr"
    write_pfm(p, img)
    np.testing.assert_array_equal(cgaprt.read_image(p), img)


@pytest.mark.parametrize("fmt", ["pfm", "exr"])  # Radiance RGBE cannot encode NaN / Inf
def test_nonfinite_texels_are_an_error_naming_the_file_unless_sanitised(tmp_path, fmt):
    img = sample_image()
    img[3, 5, 1] = np.nan
    img[7, 2, 0] = np.inf
    p = tmp_path / f"bad.{fmt}"
    if fmt == "pfm":
        write_pfm(p, img)
    else:
        write_exr(p, img)
    with pytest.raises(ValueError, match=r"bad\.%s.*not finite" % fmt):
        cgaprt.read_image(p)
    env = cgaprt.load_envmap(p, layout="latlong", sanitize=True)
    assert env.sanitized == 2
    assert np.all(np.isfinite(env.data))
    assert env.data[3, 5, 1] == 0 and env.data[7, 2, 0] == 0
    assert env.data[3, 5, 0] == img[3, 5, 0]  # only the non-finite channel is replaced


def _bad_files(tmp_path):
    """(name, bytes) of files that must be refused with an error naming them."""
    img = sample_image(h=16, w=32)
    good_pfm = tmp_path / "good.pfm"
    write_pfm(good_pfm, img)
    good_hdr = tmp_path / "good.hdr"
    write_hdr(good_hdr, img, rle=True)
    good_flat = tmp_path / "flat.hdr"
    write_hdr(good_flat, img, rle=False)
    pfm, hdr, flat = good_pfm.read_bytes(), good_hdr.read_bytes(), good_flat.read_bytes()
    header_end = hdr.index(b"+X 32\n") + 6
    zero_run = (
        hdr[:header_end] + bytes([2, 2, 0, 32]) + bytes([0]) * 64
    )  # a zero count: stb would spin forever
    return {
        "empty.pfm": b"",
        "text.hdr": b"hello, I am not an image\n" * 10,
        "truncated.pfm": pfm[: len(pfm) // 2],
        "header_only.pfm": b"PF\n32 16\n",
        "bad_width.pfm": b"PF\n3x2 16\n-1\n" + bytes(100),
        "zero_scale.pfm": b"PF\n2 2\n0\n" + bytes(48),
        "absurd.pfm": b"PF\n100000000 100000000\n-1.0\n" + bytes(64),
        "absurd_texels.pfm": b"PF\n65536 65536\n-1.0\n" + bytes(64),
        "truncated_rle.hdr": hdr[: header_end + (len(hdr) - header_end) // 2],
        "truncated_flat.hdr": flat[: len(flat) - 7],
        "zero_run.hdr": zero_run,
        "bad_scanline.hdr": hdr[:header_end] + bytes([2, 2, 0, 31]) + hdr[header_end + 4 :],
        "no_format.hdr": b"#?RADIANCE\n\n-Y 2 +X 2\n" + bytes(16),
        "flipped.hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n+Y 2 +X 2\n" + bytes(16),
        "absurd.hdr": b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 900000000 +X 900000000\n"
        + bytes(16),
        "header_only.hdr": hdr[: header_end - 6],
        "magic_only.exr": bytes([0x76, 0x2F, 0x31, 0x01]),
        "garbage.exr": bytes([0x76, 0x2F, 0x31, 0x01, 2, 0, 0, 0]) + b"\xff" * 300,
    }


def test_malformed_files_give_errors_naming_the_file(tmp_path):
    for name, data in _bad_files(tmp_path).items():
        p = tmp_path / name
        p.write_bytes(data)
        with pytest.raises(ValueError, match=name.replace(".", r"\.")) as info:
            cgaprt.read_image(p)
        if name.startswith("absurd"):
            assert "absurd" in str(info.value)
        if name.startswith("truncated"):
            assert "truncated" in str(info.value)


def test_missing_file_and_directory(tmp_path):
    with pytest.raises(FileNotFoundError, match="nothere.exr"):
        cgaprt.load_envmap(tmp_path / "nothere.exr")
    with pytest.raises(ValueError, match="directory"):
        cgaprt.read_image(tmp_path)


def _exr_with_data_window(tmp_path, xmax, ymax) -> bytes:
    p = tmp_path / "w.exr"
    write_exr(p, sample_image(h=8, w=16), "NO")
    raw = bytearray(p.read_bytes())
    i = raw.index(b"dataWindow\0box2i\0") + len(b"dataWindow\0box2i\0") + 4
    raw[i + 8 : i + 16] = struct.pack("<ii", xmax, ymax)
    return bytes(raw)


def test_exr_absurd_or_empty_data_window_is_refused_before_allocating(tmp_path):
    for name, (xm, ym) in {
        "huge.exr": (2**31 - 2, 2**31 - 2),
        "wide.exr": (10**6, 7),
        "empty.exr": (-5, 7),
    }.items():
        p = tmp_path / name
        p.write_bytes(_exr_with_data_window(tmp_path, xm, ym))
        with pytest.raises(ValueError, match=name.replace(".", r"\.")) as info:
            cgaprt.read_image(p)
        assert ("absurd" in str(info.value)) or ("empty" in str(info.value))


@pytest.mark.parametrize("cut", [0.3, 0.6, 0.95])
def test_truncated_exr(tmp_path, cut):
    p = tmp_path / "t.exr"
    write_exr(p, sample_image(h=64, w=128), "ZIP")
    raw = p.read_bytes()
    q = tmp_path / "cut.exr"
    q.write_bytes(raw[: int(len(raw) * cut)])
    with pytest.raises(ValueError, match=r"cut\.exr"):
        cgaprt.read_image(q)


def test_exr_compression_unknown_to_this_openexr_is_a_clean_error(tmp_path):
    openexr = pytest.importorskip("OpenEXR")
    if not hasattr(openexr, "ZSTD_COMPRESSION"):
        pytest.skip("this OpenEXR package cannot write ZSTD")
    p = tmp_path / "zstd.exr"
    try:
        write_exr(p, sample_image(), "ZSTD")
    except Exception:  # noqa: BLE001 - writer without ZSTD support
        pytest.skip("ZSTD writing unavailable")
    try:
        got = cgaprt.read_image(p)  # a newer system OpenEXR may read it
    except ValueError as e:
        assert "zstd.exr" in str(e)
    else:
        np.testing.assert_array_equal(got, sample_image())


# ------------------------------------------------------------------------------------------ shared
# data


def _shared(pattern):
    if SHARED_ENV is None:
        return []
    return sorted(glob.glob(os.path.join(SHARED_ENV, pattern)))


@pytest.mark.parametrize(
    "path",
    _shared("*/*.exr") or [pytest.param(None, marks=pytest.mark.skip(reason=NO_DATA_REASON))],
)
def test_shared_dwab_exr_matches_openexr_package(path):
    openexr = pytest.importorskip("OpenEXR")
    got = cgaprt.read_image(path)
    with openexr.File(path) as f:
        ref = f.channels()["RGB"].pixels.astype(np.float32)
    assert got.shape == ref.shape
    np.testing.assert_allclose(got, ref, rtol=1e-6, atol=0)
    env = cgaprt.load_envmap(path)
    assert env.layout == "latlong"
    c = cgaprt.project_envmap(env, 3)
    assert c.shape == (9, 3) and np.all(c[0] > 0)


@pytest.mark.parametrize(
    "path",
    _shared("probes/*.hdr") or [pytest.param(None, marks=pytest.mark.skip(reason=NO_DATA_REASON))],
)
def test_shared_hdr_probes(path):
    env = cgaprt.load_envmap(path)
    h, w = env.data.shape[:2]
    assert env.layout == ("angular_probe" if w == h else "latlong")
    assert np.all(env.data >= 0)
    c = env.project(3)
    assert np.all(c[0] > 0)


# --------------------------------------------------------------------------------------------
# layouts


def test_layout_inference():
    assert cgaprt.EnvMap(np.zeros((8, 16, 3))).layout == "latlong"
    assert cgaprt.EnvMap(np.zeros((16, 16, 3))).layout == "angular_probe"
    assert cgaprt.EnvMap(np.zeros((12, 16, 3))).layout == "cube_cross_horizontal"
    assert cgaprt.EnvMap(np.zeros((16, 12, 3))).layout == "cube_cross_vertical"
    assert cgaprt.EnvMap(np.zeros((6, 4, 4, 3))).layout == "cube_faces"
    assert cgaprt.EnvMap(np.zeros((8, 16, 3)), "equirectangular").layout == "latlong"
    with pytest.raises(ValueError, match="layout="):
        cgaprt.EnvMap(np.zeros((8, 24, 3)))
    with pytest.raises(ValueError, match="layout="):
        cgaprt.project_envmap(np.ones((10, 7, 3)), 3)
    assert cgaprt.EnvMap(np.zeros((8, 24, 3)), "latlong").layout == "latlong"  # explicit: any shape


def test_wrong_layouts_are_refused(tmp_path):
    with pytest.raises(ValueError, match="square"):
        cgaprt.EnvMap(np.zeros((8, 16, 3)), "angular_probe")
    with pytest.raises(ValueError, match="4S x 3S"):
        cgaprt.EnvMap(np.zeros((10, 12, 3)), "cube_cross_horizontal")
    with pytest.raises(ValueError, match="3S x 4S"):
        cgaprt.EnvMap(np.zeros((8, 16, 3)), "vcross")
    with pytest.raises(ValueError, match="cube_faces"):
        cgaprt.EnvMap(np.zeros((8, 16, 3)), "cube_faces")
    with pytest.raises(ValueError, match="unknown environment-map layout"):
        cgaprt.EnvMap(np.zeros((8, 16, 3)), "mirrorball")
    with pytest.raises(ValueError, match=r"\(H, W, 3\)"):
        cgaprt.EnvMap(np.zeros((8, 16)))
    p = tmp_path / "odd.pfm"
    write_pfm(p, np.ones((5, 7, 3)))
    with pytest.raises(ValueError, match=r"odd\.pfm.*layout="):
        cgaprt.load_envmap(p)
    with pytest.raises(ValueError, match=r"odd\.pfm.*square"):
        cgaprt.load_envmap(p, layout="probe")


def test_texel_directions_follow_the_documented_conventions():
    d, s = cgaprt.envmap_texel_directions("latlong", 32, 16)
    np.testing.assert_allclose(d, latlong_dirs(32, 16), atol=1e-14)
    d, s = cgaprt.envmap_texel_directions("angular_probe", 32, 32)
    ref, inside = probe_dirs(32)
    np.testing.assert_allclose(d[inside], ref[inside], atol=1e-14)
    faces = cube_face_dirs(8)
    d, s = cgaprt.envmap_texel_directions("cube_faces", 8, 48)
    np.testing.assert_allclose(d, faces.reshape(48, 8, 3), atol=1e-14)
    for name, vertical in (("cube_cross_horizontal", False), ("cube_cross_vertical", True)):
        w, h = (24, 32) if vertical else (32, 24)
        d, s = cgaprt.envmap_texel_directions(name, w, h)
        np.testing.assert_allclose(d, faces_to_cross(faces, vertical), atol=1e-14)
        assert np.all((s > 0) == (np.linalg.norm(d, axis=-1) > 0))


def test_orientation_landmarks():
    """Documented landmarks: lat-long centre column +x, u = 1/4 -> +y, top row +z; probe centre +x,
    up +z, right -y; the cross's centre block +z, its right neighbour +x."""
    d, _ = cgaprt.envmap_texel_directions("latlong", 4, 2, subsamples=1)
    # u = 0.625 and 0.125 (texel centres) around the equator (theta = pi/4, 3 pi/4)
    np.testing.assert_allclose(
        d[0, 1],
        [
            np.sin(np.pi / 4) * np.cos(np.pi / 4),
            np.sin(np.pi / 4) * np.sin(np.pi / 4),
            np.cos(np.pi / 4),
        ],
    )
    d, _ = cgaprt.envmap_texel_directions("latlong", 400, 201)
    np.testing.assert_allclose(d[100, 200], [1, 0, 0], atol=0.02)  # centre column
    np.testing.assert_allclose(d[100, 100], [0, 1, 0], atol=0.02)  # u = 1/4
    np.testing.assert_allclose(d[100, 300], [0, -1, 0], atol=0.02)
    np.testing.assert_allclose(d[0, 17], [0, 0, 1], atol=0.02)
    d, _ = cgaprt.envmap_texel_directions("angular_probe", 101, 101)
    np.testing.assert_allclose(d[50, 50], [1, 0, 0], atol=1e-12)
    np.testing.assert_allclose(
        d[25, 50], [0, 0, 1], atol=0.05
    )  # half way up: 90 degrees from the view axis
    np.testing.assert_allclose(d[50, 75], [0, -1, 0], atol=0.05)  # right
    d, _ = cgaprt.envmap_texel_directions("cube_cross_horizontal", 40, 30)
    np.testing.assert_allclose(d[15, 15], [0, 0, 1], atol=0.1)
    np.testing.assert_allclose(d[15, 25], [1, 0, 0], atol=0.1)
    np.testing.assert_allclose(d[5, 15], [0, 1, 0], atol=0.1)


def test_cross_is_seamless():
    """Neighbouring texels across every block edge of the crosses see neighbouring directions."""
    for name, (w, h) in (("cube_cross_horizontal", (64, 48)), ("cube_cross_vertical", (48, 64))):
        d, s = cgaprt.envmap_texel_directions(name, w, h)
        used = s > 0
        step = (
            2.5 * np.pi / (2 * (w // (3 if "vertical" in name else 4)))
        )  # a little over one texel's angle
        for axis in (0, 1):
            a, b = (d[:-1], d[1:]) if axis == 0 else (d[:, :-1], d[:, 1:])
            ua, ub = (used[:-1], used[1:]) if axis == 0 else (used[:, :-1], used[:, 1:])
            both = ua & ub
            ang = np.arccos(np.clip(np.sum(a * b, -1), -1, 1))[both]
            assert ang.max() < step


def test_texel_solid_angles_are_exact():
    d, s = cgaprt.envmap_texel_directions("latlong", 16, 8)
    t = np.pi * np.arange(9) / 8
    band = (np.cos(t[:-1]) - np.cos(t[1:])) * (2 * np.pi / 16)
    np.testing.assert_allclose(s, band[:, None] * np.ones((1, 16)), rtol=1e-13)
    n = 8
    d, s = cgaprt.envmap_texel_directions("cube_faces", n, 6 * n)
    e = np.linspace(-1, 1, n + 1)

    def f(a, b):
        return np.arctan2(a * b, np.sqrt(1 + a * a + b * b))

    exact = (
        f(e[None, 1:], e[1:, None])
        - f(e[None, :-1], e[1:, None])
        - f(e[None, 1:], e[:-1, None])
        + f(e[None, :-1], e[:-1, None])
    )
    for face in range(6):
        np.testing.assert_allclose(s[face * n : (face + 1) * n], exact, rtol=1e-13)
    for layout, (w, h) in LAYOUT_SHAPES.items():
        _, s = cgaprt.envmap_texel_directions(layout, w, h)
        assert abs(s.sum() - 4 * np.pi) < 1e-6, layout


def test_probe_solid_angles_against_brute_force():
    """The probe density pi sin(pi r) / r integrated on a fine grid, the rim clipped, per texel."""
    n = 16
    _, s = cgaprt.envmap_texel_directions("angular_probe", n, n, subsamples=3)
    fine = 200  # points per texel side
    for i, j in [(8, 8), (3, 5), (0, 7), (1, 2), (0, 0), (4, 0), (15, 10)]:
        a0, b1 = -1 + 2 * j / n, 1 - 2 * i / n
        c = (np.arange(fine) + 0.5) / fine * (2 / n)
        a = a0 + c[None, :]
        b = b1 - c[:, None]
        r = np.hypot(a, b)
        dens = np.where(r < 1, np.pi * np.sin(np.pi * np.minimum(r, 1)) / r, 0.0)
        brute = dens.sum() * (2 / n / fine) ** 2
        assert abs(s[i, j] - brute) < 2e-4 * max(brute, 1e-3) + 1e-7, (i, j, s[i, j], brute)


# -----------------------------------------------------------------------------------------
# projection


def _constant_map(layout, value, dtype=np.float64):
    w, h = LAYOUT_SHAPES[layout]
    _, s = cgaprt.envmap_texel_directions(layout, w, h)
    img = np.where(s[..., None] > 0, 1.0, 0.0) * np.asarray(
        value, np.float64
    )  # unused texels black
    img = img.astype(dtype)
    return img.reshape(6, w, w, 3) if layout == "cube_faces" else img


@pytest.mark.parametrize("layout", list(LAYOUT_SHAPES))
@pytest.mark.parametrize("dtype", [np.float32, np.float64])
def test_constant_map_projects_to_dc_only(layout, dtype):
    value = [1.0, 0.5, 2.0]
    img = _constant_map(layout, value, dtype)
    for bands in (3, 5):
        c = cgaprt.project_envmap(img, bands, layout)
        assert c.dtype == np.float64 and c.shape == (bands * bands, 3)
        np.testing.assert_allclose(c[0], np.sqrt(4 * np.pi) * np.array(value), atol=1e-6)
        np.testing.assert_allclose(c[1:], 0.0, atol=1e-6)
    # unused texels really are unused: garbage there changes nothing
    if layout in ("angular_probe", "cube_cross_horizontal", "cube_cross_vertical"):
        w, h = LAYOUT_SHAPES[layout]
        _, s = cgaprt.envmap_texel_directions(layout, w, h)
        junk = img.copy()
        junk[s == 0] = 1e6
        np.testing.assert_array_equal(
            cgaprt.project_envmap(junk, 3, layout), cgaprt.project_envmap(img, 3, layout)
        )


def _render(layout, w, h, f):
    d, s = cgaprt.envmap_texel_directions(layout, w, h)
    img = f(d) * (s[..., None] > 0)
    return img.reshape(6, w, w, 3) if layout == "cube_faces" else img


def test_layouts_agree_on_the_same_analytic_function():
    bands = 4
    truth = cgaprt.project_function(smooth_light, bands, "quadrature", 200_000)
    maps = {
        "latlong": _render("latlong", 512, 256, smooth_light),
        "cube_cross_horizontal": _render("cube_cross_horizontal", 512, 384, smooth_light),
        "cube_cross_vertical": _render("cube_cross_vertical", 384, 512, smooth_light),
        "cube_faces": _render("cube_faces", 128, 768, smooth_light),
        "angular_probe": _render("angular_probe", 512, 512, smooth_light),
    }
    coeffs = {k: cgaprt.project_envmap(v, bands, k) for k, v in maps.items()}
    for k, c in coeffs.items():
        assert np.abs(c - truth).max() < 1e-3, (k, np.abs(c - truth).max())
    assert np.abs(coeffs["latlong"] - coeffs["cube_cross_horizontal"]).max() < 1e-3


def test_single_texel_lands_where_the_convention_says():
    """One lit texel, one node per texel: c = L * solid_angle * Y(node) with scipy's SH, the node at
    the documented texel centre (lat-long: the centre in phi and in z = cos theta, the equal-area
    middle of the row)."""
    for layout, (w, h), (i, j) in (
        ("latlong", (32, 16), (4, 9)),
        ("angular_probe", (32, 32), (10, 21)),
        ("cube_cross_horizontal", (32, 24), (9, 27)),
        ("cube_cross_vertical", (24, 32), (29, 10)),
    ):
        d, s = cgaprt.envmap_texel_directions(layout, w, h, subsamples=1)
        node = d[i, j]
        if layout == "latlong":
            z = 0.5 * (np.cos(np.pi * i / h) + np.cos(np.pi * (i + 1) / h))
            phi = np.pi - 2 * np.pi * (j + 0.5) / w
            node = np.array([np.sqrt(1 - z * z) * np.cos(phi), np.sqrt(1 - z * z) * np.sin(phi), z])
        img = np.zeros((h, w, 3))
        img[i, j] = [1.0, 2.0, 3.0]
        for cs in (False, True):
            c = cgaprt.project_envmap(img, 4, layout, cs_phase=cs, subsamples=1)
            y = real_sh_scipy(node[None], 4, cs)[0]
            np.testing.assert_allclose(
                c, s[i, j] * y[:, None] * np.array([1.0, 2.0, 3.0]), atol=1e-12
            )


def test_projection_independent_of_threads_and_dtype():
    img = _render("latlong", 96, 48, smooth_light)
    one = cgaprt.project_envmap(img, 5, threads=1)
    two = cgaprt.project_envmap(img, 5, threads=2)
    three = cgaprt.project_envmap(img, 5, threads=3)
    np.testing.assert_array_equal(one, two)
    np.testing.assert_array_equal(one, three)
    f32 = cgaprt.project_envmap(img.astype(np.float32), 5)
    np.testing.assert_allclose(f32, one, rtol=1e-6, atol=1e-6)
    # non-contiguous input is accepted too (converted once)
    big = np.zeros((48, 192, 3))
    big[:, ::2] = img
    np.testing.assert_allclose(cgaprt.project_envmap(big[:, ::2], 5), one, atol=1e-12)


def test_cs_phase_convention():
    img = _render("latlong", 64, 32, smooth_light)
    plain = cgaprt.project_envmap(img, 4)
    cs = cgaprt.project_envmap(img, 4, cs_phase=True)
    np.testing.assert_allclose(cs, plain * cs_phase_signs(4)[:, None], atol=1e-14)


def test_projection_errors():
    img = np.ones((8, 16, 3))
    bad = img.copy()
    bad[2, 3, 1] = np.nan
    with pytest.raises(ValueError, match=r"row 2, column 3.*not finite"):
        cgaprt.project_envmap(bad, 3)
    with pytest.raises(ValueError, match="bands"):
        cgaprt.project_envmap(img, 0)
    with pytest.raises(ValueError, match="bands"):
        cgaprt.project_envmap(img, 99)
    with pytest.raises(ValueError, match="subsamples"):
        cgaprt.project_envmap(img, 3, subsamples=0)


def test_load_envmap_paths_and_cube_face_files(tmp_path):
    faces = _render("cube_faces", 16, 96, smooth_light).astype(np.float32)
    paths = []
    for k in range(6):
        p = tmp_path / f"face{k}.pfm"
        write_pfm(p, faces[k])
        paths.append(p)
    env = cgaprt.load_envmap(paths)
    assert env.layout == "cube_faces" and env.data.shape == (6, 16, 16, 3)
    np.testing.assert_array_equal(env.data, faces)
    np.testing.assert_allclose(
        cgaprt.project_envmap(paths, 3), cgaprt.project_envmap(faces, 3), atol=1e-12
    )
    with pytest.raises(ValueError, match="6 files"):
        cgaprt.load_envmap(paths[:5])
    write_pfm(paths[3], np.ones((8, 8, 3)))
    with pytest.raises(ValueError, match="face3.pfm"):
        cgaprt.load_envmap(paths)
    ll = tmp_path / "ll.hdr"
    expected = write_hdr(ll, _render("latlong", 64, 32, smooth_light))
    np.testing.assert_allclose(
        cgaprt.project_envmap(ll, 3), cgaprt.project_envmap(expected, 3), atol=1e-12
    )
    assert "latlong" in repr(cgaprt.load_envmap(ll))
