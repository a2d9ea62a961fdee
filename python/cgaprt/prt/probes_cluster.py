"""The probe bake (cgaprt.prt.probes) on a Dask ``distributed`` cluster, bit-identical to the local
probe bake whatever the chunking, the worker count or task retries.

Why it is identical: a probe's M, back-face fraction, nearest back-face hit, virtual offset and
depth moments depend only on its own rays (one sample set, from the seed) and the surface transfer;
the projection of its rays is summed elementwise in sample order, not by BLAS (ProbeTracer
._project), so no result depends on how many probes share a call or on a worker's BLAS threads.
Each task runs the local bake's own code (probes.first_pass, probes.second_pass) on a probe range;
the client keeps the offsets and dilates with the local bake's code. The surface transfer is baked
on the same cluster (cgaprt.bake with the client; cgaprt.prt.cluster), itself bit-identical.

How the work is split:
- the prepared mesh, the surface transfer and the options are scattered to every worker once; each
  worker process builds its Embree scene and sample set on its first task;
- round 1: one task per range of ``chunk_size`` probes at their grid positions (automatic: about
  four tasks per task slot, 16 to 4,096 probes): M, validity, the nearest back-face hit, and the
  depth moments of the valid probes;
- round 2, when some probe is invalid: the invalid probes in ranges of ``chunk_size``: the virtual
  offset, the re-bake there, and the depth moments where each is finally baked.
"""

from __future__ import annotations

import math
import time
import uuid
from contextlib import contextmanager

import numpy as np

from .cluster import WorkerScene, _import_distributed, connect

__all__ = ["ProbeRunner", "open_client", "auto_chunk_size"]
_MIN_CHUNK, _MAX_CHUNK, _TASKS_PER_SLOT = 16, 4096, 4


def _is_local(scheduler) -> bool:
    return isinstance(scheduler, str) and scheduler.startswith("local")


def _slots(client) -> tuple[int, int]:
    workers = client.scheduler_info(n_workers=-1)["workers"]
    return len(workers), sum(int(w["nthreads"]) for w in workers.values())


@contextmanager
def open_client(scheduler, threads: int):
    """(client, threads) for ``scheduler`` (cgaprt.prt.cluster.connect; the arguments already
    checked): threads 0 on a LocalCluster started here becomes this machine's cores over its task
    slots, as for cgaprt.bake, so the surface bake and the probe tasks share the cores alike."""
    with connect(scheduler) as client:
        if threads == 0 and _is_local(scheduler):
            from dask.system import CPU_COUNT

            threads = max(1, CPU_COUNT // max(1, _slots(client)[1]))
        yield client, threads


def auto_chunk_size(probe_count: int, task_slots: int) -> int:
    """About _TASKS_PER_SLOT tasks per task slot, from _MIN_CHUNK to _MAX_CHUNK probes a task."""
    chunk = math.ceil(probe_count / max(1, _TASKS_PER_SLOT * task_slots))
    return int(min(max(chunk, _MIN_CHUNK), _MAX_CHUNK))


class _ProbeScene(WorkerScene):
    """The probe bake's: the local bake's code ``work`` = (probes.ProbeTracer, probes.first_pass,
    probes.second_pass; passed in: this module does not import probes, which imports it), the
    tracer's arguments and the pass options; builds the tracer (Embree scene, sample set)."""

    def __init__(self, work, tracer_args: dict, threads: int, opts):
        self.work, self.tracer_args, self.opts = work, tracer_args, opts
        super().__init__(threads)

    def build(self, threads: int):
        return self.work[0](**self.tracer_args, threads=threads)

    def nbytes(self) -> int:
        """Bytes of the arrays every worker receives (pickling adds a little)."""
        p = self.tracer_args["prepared"]
        size = sum(np.asarray(x).nbytes for x in (p.positions, p.normals, p.offset_normals))
        size += int(p.triangle_count) * (3 + 1) * 4  # triangles and face ids, uint32
        return size + self.tracer_args["transfer"].nbytes


def _first_task(scene: _ProbeScene, positions):
    t0 = time.perf_counter()
    tracer = scene.built()
    return scene.work[1](tracer, positions, scene.opts), time.perf_counter() - t0


def _second_task(scene: _ProbeScene, positions, near_t, near_d):
    t0 = time.perf_counter()
    tracer = scene.built()
    return scene.work[2](tracer, positions, near_t, near_d, scene.opts), time.perf_counter() - t0


class ProbeRunner:
    """The two passes of cgaprt.prt.probes.bake_probes as rounds of Dask tasks over probe ranges,
    returning what probes.first_pass / second_pass return for all the probes at once. A context
    manager: on exit the cluster forgets the scene and any task still held (also after an error
    or Ctrl-C)."""

    def __init__(self, client, tracer_args: dict, threads: int, opts, chunk_size, scheduler, work):
        self.client = client
        self.address = "local" if _is_local(scheduler) else str(client.scheduler.address)
        self.workers, self.slots = _slots(client)
        self.chunk_size = None if chunk_size is None else int(chunk_size)
        self.chunks: list[int] = []
        self.tasks = 0
        self.task_seconds = 0.0  # the tasks' own time on the workers, the tracer's build included
        self.bake_id = uuid.uuid4().hex[:12]
        self.pending: dict = {}  # key -> future the bake holds on the cluster
        scene = _ProbeScene(work, tracer_args, threads, opts)
        self.scattered = scene.nbytes()
        self.scene = self._hold(client.scatter(scene, broadcast=True, hash=False))

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        for fut in list(self.pending.values()):
            fut.release()
        self.pending.clear()

    def _hold(self, future):
        self.pending[future.key] = future
        return future

    def _round(self, name: str, fn, *arrays):
        """fn's results over ranges of the arrays' rows, joined in range order (the last item, the
        ray count, summed)."""
        count = len(arrays[0])
        chunk = self.chunk_size or auto_chunk_size(count, self.slots)
        self.chunks.append(chunk)
        starts = range(0, count, chunk)
        futures = {
            self._hold(
                self.client.submit(
                    fn,
                    self.scene,
                    *(a[b : b + chunk] for a in arrays),
                    key=f"cgaprt-probes-{name}-{self.bake_id}-{b}",
                )
            ): i
            for i, b in enumerate(starts)
        }
        self.tasks += len(futures)
        parts: list = [None] * len(futures)
        distributed = _import_distributed()
        for fut, (result, seconds) in distributed.as_completed(futures, with_results=True):
            parts[futures[fut]] = result
            self.task_seconds += seconds
            self.pending.pop(fut.key).release()
        *items, rays = zip(*parts)
        return (*(np.concatenate(x) for x in items), sum(rays))

    def first_pass(self, positions):
        return self._round("first", _first_task, positions)

    def second_pass(self, positions, near_t, near_d):
        return self._round("second", _second_task, positions, near_t, near_d)

    def info(self, surface) -> dict:
        """Where the probes were baked: scheduler, workers, task slots, probes per task (per
        round), probe tasks, their seconds on the workers, bytes scattered per worker, and the
        surface bake's own cluster info (None when a surface transfer was given)."""
        return {
            "scheduler": self.address,
            "workers": self.workers,
            "task_slots": self.slots,
            "chunk_size": self.chunks,
            "tasks": self.tasks,
            "task_seconds": self.task_seconds,
            "bytes_scattered_per_worker": self.scattered,
            "surface": surface,
        }
