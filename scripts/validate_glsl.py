#!/usr/bin/env python3
"""Compile every generated GLSL snippet with glslangValidator inside a trivial fragment shader,
as GLSL 330 core, 450 and 300 es (the three targets the snippets promise). Exit 1 on any error."""

import subprocess
import sys
import tempfile
from pathlib import Path

HEADERS = {
    "330 core": "#version 330 core\n",
    "450": "#version 450\n",
    "300 es": "#version 300 es\nprecision highp float;\nprecision highp int;\n",
}
MAIN = "\nlayout(location = 0) out vec4 cgaprt_frag;\nvoid main() { cgaprt_frag = vec4(1.0); }\n"


def main() -> int:
    root = Path(__file__).resolve().parent.parent
    snippets = sorted((root / "generated" / "glsl").glob("*.glsl"))
    if not snippets:
        print("validate_glsl: no snippets under generated/glsl", file=sys.stderr)
        return 1
    failures = 0
    with tempfile.TemporaryDirectory() as tmp:
        for snippet in snippets:
            for version, header in HEADERS.items():
                # Concatenate the snippet twice: the include guards must make that harmless.
                text = header + snippet.read_text() + snippet.read_text() + MAIN
                shader = Path(tmp) / "test.frag"
                shader.write_text(text)
                r = subprocess.run(
                    ["glslangValidator", str(shader)], capture_output=True, text=True
                )
                ok = r.returncode == 0
                failures += not ok
                print(f"{'ok  ' if ok else 'FAIL'} {snippet.name} as GLSL {version}")
                if not ok:
                    print(r.stdout + r.stderr)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
