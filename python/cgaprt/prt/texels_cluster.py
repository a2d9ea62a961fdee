"""The texel bake (cgaprt.prt.texels) on a Dask ``distributed`` cluster, bit-identical to the local
texel bake whatever the chunking, the worker count or task retries.

Why it is identical: a texel's pass-0 row, its move out of geometry and its hits depend only on its
own sample point and the one sample set (no matrix products, see _Tracer), and a bounce row only on
its own hits and the previous pass's whole texture. Each task runs the local bake's own code
(_Tracer.direct, bounce_rows) on a texel range; the client assembles the passes, dilates and fills
the gutters with the local bake's code (the ``assemble`` it is given).

How the work is split:
- the prepared mesh, the atlas UVs, every texel's sample point and the sample set (directions,
  weights, SH values, computed once on the client) are scattered to every worker once; each worker
  process builds its Embree scene on its first task;
- pass 0 is one task per range of ``chunk_size`` texels (cgaprt.prt.cluster.auto_chunk_size); its
  result, hits included, stays on the worker, and only the rows, the inside and moved flags and
  the ray count come back;
- each bounce is one round: the client scatters the previous pass's texture (H, W, n^2) float32
  to every worker once, and each range's task reads it at the hits its pass-0 task kept.
"""

from __future__ import annotations

import uuid

import numpy as np

from .cluster import WorkerScene, _import_distributed, auto_chunk_size, connect

__all__ = ["bake_texels_on_cluster"]


class _TexelScene(WorkerScene):
    """The texel bake's: the tracer's class (texels._Tracer, passed in: this module does not
    import texels, which imports it) and arguments, and the texel sample points; builds the
    tracer (Embree scene)."""

    def __init__(self, tracer_class, tracer_args: dict, samples, flags):
        self.tracer_class = tracer_class
        self.tracer_args, self.samples, self.flags = tracer_args, samples, flags
        super().__init__(tracer_args["threads"])

    def build(self, threads: int):
        return self.tracer_class(**dict(self.tracer_args, threads=threads))

    def nbytes(self) -> int:
        """Bytes of the arrays every worker receives (pickling adds a little)."""
        a = self.tracer_args
        p = a["prepared"]
        size = sum(np.asarray(x).nbytes for x in (p.positions, p.normals, p.offset_normals))
        size += int(p.triangle_count) * (3 + 1) * 4  # triangles and face ids, uint32
        size += sum(np.asarray(x).nbytes for x in (a["vertices"], a["faces"], a["uvs"]))
        size += sum(x.nbytes for x in a["sample_set"])
        s = self.samples
        return size + sum(
            x.nbytes
            for x in (s.texel, s.face, s.bary, s.position, s.normal, s.offset_normal, s.footprint)
        )


def _direct_task(scene: _TexelScene, begin: int, end: int):
    return scene.built().direct(scene.samples, begin, end, *scene.flags)


def _rows_of(part):
    """What the client needs of a pass-0 result: (T0, inside, moved, rays), not the hits."""
    t0, inside, moved, _, rays = part
    return t0, inside, moved, rays


def _bounce_task(bounce_rows, texture: np.ndarray, part):
    return bounce_rows(texture, part[3], len(part[0]))


def bake_texels_on_cluster(
    scheduler, chunk_size, tracer_args, samples, flags, assemble, tracer_class, bounce_rows
):
    """(transfer (K, n^2) from ``assemble``, inside (K,), moved (K,), rays, cluster info) of the
    texel sample points ``samples`` baked on ``scheduler`` (cgaprt.prt.cluster.connect); flags:
    (visibility, want_hits); assemble(t0, inside, bounce) as in bake_texels; tracer_class and
    bounce_rows: texels._Tracer and texels.bounce_rows (the local bake's own code); the arguments
    already checked (cluster.check_cluster_arguments)."""
    distributed = _import_distributed()
    k = len(samples.texel)
    n2 = tracer_args["sample_set"][2].shape[1]
    local = isinstance(scheduler, str) and scheduler.startswith("local")
    with connect(scheduler) as client:
        address = "local" if local else str(client.scheduler.address)
        workers = client.scheduler_info(n_workers=-1)["workers"]
        slots = sum(int(w["nthreads"]) for w in workers.values())
        args = dict(tracer_args)
        if args["threads"] == 0 and local:  # a LocalCluster started here: its cores over its slots
            from dask.system import CPU_COUNT

            args["threads"] = max(1, CPU_COUNT // max(1, slots))
        chunk = int(chunk_size) if chunk_size is not None else auto_chunk_size(k, slots)
        ranges = [(b, min(k, b + chunk)) for b in range(0, k, chunk)]
        scene = _TexelScene(tracer_class, args, samples, flags)
        bake_id = uuid.uuid4().hex[:12]
        pending: dict = {}  # key -> future the bake holds on the cluster
        rounds = 0
        scattered = scene.nbytes()

        def hold(future):
            pending[future.key] = future
            return future

        def release(future):
            pending.pop(future.key).release()

        try:
            scene_f = hold(client.scatter(scene, broadcast=True, hash=False))
            parts = [
                hold(client.submit(_direct_task, scene_f, b, e, key=f"cgaprt-texels-{bake_id}-{b}"))
                for b, e in ranges
            ]
            t0 = np.empty((k, n2))
            inside = np.empty(k, dtype=bool)
            moved = np.empty(k, dtype=bool)
            rays = 0
            rows = {
                hold(client.submit(_rows_of, p, key=f"cgaprt-texels-rows-{bake_id}-{b}")): (b, e)
                for p, (b, e) in zip(parts, ranges)
            }
            for fut, (r0, r_in, r_mv, n) in distributed.as_completed(rows, with_results=True):
                b, e = rows[fut]
                t0[b:e], inside[b:e], moved[b:e] = r0, r_in, r_mv
                rays += n
            for fut in rows:
                release(fut)
            if not flags[1]:  # no bounce reads the hits
                for p in parts:
                    release(p)

            def bounce(texture: np.ndarray) -> np.ndarray:
                nonlocal rounds, scattered
                rounds += 1
                tex_f = hold(client.scatter(texture, broadcast=True, hash=False))
                scattered += texture.nbytes
                futures = {
                    hold(
                        client.submit(
                            _bounce_task,
                            bounce_rows,
                            tex_f,
                            p,
                            key=f"cgaprt-texels-b{rounds}-{bake_id}-{b}",
                        )
                    ): (b, e)
                    for p, (b, e) in zip(parts, ranges)
                }
                out = np.empty((k, texture.shape[-1]))  # n^2, or 3 n^2 for RGB
                for fut, block in distributed.as_completed(futures, with_results=True):
                    b, e = futures[fut]
                    out[b:e] = block
                for fut in futures:
                    release(fut)
                release(tex_f)
                return out

            coeffs = assemble(t0, inside, bounce)
        # the cluster forgets what the bake still holds, also after an error or Ctrl-C
        finally:
            for fut in list(pending.values()):
                fut.release()
    info = {
        "scheduler": address,
        "workers": len(workers),
        "task_slots": slots,
        "chunk_size": chunk,
        "tasks": len(ranges) * (1 + rounds),
        "bytes_scattered_per_worker": scattered,
    }
    return coeffs, inside, moved, rays, info
