"""Small test scenes written as files, shared by several test folders."""

import numpy as np


def two_mesh_gltf(path):
    """A y-up glTF scene of two meshes under transformed nodes: a ground slab and a box that floats
    above it, rotated 30 degrees about y."""
    import trimesh

    ground = trimesh.creation.box(extents=(4.0, 0.1, 4.0)).subdivide().subdivide()
    box = trimesh.creation.box(extents=(1.0, 1.0, 1.0))
    scene = trimesh.Scene()
    scene.add_geometry(ground, node_name="ground", geom_name="ground")
    m = trimesh.transformations.rotation_matrix(np.radians(30), [0, 1, 0])
    m[:3, 3] = (0.2, 1.0, -0.1)
    scene.add_geometry(box, node_name="box", geom_name="box", transform=m)
    scene.export(path, include_normals=True)
