"""The version is written once, in the file VERSION; every reader agrees with it."""

import importlib.metadata
import re
from pathlib import Path

import cgaprt
from cgaprt import generator

REPO = Path(__file__).resolve().parents[2]
VERSION = (REPO / "VERSION").read_text().strip()


def test_every_reader_agrees():
    assert re.fullmatch(r"\d+\.\d+\.\d+", VERSION)
    assert (
        cgaprt.__version__
        == generator.__version__
        == importlib.metadata.version("cgaprt")
        == VERSION
    )


def test_no_other_file_writes_it():
    assert 'dynamic = ["version"]' in (REPO / "pyproject.toml").read_text()
    assert not re.search(r"^version\s*=", (REPO / "pyproject.toml").read_text(), re.M)
    cmake = (REPO / "CMakeLists.txt").read_text()
    assert "project(cgaprt VERSION ${_cgaprt_version}" in cmake and VERSION not in cmake
    for path in [*REPO.glob("generator/**/*.py"), *REPO.glob("python/cgaprt/**/*.py")]:
        assert f'"{VERSION}"' not in path.read_text(), path
