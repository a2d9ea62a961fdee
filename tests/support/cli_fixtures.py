"""Fixtures shared by the CLI, renderer and demo tests (imported by those test modules).

`api` is the cgaprt package itself: the command line is always tested on the real implementations
(no stand-ins), so a missing or broken call fails the tests that need it.
"""

from __future__ import annotations

import cgaprt
import pytest
from conftest import SHARED_DATA

DATA = str(SHARED_DATA)


@pytest.fixture
def api():
    return cgaprt


def gl_available() -> bool:
    from cgaprt.render import renderer as render

    try:
        render.gl_context()
    except render.GLUnavailableError:
        return False
    return True


requires_gl = pytest.mark.skipif(not gl_available(), reason="no OpenGL 4.5 context through EGL")
