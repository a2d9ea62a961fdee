"""`cgaprt bake-probes`: a small bake end to end, and bad --resolution / --spacing / --bounds
refused in one line naming the argument, with no output file."""

import numpy as np
import pytest
import trimesh
from cgaprt.cli import main
from cgaprt.prt.probes import load_probes
from probe_scenes import rooms


@pytest.fixture(scope="module")
def scene(tmp_path_factory):
    v, f, _ = rooms([(0.0, 1.0)], 0, h=0.5)
    path = tmp_path_factory.mktemp("scene") / "room.obj"
    trimesh.Trimesh(v, f, process=False).export(path)
    return path


def test_bake_probes_writes_a_grid(scene, tmp_path, capsys):
    out = tmp_path / "probes.npz"
    args = ["bake-probes", str(scene), "-o", str(out), "--resolution", "3,2,2", "--samples", "64",
            "--surface-samples", "64", "--no-progress", "--depth-resolution", "4"]  # fmt: skip
    assert main(args) == 0
    assert "3x2x2 probes" in capsys.readouterr().out
    grid = load_probes(out)
    assert grid.resolution == (3, 2, 2) and grid.transfer.shape == (3, 2, 2, 9, 9)
    assert grid.depth.shape == (3, 2, 2, 4, 4, 2) and np.isfinite(grid.transfer).all()
    three = tmp_path / "probes.bin"
    assert main([*args, "--three", str(three)]) == 0
    assert three.read_bytes()[:8] == b"CGAPRTPB"


@pytest.mark.parametrize(
    "option, value, status, words",
    [
        ("--resolution", "4,0,4", 2, "--resolution"),
        ("--resolution", "4,4", 2, "--resolution"),
        ("--resolution", "a,b,c", 2, "--resolution"),
        ("--spacing", "-1", 2, "--spacing"),
        ("--spacing", "nan", 2, "--spacing"),
        ("--spacing", "0.00001", 1, "spacing"),
        ("--bounds", "0,0,0,1,1,0", 2, "--bounds"),
        ("--bounds", "0,0,0,1,1", 2, "--bounds"),
        ("--bounds", "0,0,0,1,inf,1", 2, "--bounds"),
    ],
)
def test_bad_grid_arguments(scene, tmp_path, capsys, option, value, status, words):
    out = tmp_path / "probes.npz"
    assert main(["bake-probes", str(scene), "-o", str(out), f"{option}={value}"]) == status
    err = capsys.readouterr().err
    assert err.startswith("cgaprt bake-probes: error: ") and err.count("\n") == 1, err
    assert words in err
    assert list(tmp_path.iterdir()) == []


def test_a_surface_transfer_file_is_gathered(scene, tmp_path, capsys):
    t = tmp_path / "t.npz"
    base = ["--samples", "32", "--no-progress"]
    assert main(["bake", str(scene), "-o", str(t), "--mode", "interreflected", *base]) == 0
    out = tmp_path / "p.npz"
    argv = ["bake-probes", str(scene), "-o", str(out), "--resolution", "2,2,2", "--transfer",
            str(t), "--max-offset", "0.75", *base]  # fmt: skip
    assert main(argv) == 0
    grid = load_probes(out)
    assert grid.info["surface_samples"] is None and grid.info["max_offset"] == 0.75
    argv[argv.index("--resolution")] = "--bands"
    argv[argv.index("2,2,2")] = "2"
    out.unlink()
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--transfer" in err and not out.exists()


def test_three_needs_three_bands(scene, tmp_path, capsys):
    argv = ["bake-probes", str(scene), "-o", str(tmp_path / "p.npz"), "--bands", "2", "--three",
            str(tmp_path / "p.bin")]  # fmt: skip
    assert main(argv) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--three" in err and list(tmp_path.iterdir()) == []


def test_resolution_and_spacing_exclude_each_other(scene, tmp_path, capsys):
    out = tmp_path / "probes.npz"
    argv = ["bake-probes", str(scene), "-o", str(out), "--resolution", "2,2,2", "--spacing", "1"]
    assert main(argv) == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "--spacing" in err and not out.exists()
