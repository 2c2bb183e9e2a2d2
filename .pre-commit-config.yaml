# pre-commit install   (then every commit runs these; `pre-commit run --all-files` by hand)
# The same ruff version as the test extra of pyproject.toml, so a hook and CI agree.
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.5
    hooks:
      - id: ruff
        args: [--fix]
      - id: ruff-format
  - repo: https://github.com/snakemake/snakefmt
    rev: v0.11.2
    hooks:
      - id: snakefmt
        files: ^(Snakefile|workflow/rules/.*\.smk)$
