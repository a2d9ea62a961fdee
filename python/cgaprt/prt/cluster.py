"""The PRT bake on a Dask ``distributed`` cluster (``cgaprt.bake(..., scheduler=...)``),
bit-identical
to the local bake for the same arguments whatever the chunking, the worker count or task retries.

Why it is identical: every vertex's row depends only on its own rays (one sample set for all
vertices, from the seed) and, for a bounce, on the previous pass's transfer of all vertices. Each
task runs the very C++ code of the local bake (cgaprt/prt/prt.hpp BakeContext) on one vertex range;
the client stitches the rows and sums the passes in float32 in the same order (T0, then + T1, ...).

How the work is split:
- the prepared mesh (positions, normals, kept triangles), the per-vertex albedo and the options are
  scattered to every worker once (broadcast); each worker process builds the Embree scene and the
  sample set once, on its first task, and keeps them with the scattered object;
- pass 0 (direct transfer) is one task per vertex range (``chunk_size`` vertices; automatic: about
  four tasks per worker thread, 256 to 65,536 vertices);
- each interreflection bounce is one round: the client gathers the previous pass's rows, scatters
that
  (V, n^2) float32 array to every worker once, and submits the round's ranges.

Tasks are pure (keyed by the bake and the range), so when a worker dies the scheduler re-runs its
tasks elsewhere and the rows come out the same.
"""

from __future__ import annotations

import ipaddress
import math
import os
import re
import sys
import threading
import time
import uuid
from contextlib import contextmanager
from typing import Any, Callable, Iterator

import numpy as np
from tqdm import tqdm

from .. import _core

__all__ = ["connect", "bake_on_cluster", "connect_timeout", "check_scheduler", "max_local_workers"]
_MIN_CHUNK, _MAX_CHUNK, _TASKS_PER_SLOT = 256, 65536, 4
SCHEMES = ("tcp", "tls")  # what a running 'dask scheduler' listens on (Dask's tcp/tls comms)
WORKERS_PER_CORE = 4  # local:N may start up to this many worker processes per core
_LOCAL = re.compile(r"local(?::(\d+))?")
_ADDRESS = re.compile(r"([A-Za-z][A-Za-z0-9+.\-]*)://(.*)")
_HOSTNAME = re.compile(
    r"(?=.{1,253}$)[A-Za-z0-9](?:[A-Za-z0-9\-]{0,61}[A-Za-z0-9])?"
    r"(?:\.[A-Za-z0-9](?:[A-Za-z0-9\-]{0,61}[A-Za-z0-9])?)*\.?"
)


def _cores() -> int:
    try:
        return max(1, len(os.sched_getaffinity(0)))
    except (AttributeError, OSError):
        return max(1, os.cpu_count() or 1)


def max_local_workers() -> int:
    """The most worker processes ``local:N`` may start here: WORKERS_PER_CORE per core."""
    return WORKERS_PER_CORE * _cores()


def check_scheduler(scheduler: str, name: str = "scheduler") -> str:
    """``scheduler`` (a string) checked before Dask sees it: ``local``, ``local:N`` with N from 1 to
    max_local_workers(), or ``SCHEME://HOST:PORT`` with SCHEME tcp or tls, HOST a host name, an IPv4
    address or a bracketed IPv6 address, PORT 1 to 65535. Returns it; ValueError naming ``name``
    (the CLI passes "--scheduler") otherwise."""
    if not isinstance(scheduler, str):
        raise ValueError(f"{name}: expected a string, got {type(scheduler).__name__}")
    shown = scheduler if len(scheduler) <= 80 else scheduler[:77] + "..."
    local = _LOCAL.fullmatch(scheduler)
    if local:
        limit = max_local_workers()
        digits = local.group(1)
        if digits is not None and (len(digits) > 9 or not 1 <= int(digits) <= limit):
            count = digits if len(digits) <= 12 else digits[:9] + "..."
            raise ValueError(
                f"{name}: {shown!r} asks for {count} workers; local:N takes N from 1 to {limit} "
                f"({WORKERS_PER_CORE} per core, {_cores()} core(s) here)"
            )
        return scheduler
    m = _ADDRESS.fullmatch(scheduler)
    if not m:
        raise ValueError(
            f"{name}: {shown!r} is not 'local', 'local:N' or an address like tcp://HOST:PORT"
        )
    scheme, rest = m.group(1).lower(), m.group(2)
    if scheme not in SCHEMES:
        raise ValueError(
            f"{name}: {shown!r}: scheme {m.group(1)[:20]!r} is not supported (use "
            f"{' or '.join(s + '://HOST:PORT' for s in SCHEMES)})"
        )
    host, sep, port = rest.rpartition(":")
    if not sep or not host:
        raise ValueError(f"{name}: {shown!r}: expected {scheme}://HOST:PORT (the port is required)")
    if host.startswith("[") and host.endswith("]"):
        try:
            ipaddress.IPv6Address(host[1:-1])
        except ValueError:
            raise ValueError(f"{name}: {shown!r}: {host[:60]!r} is not an IPv6 address") from None
    elif not _HOSTNAME.fullmatch(host):
        raise ValueError(f"{name}: {shown!r}: host {host[:60]!r} is not a host name or IP address")
    if not (port.isascii() and port.isdigit() and len(port) <= 5 and 1 <= int(port) <= 65535):
        raise ValueError(f"{name}: {shown!r}: port {port[:20]!r} must be a number from 1 to 65535")
    return scheduler


def check_cluster_arguments(scheduler, chunk_size) -> None:
    """ValueError naming ``scheduler`` or ``chunk_size`` unless scheduler is a string
    check_scheduler accepts or a distributed.Client, and chunk_size None or a positive integer."""
    if isinstance(scheduler, str):
        check_scheduler(scheduler)
    elif not isinstance(scheduler, _import_distributed().Client):
        raise ValueError(
            "scheduler: expected None, 'local', 'local:N', 'tcp://HOST:PORT' or a "
            f"distributed.Client, got {type(scheduler).__name__}"
        )
    if chunk_size is not None and (int(chunk_size) != chunk_size or chunk_size < 1):
        raise ValueError(
            f"chunk_size: must be a positive integer or None (automatic), got {chunk_size!r}"
        )


def _import_distributed():
    try:
        import distributed
    except ImportError:
        raise ImportError(
            "scheduler: baking on a cluster needs the 'distributed' package "
            "(pip install 'cgaprt[cluster]')"
        ) from None
    return distributed


def connect_timeout() -> float:
    """Seconds to reach a scheduler before giving up: Dask's config key ``cgaprt.connect-timeout``
    (environment: DASK_CGAPRT__CONNECT_TIMEOUT=5s), default 10 s."""
    import dask
    from dask.utils import parse_timedelta

    return float(parse_timedelta(dask.config.get("cgaprt.connect-timeout", 10)))


@contextmanager
def connect(scheduler) -> Iterator[Any]:
    """Yield a ``distributed.Client`` for ``scheduler``:

    - ``"local"`` or ``"local:N"``: a LocalCluster of N worker processes with one task slot each
      (default N: the number of cores), started here and shut down on exit;
    - an address with a scheme (``"tcp://HOST:PORT"``, ``"tls://..."``): a running scheduler
      (``dask scheduler``), reached within connect_timeout() seconds or OSError;
    - a ``distributed.Client``: used as it is (not closed).
    """
    distributed = _import_distributed()
    if isinstance(scheduler, distributed.Client):
        yield scheduler
        return
    if not isinstance(scheduler, str):
        raise ValueError(
            "scheduler: expected None, 'local', 'local:N', 'tcp://HOST:PORT' or a "
            "distributed.Client, "
            f"got {type(scheduler).__name__}"
        )
    check_scheduler(scheduler)
    local = _LOCAL.fullmatch(scheduler)
    if local:
        from dask.system import CPU_COUNT

        n = int(local.group(1)) if local.group(1) else CPU_COUNT
        with (
            distributed.LocalCluster(
                n_workers=n, threads_per_worker=1, processes=True, dashboard_address=None
            ) as lc,
            distributed.Client(lc) as client,
        ):
            yield client
        return
    timeout = connect_timeout()
    try:
        client = distributed.Client(scheduler, timeout=timeout)
    except (OSError, TimeoutError) as exc:
        raise OSError(
            f"scheduler {scheduler!r}: cannot connect ({' '.join(str(exc).split())}); is 'dask "
            "scheduler' "
            f"running there? (wait longer: DASK_CGAPRT__CONNECT_TIMEOUT={2 * timeout:g}s)"
        ) from None
    with client:
        yield client


class WorkerScene:
    """What a bake scatters to every worker once: the arguments of something expensive to build
    (an Embree scene, a sample set), which is built on first use in each worker process by the
    subclass's build(threads), lives as long as the scattered object and is never pickled.
    threads 0: the worker's cores shared among its task slots."""

    def __init__(self, threads: int):
        self.threads = threads
        self._init_cache()

    def _init_cache(self):
        self._lock = threading.Lock()
        self._built = None

    def __getstate__(self):
        return {k: v for k, v in self.__dict__.items() if k not in ("_lock", "_built")}

    def __setstate__(self, state):
        self.__dict__.update(state)
        self._init_cache()

    def build(self, threads: int):
        raise NotImplementedError

    def built(self):
        with self._lock:
            if self._built is None:
                threads = self.threads
                if threads == 0:
                    from dask.system import CPU_COUNT
                    from distributed import get_worker

                    threads = max(1, CPU_COUNT // max(1, get_worker().state.nthreads))
                self._built = self.build(threads)
            return self._built


class _Scene(WorkerScene):
    """The vertex bake's: the prepared mesh, the albedo and the bake options; builds the
    BakeContext."""

    def __init__(self, mesh, albedo, options: dict):
        self.mesh, self.albedo, self.options = mesh, albedo, options
        super().__init__(options["threads"])

    def build(self, threads: int):
        opts = dict(self.options, threads=threads)
        return _core.BakeContext(self.mesh, albedo=self.albedo, **opts)


def _task_info(ctx, rays: int, seconds: float) -> dict:
    return {
        "rays": int(rays),
        "seconds": seconds,
        "ray_offset": float(ctx.ray_offset),
        "scene_build_seconds": float(ctx.scene_build_seconds),
        "threads": int(ctx.threads),
    }


def _direct_task(scene: _Scene, begin: int, end: int):
    ctx = scene.built()
    t0 = time.perf_counter()
    rows, rays = ctx.direct(begin, end)
    return rows, _task_info(ctx, rays, time.perf_counter() - t0)


def _bounce_task(scene: _Scene, previous: np.ndarray, begin: int, end: int):
    ctx = scene.built()
    t0 = time.perf_counter()
    rows, rays = ctx.bounce(begin, end, previous)
    return rows, _task_info(ctx, rays, time.perf_counter() - t0)


def auto_chunk_size(vertex_count: int, task_slots: int) -> int:
    """About _TASKS_PER_SLOT tasks per worker thread (load balance when workers differ in speed),
    but no task below _MIN_CHUNK vertices (per-task overhead) or above _MAX_CHUNK (progress,
    memory)."""
    chunk = math.ceil(vertex_count / max(1, _TASKS_PER_SLOT * task_slots))
    return int(min(max(chunk, _MIN_CHUNK), _MAX_CHUNK))


class _ClusterProgress:
    """(done, total) vertex passes and rays/s for the whole cluster: a tqdm bar (progress=True;
    quiet
    when stderr is not a terminal) or the caller's callable (False return cancels)."""

    def __init__(self, progress, total: int, mode: str):
        self.total, self.done, self.rays, self.t0 = total, 0, 0, time.perf_counter()
        self.callback = progress if callable(progress) else None
        self.bar = None
        if progress is True:
            self.bar = tqdm(
                total=total,
                desc=f"cgaprt bake ({mode}, cluster)",
                unit="vtx",
                unit_scale=True,
                leave=False,
                disable=not sys.stderr.isatty(),
            )

    def add(self, vertices: int, rays: int) -> None:
        self.done += vertices
        self.rays += rays
        if self.bar is not None:
            self.bar.update(vertices)
            self.bar.set_postfix_str(
                f"{self.rays / max(1e-9, time.perf_counter() - self.t0) / 1e6:.2f} Mrays/s",
                refresh=False,
            )
        if self.callback is not None:
            keep_going = self.callback(self.done, self.total)
            if keep_going is not None and not keep_going:
                raise _core.BakeCancelled("PRT bake cancelled")

    def close(self) -> None:
        if self.bar is not None:
            self.bar.close()


def bake_on_cluster(
    prepared,
    *,
    bands: int,
    cs_phase: bool,
    mode: str,
    samples: int,
    seed: int,
    bounces: int,
    albedo,
    ray_offset: float,
    threads: int,
    ray_query: str,
    scheduler,
    chunk_size: int | None,
    progress,
) -> tuple[np.ndarray, dict]:
    """The transfer of ``prepared`` (a _core.PreparedMesh) baked on ``scheduler`` (see connect) and
    a
    stats dict with the keys of the local bake's plus ``cluster`` (scheduler, workers, task slots,
    chunk size, tasks, bytes scattered). Arguments as cgaprt.bake (already checked there); threads:
    C++ threads per task (0: a worker's cores divided by its task slots)."""
    if chunk_size is not None and (int(chunk_size) != chunk_size or chunk_size < 1):
        raise ValueError(
            f"chunk_size: must be a positive integer or None (automatic), got {chunk_size!r}"
        )
    t_start = time.perf_counter()
    nv = int(prepared.vertex_count)
    passes = 1 + (bounces if mode == "interreflected" else 0)
    local = isinstance(scheduler, str) and re.fullmatch(r"local(:\d+)?", scheduler) is not None
    with connect(scheduler) as client:
        address = "local" if local else str(client.scheduler.address)
        workers = client.scheduler_info(n_workers=-1)["workers"]
        slots = sum(int(w["nthreads"]) for w in workers.values())
        if (
            threads == 0 and local
        ):  # a LocalCluster started here: this machine's cores over all its slots
            from dask.system import CPU_COUNT

            threads = max(1, CPU_COUNT // max(1, slots))
        chunk = int(chunk_size) if chunk_size is not None else auto_chunk_size(nv, slots)
        ranges = [(b, min(nv, b + chunk)) for b in range(0, nv, chunk)]
        options = dict(
            bands=bands,
            cs_phase=cs_phase,
            mode=mode,
            samples=samples,
            seed=seed,
            bounces=bounces,
            ray_offset=ray_offset,
            threads=threads,
            ray_query=ray_query,
        )
        bake_id = uuid.uuid4().hex[:12]
        bar = _ClusterProgress(progress, nv * passes, mode)
        infos: list[dict] = []
        pending: dict = {}  # key -> future the bake holds on the cluster
        try:
            scene = client.scatter(_Scene(prepared, albedo, options), broadcast=True, hash=False)
            pending[scene.key] = scene

            def run_round(name: str, fn: Callable, *args) -> np.ndarray:
                futures = {
                    client.submit(fn, scene, *args, b, e, key=f"cgaprt-{name}-{bake_id}-{b}"): (
                        b,
                        e,
                    )
                    for b, e in ranges
                }
                pending.update((f.key, f) for f in futures)
                rows = np.empty((nv, bands * bands), np.float32)
                distributed = _import_distributed()
                for fut, (block, info) in distributed.as_completed(futures, with_results=True):
                    b, e = futures[fut]
                    rows[b:e] = block
                    infos.append(info)
                    bar.add(e - b, info["rays"])
                for fut in futures:
                    pending.pop(fut.key).release()
                return rows

            out = run_round("direct", _direct_task)
            occlusion_rays = sum(i["rays"] for i in infos)
            prev = out.copy() if passes > 1 else None
            scattered_bytes = _nbytes(prepared, albedo)
            for b in range(1, passes):
                prev_future = client.scatter(prev, broadcast=True, hash=False)
                pending[prev_future.key] = prev_future
                cur = run_round(f"bounce{b}", _bounce_task, prev_future)
                pending.pop(prev_future.key).release()
                scattered_bytes += prev.nbytes
                out += cur  # float32, pass order: exactly bake_transfer's sum
                prev = cur
        # the cluster forgets what the bake still holds: the scene, after an error or Ctrl-C the
        # rest
        finally:
            bar.close()
            for fut in pending.values():
                fut.release()
    stats = {
        "occlusion_rays": occlusion_rays,
        "intersection_rays": sum(i["rays"] for i in infos) - occlusion_rays,
        "seconds": time.perf_counter() - t_start,
        "scene_build_seconds": max(i["scene_build_seconds"] for i in infos) if infos else 0.0,
        "ray_offset": infos[0]["ray_offset"] if infos else float(ray_offset),
        "threads": max(i["threads"] for i in infos) if infos else threads,
        "passes": passes,
        "cluster": {
            "scheduler": address,
            "workers": len(workers),
            "task_slots": slots,
            "chunk_size": chunk,
            "tasks": len(ranges) * passes,
            "task_seconds": sum(i["seconds"] for i in infos),
            "bytes_scattered_per_worker": scattered_bytes,
        },
    }
    return out, stats


def _nbytes(prepared, albedo) -> int:
    """Bytes of the scene every worker receives (arrays only; pickling adds a few hundred bytes)."""
    size = sum(np.asarray(a).nbytes for a in (prepared.positions, prepared.normals))
    size += int(prepared.triangle_count) * (3 + 1) * 4  # triangles and face ids, uint32
    return size + (albedo.nbytes if isinstance(albedo, np.ndarray) else 0)
