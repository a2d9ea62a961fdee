"""matplotlib for `cgaprt visualize` and `cgaprt reproduce`: the optional 'plots' extra."""

from __future__ import annotations

MISSING = (
    "matplotlib is not installed; `cgaprt visualize` and "
    "`cgaprt reproduce` need it: pip install 'cgaprt[plots]'"
)


def pyplot():
    """matplotlib.pyplot on the Agg backend (files only, no display); ImportError naming the
    extra."""
    try:
        import matplotlib
    except ImportError:
        raise ImportError(MISSING) from None
    matplotlib.use("Agg", force=True)
    import matplotlib.pyplot as plt

    return plt
