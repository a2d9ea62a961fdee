"""The glTF vendor extensions of `cgaprt export` (cgaprt/io/gltf_extensions.py): a probe volume
(--probes, CGAPRT_probe_volume) and a texel transfer (--texels, CGAPRT_texel_transfer). The files
pass the Khronos glTF-Validator, the extension objects match their schemas in docs/schema/, the
accessors decoded by a GLB reader written here give the .npz arrays bit for bit (positions and
offsets turned into glTF's frame exactly), the documented recipe (light turned back with
from_y_up) shades as the .npz does, and wrong files are refused in one line."""

import json
import struct

import cgaprt
import numpy as np
import pytest
import trimesh
from cgaprt.cli import main
from cgaprt.cli.inputs import load_mesh_spec, project_light
from cgaprt.core.conventions import Y_UP_MATRIX
from cgaprt.io import gltf_extensions as ext
from cgaprt.io.engine_formats import from_y_up, to_y_up
from cgaprt.prt import probes, texels
from conftest import REPO
from node_tools import requires_node, validate
from probe_scenes import rooms

SCHEMAS = REPO / "docs" / "schema"
FAST = ["--samples", "32", "--no-progress"]


@pytest.fixture(scope="module")
def files(tmp_path_factory):
    """A one-room scene with its transfer, a probe volume, texel bakes (float16, uint8) and wrong
    files: 2-band bakes and bakes of another mesh."""
    d = tmp_path_factory.mktemp("ext")
    v, f, _ = rooms([(0.0, 1.0)], 0, h=0.5)
    trimesh.Trimesh(v, f, process=False).export(d / "room.obj")
    room = str(d / "room.obj")
    probe_args = ["--resolution", "3,2,2", "--surface-samples", "32", "--depth-resolution", "4"]
    texel_args = ["--atlas-size", "64", "--samples", "32"]
    jobs = [
        ["bake", room, "-o", d / "t.npz", *FAST],
        ["bake", "builtin:sphere", "-o", d / "tsphere.npz", *FAST],
        ["bake-probes", room, "-o", d / "p.npz", *probe_args, *FAST],
        ["bake-probes", room, "-o", d / "p2.npz", "--bands", "2", *probe_args, *FAST],
        ["bake-texels", room, "-o", d / "x16f.npz", *texel_args],
        ["bake-texels", room, "-o", d / "x8.npz", "--quantize", "8", *texel_args],
        ["bake-texels", room, "-o", d / "x2.npz", "--bands", "2", *texel_args],
        ["bake-texels", "builtin:sphere", "-o", d / "xsphere.npz", *texel_args],
        ["bake-probes", "builtin:sphere", "-o", d / "psphere.npz", *probe_args, *FAST],
    ]
    for job in jobs:
        assert main([str(a) for a in job]) == 0, job
    return d


def _export(d, out, *extra, mesh=None, transfer="t.npz"):
    mesh = mesh or str(d / "room.obj")
    return main(["export", mesh, "--transfer", str(d / transfer), "-o", str(out), *map(str, extra)])


# --- an independent reader of the files (the GLB container and accessors, glTF 2.0 spec) -------

_DTYPES = {5121: "u1", 5123: "<u2", 5125: "<u4", 5126: "<f4"}
_WIDTHS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4}


def read(path):
    """(document, binary buffer) of a .glb, or of a .gltf and its .bin."""
    data = path.read_bytes()
    if path.suffix == ".gltf":
        doc = json.loads(data)
        return doc, (path.parent / doc["buffers"][0]["uri"]).read_bytes()
    magic, version, length = struct.unpack_from("<III", data, 0)
    assert (magic, version, length) == (0x46546C67, 2, len(data))
    n, kind = struct.unpack_from("<II", data, 12)
    assert kind == 0x4E4F534A
    doc = json.loads(data[20 : 20 + n])
    m, kind = struct.unpack_from("<II", data, 20 + n)
    assert kind == 0x004E4942
    return doc, data[28 + n : 28 + n + m]


def untargeted(doc, indices) -> bool:
    """Extension data is neither vertex nor index data: its bufferViews have no target."""
    views = [doc["bufferViews"][doc["accessors"][i]["bufferView"]] for i in indices]
    return all("target" not in v for v in views)


def accessor(doc, blob, index):
    """(count, width) array of an accessor, in its component type."""
    a = doc["accessors"][index]
    view = doc["bufferViews"][a["bufferView"]]
    assert "byteStride" not in view
    width = _WIDTHS[a["type"]]
    start = view["byteOffset"] + a.get("byteOffset", 0)
    dtype = np.dtype(_DTYPES[a["componentType"]])
    assert a["count"] * width * dtype.itemsize <= view["byteLength"]
    return np.frombuffer(blob, dtype, a["count"] * width, start).reshape(a["count"], width)


# --- the subset of JSON Schema (2020-12) the two schemas use ------------------------------------


def schema_errors(value, schema, root=None, at="$"):
    """Where ``value`` breaks ``schema`` (type, const, enum, required, properties,
    additionalProperties, items, minItems, maxItems, minimum, maximum, $ref, allOf, anyOf, not,
    if / then / else); [] when it conforms."""
    root = schema if root is None else root
    if "$ref" in schema:
        target = root
        for part in schema["$ref"].removeprefix("#/").split("/"):
            target = target[part]
        return schema_errors(value, target, root, at)
    types = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}
    errors = []
    if "type" in schema:
        names = schema["type"] if isinstance(schema["type"], list) else [schema["type"]]
        number = isinstance(value, (int, float)) and not isinstance(value, bool)
        ok = any(
            (n == "integer" and number and float(value).is_integer())
            or (n == "number" and number)
            or (n in types and isinstance(value, types[n]))
            for n in names
        )
        if not ok:
            return [f"{at}: {value!r} is not {names}"]
    if "const" in schema and (value != schema["const"] or type(value) is not type(schema["const"])):
        errors.append(f"{at}: {value!r} is not {schema['const']!r}")
    if "enum" in schema and value not in schema["enum"]:
        errors.append(f"{at}: {value!r} not in {schema['enum']}")
    if "minimum" in schema and value < schema["minimum"]:
        errors.append(f"{at}: {value} < {schema['minimum']}")
    if "maximum" in schema and value > schema["maximum"]:
        errors.append(f"{at}: {value} > {schema['maximum']}")
    if isinstance(value, dict):
        errors += [f"{at}: {k} missing" for k in schema.get("required", []) if k not in value]
        props = schema.get("properties", {})
        for k, v in value.items():
            if k in props:
                errors += schema_errors(v, props[k], root, f"{at}.{k}")
            elif schema.get("additionalProperties", True) is False:
                errors.append(f"{at}: unexpected {k}")
    if isinstance(value, list):
        if len(value) < schema.get("minItems", 0) or len(value) > schema.get("maxItems", 1e9):
            errors.append(f"{at}: {len(value)} items")
        for i, v in enumerate(value):
            errors += schema_errors(v, schema.get("items", {}), root, f"{at}[{i}]")
    for sub in schema.get("allOf", []):
        errors += schema_errors(value, sub, root, at)
    if "anyOf" in schema and all(schema_errors(value, s, root, at) for s in schema["anyOf"]):
        errors.append(f"{at}: matches none of anyOf")
    if "not" in schema and not schema_errors(value, schema["not"], root, at):
        errors.append(f"{at}: matches what 'not' forbids")
    if "if" in schema:
        branch = "then" if not schema_errors(value, schema["if"], root, at) else "else"
        errors += schema_errors(value, schema.get(branch, {}), root, at)
    return errors


def conforms(obj, name):
    schema = json.loads((SCHEMAS / f"{name}.schema.json").read_text())
    assert schema["title"] == name
    assert schema_errors(obj, schema) == []
    return schema


def test_the_schema_check_can_fail():
    schema = json.loads((SCHEMAS / "CGAPRT_texel_transfer.schema.json").read_text())
    assert schema_errors({"encoding": "uint8"}, schema)
    bad = {"bands": 3.5, "encoding": "float16", "scale": [1.0], "extra": 1}
    errors = "\n".join(schema_errors(bad, schema))
    for words in ("bands", "format missing", "unexpected extra", "'not' forbids"):
        assert words in errors


def test_formats_agree_with_the_bakers():
    assert ext.PROBE_FORMAT == probes.FORMAT and ext.TEXEL_FORMAT == texels.FORMAT
    assert ext.PROBE_STATES == {
        "valid": probes.VALID,
        "offset": probes.OFFSET,
        "dilated": probes.DILATED,
        "empty": probes.EMPTY,
    }


# --- the probe volume -------------------------------------------------------------------------


@pytest.mark.parametrize("suffix", [".glb", ".gltf"])
def test_probe_volume_round_trips(files, tmp_path, suffix):
    out = tmp_path / f"s{suffix}"
    assert _export(files, out, "--probes", files / "p.npz", "--env", "builtin:paper") == 0
    doc, blob = read(out)
    assert doc["extensionsUsed"] == [ext.PROBE_EXTENSION] and "extensionsRequired" not in doc
    e = doc["scenes"][0]["extensions"][ext.PROBE_EXTENSION]
    conforms(e, ext.PROBE_EXTENSION)
    grid = probes.load_probes(files / "p.npz")
    res, nn = grid.resolution, grid.bands**2
    count = int(np.prod(res))
    assert e["resolution"] == list(res) and e["bands"] == grid.bands
    acc = e["accessors"]
    assert untargeted(doc, acc.values())
    m = accessor(doc, blob, acc["transfer"]).reshape(res + (nn, nn))
    assert m.dtype == np.float32 and np.array_equal(m, grid.transfer)
    assert np.array_equal(accessor(doc, blob, acc["state"]).reshape(res), grid.state)
    assert np.array_equal(accessor(doc, blob, acc["backface"]).reshape(res), grid.backface)
    offset = accessor(doc, blob, acc["offset"]).reshape(res + (3,))
    assert np.array_equal(offset, (grid.offset @ Y_UP_MATRIX.T).astype(np.float32))  # exact
    depth = accessor(doc, blob, acc["depth"]).view(np.float16)
    assert np.array_equal(depth.reshape(grid.depth.shape), grid.depth)
    # the documented position formula gives where each probe was baked, in glTF world
    ijk = np.stack(np.meshgrid(*[np.arange(n) for n in res], indexing="ij"), axis=-1)
    pos = np.array(e["origin"]) + (ijk + 0.5) @ np.array(e["cells"]) + offset
    assert np.allclose(pos, grid.positions() @ Y_UP_MATRIX.T, rtol=0, atol=1e-12)
    lo, hi = np.array(e["bounds"]["min"]), np.array(e["bounds"]["max"])
    assert np.all((pos - offset > lo) & (pos - offset < hi))
    # the recipe: the scene's glTF-frame light, turned back by sh_from_gltf's rotation
    assert np.array_equal(np.array(e["sh_from_gltf"]), Y_UP_MATRIX.T)
    light_gltf = np.array(doc["scenes"][0]["extras"]["cgaprt_light"]["coefficients"])
    light = from_y_up(light_gltf)
    got = m.reshape(count, nn, nn).astype(np.float64) @ light
    want = probes.relight(grid, paper_light())
    assert np.allclose(got, want.reshape(count, nn, 3), rtol=1e-5, atol=1e-6)


def paper_light():
    """builtin:paper at 3 bands in the bake's z-up frame, as `export --env` projects it."""
    return project_light("builtin:paper", 3)[0]


# --- the texel transfer -----------------------------------------------------------------------


@pytest.mark.parametrize("name", ["x16f", "x8", "xsphere"])
def test_texel_transfer_round_trips(files, tmp_path, name):
    """The room has a vertex per quad corner already; the sphere's welded vertices are split at
    the atlas's seams."""
    out = tmp_path / "s.glb"
    mesh_spec, transfer = (
        ("builtin:sphere", "tsphere.npz") if name == "xsphere" else (None, "t.npz")
    )
    args = ("--texels", files / f"{name}.npz", "--env", "builtin:paper")
    assert _export(files, out, *args, mesh=mesh_spec, transfer=transfer) == 0
    doc, blob = read(out)
    assert doc["extensionsUsed"] == [ext.TEXEL_EXTENSION] and "extensionsRequired" not in doc
    prim = doc["meshes"][0]["primitives"][0]
    e = prim["extensions"][ext.TEXEL_EXTENSION]
    conforms(e, ext.TEXEL_EXTENSION)
    with np.load(files / f"{name}.npz") as z:
        stored, uvs = z["transfer"], z["uvs"]
        scale_bias = (z["scale"], z["bias"]) if "scale" in z else None
    h, w, nn = stored.shape
    assert (e["width"], e["height"], e["layers"], e["encoding"]) == (w, h, 3, stored.dtype.name)
    assert untargeted(doc, e["accessors"].values())
    layers = accessor(doc, blob, e["accessors"]["texture"])
    if stored.dtype == np.float16:
        layers = layers.view(np.float16)
    layers = layers.reshape(e["layers"], h, w, 4)
    assert np.all(layers[-1, ..., nn % 4 or 4 :] == 0)
    back = layers.transpose(1, 2, 0, 3).reshape(h, w, -1)[..., :nn]
    assert back.dtype == stored.dtype and np.array_equal(back, stored)
    loaded = texels.load_texels(files / f"{name}.npz")
    if scale_bias is None:
        assert "scale" not in e and "bias" not in e
        values = back.astype(np.float32)
    else:
        assert np.array_equal(np.float32(e["scale"]), scale_bias[0])
        assert np.array_equal(np.float32(e["bias"]), scale_bias[1])
        values = (back * np.float64(e["scale"]) + np.float32(e["bias"])).astype(np.float32)
    assert np.array_equal(values, loaded.coeffs)
    # the lightmap UVs: TEXCOORD_0 at each triangle's corners are the file's per-corner UVs,
    # and the split vertices keep their positions
    faces = accessor(doc, blob, prim["indices"]).reshape(-1, 3)
    corner_uv = accessor(doc, blob, prim["attributes"][f"TEXCOORD_{e['tex_coord']}"])[faces]
    assert np.array_equal(corner_uv, uvs)
    mesh = load_mesh_spec(mesh_spec or str(files / "room.obj"))
    vertices = accessor(doc, blob, prim["attributes"]["POSITION"])
    if name == "xsphere":  # 2,112 welded vertices, 2,727 once split at the seams (measured)
        assert len(vertices) > 1.2 * len(mesh.vertices)
    else:
        assert len(vertices) == len(mesh.vertices)
    want = (np.asarray(mesh.vertices, np.float64)[mesh.faces] @ Y_UP_MATRIX.T).astype(np.float32)
    assert np.array_equal(vertices[faces], want)
    t_y = to_y_up(cgaprt.load_transfer(files / transfer).coeffs.astype(np.float64))
    t_glb = np.column_stack(
        [accessor(doc, blob, prim["attributes"][f"_PRT_T{k}"]) for k in range(3)]
    )
    assert np.array_equal(t_glb[faces], t_y.astype(np.float32)[mesh.faces])
    # shading by the recipe: bilinear lookup at the UV times the glTF light turned back
    light = from_y_up(np.array(doc["scenes"][0]["extras"]["cgaprt_light"]["coefficients"]))
    uv = corner_uv.reshape(-1, 2)
    got = texels.sample_bilinear(values, uv) @ light
    assert np.allclose(got, loaded.shade(uv, paper_light()), rtol=1e-6, atol=1e-9)


@requires_node
def test_khronos_validator_reports_no_errors(files, tmp_path):
    outs = []
    for name, args in (
        ("both.glb", ("--probes", files / "p.npz", "--texels", files / "x16f.npz")),
        ("both.gltf", ("--probes", files / "p.npz", "--texels", files / "x8.npz")),
        ("texels8.glb", ("--texels", files / "x8.npz", "--env", "builtin:paper")),
    ):
        assert _export(files, tmp_path / name, *args) == 0
        outs.append(tmp_path / name)
    for out, report in zip(outs, validate(*outs)):
        assert (report["errors"], report["warnings"]) == (0, 0), report["messages"]
        # the infos: each extension unknown to the validator, and each object only an extension
        # (or no material) uses: the extension accessors and the TEXCOORD_0 of every primitive
        doc, _ = read(out)
        used = set()
        for e in [*doc["scenes"][0].get("extensions", {}).values()] + [
            p["extensions"][ext.TEXEL_EXTENSION]
            for m in doc["meshes"]
            for p in m["primitives"]
            if "extensions" in p
        ]:
            used |= set(e["accessors"].values())
        texcoords = sum(
            "TEXCOORD_0" in p["attributes"] for m in doc["meshes"] for p in m["primitives"]
        )
        assert report["infos"] == len(doc["extensionsUsed"]) + len(used) + texcoords, report


# --- bad input --------------------------------------------------------------------------------


@pytest.mark.parametrize(
    "option, name, words",
    [
        ("--probes", "t.npz", "format 'cgaprt-transfer', expected 'cgaprt-probes'"),
        ("--probes", "room.obj", "not a readable .npz"),
        ("--probes", "p2.npz", "2 bands, the transfer has 3"),
        ("--probes", "missing.npz", "no such file"),
        ("--probes", "psphere.npz", "baked for another mesh"),
        ("--texels", "p.npz", "format 'cgaprt-probes', expected 'cgaprt-texel-transfer'"),
        ("--texels", "room.obj", "not a readable .npz"),
        ("--texels", "x2.npz", "2 bands, the transfer has 3"),
        ("--texels", "xsphere.npz", "baked for another mesh"),
    ],
)
def test_wrong_files_are_refused_in_one_line(files, tmp_path, capsys, option, name, words):
    out = tmp_path / "x.glb"
    assert _export(files, out, option, files / name) == 1
    err = capsys.readouterr().err
    assert err.startswith("cgaprt export: error: ") and err.count("\n") == 1, err
    assert str(files / name) in err and words in err, err
    assert list(tmp_path.iterdir()) == []
