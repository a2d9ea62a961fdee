"""One API: the command line and the Python functions share defaults, units, options and files
(each test here is one item a new user ran into)."""
import inspect
import re
import subprocess
import sys

import numpy as np
import pytest
import trimesh

import cgaprt
from cgaprt import cli
from conftest import REPO, cli_process


def _subparser(name):
    parser = cli.build_parser()
    sub = next(a for a in parser._actions if a.dest == "command")
    return sub.choices[name]


def _defaults(parser):
    return {a.dest: a.default for a in parser._actions if a.dest != "help"}


def test_bake_defaults_are_the_same_in_python_and_on_the_command_line():
    python = inspect.signature(cgaprt.bake).parameters
    command = _defaults(_subparser("bake"))
    for name in ("bands", "mode", "samples", "bounces", "albedo", "seed"):
        assert python[name].default == command[name], name
    assert python["mode"].default == "shadowed"


def test_angles_radians_in_python_degrees_on_the_command_line_and_both_explicit():
    by_radians = cgaprt.Rotor.from_axis_angle([0, 1, 0], np.pi / 2)
    by_degrees = cgaprt.Rotor.from_axis_angle([0, 1, 0], 90, degrees=True)
    np.testing.assert_allclose(by_degrees.as_array(), by_radians.as_array(), atol=1e-15)
    args = cli.build_parser().parse_args(["rotate", "c.json", "-o", "o.json", "--axis-angle", "0,1,0,90"])
    np.testing.assert_allclose(cli._rotor_of(args), by_degrees.as_array(), atol=1e-15)
    args = cli.build_parser().parse_args(["rotate", "c.json", "-o", "o.json", "--euler-xyz", "10,20,30"])
    np.testing.assert_allclose(cli._rotor_of(args), cgaprt.Rotor.from_euler_xyz(10, 20, 30, degrees=True).as_array(),
                               atol=1e-15)
    doc = inspect.getdoc(cgaprt.conventions)
    assert "radians" in doc and "degrees" in doc  # the one place that says which


def test_load_mesh_up_matches_bake_up(tmp_path):
    """bake(load_mesh(p, up="y")) is the CLI's `bake p --up y`: same mesh hash, same transfer."""
    trimesh.creation.icosphere(subdivisions=1).export(tmp_path / "ball.obj")
    r = cli_process("bake", tmp_path / "ball.obj", "-o", tmp_path / "cli.npz", "--up", "y", "--samples", "64",
                    "--no-progress")
    assert r.returncode == 0, r.stderr
    mesh = cgaprt.load_mesh(tmp_path / "ball.obj", up="y")
    assert mesh.up == "y"
    t = cgaprt.bake(mesh, samples=64, progress=False, return_info=True)
    from_cli = cgaprt.load_transfer(tmp_path / "cli.npz", mesh)
    assert t.info["mesh_hash"] == from_cli.info["mesh_hash"] and t.info["mesh_up"] == from_cli.info["mesh_up"] == "y"
    np.testing.assert_array_equal(t.coeffs, from_cli.coeffs)
    as_stored = cgaprt.load_mesh(tmp_path / "ball.obj")
    np.testing.assert_array_equal(as_stored.vertices[:, 1], mesh.vertices[:, 2])  # y-up -> z-up
    with pytest.raises(ValueError, match="up: the file's up axis must be one of"):
        cgaprt.load_mesh(tmp_path / "ball.obj", up="x")
    assert cgaprt.mesh.default_up("scene.glb") == "y" and cgaprt.mesh.default_up("ball.obj") == "z"


@pytest.mark.parametrize("command", ["visualize", "demo", "reproduce"])
def test_every_command_has_a_description(command):
    assert _subparser(command).description


def test_bake_arguments_have_help():
    helps = {a.dest: a.help for a in _subparser("bake")._actions}
    for name in ("mesh", "bands", "seed", "mode"):
        assert helps[name], name


def test_generate_help_names_cgaprt_generate():
    r = cli_process("generate", "--help")
    assert r.returncode == 0 and r.stdout.startswith("usage: cgaprt generate"), r.stdout
    r = cli_process("generate", "--bands", "0", "specs/sh_eval.cga", "--out", "x")
    assert r.returncode == 2 and r.stderr.startswith("cgaprt generate: error:"), r.stderr


def test_visualize_without_matplotlib_names_the_extra(tmp_path):
    code = ("import sys; sys.modules['matplotlib'] = None; from cgaprt import cli; "
            f"sys.exit(cli.main(['visualize', '-o', {str(tmp_path / 'v')!r}]))")
    r = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert r.returncode == 1 and len(r.stderr.strip().splitlines()) == 1, r.stderr
    assert r.stderr.startswith("cgaprt visualize: error:") and "pip install 'cgaprt[plots]'" in r.stderr
    assert not (tmp_path / "v").exists()


def test_plots_extra_is_declared():
    text = (REPO / "pyproject.toml").read_text()
    assert re.search(r'^plots = \["matplotlib', text, re.M)


def test_readme_lists_every_file_the_demo_writes():
    from test_demo import DEMO_FILES

    readme = (REPO / "README.md").read_text()
    quick_start = readme.split("## Conventions")[0]
    for name in DEMO_FILES:
        assert f"`{name}`" in quick_start, name
