"""glTF 2.0 / GLB reading for load_mesh: strict and bounded.

cgaprt reads the geometry of a glTF scene itself (trimesh still reads OBJ, PLY, STL and OFF):

- the container: a GLB header and its chunks, or a .gltf JSON file; the JSON nested at most
  MAX_JSON_DEPTH deep, UTF-8, without NaN or Infinity;
- every buffer, bufferView, accessor, mesh, node and scene is checked as the glTF 2.0
  specification asks before anything is allocated: integer counts >= 1, offsets and strides
  aligned and inside their views and buffers, component types allowed for each attribute
  (POSITION and NORMAL float VEC3, indices unsigned byte/short/int SCALAR), node hierarchies that
  are strict trees (a cycle is named), finite transforms;
- a memory budget: the flattened scene's vertex and face count (instances x their primitives)
  and the bytes of every buffer read are known from the JSON alone, and a scene that would need
  more than half of this process's memory limit (or than MAX_VERTICES / MAX_FACES) is refused;
- buffers come from the GLB's BIN chunk, from base64 ``data:`` URIs, or from regular files named
  by a relative URI inside the glTF file's folder (no absolute paths, no ``..`` out of it, no
  symbolic link leading out of it); FIFOs, devices and directories are refused before they are
  read, and a file shorter than its buffer's byteLength too;
- sparse accessors are applied; index values are checked against the vertex count; a node whose
  world transform is singular (a zero scale) cannot be placed: its mesh instances are dropped and
  one warning line (logger ``cgaprt``) names the nodes.

Every refusal is a ValueError whose message starts with the file and the JSON path of the value,
e.g. ``scene.glb: accessors[3].count: -1 is negative``.

The traversal order and the instance names are those trimesh gave (cgaprt read glTF through it
before), so a mesh hash computed from a glTF file stays the same: the scene's root nodes and each
node's children are taken last first (a stack), a node is named by its ``name`` (else its index)
made unique with ``_1``, ``_2``..., and a node whose mesh has several primitives gives one
instance per primitive, named ``<node>_1``, ``<node>_2``...
"""

from __future__ import annotations

import base64
import binascii
import json
import logging
import math
import os
import re
import stat
import struct
from dataclasses import dataclass
from pathlib import Path
from urllib.parse import unquote

import numpy as np

try:
    import resource  # POSIX only: the process's memory limits
except ImportError:  # pragma: no cover (Windows)
    resource = None

__all__ = ["Instance", "Document", "load_document", "parse_document", "read_scene"]

log = logging.getLogger("cgaprt")

MAX_JSON_DEPTH = 64  # glTF itself nests about 6 deep; extras get the rest
MAX_FILE_BYTES = 4 << 30  # a .gltf, .glb or external buffer larger than this is refused
MAX_VERTICES = 1 << 26  # vertices of the flattened scene (every instance counted)
MAX_FACES = 1 << 27
# What load_mesh holds per flattened vertex and face at its peak (float64 positions and normals,
# their concatenation, the float32 result): the budget's estimate.
BYTES_PER_VERTEX = 160
BYTES_PER_FACE = 64

_GLB_MAGIC, _JSON_CHUNK, _BIN_CHUNK = b"glTF", 0x4E4F534A, 0x004E4942
_COMPONENTS = {
    5120: np.dtype("i1"),
    5121: np.dtype("u1"),
    5122: np.dtype("<i2"),
    5123: np.dtype("<u2"),
    5125: np.dtype("<u4"),
    5126: np.dtype("<f4"),
}
_COMPONENT_NAMES = {
    5120: "BYTE",
    5121: "UNSIGNED_BYTE",
    5122: "SHORT",
    5123: "UNSIGNED_SHORT",
    5125: "UNSIGNED_INT",
    5126: "FLOAT",
}
_TYPES = {  # type -> (columns, rows): a matrix is stored column by column
    "SCALAR": (1, 1),
    "VEC2": (1, 2),
    "VEC3": (1, 3),
    "VEC4": (1, 4),
    "MAT2": (2, 2),
    "MAT3": (3, 3),
    "MAT4": (4, 4),
}
_FLOAT, _UBYTE, _USHORT, _UINT = 5126, 5121, 5123, 5125
_INDEX_TYPES = (_UBYTE, _USHORT, _UINT)
# Attributes of the specification: allowed types and component types (None: float, or the listed
# integer types only when normalized).
_ATTRIBUTES = {
    "POSITION": (("VEC3",), (_FLOAT,), ()),
    "NORMAL": (("VEC3",), (_FLOAT,), ()),
    "TANGENT": (("VEC4",), (_FLOAT,), ()),
    "TEXCOORD": (("VEC2",), (_FLOAT,), (_UBYTE, _USHORT)),
    "COLOR": (("VEC3", "VEC4"), (_FLOAT,), (_UBYTE, _USHORT)),
    "JOINTS": (("VEC4",), (_UBYTE, _USHORT), ()),
    "WEIGHTS": (("VEC4",), (_FLOAT,), (_UBYTE, _USHORT)),
}
_TRIANGLES, _STRIP, _FAN = 4, 5, 6
# Extensions that only concern materials, textures or lights: a file requiring them still has
# geometry cgaprt reads correctly. Any other required extension is refused.
_HARMLESS_PREFIXES = ("KHR_materials_", "KHR_texture_", "EXT_texture_", "KHR_lights_punctual")
_HARMLESS = {"KHR_xmp_json_ld", "EXT_lights_image_based"}
_DATA_URI = re.compile(r"data:([^,;]*)(;[^,]*)?,", re.S)


@dataclass(frozen=True, eq=False)
class Instance:
    """One placed triangle primitive: local positions, faces, normals (or None), the node's world
    matrix (4x4 row-major) and the instance's name."""

    name: str
    node: int
    matrix: np.ndarray
    positions: np.ndarray  # (V, 3) float64
    faces: np.ndarray  # (F, 3) int64
    normals: np.ndarray | None  # (V, 3) float64
    # (V, 3) float64 linear RGB albedo in [0, 1]: COLOR_0 (alpha dropped) times the material's
    # baseColorFactor; None when the primitive has neither (baseColorTexture is not read here)
    colours: np.ndarray | None = None


def _memory_limit() -> int:
    """The smallest of physical memory and this process's address-space / data limits (0: none
    known)."""
    limits = []
    try:
        limits.append(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES"))
    except (ValueError, OSError, AttributeError):
        pass
    for name in ("RLIMIT_AS", "RLIMIT_DATA"):
        try:
            soft = resource.getrlimit(getattr(resource, name))[0]
        except (AttributeError, OSError, ValueError):
            continue
        if soft != resource.RLIM_INFINITY and soft > 0:
            limits.append(soft)
    return min(limits) if limits else 0


def _describe(mode: int) -> str:
    if stat.S_ISFIFO(mode):
        return "a FIFO"
    if stat.S_ISCHR(mode) or stat.S_ISBLK(mode):
        return "a device"
    if stat.S_ISDIR(mode):
        return "a directory"
    if stat.S_ISSOCK(mode):
        return "a socket"
    return "not a regular file"


def _json_depth(text: bytes) -> int:
    """The deepest nesting of [ and { outside strings."""
    stripped = re.sub(rb'"(?:[^"\\]|\\.)*"', b"", text, flags=re.S)
    code = np.frombuffer(stripped, dtype=np.uint8)
    step = np.isin(code, (0x5B, 0x7B)).astype(np.int64) - np.isin(code, (0x5D, 0x7D))
    return int(np.cumsum(step).max()) if step.size else 0


def _parse_json(text: bytes, where: str) -> dict:
    if text.startswith(b"\xef\xbb\xbf"):
        text = text[3:]
    text = text.rstrip(b" \t\r\n\0")
    try:
        decoded = text.decode("utf-8")
    except UnicodeDecodeError as exc:
        bad = text[exc.start : exc.start + 1]
        raise ValueError(f"{where}: not UTF-8 (byte {exc.start} is {bad!r})") from None
    depth = _json_depth(text)
    if depth > MAX_JSON_DEPTH:
        raise ValueError(
            f"{where}: JSON nested {depth} deep, more than the {MAX_JSON_DEPTH} allowed"
        )

    def constant(name):
        raise ValueError(f"{name} is not a JSON number")

    def finite(s):
        v = float(s)
        if not math.isfinite(v):
            raise ValueError(f"{s} is too large for a number")
        return v

    try:
        doc = json.loads(decoded, parse_constant=constant, parse_float=finite)
    except json.JSONDecodeError as exc:
        raise ValueError(f"{where}: not valid JSON ({exc})") from None
    except (ValueError, RecursionError) as exc:
        raise ValueError(f"{where}: not valid JSON ({exc or type(exc).__name__})") from None
    if not isinstance(doc, dict):
        raise ValueError(f"{where}: the JSON is a {type(doc).__name__}, expected an object")
    return doc


def _container(data: bytes, path: Path) -> tuple[dict, bytes | None]:
    """(JSON document, BIN chunk or None) of a .glb or .gltf file's bytes."""
    if data[:4] != _GLB_MAGIC:
        if path.name.lower().endswith((".glb", ".glb.gz")):
            raise ValueError(f"{path}: GLB header: the file does not start with 'glTF'")
        return _parse_json(data, f"{path}"), None
    if len(data) < 20:
        raise ValueError(f"{path}: GLB header: {len(data)} bytes, too short for a GLB file")
    version, total = struct.unpack_from("<II", data, 4)
    if version != 2:
        raise ValueError(f"{path}: GLB header: version {version}, cgaprt reads glTF 2.0")
    if total != len(data):
        raise ValueError(f"{path}: GLB header: length {total}, the file has {len(data)} bytes")
    chunks, offset, index = [], 12, 0
    while offset < total:
        if offset + 8 > total:
            raise ValueError(f"{path}: GLB chunk {index}: its header runs past the end of the file")
        length, kind = struct.unpack_from("<II", data, offset)
        if offset + 8 + length > total:
            raise ValueError(
                f"{path}: GLB chunk {index}: {length} bytes at byte {offset + 8} run past the end "
                f"of the file ({total} bytes)"
            )
        chunks.append((kind, data[offset + 8 : offset + 8 + length]))
        offset += 8 + length
        index += 1
    if not chunks or chunks[0][0] != _JSON_CHUNK:
        raise ValueError(f"{path}: GLB chunk 0: not a JSON chunk (the first chunk must be)")
    doc = _parse_json(chunks[0][1], f"{path}: GLB JSON chunk")
    binary = chunks[1][1] if len(chunks) > 1 and chunks[1][0] == _BIN_CHUNK else None
    return doc, binary


def read_regular_file(path: Path, size: int | None, what: str) -> bytes:
    """The first `size` bytes (all when None) of a regular file; FIFOs, devices and directories are
    refused before they are opened, and a file shorter than `size`. ValueError starting with
    `what`."""
    try:
        st = os.stat(path)
    except OSError as exc:
        raise ValueError(f"{what}: cannot read {str(path)!r} ({exc.strerror})") from None
    if not stat.S_ISREG(st.st_mode):
        raise ValueError(f"{what}: {str(path)!r} is {_describe(st.st_mode)}, not a regular file")
    want = st.st_size if size is None else size
    if want > MAX_FILE_BYTES:
        raise ValueError(
            f"{what}: {want} bytes, more than the {MAX_FILE_BYTES >> 30} GiB cgaprt reads"
        )
    flags = os.O_RDONLY | getattr(os, "O_NONBLOCK", 0) | getattr(os, "O_CLOEXEC", 0)
    try:
        fd = os.open(path, flags)
    except OSError as exc:
        raise ValueError(f"{what}: cannot open {str(path)!r} ({exc.strerror})") from None
    try:
        st = os.fstat(fd)  # the file opened, not a replacement made after the stat above
        if not stat.S_ISREG(st.st_mode):
            kind = _describe(st.st_mode)
            raise ValueError(f"{what}: {str(path)!r} is {kind}, not a regular file")
        if st.st_size < want:
            raise ValueError(
                f"{what}: {str(path)!r} has {st.st_size} bytes, fewer than the {want} declared"
            )
        with os.fdopen(fd, "rb", closefd=True) as fh:
            fd = -1
            data = fh.read(want)
    finally:
        if fd >= 0:
            os.close(fd)
    if len(data) < want:
        raise ValueError(f"{what}: {str(path)!r} ended after {len(data)} of {want} bytes")
    return data


class Document:
    """A parsed glTF document, its checks and its buffers (read on demand, bounded)."""

    def __init__(self, doc: dict, binary: bytes | None, path: Path) -> None:
        self.doc, self.binary, self.path = doc, binary, path
        self._buffers: dict[int, bytes] = {}
        self._check_top()

    # -- typed access, each refusal naming the JSON path --------------------------------------
    def error(self, where: str, message: str) -> ValueError:
        return ValueError(f"{self.path}: {where}: {message}")

    def items(self, key: str) -> list:
        value = self.doc.get(key, [])
        if not isinstance(value, list):
            raise self.error(key, f"expected an array, got {_kind(value)}")
        for i, item in enumerate(value):
            if not isinstance(item, dict):
                raise self.error(f"{key}[{i}]", f"expected an object, got {_kind(item)}")
        return value

    def integer(
        self,
        obj: dict,
        key: str,
        where: str,
        lo: int = 0,
        hi: int | None = None,
        default: int | None = None,
    ) -> int:
        if key not in obj:
            if default is None:
                raise self.error(f"{where}.{key}" if where else key, "missing")
            return default
        value = obj[key]
        jp = f"{where}.{key}" if where else key
        if isinstance(value, bool) or not isinstance(value, int):
            raise self.error(jp, f"{_short(value)} is not an integer")
        if value < lo:
            raise self.error(jp, f"{value} is negative" if value < 0 else f"{value} is below {lo}")
        if hi is not None and value > hi:
            raise self.error(jp, f"{value} is more than {hi}")
        return value

    def ref(self, obj: dict, key: str, where: str, table: str, required: bool = True) -> int | None:
        """An index into the top-level array `table`."""
        if key not in obj and not required:
            return None
        n = len(self.items(table))
        value = self.integer(obj, key, where)
        if value >= n:
            jp = f"{where}.{key}" if where else key
            raise self.error(jp, f"{value} is not an index of {table} ({n} entries)")
        return value

    def numbers(self, obj: dict, key: str, where: str, count: int) -> np.ndarray | None:
        if key not in obj:
            return None
        value = obj[key]
        ok = isinstance(value, list) and len(value) == count
        if ok and not all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in value):
            ok = False
        try:
            out = np.asarray(value, dtype=np.float64) if ok else None
        except OverflowError:
            out = None
        if out is None or not np.isfinite(out).all():
            raise self.error(
                f"{where}.{key}", f"expected {count} finite numbers, got {_short(value)}"
            )
        return out

    # -- the document's structure --------------------------------------------------------------
    def _check_top(self) -> None:
        asset = self.doc.get("asset")
        if not isinstance(asset, dict) or not isinstance(asset.get("version"), str):
            raise self.error("asset.version", "missing (not a glTF 2.0 file?)")
        if not asset["version"].startswith("2."):
            raise self.error("asset.version", f"{asset['version']!r}, cgaprt reads glTF 2.x")
        required = self.doc.get("extensionsRequired", [])
        if not isinstance(required, list):
            raise self.error("extensionsRequired", f"expected an array, got {_kind(required)}")
        for i, name in enumerate(required):
            if not isinstance(name, str):
                raise self.error(f"extensionsRequired[{i}]", f"{_short(name)} is not a name")
            if name not in _HARMLESS and not name.startswith(_HARMLESS_PREFIXES):
                raise self.error(
                    f"extensionsRequired[{i}]",
                    f"the file requires {name}, which cgaprt does not read",
                )
        for i, buf in enumerate(self.items("buffers")):
            self.integer(buf, "byteLength", f"buffers[{i}]", lo=1)
            if "uri" in buf and not isinstance(buf["uri"], str):
                raise self.error(f"buffers[{i}].uri", f"{_short(buf['uri'])} is not a string")
        for i, view in enumerate(self.items("bufferViews")):
            self._check_view(i, view)
        for i, acc in enumerate(self.items("accessors")):
            self._check_accessor(i, acc)

    def _check_view(self, i: int, view: dict) -> None:
        where = f"bufferViews[{i}]"
        b = self.ref(view, "buffer", where, "buffers")
        offset = self.integer(view, "byteOffset", where, default=0)
        length = self.integer(view, "byteLength", where, lo=1)
        size = self.doc["buffers"][b]["byteLength"]
        if offset + length > size:
            raise self.error(
                where,
                f"byteOffset {offset} + byteLength {length} runs past the {size} bytes of "
                f"buffers[{b}]",
            )
        if "byteStride" in view:
            stride = self.integer(view, "byteStride", where, lo=4, hi=252)
            if stride % 4:
                raise self.error(f"{where}.byteStride", f"{stride} is not a multiple of 4")
        if "target" in view and view["target"] not in (34962, 34963):
            raise self.error(f"{where}.target", f"{_short(view['target'])} is not 34962 or 34963")

    def _element(self, acc: dict, where: str) -> tuple[np.dtype, int, int]:
        """(component dtype, components per element, bytes per element, with matrix column
        padding)."""
        ctype = acc.get("componentType")
        if not isinstance(ctype, int) or isinstance(ctype, bool) or ctype not in _COMPONENTS:
            raise self.error(
                f"{where}.componentType",
                f"{_short(ctype)} is not a glTF component type (5120-5123, 5125, 5126)",
            )
        kind = acc.get("type")
        if kind not in _TYPES:
            raise self.error(f"{where}.type", f"{_short(kind)} is not SCALAR, VEC2-4 or MAT2-4")
        dtype = _COMPONENTS[ctype]
        columns, rows = _TYPES[kind]
        column = rows * dtype.itemsize
        if columns > 1:
            column += -column % 4  # matrix columns start on 4-byte boundaries
        return dtype, columns * rows, columns * column

    def _check_accessor(self, i: int, acc: dict) -> None:
        where = f"accessors[{i}]"
        dtype, _, size = self._element(acc, where)
        count = self.integer(acc, "count", where, lo=1)
        normalized = acc.get("normalized", False)
        if not isinstance(normalized, bool):
            raise self.error(f"{where}.normalized", f"{_short(normalized)} is not true or false")
        if normalized and acc["componentType"] in (_FLOAT, _UINT):
            raise self.error(f"{where}.normalized", "true for a FLOAT or UNSIGNED_INT accessor")
        view = self.ref(acc, "bufferView", where, "bufferViews", required=False)
        if view is None:
            if "byteOffset" in acc:
                raise self.error(f"{where}.byteOffset", "given without a bufferView")
        else:
            self._check_span(where, acc, view, count, dtype.itemsize, size)
        if "sparse" in acc:
            self._check_sparse(where, acc, count, dtype.itemsize, size)

    def _check_span(self, where, obj, view_index, count, itemsize, size, stride_ok=True) -> None:
        """obj.byteOffset and `count` elements of `size` bytes inside bufferViews[view_index],
        aligned to the component size."""
        view = self.doc["bufferViews"][view_index]
        offset = self.integer(obj, "byteOffset", where, default=0)
        stride = view.get("byteStride", size) if stride_ok else size
        if not stride_ok and "byteStride" in view:
            raise self.error(where, f"bufferViews[{view_index}] has a byteStride, not allowed here")
        if (view.get("byteOffset", 0) + offset) % itemsize:
            raise self.error(
                f"{where}.byteOffset",
                f"{offset} (+ bufferViews[{view_index}].byteOffset {view.get('byteOffset', 0)}) is "
                f"not a multiple of the component size {itemsize}",
            )
        if stride % itemsize:
            raise self.error(
                where,
                f"bufferViews[{view_index}].byteStride {stride} is not a multiple of the "
                f"component size {itemsize}",
            )
        if stride < size:
            raise self.error(
                where,
                f"bufferViews[{view_index}].byteStride {stride} is less than the {size}-byte "
                "element",
            )
        end = offset + stride * (count - 1) + size
        if end > view["byteLength"]:
            raise self.error(
                where,
                f"{count} elements of {size} bytes from byteOffset {offset} (stride {stride}) "
                f"need {end} bytes, bufferViews[{view_index}] has {view['byteLength']}",
            )

    def _check_sparse(self, where, acc, count, itemsize, size) -> None:
        sparse = acc["sparse"]
        jp = f"{where}.sparse"
        if not isinstance(sparse, dict):
            raise self.error(jp, f"expected an object, got {_kind(sparse)}")
        n = self.integer(sparse, "count", jp, lo=1)
        if n > count:
            raise self.error(f"{jp}.count", f"{n} is more than the accessor's count {count}")
        for key in ("indices", "values"):
            if not isinstance(sparse.get(key), dict):
                raise self.error(f"{jp}.{key}", "missing or not an object")
        indices = sparse["indices"]
        ctype = indices.get("componentType")
        if not isinstance(ctype, int) or isinstance(ctype, bool) or ctype not in _INDEX_TYPES:
            raise self.error(
                f"{jp}.indices.componentType",
                f"{_short(ctype)} is not UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT",
            )
        isize = _COMPONENTS[ctype].itemsize
        view = self.ref(indices, "bufferView", f"{jp}.indices", "bufferViews")
        self._check_span(f"{jp}.indices", indices, view, n, isize, isize, stride_ok=False)
        values = sparse["values"]
        view = self.ref(values, "bufferView", f"{jp}.values", "bufferViews")
        self._check_span(f"{jp}.values", values, view, n, itemsize, size, stride_ok=False)

    # -- buffers and accessor data ---------------------------------------------------------------
    def buffer(self, index: int) -> bytes:
        """buffers[index]'s bytes: the GLB BIN chunk, a data: URI or a regular file beside the
        glTF file (bounded by its byteLength)."""
        if index in self._buffers:
            return self._buffers[index]
        buf = self.doc["buffers"][index]
        where = f"buffers[{index}]"
        length = buf["byteLength"]
        uri = buf.get("uri")
        if uri is None:
            if index != 0 or self.binary is None:
                raise self.error(where, "no uri, and it is not the GLB's BIN chunk")
            data = self.binary
        elif uri.startswith("data:"):
            m = _DATA_URI.match(uri)
            if not m or (m.group(2) or "").split(";")[-1] != "base64":
                raise self.error(f"{where}.uri", "a data: URI that is not base64")
            try:
                data = base64.b64decode(uri[m.end() :], validate=True)
            except (binascii.Error, ValueError) as exc:
                raise self.error(f"{where}.uri", f"invalid base64 ({exc})") from None
        else:
            target = self._resolve(uri, f"{where}.uri")
            data = read_regular_file(target, length, f"{self.path}: {where}.uri")
        if len(data) < length:
            raise self.error(where, f"byteLength {length}, but the data has {len(data)} bytes")
        self._buffers[index] = data
        return data

    def _resolve(self, uri: str, where: str) -> Path:
        """A relative URI as a path inside the glTF file's folder."""
        if re.match(r"[A-Za-z][A-Za-z0-9+.-]*:", uri) or uri.startswith(("/", "\\")) or "\\" in uri:
            raise self.error(
                where,
                f"{uri!r} is not a relative path (cgaprt reads files beside the glTF file only)",
            )
        rel = unquote(uri)
        if "\0" in rel or not rel:
            raise self.error(where, f"{uri!r} is not a file name")
        parts = [p for p in rel.split("/") if p not in ("", ".")]
        if ".." in parts or not parts:
            raise self.error(where, f"{uri!r} leads out of the glTF file's folder")
        folder = self.path.parent
        target = folder.joinpath(*parts)
        real_folder = os.path.realpath(folder)
        real = os.path.realpath(target)
        if os.path.commonpath([real_folder, real]) != real_folder:
            raise self.error(where, f"{uri!r} is a link leading out of the glTF file's folder")
        return target

    def accessor(self, index: int) -> np.ndarray:
        """accessors[index] as an (count, components) array of its component type, sparse values
        applied (a copy)."""
        acc = self.doc["accessors"][index]
        where = f"accessors[{index}]"
        dtype, width, size = self._element(acc, where)
        count = acc["count"]
        if "bufferView" in acc:
            out = self._elements(acc, acc["bufferView"], count, dtype, width, size, True)
        else:
            out = np.zeros((count, width), dtype=dtype)
        if "sparse" in acc:
            sparse = acc["sparse"]
            n = sparse["count"]
            ind = sparse["indices"]
            itype = _COMPONENTS[ind["componentType"]]
            idx = self._elements(ind, ind["bufferView"], n, itype, 1, itype.itemsize, False)[:, 0]
            idx = idx.astype(np.int64)
            if idx.max() >= count:
                k = int(np.argmax(idx >= count))
                raise self.error(
                    f"{where}.sparse.indices",
                    f"index {int(idx[k])} (entry {k}) is not below the accessor's count {count}",
                )
            if n > 1 and not np.all(np.diff(idx) > 0):
                k = int(np.argmax(np.diff(idx) <= 0)) + 1
                raise self.error(
                    f"{where}.sparse.indices",
                    f"entry {k} ({int(idx[k])}) is not "
                    "greater than the one before (they must increase strictly)",
                )
            vals = sparse["values"]
            out[idx] = self._elements(vals, vals["bufferView"], n, dtype, width, size, False)
        return out

    def _elements(self, obj, view_index, count, dtype, width, size, strided) -> np.ndarray:
        view = self.doc["bufferViews"][view_index]
        data = self.buffer(view["buffer"])
        start = view.get("byteOffset", 0) + obj.get("byteOffset", 0)
        stride = view.get("byteStride", size) if strided else size
        if width > 1 and size != width * dtype.itemsize:  # padded matrix columns: not read here
            raise self.error(f"bufferViews[{view_index}]", "padded matrix elements are not read")
        a = np.ndarray(
            (count, width), dtype=dtype, buffer=data, offset=start, strides=(stride, dtype.itemsize)
        )
        return a.copy()


def parse_document(data: bytes, path) -> Document:
    """The checked Document of a .glb or .gltf file's bytes (external buffers beside `path`)."""
    path = Path(os.fspath(path))
    doc, binary = _container(data, path)
    return Document(doc, binary, path)


def load_document(path) -> Document:
    """parse_document of the file at `path` (a regular file)."""
    path = Path(os.fspath(path))
    return parse_document(read_regular_file(path, None, f"{path}"), path)


def _kind(value) -> str:
    return {dict: "an object", list: "an array", str: "a string"}.get(type(value), _short(value))


def _short(value) -> str:
    text = json.dumps(value) if not isinstance(value, float) or math.isfinite(value) else str(value)
    return text if len(text) <= 40 else text[:37] + "..."


# -- the scene ---------------------------------------------------------------------------------
def _unique(name: str, taken: set) -> str:
    if name and name not in taken:
        return name
    base, k = (name or "geometry"), 1
    while f"{base}_{k}" in taken:
        k += 1
    return f"{base}_{k}"


def _local_matrix(d: Document, i: int, node: dict) -> np.ndarray:
    where = f"nodes[{i}]"
    m = d.numbers(node, "matrix", where, 16)
    trs = [k for k in ("translation", "rotation", "scale") if k in node]
    if m is not None:
        if trs:
            raise d.error(where, f"has both a matrix and {trs[0]} (glTF allows one or the other)")
        m = m.reshape(4, 4).T  # column-major in the file
        if not np.array_equal(m[3], [0.0, 0.0, 0.0, 1.0]):
            raise d.error(f"{where}.matrix", f"last row {m[3].tolist()} is not [0, 0, 0, 1]")
        return m
    out = np.eye(4)
    t = d.numbers(node, "translation", where, 3)
    if t is not None:
        out[:3, 3] = t
    q = d.numbers(node, "rotation", where, 4)
    if q is not None:
        norm = float(np.sqrt(q @ q))
        if not norm > 1e-12 or not math.isfinite(norm):
            raise d.error(f"{where}.rotation", f"{q.tolist()} is not a unit quaternion")
        x, y, z, w = q / norm
        out[:3, :3] = [
            [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
        ]
    s = d.numbers(node, "scale", where, 3)
    if s is not None:
        out[:3, :3] = out[:3, :3] * s  # T R S: scale the columns
    return out


def _check_nodes(d: Document) -> list[int | None]:
    """Each node's parent (None for a root); refuses a node with two parents, cycles and bad
    transforms."""
    nodes = d.items("nodes")
    parent: list[int | None] = [None] * len(nodes)
    for i, node in enumerate(nodes):
        children = node.get("children", [])
        if not isinstance(children, list):
            raise d.error(f"nodes[{i}].children", f"expected an array, got {_kind(children)}")
        for k, c in enumerate(children):
            where = f"nodes[{i}].children[{k}]"
            if isinstance(c, bool) or not isinstance(c, int) or not 0 <= c < len(nodes):
                raise d.error(where, f"{_short(c)} is not an index of nodes ({len(nodes)} entries)")
            if c == i:
                raise d.error(where, f"node {i} is its own child (a cycle)")
            if parent[c] is not None:
                raise d.error(
                    where,
                    f"node {c} is already a child of nodes[{parent[c]}] (nodes form strict trees)",
                )
            parent[c] = i
        if "mesh" in node:
            d.ref(node, "mesh", f"nodes[{i}]", "meshes")
        _local_matrix(d, i, node)
    # with one parent each, a cycle is a chain of parents that comes back
    state = [0] * len(nodes)  # 0 unseen, 1 on the current chain, 2 done
    for start in range(len(nodes)):
        chain, i = [], start
        while i is not None and state[i] == 0:
            state[i] = 1
            chain.append(i)
            i = parent[i]
        if i is not None and state[i] == 1:  # back on the chain: a cycle (children order)
            loop = list(reversed(chain[chain.index(i) :]))
            path = " -> ".join(str(n) for n in loop + loop[:1])
            raise d.error(f"nodes[{parent[i]}].children", f"the nodes form a cycle: {path}")
        for n in chain:
            state[n] = 2
    return parent


def _scene_roots(d: Document, parent: list) -> tuple[int, list[int]] | None:
    scenes = d.items("scenes")
    if not scenes:
        return None
    s = d.ref(d.doc, "scene", "", "scenes", required=False)
    s = 0 if s is None else s
    roots = scenes[s].get("nodes", [])
    where = f"scenes[{s}].nodes"
    if not isinstance(roots, list):
        raise d.error(where, f"expected an array, got {_kind(roots)}")
    seen: dict[int, int] = {}
    for k, r in enumerate(roots):
        n = len(parent)
        if isinstance(r, bool) or not isinstance(r, int) or not 0 <= r < n:
            raise d.error(f"{where}[{k}]", f"{_short(r)} is not an index of nodes ({n} entries)")
        if r in seen:
            raise d.error(
                f"{where}[{k}]",
                f"node {r} is listed again (first at [{seen[r]}]; a scene lists each root once)",
            )
        if parent[r] is not None:
            raise d.error(f"{where}[{k}]", f"node {r} is a child of nodes[{parent[r]}], not a root")
        seen[r] = k
    return s, roots


def _primitive_plan(d: Document, m: int, k: int, prim: dict):
    """(mode, POSITION accessor, NORMAL accessor or None, indices accessor or None, vertex count,
    face count) of a triangle primitive, or None when it draws no triangles."""
    where = f"meshes[{m}].primitives[{k}]"
    if not isinstance(prim, dict):
        raise d.error(where, f"expected an object, got {_kind(prim)}")
    mode = d.integer(prim, "mode", where, hi=6, default=_TRIANGLES)
    attrs = prim.get("attributes")
    if not isinstance(attrs, dict):
        raise d.error(f"{where}.attributes", "missing or not an object")
    accessors = d.doc.get("accessors", [])
    counts = {}
    for name in attrs:
        a = d.ref(attrs, name, f"{where}.attributes", "accessors")
        acc = accessors[a]
        counts[name] = acc["count"]
        rule = _ATTRIBUTES.get(name) if name in ("POSITION", "NORMAL", "TANGENT") else None
        base, _, set_index = name.rpartition("_")
        if base in ("TEXCOORD", "COLOR", "JOINTS", "WEIGHTS") and set_index.isdigit():
            rule = _ATTRIBUTES[base]
        if rule:
            types, plain, normalized = rule
            ctype, norm = acc["componentType"], acc.get("normalized", False)
            ok_type = acc["type"] in types
            ok_comp = (ctype in plain and not (norm and ctype == _FLOAT)) or (
                ctype in normalized and norm
            )
            if not (ok_type and ok_comp):
                allowed = (
                    " or ".join(types)
                    + " of "
                    + ", ".join(
                        [_COMPONENT_NAMES[c] for c in plain]
                        + [f"normalized {_COMPONENT_NAMES[c]}" for c in normalized]
                    )
                )
                raise d.error(
                    f"{where}.attributes.{name}",
                    f"accessors[{a}] is {acc['type']} {'normalized ' if norm else ''}"
                    f"{_COMPONENT_NAMES[ctype]}, {name} must be {allowed}",
                )
            if acc.get("byteOffset", 0) % 4:
                raise d.error(
                    f"{where}.attributes.{name}",
                    f"accessors[{a}].byteOffset {acc.get('byteOffset')} is not a multiple of 4 "
                    "(vertex attributes are 4-byte aligned)",
                )
    if len(set(counts.values())) > 1:
        raise d.error(f"{where}.attributes", f"the attributes have different counts: {counts}")
    if mode < _TRIANGLES or "POSITION" not in attrs:
        return None  # points or lines, or nothing to draw
    vcount = counts["POSITION"]
    idx = d.ref(prim, "indices", where, "accessors", required=False)
    if idx is not None:
        acc = accessors[idx]
        if (
            acc["type"] != "SCALAR"
            or acc["componentType"] not in _INDEX_TYPES
            or acc.get("normalized", False)
        ):
            raise d.error(
                f"{where}.indices",
                f"accessors[{idx}] is {acc['type']} {_COMPONENT_NAMES[acc['componentType']]}, "
                "indices must be SCALAR UNSIGNED_BYTE, UNSIGNED_SHORT or UNSIGNED_INT",
            )
        if "bufferView" in acc and "byteStride" in d.doc["bufferViews"][acc["bufferView"]]:
            raise d.error(
                f"{where}.indices",
                f"accessors[{idx}]'s bufferView has a byteStride (not allowed for indices)",
            )
        n = acc["count"]
    else:
        n = vcount
    if mode == _TRIANGLES and n % 3:
        raise d.error(
            f"{where}.indices" if idx is not None else f"{where}.attributes.POSITION",
            f"{n} vertex references, not a multiple of 3 (mode TRIANGLES)",
        )
    if n < 3:
        raise d.error(where, f"{n} vertex references, fewer than one triangle")
    faces = n // 3 if mode == _TRIANGLES else n - 2
    material = d.ref(prim, "material", where, "materials", required=False)
    return (
        mode,
        attrs["POSITION"],
        attrs.get("NORMAL"),
        idx,
        vcount,
        faces,
        attrs.get("COLOR_0"),
        material,
    )


def _faces(mode: int, flat: np.ndarray) -> np.ndarray:
    if mode == _TRIANGLES:
        return flat.reshape(-1, 3)
    if mode == _STRIP:  # every other triangle reversed to keep the winding (as trimesh does)
        tri = np.stack([flat[:-2], flat[1:-1], flat[2:]], axis=1)
        tri[1::2] = tri[1::2, ::-1].copy()
        return tri
    return np.stack([flat[1:-1], flat[2:], np.full(len(flat) - 2, flat[0])], axis=1)  # fan


_NORMALIZED_MAX = {_UBYTE: 255.0, _USHORT: 65535.0}


def _base_colour(d: Document, material: int) -> np.ndarray:
    """materials[material].pbrMetallicRoughness.baseColorFactor's RGB (default 1, 1, 1)."""
    where = f"materials[{material}]"
    pbr = d.doc["materials"][material].get("pbrMetallicRoughness", {})
    if not isinstance(pbr, dict):
        raise d.error(f"{where}.pbrMetallicRoughness", f"expected an object, got {_kind(pbr)}")
    factor = d.numbers(pbr, "baseColorFactor", f"{where}.pbrMetallicRoughness", 4)
    if factor is None:
        return np.ones(3)
    if not np.all((factor >= 0) & (factor <= 1)):
        raise d.error(
            f"{where}.pbrMetallicRoughness.baseColorFactor",
            f"{factor.tolist()} is outside [0, 1]",
        )
    return factor[:3]


def _colours(d: Document, where: str, col, material, vcount: int) -> np.ndarray | None:
    """The primitive's (V, 3) linear albedo (Instance.colours), checked: finite, in [0, 1]."""
    if col is None and material is None:
        return None
    factor = np.ones(3) if material is None else _base_colour(d, material)
    if col is None:
        return np.tile(factor, (vcount, 1))
    acc = d.doc["accessors"][col]
    c = d.accessor(col)
    if acc["componentType"] in _NORMALIZED_MAX:  # normalized integers (checked in the plan)
        c = c.astype(np.float64) / _NORMALIZED_MAX[acc["componentType"]]
    c = c[:, :3].astype(np.float64)
    bad = ~(np.isfinite(c) & (c >= 0) & (c <= 1)).all(axis=1)
    if bad.any():
        k = int(np.flatnonzero(bad)[0])
        raise d.error(
            f"{where}.attributes.COLOR_0",
            f"colour {k} of accessors[{col}] is {c[k].tolist()}, not finite in [0, 1]",
        )
    return c * factor


def read_scene(data: bytes, path) -> list[Instance]:
    """The triangle instances of a .glb or .gltf file's bytes in world space order (module
    docstring), every value checked. ValueError naming the file and the JSON path otherwise."""
    d = parse_document(data, path)
    meshes = d.items("meshes")
    for m, mesh in enumerate(meshes):
        prims = mesh.get("primitives")
        if not isinstance(prims, list) or not prims:
            raise d.error(f"meshes[{m}].primitives", "missing, empty or not an array")
    plans = {
        m: [_primitive_plan(d, m, k, p) for k, p in enumerate(mesh["primitives"])]
        for m, mesh in enumerate(meshes)
    }
    nodes = d.items("nodes")
    parent = _check_nodes(d)
    chosen = _scene_roots(d, parent)
    if chosen is None:
        return []
    s, roots = chosen

    names, taken = [], set()
    for i, node in enumerate(nodes):
        raw = node.get("name", str(i))
        name = _unique(raw if isinstance(raw, str) else str(i), taken)
        taken.add(name)
        names.append(name)

    # the traversal: a stack, as trimesh walked it (module docstring)
    world: dict[int, np.ndarray] = {}
    placed, dropped = [], []
    stack = [(None, r) for r in roots]
    while stack:
        p, i = stack.pop()
        node = nodes[i]
        with np.errstate(all="ignore"):
            w = _local_matrix(d, i, node) if p is None else world[p] @ _local_matrix(d, i, node)
        if not np.isfinite(w).all():
            raise d.error(f"nodes[{i}]", "its world transform overflows (not finite)")
        world[i] = w
        stack.extend((i, c) for c in node.get("children", []))
        if "mesh" not in node:
            continue
        m = node["mesh"]
        sv = np.linalg.svd(w[:3, :3], compute_uv=False)
        if not sv[-1] > 1e-12 * max(sv[0], 1e-300):
            dropped.append(i)
            continue
        prims = meshes[m]["primitives"]
        for k, plan in enumerate(plans[m]):
            if len(prims) > 1:
                name = _unique(names[i], taken)
                taken.add(name)
            else:
                name = names[i]
            if plan is not None:
                placed.append((i, m, k, name, w))

    # the budget, from the JSON alone
    vertices = sum(plans[m][k][4] for _, m, k, _, _ in placed)
    faces = sum(plans[m][k][5] for _, m, k, _, _ in placed)
    used = {(m, k) for _, m, k, _, _ in placed}
    data_bytes = 0
    views, acc_list = set(), d.doc.get("accessors", [])
    for m, k in used:
        _, pos, nor, idx, vcount, _, col, _ = plans[m][k]
        for a in (pos, nor, idx, col):
            if a is None:
                continue
            acc = acc_list[a]
            data_bytes += 8 * acc["count"] * _TYPES[acc["type"]][1]
            for v in (
                acc.get("bufferView"),
                acc.get("sparse", {}).get("indices", {}).get("bufferView"),
                acc.get("sparse", {}).get("values", {}).get("bufferView"),
            ):
                if v is not None:
                    views.add(d.doc["bufferViews"][v]["buffer"])
    data_bytes += sum(d.doc["buffers"][b]["byteLength"] for b in views)
    need = vertices * BYTES_PER_VERTEX + faces * BYTES_PER_FACE + data_bytes
    limit = _memory_limit() // 2
    scene = f"scenes[{s}]"
    if vertices > MAX_VERTICES or faces > MAX_FACES:
        raise d.error(
            scene,
            f"{len(placed)} mesh instances make {vertices:,} vertices and {faces:,} triangles, "
            f"more than cgaprt reads ({MAX_VERTICES:,} vertices, {MAX_FACES:,} triangles)",
        )
    if limit and need > limit:
        raise d.error(
            scene,
            f"{len(placed)} mesh instances make {vertices:,} vertices and {faces:,} triangles, "
            f"about {need / 2**30:.1f} GiB to load, more than half of the {2 * limit / 2**30:.1f} "
            "GiB of memory this process may use",
        )

    # the data: each used primitive read once, shared by its instances
    geometry = {}
    for m, k in sorted(used):
        mode, pos, nor, idx, vcount, _, col, material = plans[m][k]
        where = f"meshes[{m}].primitives[{k}]"
        v = d.accessor(pos).astype(np.float64)
        if not np.isfinite(v).all():
            bad = int(np.flatnonzero(~np.isfinite(v).all(axis=1))[0])
            raise d.error(
                f"{where}.attributes.POSITION",
                f"vertex {bad} of accessors[{pos}] is not finite ({v[bad].tolist()})",
            )
        n = None
        if nor is not None:
            n = d.accessor(nor).astype(np.float64)
            if not np.isfinite(n).all():
                bad = int(np.flatnonzero(~np.isfinite(n).all(axis=1))[0])
                raise d.error(
                    f"{where}.attributes.NORMAL",
                    f"normal {bad} of accessors[{nor}] is not finite ({n[bad].tolist()})",
                )
        if idx is not None:
            flat = d.accessor(idx)[:, 0].astype(np.int64)
            if flat.max() >= vcount:
                bad = int(np.argmax(flat >= vcount))
                raise d.error(
                    f"{where}.indices",
                    f"index {int(flat[bad])} (entry {bad} of accessors[{idx}]) is past the "
                    f"{vcount} vertices of POSITION",
                )
        else:
            flat = np.arange(vcount, dtype=np.int64)
        geometry[m, k] = (v, _faces(mode, flat), n, _colours(d, where, col, material, vcount))

    if dropped:
        listed = ", ".join(f"nodes[{i}] ({names[i]!r})" for i in dropped[:3])
        more = f" and {len(dropped) - 3} more" if len(dropped) > 3 else ""
        log.warning(
            "%s: warning: %s%s: singular transform (a zero scale?), %s dropped",
            d.path,
            listed,
            more,
            "its mesh is" if len(dropped) == 1 else "their meshes are",
        )
    return [Instance(name, i, w, *geometry[m, k]) for i, m, k, name, w in placed]
