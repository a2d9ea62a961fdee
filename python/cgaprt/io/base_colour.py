"""A glTF material's base colour texture (pbrMetallicRoughness.baseColorTexture) as the albedo of a
texel bake (cgaprt.prt.texels): every primitive's image, decoded from sRGB to linear RGB (alpha
dropped), and the per-corner UVs of the TEXCOORD set the material names (``texCoord``).

Sampling (``BaseColour.at``) is bilinear with glTF's UV convention: u = 0 is the image's left
column, v = 0 its top row, texel centres at ((i + 0.5) / width, (j + 0.5) / height), wrapping as
the texture's sampler says (repeat when it has none; clamp-to-edge and mirrored repeat too). Mipmaps
and the sampler's filters are not used: one texel's albedo is read at one point. A texture with
KHR_texture_transform is refused (its offset and scale are not applied here).
"""

from __future__ import annotations

import base64
import binascii
import io
import os
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import gltf_read
from .uv_atlas import instance_primitives

__all__ = ["BaseColour", "read_base_colour", "srgb_to_linear"]

_WRAP = {10497: "repeat", 33071: "clamp", 33648: "mirror"}


@dataclass(frozen=True, eq=False)
class BaseColour:
    """Base colour textures of a mesh: ``images`` (h, w, 3) float64 linear RGB, ``face_image``
    (F,) the image of each face (-1: none, white), ``uvs`` (F, 3, 2) the faces' corner UVs in the
    texture's set, ``wrap`` (image count, 2) the u and v wrap mode names."""

    images: tuple
    face_image: np.ndarray
    uvs: np.ndarray
    wrap: tuple

    def at(self, face, bary) -> np.ndarray:
        """(K, 3) linear RGB at points of faces ``face`` (K,) with barycentrics ``bary`` (K, 3)."""
        face = np.asarray(face, np.int64)
        uv = np.einsum("kc,kcd->kd", np.asarray(bary, np.float64), self.uvs[face])
        out = np.ones((len(face), 3))
        image = self.face_image[face]
        for i, img in enumerate(self.images):
            sel = image == i
            if sel.any():
                out[sel] = sample_image(img, uv[sel], self.wrap[i])
        return out


def srgb_to_linear(c: np.ndarray) -> np.ndarray:
    """The sRGB transfer function inverted (IEC 61966-2-1), values in [0, 1]."""
    c = np.asarray(c, np.float64)
    return np.where(c <= 0.04045, c / 12.92, ((c + 0.055) / 1.055) ** 2.4)


def _wrapped(i: np.ndarray, n: int, mode: str) -> np.ndarray:
    if mode == "clamp":
        return np.clip(i, 0, n - 1)
    if mode == "mirror":
        period = np.mod(i, 2 * n)
        return np.where(period < n, period, 2 * n - 1 - period)
    return np.mod(i, n)


def sample_image(img: np.ndarray, uv: np.ndarray, wrap=("repeat", "repeat")) -> np.ndarray:
    """Bilinear lookup of img (h, w, C) at glTF UVs (K, 2): row 0 at v = 0 (the image's top)."""
    h, w = img.shape[:2]
    x = uv[:, 0] * w - 0.5
    y = uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x), np.floor(y)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    x0, y0 = x0.astype(np.int64), y0.astype(np.int64)
    xa, xb = _wrapped(x0, w, wrap[0]), _wrapped(x0 + 1, w, wrap[0])
    ya, yb = _wrapped(y0, h, wrap[1]), _wrapped(y0 + 1, h, wrap[1])
    return (
        (1 - fx) * (1 - fy) * img[ya, xa]
        + fx * (1 - fy) * img[ya, xb]
        + (1 - fx) * fy * img[yb, xa]
        + fx * fy * img[yb, xb]
    )


def _image_bytes(d: gltf_read.Document, index: int) -> bytes:
    where = f"images[{index}]"
    img = d.items("images")[index]
    if "bufferView" in img:
        v = d.ref(img, "bufferView", where, "bufferViews")
        view = d.doc["bufferViews"][v]
        start = view.get("byteOffset", 0)
        return d.buffer(view["buffer"])[start : start + view["byteLength"]]
    uri = img.get("uri")
    if not isinstance(uri, str):
        raise d.error(where, "neither a bufferView nor a uri")
    if uri.startswith("data:"):
        head, _, payload = uri.partition(",")
        if not head.endswith(";base64"):
            raise d.error(f"{where}.uri", "a data: URI that is not base64")
        try:
            return base64.b64decode(payload, validate=True)
        except (binascii.Error, ValueError) as exc:
            raise d.error(f"{where}.uri", f"invalid base64 ({exc})") from None
    target = d._resolve(uri, f"{where}.uri")
    return gltf_read.read_regular_file(target, None, f"{d.path}: {where}.uri")


def _decode(d: gltf_read.Document, index: int) -> np.ndarray:
    """images[index] as (h, w, 3) float64 linear RGB."""
    from PIL import Image, UnidentifiedImageError

    data = _image_bytes(d, index)
    try:
        with Image.open(io.BytesIO(data)) as im:
            if im.format not in ("PNG", "JPEG"):
                raise d.error(f"images[{index}]", f"a {im.format} image, glTF allows PNG or JPEG")
            rgb = np.asarray(im.convert("RGB"), dtype=np.float64) / 255.0
    except (UnidentifiedImageError, OSError) as exc:
        raise d.error(f"images[{index}]", f"not a readable PNG or JPEG ({exc})") from None
    return srgb_to_linear(rgb)


def _texture(d: gltf_read.Document, material: int):
    """(image index, texCoord set, wrap (u, v)) of materials[material]'s baseColorTexture, or
    None."""
    where = f"materials[{material}].pbrMetallicRoughness.baseColorTexture"
    pbr = d.items("materials")[material].get("pbrMetallicRoughness") or {}
    info = pbr.get("baseColorTexture")
    if info is None:
        return None
    if not isinstance(info, dict):
        raise d.error(where, "expected an object")
    if "KHR_texture_transform" in (info.get("extensions") or {}):
        raise d.error(f"{where}.extensions", "KHR_texture_transform is not supported")
    t = d.ref(info, "index", where, "textures")
    tex_coord = d.integer(info, "texCoord", where, 0, None, 0)
    texture = d.items("textures")[t]
    if "source" not in texture:
        raise d.error(f"textures[{t}]", "no source image (an extension's image is not read)")
    source = d.ref(texture, "source", f"textures[{t}]", "images")
    wrap = ("repeat", "repeat")
    if "sampler" in texture:
        s = d.ref(texture, "sampler", f"textures[{t}]", "samplers")
        sampler = d.items("samplers")[s]
        modes = []
        for key in ("wrapS", "wrapT"):
            mode = sampler.get(key, 10497)
            if mode not in _WRAP:
                raise d.error(f"samplers[{s}].{key}", f"{mode!r} is not a glTF wrap mode")
            modes.append(_WRAP[mode])
        wrap = tuple(modes)
    return source, tex_coord, wrap


def read_base_colour(path, vertices, faces) -> BaseColour | None:
    """The base colour textures of a glTF file whose mesh cgaprt.io.mesh.load_mesh read as
    (vertices, faces); None when no primitive's material has one. ValueError naming the file and
    the JSON field when a texture, its image or its UV set is unusable."""
    p = Path(os.fspath(path))
    if p.suffix.lower() not in (".gltf", ".glb"):
        return None
    data = p.read_bytes()
    d = gltf_read.parse_document(data, p)
    f = np.asarray(faces, np.int64)
    uv = np.zeros((len(vertices), 2))
    vertex_image = np.full(len(vertices), -1, np.int64)
    decoded: dict[int, int] = {}
    images, wraps = [], []
    start = 0
    for (m, k), inst, prim in instance_primitives(d, gltf_read.read_scene(data, p)):
        stop = start + len(inst.positions)
        material = prim.get("material")
        found = None if material is None else _texture(d, material)
        if found is not None:
            source, tex_coord, wrap = found
            name = f"TEXCOORD_{tex_coord}"
            where = f"meshes[{m}].primitives[{k}].attributes"
            acc = (prim.get("attributes") or {}).get(name)
            if acc is None:
                raise d.error(where, f"no {name}, which the material's baseColorTexture reads")
            raw = d.accessor(acc).astype(np.float64)
            a = d.doc["accessors"][acc]
            if a.get("normalized", False):
                raw /= {5121: 255.0, 5123: 65535.0}[a["componentType"]]
            if raw.shape != (len(inst.positions), 2):
                raise d.error(f"{where}.{name}", f"shape {raw.shape}, expected VEC2 per vertex")
            key = (source, wrap)
            if key not in decoded:
                decoded[key] = len(images)
                images.append(_decode(d, source))
                wraps.append(wrap)
            uv[start:stop] = raw
            vertex_image[start:stop] = decoded[key]
        start = stop
    if start != len(vertices):
        raise ValueError(f"{p}: the primitives' {start} vertices, the mesh has {len(vertices)}")
    if not images:
        return None
    return BaseColour(tuple(images), vertex_image[f[:, 0]], uv[f], tuple(wraps))
