"""The Dask cluster the cluster tests bake on: two worker processes of one thread each, no
dashboard (distributed.LocalCluster)."""

from contextlib import contextmanager


@contextmanager
def two_worker_client():
    import distributed  # the tests importorskip it first

    with (
        distributed.LocalCluster(
            n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
        ) as lc,
        distributed.Client(lc) as c,
    ):
        yield c
