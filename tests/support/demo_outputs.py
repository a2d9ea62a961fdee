"""What `cgaprt demo -o DIR` writes (tests/python/test_demo.py checks it; the README's quick start
names each: tests/project/test_docs.py)."""

DEMO_FILES = (
    "contact_sheet.png",
    "difference.png",
    "rotated_exact.png",
    "rotated_paper.png",
    "unrotated.png",
    "light.json",
    "light_rotated_exact.json",
    "light_rotated_paper.json",
    "report.md",
    "scene.glb",
    "transfer.npz",
)
