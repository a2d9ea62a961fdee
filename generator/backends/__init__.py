"""Backends turn IR into template context (strings); registered by name as Gaalop's plugins are."""

from . import cpp, glsl, hlsl, wgsl

BACKENDS = {"cpp": cpp, "glsl": glsl, "wgsl": wgsl, "hlsl": hlsl}
