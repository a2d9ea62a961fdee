"""Offscreen OpenGL 4.5 renderer for PRT-lit meshes (moderngl + EGL; Mesa llvmpipe without a GPU).

Pipeline and conventions:
- Geometry: vertices (V, 3), faces (F, 3) int; world is z-up (the SH convention), so the default
  camera uses +z as up. `up="y"` frames y-up meshes (OBJ files usually are) upright.
- PRT shading (render_prt): per-vertex exit radiance c_v = sum_i T_v[i] L[i] (i < n^2), evaluated
  in the vertex shader from two shader storage buffers: the transfer matrix (V, n^2) float32 and
  the light (n^2, 3). T and L must be in the same SH convention (same cs_phase). The GLSL lives in
  one place (shaders.py) and uses the generated PRT snippet when it is installed.
- The framebuffer is RGBA32F, 4x multisampled, holding LINEAR radiance (alpha = coverage).
- Display transform (to_display), done on the CPU so it is exact and testable:
      display = srgb_oetf(tonemap(exposure * radiance)), then composited over the background,
  tonemap "clamp": clip to [0, 1]; "reinhard": x / (1 + x) per channel (negative values, SH ringing,
  are clipped to 0 first). exposure "auto": 0.8 / (99th percentile of covered pixels' luminance),
  luminance = 0.2126 R + 0.7152 G + 0.0722 B. The sRGB curve is the IEC 61966-2-1 piecewise one.
- PNG output through Pillow, written atomically.
"""

from __future__ import annotations

import os
from dataclasses import dataclass

import numpy as np

from ..core import validate
from ..io import atomic
from ..io.gltf_extensions import texel_layers
from ..prt.shading import shade
from . import shaders, texel_program


class GLUnavailableError(RuntimeError):
    """No OpenGL 4.5 context could be created."""


_CONTEXT = None


def gl_context():
    """The shared standalone OpenGL 4.5 context (created on first use)."""
    global _CONTEXT
    if _CONTEXT is None:
        try:
            import moderngl
        except ImportError as exc:  # pragma: no cover - moderngl is a declared dependency
            raise GLUnavailableError(f"moderngl is not installed ({exc})") from None
        try:
            _CONTEXT = moderngl.create_standalone_context(backend="egl", require=450)
        except Exception as exc:  # moderngl raises a bare Exception for EGL failures
            raise GLUnavailableError(
                "could not create an offscreen OpenGL 4.5 context through EGL "
                f"({str(exc).strip() or type(exc).__name__}); on Debian/Ubuntu install libegl1 and "
                "libgl1-mesa-dri (Mesa llvmpipe renders without a GPU)"
            ) from None
    return _CONTEXT


@dataclass
class Camera:
    """A perspective camera; `view` and `proj` are 4x4 row-major (numpy convention)."""

    eye: np.ndarray
    target: np.ndarray
    up: np.ndarray
    fov_y_deg: float
    aspect: float
    near: float
    far: float

    def view(self) -> np.ndarray:
        f = self.target - self.eye
        f = f / np.linalg.norm(f)
        s = np.cross(f, self.up)
        s = s / np.linalg.norm(s)
        u = np.cross(s, f)
        m = np.eye(4)
        m[0, :3], m[1, :3], m[2, :3] = s, u, -f
        m[:3, 3] = -m[:3, :3] @ self.eye
        return m

    def proj(self) -> np.ndarray:
        t = 1.0 / np.tan(np.radians(self.fov_y_deg) / 2)
        n, f = self.near, self.far
        m = np.zeros((4, 4))
        m[0, 0] = t / self.aspect
        m[1, 1] = t
        m[2, 2] = (f + n) / (n - f)
        m[2, 3] = 2 * f * n / (n - f)
        m[3, 2] = -1.0
        return m

    def mvp(self) -> np.ndarray:
        return self.proj() @ self.view()


def frame_mesh(
    vertices: np.ndarray,
    size: tuple[int, int],
    azimuth_deg: float = -60.0,
    elevation_deg: float = 25.0,
    up: str = "z",
    fov_y_deg: float = 35.0,
) -> Camera:
    """A camera that sees the whole mesh: aimed at the bounding-box centre from the given azimuth
    (about the up axis) and elevation, far enough that the bounding sphere fits both fovs."""
    v = np.asarray(vertices, dtype=np.float64)
    lo, hi = v.min(axis=0), v.max(axis=0)
    centre = (lo + hi) / 2
    radius = max(float(np.linalg.norm(v - centre, axis=1).max()), 1e-9)
    w, h = _check_size(size)
    aspect = w / h
    half = np.radians(fov_y_deg) / 2
    half_min = min(half, np.arctan(np.tan(half) * aspect))
    dist = radius / np.sin(half_min) * 1.02
    az, el = np.radians(azimuth_deg), np.radians(elevation_deg)
    if up == "z":
        d = np.array([np.cos(el) * np.cos(az), np.cos(el) * np.sin(az), np.sin(el)])
        upv = np.array([0.0, 0.0, 1.0])
    elif up == "y":
        d = np.array([np.cos(el) * np.sin(az), np.sin(el), np.cos(el) * np.cos(az)])
        upv = np.array([0.0, 1.0, 0.0])
    else:
        raise ValueError(f"up must be 'z' or 'y', got {up!r}")

    def camera(dist):
        return Camera(
            centre + dist * d,
            centre,
            upv,
            fov_y_deg,
            aspect,
            max(dist - radius * 1.1, dist * 1e-3),
            dist + radius * 1.1,
        )

    # The bounding sphere is conservative: pull the camera in until the projected mesh spans ~92%
    # of the frame's tighter direction (a few fixed-point steps; the sphere bound keeps it in
    # front).
    sample = v[:: max(1, len(v) // 20000)]
    for _ in range(4):
        cam = camera(dist)
        clip = np.c_[sample, np.ones(len(sample))] @ cam.mvp().T
        extent = float(np.max(np.abs(clip[:, :2] / clip[:, 3:4])))
        dist_new = max(dist * (1 - (0.92 - extent) * 0.6), radius * 1.05)
        if abs(dist_new - dist) < 1e-3 * dist:
            break
        dist = dist_new
    return camera(dist)


def _gl_buffers(vertices, faces):
    """The vertex (float32) and index (uint32) buffers of a mesh, its values checked for drawing."""
    v = np.ascontiguousarray(vertices, dtype=np.float32)
    f = np.ascontiguousarray(faces)
    if v.ndim != 2 or v.shape[1] != 3 or v.shape[0] == 0:
        raise ValueError(f"vertices must have shape (V, 3) with V > 0, got {v.shape}")
    if f.ndim != 2 or f.shape[1] != 3 or f.shape[0] == 0:
        raise ValueError(f"faces must have shape (F, 3) with F > 0, got {f.shape}")
    if not np.issubdtype(f.dtype, np.integer):
        raise ValueError(f"faces must be integers, got {f.dtype}")
    if f.min() < 0 or f.max() >= v.shape[0]:
        raise ValueError(
            f"face indices must be in [0, {v.shape[0] - 1}], found {int(f.min())}..{int(f.max())}"
        )
    if not np.all(np.isfinite(v)):
        raise ValueError("vertices contain NaN or infinite values")
    return v, f.astype(np.uint32)


def _check_size(size):
    w, h = (int(size[0]), int(size[1]))
    if not (1 <= w <= 8192 and 1 <= h <= 8192):
        raise ValueError(f"image size must be between 1x1 and 8192x8192, got {w}x{h}")
    return w, h


def _framebuffers(ctx, w: int, h: int, samples: int, resources: list):
    """The multisampled and the resolved RGBA32F framebuffers, or a ValueError naming the size."""
    import moderngl

    limit = int(ctx.info.get("GL_MAX_RENDERBUFFER_SIZE", 0) or 0)
    if limit and max(w, h) > limit:
        raise ValueError(f"image size {w}x{h}: this OpenGL renderer draws at most {limit}x{limit}")
    validate.memory(
        "image size",
        w * h * (20 * samples + 16),
        f"a {w}x{h} {samples}x multisampled float framebuffer",
    )
    try:
        color_ms = ctx.renderbuffer((w, h), components=4, dtype="f4", samples=samples)
        resources.append(color_ms)
        depth_ms = ctx.depth_renderbuffer((w, h), samples=samples)
        resources.append(depth_ms)
        fbo_ms = ctx.framebuffer([color_ms], depth_ms)
        resources.append(fbo_ms)
        color = ctx.renderbuffer((w, h), components=4, dtype="f4")
        resources.append(color)
        fbo = ctx.framebuffer([color])
        resources.append(fbo)
    except moderngl.Error as exc:
        raise ValueError(
            f"image size {w}x{h}: the OpenGL renderer could not allocate its framebuffer "
            f"({str(exc).splitlines()[0]}); use a smaller size"
        ) from None
    return fbo_ms, fbo


def _draw(
    program_src: tuple[str, str],
    vertices,
    faces,
    size,
    camera,
    storage: dict,
    attribs: dict,
    uniforms: dict,
    texture_arrays: dict | None = None,
):
    """Draw once and return the linear RGBA float32 image (H, W, 4), row 0 at the top.
    texture_arrays: sampler name -> (layers, H, W, 4) float32, uploaded as an RGBA32F
    TEXTURE_2D_ARRAY with linear filtering and clamp-to-edge (the sampler of the generated
    texel_transfer.glsl)."""
    import moderngl

    ctx = gl_context()
    w, h = _check_size(size)
    vert, frag = program_src
    prog = ctx.program(vertex_shader=vert, fragment_shader=frag)
    resources = [prog]
    try:
        for name, value in uniforms.items():
            if name not in prog:
                continue  # optimised out by the GLSL compiler
            if isinstance(value, np.ndarray):
                prog[name].write(np.ascontiguousarray(value, dtype=np.float32).tobytes())
            else:
                prog[name].value = value
        for unit, (name, layers) in enumerate((texture_arrays or {}).items()):
            arr = np.ascontiguousarray(layers, dtype=np.float32)
            size3 = (arr.shape[2], arr.shape[1], arr.shape[0])  # width, height, layers
            tex = ctx.texture_array(size3, 4, arr.tobytes(), dtype="f4")
            resources.append(tex)
            tex.filter = (moderngl.LINEAR, moderngl.LINEAR)
            tex.repeat_x = tex.repeat_y = False
            tex.use(location=unit)
            if name in prog:
                prog[name].value = unit
        for binding, data in storage.items():
            buf = ctx.buffer(np.ascontiguousarray(data, dtype=np.float32).tobytes())
            buf.bind_to_storage_buffer(binding)
            resources.append(buf)
        content = []
        for name, data in attribs.items():
            arr = np.ascontiguousarray(data, dtype=np.float32)
            buf = ctx.buffer(arr.tobytes())
            resources.append(buf)
            content.append((buf, f"{arr.shape[1]}f", name))
        ibo = ctx.buffer(faces.tobytes())
        resources.append(ibo)
        vao = ctx.vertex_array(prog, content, index_buffer=ibo, index_element_size=4)
        resources.append(vao)
        samples = min(4, ctx.max_samples)
        fbo_ms, fbo = _framebuffers(ctx, w, h, samples, resources)
        fbo_ms.use()
        ctx.viewport = (0, 0, w, h)
        ctx.clear(0.0, 0.0, 0.0, 0.0, depth=1.0)
        ctx.enable(ctx.DEPTH_TEST)
        ctx.disable(ctx.CULL_FACE)
        vao.render()
        ctx.copy_framebuffer(fbo, fbo_ms)
        raw = fbo.read(components=4, dtype="f4")
        img = np.frombuffer(raw, dtype=np.float32).reshape(h, w, 4)[::-1].copy()
    finally:
        for r in reversed(resources):
            r.release()
    return img


def render_prt(
    vertices, faces, transfer, light, size=(640, 480), camera: Camera | None = None, **frame_kw
) -> np.ndarray:
    """Render PRT exit radiance c_v = sum_i transfer[v, i] * light[i] (RGB) per vertex,
    interpolated.

    vertices (V, 3), faces (F, 3), transfer (V, n^2) or RGB (V, n^2, 3), light (n^2, 3) or
    (n^2,) (same cs_phase as the transfer). Returns linear RGBA float32 (H, W, 4), alpha =
    coverage."""
    v, f = _gl_buffers(vertices, faces)
    size = _check_size(size)
    t = np.asarray(transfer, dtype=np.float32)
    if t.ndim == 3 and t.shape[0] == v.shape[0] and t.shape[2] == 3:
        # RGB transfer (V, n^2, 3): shaded per channel on the CPU (cgaprt.shade), then drawn
        lt = np.asarray(light, dtype=np.float64)
        if lt.shape not in ((t.shape[1], 3), (t.shape[1],)):
            raise ValueError(f"light must have shape ({t.shape[1]}, 3), got {lt.shape}")
        return render_colors(vertices, faces, shade(t, lt), size, camera, **frame_kw)
    if t.ndim != 2 or t.shape[0] != v.shape[0]:
        raise ValueError(f"transfer must have shape (V={v.shape[0]}, n^2), got {t.shape}")
    lt = np.asarray(light, dtype=np.float64)
    if lt.ndim == 1:
        lt = np.repeat(lt[:, None], 3, axis=1)
    if lt.shape != (t.shape[1], 3):
        raise ValueError(
            f"light must have shape ({t.shape[1]}, 3) to match the transfer's {t.shape[1]} "
            f"coefficients, got {lt.shape}"
        )
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(lt))):
        raise ValueError("transfer or light contains NaN or infinite values")
    cam = camera or frame_mesh(v, size, **frame_kw)
    return _draw(
        shaders.prt_program(t.shape[1]),
        v,
        f,
        size,
        cam,
        storage={0: t.reshape(-1), 1: lt.astype(np.float32).reshape(-1)},
        attribs={"in_position": v},
        uniforms={"u_mvp": cam.mvp().T},
    )


def render_texels(
    vertices,
    faces,
    uvs,
    texture,
    light,
    size=(640, 480),
    camera: Camera | None = None,
    **frame_kw,
) -> np.ndarray:
    """Render per-texel PRT exit radiance sum_i T(uv)[i] * light[i] (RGB) per pixel: T the
    bilinear lookup of ``texture`` (H, W, n^2), or RGB (H, W, n^2, 3) with channel c dotted with
    light channel c, at the pixel's interpolated lightmap UV (per-corner
    ``uvs`` (F, 3, 2)), as cgaprt.prt.texels.shade_texels. light (n^2, 3) or (n^2,). Returns
    linear RGBA float32 (H, W, 4), alpha = coverage."""
    v, f = _gl_buffers(vertices, faces)
    size = _check_size(size)
    t = np.asarray(texture, dtype=np.float32)
    uv = np.asarray(uvs, dtype=np.float32)
    if uv.shape != (f.shape[0], 3, 2):
        raise ValueError(f"uvs must have shape (F={f.shape[0]}, 3, 2), got {uv.shape}")
    if not (t.ndim == 3 or (t.ndim == 4 and t.shape[3] == 3)):
        raise ValueError(f"texture must have shape (H, W, n^2) or (H, W, n^2, 3), got {t.shape}")
    n2 = t.shape[2]
    lt = np.asarray(light, dtype=np.float64)
    if lt.ndim == 1:
        lt = np.repeat(lt[:, None], 3, axis=1)
    if lt.shape != (n2, 3):
        raise ValueError(
            f"light must have shape ({n2}, 3) to match the texture's {n2} coefficients, "
            f"got {lt.shape}"
        )
    if not (np.all(np.isfinite(t)) and np.all(np.isfinite(lt)) and np.all(np.isfinite(uv))):
        raise ValueError("texture, uvs or light contains NaN or infinite values")
    cam = camera or frame_mesh(v, size, **frame_kw)
    layers = texel_layers(t)
    light_slots = np.zeros(((n2 + 3) // 4 * 4, 3), dtype=np.float32)  # zero past n^2
    light_slots[:n2] = lt
    corners = v[f.reshape(-1)]  # one vertex per corner: a UV seam splits vertices
    return _draw(
        texel_program.program(n2, 1 if t.ndim == 3 else 3),
        corners,
        np.arange(len(corners), dtype=np.uint32).reshape(-1, 3),
        size,
        cam,
        storage={},
        attribs={"in_position": corners, "in_uv": uv.reshape(-1, 2)},
        uniforms={"u_mvp": cam.mvp().T, "u_texel_light": light_slots},
        texture_arrays={"u_texel_transfer": layers},
    )


def render_colors(
    vertices, faces, colors, size=(640, 480), camera: Camera | None = None, **frame_kw
) -> np.ndarray:
    """Render given per-vertex linear RGB colours (V, 3), interpolated. Returns (H, W, 4)
    float32."""
    v, f = _gl_buffers(vertices, faces)
    size = _check_size(size)
    c = np.asarray(colors, dtype=np.float32)
    if c.shape != v.shape:
        raise ValueError(f"colors must have shape {v.shape}, got {c.shape}")
    cam = camera or frame_mesh(v, size, **frame_kw)
    return _draw(
        shaders.color_program(),
        v,
        f,
        size,
        cam,
        storage={},
        attribs={"in_position": v, "in_color": c},
        uniforms={"u_mvp": cam.mvp().T},
    )


def luminance(rgb: np.ndarray) -> np.ndarray:
    return rgb[..., 0] * 0.2126 + rgb[..., 1] * 0.7152 + rgb[..., 2] * 0.0722


def auto_exposure(image: np.ndarray) -> float:
    """0.8 / the 99th percentile of luminance over covered pixels (1.0 if nothing is lit)."""
    mask = image[..., 3] > 0.5
    lum = luminance(np.maximum(image[..., :3], 0.0))[mask]
    p = float(np.percentile(lum, 99)) if lum.size else 0.0
    return 0.8 / p if p > 1e-12 else 1.0


def srgb_oetf(x: np.ndarray) -> np.ndarray:
    x = np.clip(x, 0.0, 1.0)
    return np.where(x <= 0.0031308, 12.92 * x, 1.055 * np.power(x, 1 / 2.4) - 0.055)


def to_display(
    image: np.ndarray,
    exposure: float | str = "auto",
    tonemap: str = "clamp",
    background=(0.18, 0.18, 0.2),
) -> np.ndarray:
    """Linear RGBA (H, W, 4) -> display sRGB uint8 (H, W, 3); see the module docstring."""
    if isinstance(exposure, str):
        if exposure != "auto":
            raise ValueError(f"exposure must be a positive number or 'auto', got {exposure!r}")
        exposure = auto_exposure(image)
    if not (np.isfinite(exposure) and exposure > 0):
        raise ValueError(f"exposure must be a positive finite number, got {exposure}")
    x = np.maximum(image[..., :3].astype(np.float64) * exposure, 0.0)
    if tonemap == "reinhard":
        x = x / (1.0 + x)
    elif tonemap != "clamp":
        raise ValueError(f"tonemap must be 'clamp' or 'reinhard', got {tonemap!r}")
    rgb = srgb_oetf(x)
    a = np.clip(image[..., 3:4].astype(np.float64), 0.0, 1.0)
    out = rgb * a + np.asarray(background, dtype=np.float64) * (1 - a)
    return np.round(out * 255).astype(np.uint8)


def save_png(path: str | os.PathLike, rgb8: np.ndarray) -> None:
    """Write an (H, W, 3) uint8 image as PNG, atomically."""
    from PIL import Image

    arr = np.ascontiguousarray(rgb8)
    if arr.dtype != np.uint8 or arr.ndim != 3 or arr.shape[2] not in (3, 4):
        raise ValueError(
            f"save_png expects an (H, W, 3|4) uint8 image, got {arr.dtype} {arr.shape}"
        )
    img = Image.fromarray(arr)
    atomic.write_with(path, lambda tmp: img.save(tmp, format="PNG"))
