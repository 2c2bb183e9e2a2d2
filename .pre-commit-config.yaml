# pre-commit install   (then every commit runs these; `pre-commit run --all-files` by hand)
# Local hooks run the versions pinned in the lock file (pip install -r requirements.lock), so a
# hook and CI agree and no hook environment is downloaded.
repos:
  - repo: local
    hooks:
      - id: ruff
        name: ruff (lint)
        entry: ruff check --fix
        language: system
        types_or: [python]
      - id: ruff-format
        name: ruff (format)
        entry: ruff format
        language: system
        types_or: [python]
      - id: snakefmt
        name: snakefmt (Snakefile and workflow/rules)
        entry: snakefmt
        language: system
        files: ^(Snakefile|workflow/rules/.*\.smk)$
