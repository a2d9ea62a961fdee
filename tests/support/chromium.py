"""Debian's chromium for the browser tests, headless through playwright: where it is, the flags
that give WebGL2 and WebGPU on SwiftShader, and the skip marker when either is missing."""

import shutil

import pytest

try:
    from playwright.sync_api import sync_playwright
except ImportError:  # the tests that need it skip (and fail under CGAPRT_NO_SKIP=1)
    sync_playwright = None

CHROMIUM = shutil.which("chromium")
# WebGL2 (with float render targets) on SwiftShader through ANGLE; no network, no first-run UI.
FLAGS = [
    "--no-sandbox",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]
# WebGPU on SwiftShader too. A compute dispatch needs only --enable-unsafe-webgpu; a WebGPU canvas
# also needs Vulkan on SwiftShader, or its first getCurrentTexture() loses the device.
WEBGPU_FLAGS = FLAGS + [
    "--enable-unsafe-webgpu",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
]


requires_browser = pytest.mark.skipif(
    CHROMIUM is None or sync_playwright is None,
    reason="needs Debian's chromium and the playwright package (scripts/install-debian.sh)",
)
