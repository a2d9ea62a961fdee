"""Kernel families: how one spec becomes generated files. A spec file's stem selects its family
(specs/<stem>.cga -> FAMILIES[stem]); specs without one use the plain family."""

from __future__ import annotations

from . import plain
from .probe_irradiance import build as build_probe_irradiance
from .probe_relight import build as build_probe_relight
from .rotation import exact, paper
from .sh_eval import family as sh_eval
from .texel_transfer import build as build_texel_transfer

FAMILIES = {
    "probe_irradiance": build_probe_irradiance,
    "probe_relight": build_probe_relight,
    "sh_eval": sh_eval.build,
    "sh_rotate": exact.build,
    "sh_rotate_paper": paper.build,
    "texel_transfer": build_texel_transfer,
}


def family_for(stem: str):
    return FAMILIES.get(stem, plain.build)
