from pathlib import Path

from nes_repro.claims import paper


def test_paper_found_through_the_environment(tmp_path, monkeypatch):
    tex = tmp_path / "p.tex"
    tex.write_text("\\section{x}\n")
    monkeypatch.setenv(paper.ENV_VAR, str(tex))
    assert paper.find_paper(tmp_path / "repo") == (tex, "")
    monkeypatch.setenv(paper.ENV_VAR, str(tmp_path / "missing.tex"))
    path, why = paper.find_paper(tmp_path / "repo")
    assert path is None and paper.ENV_VAR in why and "missing.tex" in why


def test_paper_found_next_to_the_repository(tmp_path, monkeypatch):
    monkeypatch.delenv(paper.ENV_VAR, raising=False)
    repo = tmp_path / "repo"
    repo.mkdir()
    path, why = paper.find_paper(repo)
    assert path is None and "../shared/paper/" in why and paper.ENV_VAR in why
    tex = repo / paper.RELATIVE_PATH
    tex.parent.mkdir(parents=True)
    tex.write_text("\\section{x}\n")
    path, why = paper.find_paper(repo)
    assert path == Path(tex).resolve() and why == ""
