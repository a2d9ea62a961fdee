"""Inputs the fuzzer (tests/fuzz) found that the Python loaders mishandled: each is now refused
with one line naming the file (ValueError), before any large allocation."""

import gzip
import io
import json
import zipfile

import numpy as np
import pytest
from cgaprt.io.mesh import load_mesh
from cgaprt.io.transfer import load_transfer

TETRA = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nf 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n"


def _refused(load, path, fragment):
    with pytest.raises(ValueError) as err:
        load(path)
    message = str(err.value)
    assert str(path) in message and "\n" not in message and fragment in message, message


def test_obj_vertex_with_two_coordinates(tmp_path):
    path = tmp_path / "short.obj"
    path.write_text(TETRA.replace("v 0 0 1", "v 0 0"))
    _refused(load_mesh, path, "vertices have shape (4, 2), expected (V, 3)")


def test_obj_with_a_nan_vertex(tmp_path):
    path = tmp_path / "nan.obj"
    path.write_text(TETRA.replace("v 1 0 0", "v nan 0 0"))
    _refused(load_mesh, path, "vertex 1 is not finite")


def test_ply_gz_with_a_corrupt_checksum(tmp_path):
    data = bytearray(
        gzip.compress(b"ply\nformat ascii 1.0\nelement vertex 0\nend_header\n", mtime=0)
    )
    data[-8] ^= 0xFF  # the CRC32 of the trailer
    path = tmp_path / "bad.ply.gz"
    path.write_bytes(bytes(data))
    _refused(load_mesh, path, "not a readable gzip file")


def _npz(path, arrays: dict):
    with zipfile.ZipFile(path, "w") as zf:
        for name, raw in arrays.items():
            zf.writestr(f"{name}.npy", raw)


def _npy(array, header_shape=None) -> bytes:
    buf = io.BytesIO()
    np.lib.format.write_array_header_1_0(
        buf,
        {
            "descr": np.lib.format.dtype_to_descr(array.dtype),
            "fortran_order": False,
            "shape": header_shape or array.shape,
        },
    )
    return buf.getvalue() + (array.tobytes() if array.dtype != object else b"")


def test_transfer_with_an_object_array(tmp_path):
    path = tmp_path / "pickled.npz"
    _npz(path, {"transfer": _npy(np.empty(2, dtype=object)), "metadata": _npy(np.array("{}"))})
    _refused(load_transfer, path, "array 'transfer' has dtype object, expected numbers or text")


def test_transfer_header_shape_is_not_trusted(tmp_path):
    path = tmp_path / "forged.npz"  # 16 bytes of data under a header claiming 4 TB
    _npz(
        path,
        {
            "transfer": _npy(np.zeros(4, np.float32), header_shape=(10**12,)),
            "metadata": _npy(np.array("{}")),
        },
    )
    _refused(load_transfer, path, "declares shape (1000000000000,)")


def test_transfer_metadata_that_is_not_an_object(tmp_path):
    path = tmp_path / "list.npz"
    _npz(
        path,
        {
            "transfer": _npy(np.zeros((1, 1), np.float32)),
            "metadata": _npy(np.array(json.dumps([1, 2, 3]))),
        },
    )
    _refused(load_transfer, path, "metadata is a JSON list, expected an object")


def test_transfer_with_an_unterminated_npy_header(tmp_path):
    path = tmp_path / "header.npz"
    header = b"{'descr': '<f4', 'fortran_order': False, 'shape': (1,\n"
    raw = b"\x93NUMPY\x01\x00" + len(header).to_bytes(2, "little") + header
    _npz(path, {"transfer": raw, "metadata": _npy(np.array("{}"))})
    _refused(load_transfer, path, "not a readable .npz transfer file")
