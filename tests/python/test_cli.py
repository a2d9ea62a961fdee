"""The `cgaprt` command: help, usage errors, the coefficient JSON round trip, rotation, render,
and one-line errors without output for missing / corrupt / absurd inputs and invalid rotors."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys

import cli_reference as ref
import numpy as np
import pytest
from cgaprt import cli
from cgaprt.apps import lights
from cgaprt.core.conventions import cs_phase_signs
from cgaprt.io.coefficients import read_coefficients
from cli_fixtures import api, requires_gl  # noqa: F401  (fixture)

SUBCOMMANDS = [
    "project",
    "bake",
    "rotate",
    "render",
    "export",
    "convert",
    "view",
    "visualize",
    "demo",
    "reproduce",
]


def run(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


def assert_one_line_error(rc, err, sub, expected_rc=1):
    assert rc == expected_rc, err
    assert err.count("\n") == 1 and err.startswith(f"cgaprt {sub}: error: "), err
    assert "Traceback" not in err


def only(tmp_path, *names):
    """The directory holds exactly these files (no output, no temporary left behind)."""
    assert sorted(p.name for p in tmp_path.iterdir()) == sorted(names)


@pytest.mark.parametrize("sub", SUBCOMMANDS)
def test_every_subcommand_has_help(capsys, sub):
    rc, out, _ = run(capsys, sub, "--help")
    assert rc == 0 and out.startswith(f"usage: cgaprt {sub}")


def test_top_level_help_lists_the_subcommands(capsys):
    rc, out, _ = run(capsys, "--help")
    assert rc == 0
    for sub in SUBCOMMANDS:
        assert sub in out


def test_installed_entry_point():
    exe = shutil.which(
        "cgaprt", path=os.path.dirname(sys.executable) + os.pathsep + os.environ.get("PATH", "")
    )
    if exe is None:
        pytest.skip("the cgaprt script is not installed next to this interpreter")
    proc = subprocess.run([exe, "rotate", "--help"], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0 and "--axis-angle" in proc.stdout


def test_usage_errors_are_one_line_exit_2(capsys, tmp_path):
    rc, _, err = run(capsys, "rotate", tmp_path / "c.json")  # no -o, no rotation
    assert_one_line_error(
        rc, err.replace(" (see 'cgaprt rotate --help')", ""), "rotate", expected_rc=2
    )
    rc, _, err = run(capsys, "bake", "m.obj", "-o", tmp_path / "t.npz", "--mode", "glossy")
    assert rc == 2 and err.count("\n") == 1 and "glossy" in err
    rc, _, err = run(capsys, "nonsense")
    assert rc == 2 and err.count("\n") == 1
    only(tmp_path)


def test_project_builtin_writes_the_documented_schema(capsys, tmp_path, api):  # noqa: F811
    rc, out, err = run(
        capsys, "project", "builtin:paper", "-o", tmp_path / "c.json", "--bands", "4"
    )
    assert rc == 0, err
    d = json.loads((tmp_path / "c.json").read_text())
    assert d["format"] == "cgaprt-sh-coefficients" and d["version"] == 1
    assert (
        d["bands"] == 4
        and d["cs_phase"] is False
        and d["index_order"] == "l(l+1)+m"
        and d["up_axis"] == "z"
    )
    c = np.array(d["coefficients"])
    assert c.shape == (16, 3)
    expected = ref.project(lights.paper_light, 4)
    np.testing.assert_allclose(c, np.repeat(expected[:, None], 3, 1), atol=2e-3)
    # with --cs-phase the odd-m coefficients are negated, and the file says so
    rc, _, err = run(
        capsys, "project", "builtin:paper", "-o", tmp_path / "cs.json", "--bands", "4", "--cs-phase"
    )
    assert rc == 0, err
    cs = read_coefficients(tmp_path / "cs.json")
    assert cs.cs_phase is True
    np.testing.assert_allclose(cs.coeffs, c * cs_phase_signs(4)[:, None], atol=1e-12)
    only(tmp_path, "c.json", "cs.json")


@pytest.mark.parametrize("cs_phase", [False, True])
def test_rotate_matches_the_reference_and_keeps_the_convention(
    capsys,
    tmp_path,
    api,  # noqa: F811 (a fixture)
    cs_phase,
):
    flags = ["--cs-phase"] if cs_phase else []
    assert run(capsys, "project", "builtin:paper", "-o", tmp_path / "c.json", *flags)[0] == 0
    c = read_coefficients(tmp_path / "c.json")
    q = np.array([np.cos(np.radians(95)), 0.0, np.sin(np.radians(95)), 0.0])  # 190 deg about +y
    for opt, val in [
        ("--axis-angle", "0,2,0,190"),
        ("--rotor", ",".join(str(v) for v in -q)),
        ("--rotor", ",".join(str(v) for v in 3 * q)),
        ("--euler-xyz", "0,190,0"),
    ]:
        rc, _, err = run(capsys, "rotate", tmp_path / "c.json", opt, val, "-o", tmp_path / "r.json")
        assert rc == 0, err
        r = read_coefficients(tmp_path / "r.json")
        assert r.cs_phase is cs_phase and r.rotations[-1]["method"] == "exact"
        rec = np.array(r.rotations[-1]["rotor_wxyz"])
        np.testing.assert_allclose(
            rec * np.sign(rec @ q), q, atol=1e-12
        )  # q and -q are the same rotation
        np.testing.assert_allclose(r.coeffs, ref.rotate_exact(c.coeffs, q, cs_phase), atol=1e-9)
    rc, _, err = run(
        capsys,
        "rotate",
        tmp_path / "c.json",
        "--axis-angle",
        "0,1,0,190",
        "--method",
        "paper",
        "-o",
        tmp_path / "p.json",
    )
    assert rc == 0, err
    np.testing.assert_allclose(
        read_coefficients(tmp_path / "p.json").coeffs,
        ref.rotate_paper(c.coeffs, q, cs_phase),
        atol=1e-9,
    )


def test_euler_xyz_is_extrinsic():
    from cgaprt import Rotor
    from cgaprt.cli.args import euler_arg

    def rotor_matrix(q):
        return Rotor.from_array(q).matrix()

    a, b, c = 30.0, -50.0, 120.0
    rx, ry, rz = (
        rotor_matrix(ref_q)
        for ref_q in (
            [np.cos(np.radians(a / 2)), np.sin(np.radians(a / 2)), 0, 0],
            [np.cos(np.radians(b / 2)), 0, np.sin(np.radians(b / 2)), 0],
            [np.cos(np.radians(c / 2)), 0, 0, np.sin(np.radians(c / 2))],
        )
    )
    np.testing.assert_allclose(rotor_matrix(euler_arg(f"{a},{b},{c}")), rz @ ry @ rx, atol=1e-12)
    np.testing.assert_allclose(
        rotor_matrix([np.cos(0.3), 0, 0, np.sin(0.3)]),
        ref.rot_matrix([np.cos(0.3), 0, 0, np.sin(0.3)]),
        atol=1e-15,
    )


@pytest.mark.parametrize(
    "value", ["0,0,0,0", "nan,0,0,0", "1,0,inf,0", "1,2,3", "1,2,3,4,5", "a,b,c,d", ""]
)
def test_invalid_rotor_is_a_one_line_error(capsys, tmp_path, api, value):  # noqa: F811
    assert run(capsys, "project", "builtin:paper", "-o", tmp_path / "c.json")[0] == 0
    rc, _, err = run(
        capsys, "rotate", tmp_path / "c.json", f"--rotor={value}", "-o", tmp_path / "r.json"
    )
    assert (
        rc == 2
        and err.count("\n") == 1
        and err.startswith("cgaprt rotate: error:")
        and "rotor" in err
    )
    only(tmp_path, "c.json")


@pytest.mark.parametrize(
    "opt,value",
    [
        ("--axis-angle", "0,0,0,90"),
        ("--axis-angle", "0,1,0"),
        ("--axis-angle", "0,1,0,nan"),
        ("--euler-xyz", "1,2"),
    ],
)
def test_invalid_axis_angle_and_euler(capsys, tmp_path, api, opt, value):  # noqa: F811
    assert run(capsys, "project", "builtin:paper", "-o", tmp_path / "c.json")[0] == 0
    rc, _, err = run(
        capsys, "rotate", tmp_path / "c.json", f"{opt}={value}", "-o", tmp_path / "r.json"
    )
    assert rc == 2 and err.count("\n") == 1 and err.startswith("cgaprt rotate: error:")
    only(tmp_path, "c.json")


def _write(path, data: bytes | str):
    path.write_bytes(data if isinstance(data, bytes) else data.encode())
    return path


CORRUPT_JSON = [
    b"\x00\xff garbage",
    b'{"format": "cgaprt-sh-coefficients"',
    b"[1, 2, 3]",
    json.dumps(
        {
            "format": "cgaprt-sh-coefficients",
            "version": 1,
            "bands": 3,
            "cs_phase": False,
            "index_order": "l(l+1)+m",
            "up_axis": "z",
            "coefficients": [[1, 2, 3]] * 8,
        }
    ).encode(),
    json.dumps(
        {
            "format": "cgaprt-sh-coefficients",
            "version": 1,
            "bands": 1,
            "cs_phase": False,
            "index_order": "l(l+1)+m",
            "up_axis": "y",
            "coefficients": [[1, 2, 3]],
        }
    ).encode(),
    b'{"format": "cgaprt-sh-coefficients", "version": 1, "bands": 1, "cs_phase": false, '
    b'"index_order": "l(l+1)+m", "up_axis": "z", "coefficients": [[NaN, 0, 0]]}',
]


@pytest.mark.parametrize("k", range(len(CORRUPT_JSON)))
def test_corrupt_coefficient_file(capsys, tmp_path, api, k):  # noqa: F811
    bad = _write(tmp_path / "bad.json", CORRUPT_JSON[k])
    rc, _, err = run(capsys, "rotate", bad, "--axis-angle", "0,0,1,30", "-o", tmp_path / "r.json")
    assert_one_line_error(rc, err, "rotate")
    assert "bad.json" in err
    only(tmp_path, "bad.json")


def test_missing_files(capsys, tmp_path, api):  # noqa: F811
    cases = [
        ("project", [tmp_path / "none.hdr", "-o", tmp_path / "c.json"]),
        ("rotate", [tmp_path / "none.json", "--rotor", "1,0,0,0", "-o", tmp_path / "r.json"]),
        ("bake", [tmp_path / "none.obj", "-o", tmp_path / "t.npz", "--no-progress"]),
        (
            "render",
            [
                "builtin:sphere",
                "--transfer",
                tmp_path / "none.npz",
                "--env",
                "builtin:paper",
                "-o",
                tmp_path / "o.png",
            ],
        ),
        (
            "render",
            [
                tmp_path / "none.obj",
                "--transfer",
                tmp_path / "none.npz",
                "--env",
                "builtin:paper",
                "-o",
                tmp_path / "o.png",
            ],
        ),
        ("project", ["builtin:paper", "-o", tmp_path / "no" / "dir" / "c.json"]),
        ("visualize", ["-o", tmp_path / "no" / "dir"]),
        ("reproduce", ["-o", tmp_path / "no" / "dir", "--quick", "--no-progress"]),
    ]
    for sub, argv in cases:
        rc, _, err = run(capsys, sub, *argv)
        assert_one_line_error(rc, err, sub)
    only(tmp_path)


OBJ_OUT_OF_RANGE = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 2 99\n"
OBJ_GARBAGE = "this is not\x00 an obj \xff file"


@pytest.mark.parametrize(
    "content,name",
    [
        (OBJ_OUT_OF_RANGE, "range.obj"),
        (OBJ_GARBAGE, "garbage.obj"),
        ("", "empty.obj"),
        ("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nend_header\n", "trunc.ply"),
    ],
)
def test_bad_meshes(capsys, tmp_path, api, content, name):  # noqa: F811
    mesh = _write(tmp_path / name, content)
    rc, _, err = run(
        capsys, "bake", mesh, "-o", tmp_path / "t.npz", "--samples", "4", "--no-progress"
    )
    assert_one_line_error(rc, err, "bake")
    only(tmp_path, name)


def test_check_mesh_rejects_out_of_range_faces():
    from cgaprt.io.mesh import checked_mesh as check_mesh

    v = np.zeros((3, 3))
    with pytest.raises(ValueError, match="out of range"):
        check_mesh(v, [[0, 1, 3]])
    with pytest.raises(ValueError, match="out of range"):
        check_mesh(v, [[0, 1, -1]])
    with pytest.raises(ValueError, match="NaN"):
        check_mesh(np.full((3, 3), np.nan), [[0, 1, 2]])


def test_corrupt_transfer_file(capsys, tmp_path, api):  # noqa: F811
    bad = _write(tmp_path / "t.npz", b"PK\x03\x04 not really a zip")
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        bad,
        "--env",
        "builtin:paper",
        "-o",
        tmp_path / "o.png",
    )
    assert_one_line_error(rc, err, "render")
    only(tmp_path, "t.npz")


ABSURD_HDR = (
    b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2000000000 +X 2000000000\n" + b"\x02\x02\x00\x10" * 8
)
ABSURD_PNG = (
    b"\x89PNG\r\n\x1a\n\x00\x00\x00\rIHDR"
    b"\x7f\xff\xff\xff\x7f\xff\xff\xff\x08\x02\x00\x00\x00\x00\x00\x00\x00"
)


@pytest.mark.parametrize(
    "content,name",
    [
        (ABSURD_HDR, "absurd.hdr"),
        (ABSURD_PNG, "absurd.png"),
        (b"#?RADIANCE\n\x00\x01garbage", "trunc.hdr"),
        (b"v/1\x01" + b"\x00" * 20, "bad.exr"),
    ],
)
def test_absurd_or_corrupt_images(capsys, tmp_path, name, content):
    img = _write(tmp_path / name, content)
    rc, _, err = run(capsys, "project", img, "-o", tmp_path / "c.json")
    assert_one_line_error(rc, err, "project")
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        img,
        "-o",
        tmp_path / "o.png",
    )
    assert_one_line_error(rc, err, "render")
    only(tmp_path, name)


@pytest.mark.gl
@requires_gl
def test_bake_and_render_builtin(capsys, tmp_path, api):  # noqa: F811
    rc, _, err = run(
        capsys,
        "bake",
        "builtin:sphere",
        "-o",
        tmp_path / "t.npz",
        "--mode",
        "unshadowed",
        "--samples",
        "256",
        "--no-progress",
    )
    assert rc == 0, err
    assert (
        run(
            capsys,
            "project",
            "builtin:paper",
            "-o",
            tmp_path / "c.json",
            "--bands",
            "5",
            "--cs-phase",
        )[0]
        == 0
    )
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        tmp_path / "t.npz",
        "--coeffs",
        tmp_path / "c.json",
        "--size",
        "96x64",
        "--view=-90,0",
        "-o",
        tmp_path / "a.png",
    )
    assert rc == 0, err
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        "builtin:paper",
        "--size",
        "96x64",
        "--view=-90,0",
        "-o",
        tmp_path / "b.png",
    )
    assert rc == 0, err
    from PIL import Image

    with Image.open(tmp_path / "a.png") as a, Image.open(tmp_path / "b.png") as b:
        pa, pb = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    # the CS-phase 5-band file is converted and truncated to the 3-band, no-phase transfer: same
    # picture
    assert np.abs(pa - pb).max() <= 2 and pa.std() > 10
    # the top of the sphere (light mostly from +z) is brighter than the bottom
    assert pa[16, 48].mean() > pa[48, 48].mean() + 20
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        "builtin:paper",
        "--axis-angle",
        "1,0,0,180",
        "--size",
        "96x64",
        "--view=-90,0",
        "-o",
        tmp_path / "flip.png",
    )
    assert rc == 0, err
    with Image.open(tmp_path / "flip.png") as f:
        pf = np.asarray(f, dtype=float)
    assert pf[48, 48].mean() > pf[16, 48].mean() + 20  # turned upside down: now lit from below
    # a transfer of another mesh is refused
    rc, _, err = run(
        capsys,
        "render",
        "builtin:demo",
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        "builtin:paper",
        "-o",
        tmp_path / "x.png",
    )
    assert_one_line_error(rc, err, "render")
    assert "vertices" in err
    rc, _, err = run(
        capsys,
        "render",
        "builtin:sphere",
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        "builtin:paper",
        "-o",
        tmp_path / "x.jpg",
    )
    assert_one_line_error(rc, err, "render")
    only(tmp_path, "t.npz", "c.json", "a.png", "b.png", "flip.png")


def test_bake_up_y_rotates_a_y_up_mesh_into_the_light_frame(capsys, tmp_path, api):  # noqa: F811
    """A y-up file baked with --up y gives the transfer of the same scene stored z-up; render takes
    the axis from the transfer and refuses a different one."""
    from cgaprt.apps import assets

    scene = assets.demo_scene()
    v = np.asarray(scene.vertices)
    y_up = np.stack([v[:, 0], v[:, 2], -v[:, 1]], axis=1)  # z-up -> y-up, the inverse of --up y
    n = np.asarray(scene.normals)
    n_up = np.stack(
        [n[:, 0], n[:, 2], -n[:, 1]], axis=1
    )  # the scene's own normals (not the bake's welded ones)
    lines = (
        [f"v {a:.9g} {b:.9g} {c:.9g}" for a, b, c in y_up]
        + [f"vn {a:.9g} {b:.9g} {c:.9g}" for a, b, c in n_up]
        + [f"f {a + 1}//{a + 1} {b + 1}//{b + 1} {c + 1}//{c + 1}" for a, b, c in scene.faces]
    )
    (tmp_path / "scene_yup.obj").write_text("\n".join(lines) + "\n")
    common = ["--mode", "unshadowed", "--samples", "64", "--no-progress"]
    assert (
        run(
            capsys,
            "bake",
            tmp_path / "scene_yup.obj",
            "-o",
            tmp_path / "y.npz",
            "--up",
            "y",
            *common,
        )[0]
        == 0
    )
    assert run(capsys, "bake", "builtin:demo", "-o", tmp_path / "z.npz", *common)[0] == 0
    ty, tz = np.load(tmp_path / "y.npz")["transfer"], np.load(tmp_path / "z.npz")["transfer"]
    np.testing.assert_allclose(ty, tz, atol=2e-3)
    assert np.abs(tz).max() > 0.1
    rc, _, err = run(
        capsys,
        "render",
        tmp_path / "scene_yup.obj",
        "--transfer",
        tmp_path / "y.npz",
        "--env",
        "builtin:paper",
        "--up",
        "z",
        "-o",
        tmp_path / "x.png",
    )
    assert_one_line_error(rc, err, "render")
    assert "--up y" in err
    only(tmp_path, "scene_yup.obj", "y.npz", "z.npz")


def test_bake_reports_its_mesh_checks(capsys, tmp_path):
    """A new user learns from the bake, one line per check, what it found, repaired, or left
    alone."""
    obj = tmp_path / "m.obj"
    # a quad, a degenerate face (a repeated index) whose third vertex no other face uses: no normal,
    # a copy of vertex 3 (a seam) and a face wound against its neighbour
    obj.write_text(
        "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 5 5 5\nv 1 1 0\nf 1 2 3\nf 1 4 6\nf 1 1 5\n"
    )
    rc, out, err = run(
        capsys, "bake", obj, "-o", tmp_path / "m.npz", "--samples", "16", "--no-progress"
    )
    assert rc == 0, err
    assert "  normals: computed from the faces (area-weighted)" in out
    assert (
        "  vertices without a normal: 1 (zero transfer)" in out
        and "  degenerate faces: 1 (skipped)" in out
    )
    assert "  seams: 1 vertex shares a position with another vertex; welded" in out
    assert "  winding: inconsistent; 1 face flipped for the bake" in out
    assert "  open surfaces: 2 faces (two-sided" in out
    assert (
        np.load(tmp_path / "m.npz")["transfer"][[0, 1, 2, 3, 5], 0].min() > 0.1
    )  # the flipped face is lit
    rc, out, err = run(
        capsys,
        "bake",
        obj,
        "-o",
        tmp_path / "n.npz",
        "--samples",
        "16",
        "--no-progress",
        "--no-repair",
    )
    assert rc == 0, err
    assert "  winding: inconsistent; 1 face would be flipped (--no-repair" in out


# --- one API: the command line and the Python functions share defaults, units, options and files
# (each test here is one item a new user ran into)


def _subparser(name):
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices[name]


def _defaults(parser):
    return {a.dest: a.default for a in parser._actions if a.dest != "help"}


def test_bake_defaults_are_the_same_in_python_and_on_the_command_line():
    import inspect

    import cgaprt

    python = inspect.signature(cgaprt.bake).parameters
    command = _defaults(_subparser("bake"))
    for name in ("bands", "mode", "samples", "bounces", "albedo", "seed"):
        assert python[name].default == command[name], name
    assert python["mode"].default == "shadowed"


def test_angles_radians_in_python_degrees_on_the_command_line_and_both_explicit():
    import inspect

    import cgaprt
    from cgaprt.cli.args import rotor_of

    by_radians = cgaprt.Rotor.from_axis_angle([0, 1, 0], np.pi / 2)
    by_degrees = cgaprt.Rotor.from_axis_angle([0, 1, 0], 90, degrees=True)
    np.testing.assert_allclose(by_degrees.as_array(), by_radians.as_array(), atol=1e-15)
    args = cli.build_parser().parse_args(
        ["rotate", "c.json", "-o", "o.json", "--axis-angle", "0,1,0,90"]
    )
    np.testing.assert_allclose(rotor_of(args), by_degrees.as_array(), atol=1e-15)
    args = cli.build_parser().parse_args(
        ["rotate", "c.json", "-o", "o.json", "--euler-xyz", "10,20,30"]
    )
    np.testing.assert_allclose(
        rotor_of(args), cgaprt.Rotor.from_euler_xyz(10, 20, 30, degrees=True).as_array(), atol=1e-15
    )
    doc = inspect.getdoc(cgaprt.core.conventions)
    assert "radians" in doc and "degrees" in doc  # the one place that says which


@pytest.mark.parametrize("command", ["visualize", "demo", "reproduce"])
def test_every_command_has_a_description(command):
    assert _subparser(command).description


def test_bake_arguments_have_help():
    helps = {a.dest: a.help for a in _subparser("bake")._actions}
    for name in ("mesh", "bands", "seed", "mode"):
        assert helps[name], name


def test_visualize_without_matplotlib_names_the_extra(tmp_path):
    code = (
        "import sys; sys.modules['matplotlib'] = None; from cgaprt import cli; "
        f"sys.exit(cli.main(['visualize', '-o', {str(tmp_path / 'v')!r}]))"
    )
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert (
        r.stderr.startswith("cgaprt visualize: error:")
        and "pip install 'cgaprt[plots]'" in r.stderr
    )
    assert not (tmp_path / "v").exists()


def test_plots_extra_is_declared():
    import re

    from conftest import REPO

    text = (REPO / "pyproject.toml").read_text()
    assert re.search(r'^plots = \["matplotlib', text, re.M)
