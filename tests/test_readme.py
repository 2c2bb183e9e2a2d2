"""Every ``python`` code block of README.md and docs/*.md runs; the facade exports what it promises.

Shell blocks (``bash``, ``console``, untagged) are not run.  Each python block runs on its
own, in a fresh namespace, from the repository root (so relative paths such as
``config/systems/chain3.yaml`` resolve as they do for a reader in a clone).
"""

import re
from pathlib import Path

import pytest

import nes_repro

ROOT = Path(__file__).resolve().parents[1]
README = ROOT / "README.md"
PYTHON_BLOCK = re.compile(r"^```python\n(.*?)^```", re.S | re.M)


def _python_blocks() -> list:
    out = []
    for path in [README, *sorted((ROOT / "docs").glob("*.md"))]:
        rel = path.relative_to(ROOT).as_posix()
        for i, m in enumerate(PYTHON_BLOCK.finditer(path.read_text())):
            out.append(pytest.param(rel, m.group(1), id=f"{rel}[{i}]"))
    return out


BLOCKS = _python_blocks()


def test_the_blocks_are_found():
    # the README's library snippet at least: a collector that finds nothing would pass vacuously
    assert any(p.values[0] == "README.md" for p in BLOCKS)
    assert PYTHON_BLOCK.findall("text\n```python\nx = 1\n```\n```bash\nls\n```\n") == ["x = 1\n"]


@pytest.mark.parametrize(("source", "code"), BLOCKS)
def test_doc_python_block_runs(source, code, monkeypatch):
    monkeypatch.chdir(ROOT)
    exec(compile(code, source, "exec"), {"__name__": "__doc_snippet__"})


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
