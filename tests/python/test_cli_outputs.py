"""`cgaprt visualize`, `cgaprt reproduce`, and bake/render on the real data ($CGAPRT_DATA, else the
data folder beside the clone; skipped with NO_DATA_REASON where it is absent)."""

from __future__ import annotations

import json
import os

import numpy as np
import pytest
from cgaprt import cli
from cgaprt.apps import visualize
from cli_fixtures import DATA, api, requires_gl  # noqa: F401  (fixture)
from conftest import NO_DATA_REASON
from PIL import Image


def run(capsys, *argv):
    rc = cli.main([str(a) for a in argv])
    out = capsys.readouterr()
    return rc, out.out, out.err


def _png(path):
    with Image.open(path) as im:
        return np.asarray(im.convert("RGB"), dtype=float)


def test_lobe_directions_are_the_ones_in_the_notes():
    s = 1 / np.sqrt(2)
    expected = [
        (0, 0, 1),
        (0, 1, 0),
        (0, 0, 1),
        (1, 0, 0),
        (s, s, 0),
        (0, s, s),
        (0, 0, 1),
        (s, 0, s),
        (1, 0, 0),
    ]
    np.testing.assert_allclose(visualize.lobe_directions(3), expected, atol=2e-3)
    p = visualize.lobe_directions(5)
    from cgaprt import sh_eval

    vals = sh_eval(p, 5)[np.arange(25), np.arange(25)]
    assert np.all(vals[1:] > 0)  # each p_i is on a positive lobe


def test_visualize_writes_the_figures(capsys, tmp_path):
    rc, out, err = run(
        capsys, "visualize", "-o", tmp_path / "v", "--bands", "2", "--axis-angle", "1,1,0,70"
    )
    assert rc == 0, err
    names = sorted(os.listdir(tmp_path / "v"))
    assert names == ["band1_spheres.png", "lobes_after.png", "lobes_before.png"]
    before, after = (
        _png(tmp_path / "v" / "lobes_before.png"),
        _png(tmp_path / "v" / "lobes_after.png"),
    )
    assert before.std() > 5 and before.shape == after.shape and np.abs(before - after).mean() > 0.5


def test_visualize_refuses_a_png_name(capsys, tmp_path):
    rc, out, err = run(capsys, "visualize", "-o", tmp_path / "cga.png")
    assert rc == 1 and "writes three PNGs into a directory" in err and err.count("\n") == 1
    assert not (tmp_path / "cga.png").exists()


def test_sh_index_labels_print_as_plain_numbers():
    from cgaprt.core.conventions import lm_of_index

    assert f"{lm_of_index(np.int64(5))}" == "(2, -1)"  # the reproduce.png tick labels


def test_reproduce_refuses_a_data_folder_without_probes(capsys, tmp_path):
    rc, out, err = run(
        capsys,
        "reproduce",
        "-o",
        tmp_path / "r",
        "--quick",
        "--no-progress",
        "--data",
        tmp_path / "nodata",
    )
    assert rc != 0 and "nodata has no env/ folder" in err and len(err.strip().splitlines()) == 1
    assert not (tmp_path / "r").exists()


def test_reproduce_quick(capsys, tmp_path, api):  # noqa: F811
    rc, out, err = run(
        capsys, "reproduce", "-o", tmp_path / "r", "--quick", "--no-progress", "--builtin-lights"
    )
    assert rc == 0, err
    assert sorted(os.listdir(tmp_path / "r")) == ["reproduce.json", "reproduce.md", "reproduce.png"]
    text = (tmp_path / "r" / "reproduce.md").read_text()
    for table in ("Table 2", "Table 3", "Table 7", "Table 8", "Table 9", "Table 10"):
        assert table in text
    import re

    table7 = text.split("## Table 7", 1)[1].split("\n## ", 1)[0]
    assert not re.search(r"(?<![\d.])-0(?![.\d])", table7), table7  # no "-0" rotor components
    summary = json.loads((tmp_path / "r" / "reproduce.json").read_text())
    np.testing.assert_allclose(
        summary["table2"]["paper"],
        [0.39809, -0.21072, -0.28164, -0.27737, 0.309526, 0.001428, 0.12517, 0.00038, 0.09039],
        atol=3e-3,
    )
    assert summary["lights"][0].startswith("paper light")
    # the paper's method is exact at 0 and 180 degrees about an axis and wrong in between
    mse = summary["axis_max_mse_percent"]
    assert all(v[0] > 1.0 for v in mse.values())


needs_data = pytest.mark.skipif(
    not os.path.isdir(os.path.join(DATA, "mesh")), reason=NO_DATA_REASON
)


@needs_data
@pytest.mark.gl
@requires_gl
@pytest.mark.parametrize(
    "mesh,env,up",
    [
        ("mesh/spot.obj", "env/probes/uffizi.hdr", "y"),
        ("mesh/dragon_vrip_res4.ply.gz", "env/pmndrs/sky.exr", "y"),
        ("mesh/utah-teapot.obj", "env/probes/grace_probe.hdr", "y"),
    ],
)
def test_bake_and_render_shared_data(capsys, tmp_path, api, mesh, env, up):  # noqa: F811
    mesh_path, env_path = os.path.join(DATA, mesh), os.path.join(DATA, env)
    if not (os.path.isfile(mesh_path) and os.path.isfile(env_path)):
        pytest.skip(NO_DATA_REASON)
    rc, _, err = run(
        capsys,
        "bake",
        mesh_path,
        "-o",
        tmp_path / "t.npz",
        "--mode",
        "shadowed",
        "--samples",
        "64",
        "--up",
        up,
        "--no-progress",
    )
    assert rc == 0, err
    rc, _, err = run(
        capsys,
        "render",
        mesh_path,
        "--transfer",
        tmp_path / "t.npz",
        "--env",
        env_path,
        "--size",
        "160x120",
        "-o",
        tmp_path / "a.png",
    )
    assert rc == 0, err
    img = _png(tmp_path / "a.png")
    assert img.std() > 5
    rc, _, err = run(capsys, "project", env_path, "-o", tmp_path / "c.json", "--bands", "3")
    assert rc == 0, err
    rc, _, err = run(
        capsys,
        "render",
        mesh_path,
        "--transfer",
        tmp_path / "t.npz",
        "--coeffs",
        tmp_path / "c.json",
        "--up",
        up,
        "--size",
        "160x120",
        "-o",
        tmp_path / "b.png",
    )
    assert rc == 0, err
    assert (
        np.abs(_png(tmp_path / "b.png") - img).max() <= 2
    )  # --env and --coeffs of the same map agree
