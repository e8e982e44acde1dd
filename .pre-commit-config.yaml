# pre-commit install  (then ruff runs on every commit, the version the tests pin)
repos:
  - repo: https://github.com/astral-sh/ruff-pre-commit
    rev: v0.17.7
    hooks:
      - id: ruff
