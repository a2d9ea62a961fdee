"""Watertight voxel-built test scenes for the probe tests (tests/python/test_probes*.py): rooms of
slab walls made as the boundary of occupied cells of a rectilinear grid, so every piece is closed
and consistently wound (the mesh checks repair nothing, the back of a wall is its unlit inside)."""

import numpy as np
from cgaprt.prt.probes import bake_probes

K1 = np.sqrt(3 / (4 * np.pi))  # Y_1m = K1 * coordinate


def voxel_mesh(xs, ys, zs, occ):
    """Boundary of the occupied cells of a rectilinear grid (cell boundaries xs, ys, zs): one quad
    per face between an occupied and an empty cell (outside the grid is empty), wound to face the
    empty side, each with its own 4 vertices and flat normals: watertight once welded."""
    occ = np.pad(np.asarray(occ, bool), 1)
    cs = [np.asarray(a, float) for a in (xs, ys, zs)]
    verts, faces, normals = [], [], []
    for axis in range(3):
        for sign in (1, -1):
            nb = np.roll(occ, -sign, axis=axis)
            cells = np.argwhere(occ & ~nb)
            for c in cells:
                c = c - 1
                u, v = (axis + 1) % 3, (axis + 2) % 3
                lo = [cs[a][c[a]] for a in range(3)]
                hi = [cs[a][c[a] + 1] for a in range(3)]
                p = np.array(lo)
                p[axis] = hi[axis] if sign > 0 else lo[axis]
                du = np.zeros(3)
                du[u] = hi[u] - lo[u]
                dv = np.zeros(3)
                dv[v] = hi[v] - lo[v]
                quad = [p, p + du, p + du + dv, p + dv]
                if sign < 0:
                    quad = quad[::-1]
                k = len(verts)
                verts += quad
                faces += [[k, k + 1, k + 2], [k, k + 2, k + 3]]
                nrm = np.zeros(3)
                nrm[axis] = sign
                normals += [nrm] * 4
    return np.array(verts), np.array(faces, np.int64), np.array(normals)


def rooms(xs_rooms, hole_room, h=0.1, t=0.1, objects=()):
    """Rooms side by side along x: interiors [a, b] x [0, 1] x [0, 1] for (a, b) in xs_rooms, walls
    t thick outside and between them (the gaps between the rooms), floor and ceiling t thick, a
    ceiling hole [0.3, 0.7]^2 (in y, and in x relative to the room) in room hole_room (None: no
    hole). Interiors are divided in cells of about h."""

    def split(a, b):
        n = max(1, int(round((b - a) / h)))
        return list(np.linspace(a, b, n + 1))

    xs = [xs_rooms[0][0] - t]
    for a, b in xs_rooms:
        xs += split(a, b)
    xs.append(xs_rooms[-1][1] + t)
    xs = np.array(sorted(set(np.round(xs, 12))))
    ys = np.array([-t] + split(0, 1) + [1 + t])
    zs = np.array([-t] + split(0, 1) + [1 + t])
    centre = [(a[1:] + a[:-1]) / 2 for a in (xs, ys, zs)]
    cx, cy, cz = np.meshgrid(*centre, indexing="ij")
    empty = np.zeros(cx.shape, bool)
    for i, (a, b) in enumerate(xs_rooms):
        inside = (cx > a) & (cx < b) & (cy > 0) & (cy < 1) & (cz > 0) & (cz < 1)
        empty |= inside
        if i == hole_room:
            empty |= (cx > a + 0.3) & (cx < a + 0.7) & (cy > 0.3) & (cy < 0.7) & (cz > 1)
    occ = ~empty
    for lo, hi in objects:
        occ |= (
            (cx > lo[0]) & (cx < hi[0]) & (cy > lo[1]) & (cy < hi[1]) & (cz > lo[2]) & (cz < hi[2])
        )
    return voxel_mesh(xs, ys, zs, occ)


def room_with_a_box():
    """(grid, light): a closed room with a box on its floor baked at 4 x 3 x 3 probes (256 samples,
    one bounce, albedo 0.5; at least one probe is offset out of the box), and an RGB light with a
    linear part. The scene on which the C++ and GLSL samplers are checked against the Python one."""
    v, f, n = rooms([(0.0, 1.0)], 0, h=0.25, objects=[([0.5, 0.25, 0], [0.75, 0.5, 0.25])])
    grid = bake_probes(
        v, f, n, bounds=([0, 0, 0], [1, 1, 1]), resolution=(4, 3, 3), samples=256,
        surface_samples=256, bounces=1, albedo=0.5,
    )  # fmt: skip
    assert grid.info["states"]["offset"] >= 1
    light = np.zeros((9, 3))
    light[0] = np.sqrt(4 * np.pi) * np.array([1.0, 0.8, 0.6])
    light[2] = 0.6 / K1
    light[3] = [0.3 / K1, 0.1 / K1, -0.2 / K1]
    return grid, light
