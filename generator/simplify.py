"""Stage 3: prune zero blades and simplify each output coefficient.

Plain sympy simplification does not reduce the band-1 CGA-SH distance to the coordinate
(docs/generator.md, "Simplification": it stops at |y + |y|| / (2|s|)). Two features do:
  * side relations: every `unit vector` input satisfies x^2 + y^2 + z^2 = 1; numerators and
    denominators are reduced modulo it (kept only where that lowers the operation count);
  * sign case split: for a symbol u under Abs/Max, the expression is simplified once with u > 0
    and once with u < 0; when both branches are the same expression, that expression is exact
    for every u (u = 0 by continuity), so it replaces the original. No branch is emitted.
"""

from __future__ import annotations

import sympy as sp

from .multivector import Multivector


def _reduce_poly(expr, relations, gens):
    if not relations or not expr.free_symbols & set(gens):
        return expr
    try:
        _, remainder = sp.reduced(sp.expand(expr), relations, *gens, order="grevlex")
    except sp.PolynomialError:
        return expr
    return remainder if sp.count_ops(remainder) <= sp.count_ops(expr) else expr


def apply_side_relations(expr, unit_groups):
    """Reduce every rational sub-expression modulo |v|^2 = 1 for each unit vector v."""
    relations = [sum(c * c for c in g) - 1 for g in unit_groups]
    gens = [c for g in unit_groups for c in g]
    if not relations:
        return expr

    def walk(e):
        if e.is_Atom:
            return e
        e = e.func(*[walk(a) for a in e.args])
        if e.is_Add or e.is_Mul or e.is_Pow:
            num, den = sp.fraction(sp.together(e))
            if num.is_polynomial(*gens) and den.is_polynomial(*gens):
                num, den = _reduce_poly(num, relations, gens), _reduce_poly(den, relations, gens)
                return sp.cancel(num / den) if den != 1 else num
        return e

    return walk(expr)


def _abs_symbols(expr):
    out = set()
    for node in sp.preorder_traversal(expr):
        if isinstance(node, (sp.Abs, sp.Max, sp.Min)):
            out |= {s for s in node.free_symbols if s.is_real}
    return sorted(out, key=lambda s: s.name)


def sign_case_split(expr, unit_groups):
    """Replace expr by its u > 0 branch when the u > 0 and u < 0 branches agree (see module doc)."""
    for u in _abs_symbols(expr):
        t = sp.Symbol(u.name + "_pos", positive=True)
        pos = _clean(apply_side_relations(expr.subs(u, t), _subs_groups(unit_groups, u, t)))
        neg = _clean(apply_side_relations(expr.subs(u, -t), _subs_groups(unit_groups, u, -t)))
        pos_u, neg_u = pos.subs(t, u), neg.subs(t, -u)
        if sp.simplify(pos_u - neg_u) == 0:
            expr = pos_u
    return expr


def _subs_groups(groups, u, v):
    return [[v if c == u else c for c in g] for g in groups]


def _clean(e):
    return sp.simplify(sp.powsimp(sp.radsimp(e)))


# Above this many expression nodes a coefficient is emitted as expanded, unsimplified (still exact;
# CSE still shares its subexpressions): sympy.simplify, the sign case split and the side-relation
# reduction grow much faster than the expression (200 abs() terms: minutes); the committed specs'
# coefficients have about 120 nodes.
SIMPLIFY_MAX_NODES = 500


def simplify_coefficient(expr, unit_groups, light: bool = False):
    """Stage 3 on one coefficient. light=True skips sympy.simplify (large polynomial kernels)."""
    if _nodes(expr) > SIMPLIFY_MAX_NODES:
        return expr
    expr = sp.expand(expr) if light else expr
    if light:
        return apply_side_relations(expr, unit_groups) if unit_groups else expr
    expr = apply_side_relations(expr, unit_groups)
    expr = sign_case_split(expr, unit_groups)
    expr = _clean(expr)
    return apply_side_relations(expr, unit_groups)


def _nodes(expr, cap: int = SIMPLIFY_MAX_NODES + 1) -> int:
    n = 0
    for n, _ in enumerate(sp.preorder_traversal(expr), start=1):
        if n >= cap:
            break
    return n


def simplify_outputs(outputs: dict, unit_groups, light: bool = False) -> dict:
    """Stage 3: {name: Multivector} -> {name: Multivector} with zero blades pruned."""
    return {
        name: Multivector(
            {b: simplify_coefficient(c, unit_groups, light) for b, c in mv.terms.items()}
        )
        for name, mv in outputs.items()
    }
