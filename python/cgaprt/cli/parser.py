"""build_parser: the `cgaprt` argument parser, every command in the order `cgaprt --help` lists them
(each command's options are defined beside its code, in the cmd_* modules)."""

from __future__ import annotations

import argparse

from .._meta import ISA_LEVEL, MAX_BANDS, __version__
from . import cmd_apps, cmd_bake, cmd_light, cmd_probes, cmd_scene
from .args import EPILOG
from .cmd_texels import add_bake_texels
from .errors import UsageErrorParser


def build_parser() -> argparse.ArgumentParser:
    top = UsageErrorParser(
        prog="cgaprt",
        description="Precomputed radiance transfer with spherical harmonics and CGA rotors.",
        epilog=EPILOG,
    )
    top.add_argument(
        "--version",
        action="version",
        version=f"cgaprt {__version__} (bands 1..{MAX_BANDS}, instruction set {ISA_LEVEL})",
    )
    sub = top.add_subparsers(dest="command", metavar="COMMAND", parser_class=UsageErrorParser)
    sub.required = True

    for add in (
        cmd_light.add_project,
        cmd_bake.add_bake,
        cmd_bake.add_bake_many,
        cmd_probes.add_bake_probes,
        add_bake_texels,
        cmd_light.add_rotate,
        cmd_scene.add_render,
        cmd_scene.add_export,
        cmd_light.add_convert,
        cmd_scene.add_view,
        cmd_apps.add_visualize,
        cmd_apps.add_demo,
        cmd_apps.add_reproduce,
    ):
        add(sub)
    return top
