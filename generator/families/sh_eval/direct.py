"""The order of the C++ scalar sh_eval's statements: coefficients in index order, each temporary
just before the first coefficient that needs it.

The order is what lets the scalar code run on W directions per vector with no stage
(detail::DirectBatch, templates/cpp_direct_rows.hpp.j2: double at SSE2 and AVX2, float at SSE2):
each group of W adjacent coefficients is transposed into W output rows as soon as it is known.
Computed all first, the n^2 vectors were live at once and spilled from 6 bands (a prototype).
Values do not depend on the order (each expression and its association is unchanged), so every
shape and level stays bit-identical (docs/portability.md).
"""

from __future__ import annotations

from ...ir import IRKernel

# The band counts whose batch runs direct where the level has it: 1 band is one constant per
# direction, which the staged batch stores whole.
DIRECT_BANDS = range(2, 65)


def statement_order(kernel: IRKernel) -> list:
    """[("temp", i) into kernel.temps or ("out", i) into kernel.outputs], in emission order."""
    position = {t: i for i, (t, _) in enumerate(kernel.temps)}
    done: set = set()
    order = []

    def emit_needs(expr):
        want, stack = set(), [expr]
        while stack:
            for s in stack.pop().free_symbols:
                if s in position and s not in done and s not in want:
                    want.add(s)
                    stack.append(kernel.temps[position[s]][1])
        for i in sorted(position[s] for s in want):  # the kernel's order is topological
            order.append(("temp", i))
            done.add(kernel.temps[i][0])

    for k, (_, e) in enumerate(kernel.outputs):
        emit_needs(e)
        order.append(("out", k))
    return order
