"""The README's "use it as a library" snippet runs, and the facade exports what it promises."""

import re
from pathlib import Path

import nes_repro

README = Path(__file__).resolve().parents[1] / "README.md"


def test_library_snippet_runs(capsys):
    text = README.read_text()
    section = text.split("## Use it as a library", 1)[1]
    code = re.search(r"```python\n(.*?)```", section, re.S).group(1)
    exec(compile(code, "README.md", "exec"), {})
    printed = float(capsys.readouterr().out.strip())
    assert 0.0 < printed < 10.0


def test_facade_exports_resolve():
    for name in nes_repro.__all__:
        assert getattr(nes_repro, name) is not None, name
    for name in (
        "reduce_system",
        "predict",
        "mitigation_limit",
        "design",
        "load_structure",
        "PrimaryStructure",
        "NES",
        "StructureSpec",
    ):
        assert name in nes_repro.__all__
