"""A cgaprt probe volume in three.js (web/cgaprt_probes.mjs run under node on three 0.187): the
LightProbeGridWebGL it builds has cgaprt's probes at three's probe positions (y-up), its atlas is
the Python reference's packing (cgaprt.render.probe_web.three_atlas), and three's shader formula on
it gives cgaprt's irradiance at the same (turned) normals."""

import json
import subprocess

import numpy as np
from cgaprt.core.conventions import Y_UP_MATRIX
from cgaprt.io.engine_formats import to_y_up
from cgaprt.prt.probes import bake_probes, radiance_irradiance, relight
from cgaprt.render.probe_web import save_three_probes, three_atlas
from node_tools import WEB, requires_node
from probe_scenes import rooms

K1 = np.sqrt(3 / (4 * np.pi))


@requires_node
def test_three_grid_matches_cgaprt(tmp_path):
    v, f, n = rooms([(0.0, 1.0)], 0, h=0.25, objects=[([0.5, 0.25, 0], [0.75, 0.5, 0.25])])
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [1.2, 1, 0.9]), resolution=(4, 3, 2), samples=128,
        surface_samples=128, bounces=1, albedo=0.5, depth_resolution=4,
    )  # fmt: skip
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi) * np.array([1.0, 0.8, 0.6])
    light[2] = 0.6 / K1
    light[3] = [0.3 / K1, 0.1 / K1, -0.2 / K1]
    light[6] = 0.2
    light_y = to_y_up(light)
    path = save_three_probes(tmp_path / "probes.bin", grid)
    rng = np.random.default_rng(2)
    cg = [(ix, iy, iz) for ix in range(4) for iy in range(3) for iz in range(2)]
    three_idx = [(ix, iz, 3 - 1 - iy) for ix, iy, iz in cg]  # three (jx, jy, jz)
    normals_z = rng.normal(size=(len(cg), 3))
    normals_z /= np.linalg.norm(normals_z, axis=1, keepdims=True)
    job = {
        "file": str(path),
        "light": light_y.reshape(-1).tolist(),
        "probes": three_idx,
        "normals": (normals_z @ Y_UP_MATRIX.T).tolist(),
    }
    r = subprocess.run(
        ["node", str(WEB / "tools" / "probe_check.mjs")],
        input=json.dumps(job), capture_output=True, text=True, timeout=120,
    )  # fmt: skip
    assert r.returncode == 0, r.stderr
    out = json.loads(r.stdout)
    assert out["resolution"] == [4, 2, 3] and out["image"] == [4, 2, 7 * (3 + 2)]
    want_box = np.sort(np.stack([[0, 0, 0], [1.2, 1, 0.9]]) @ Y_UP_MATRIX.T, axis=0)
    np.testing.assert_allclose(out["box"], want_box, atol=1e-6)
    pos = grid.grid_positions()
    want_pos = np.array([pos[c] for c in cg]) @ Y_UP_MATRIX.T
    np.testing.assert_allclose(out["positions"], want_pos, atol=1e-6)
    atlas = np.array(out["atlas"]).reshape(7 * 5, 2, 4, 4)
    np.testing.assert_allclose(atlas, three_atlas(grid, light_y), rtol=1e-5, atol=1e-6)
    rad = relight(grid, light)
    want = radiance_irradiance(np.array([rad[c] for c in cg]), normals_z)
    # three's constants (0.886227, 0.511664, ...) carry 6 digits
    np.testing.assert_allclose(out["irradiance"], want, rtol=0, atol=2e-5 * np.abs(want).max())
