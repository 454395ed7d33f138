# The checks of `make lint` and `make typecheck` and the editor's `npm run lint` / `npm run typecheck`, before each
# commit: `pre-commit install` once (pre-commit is not in the lock files: `pipx install pre-commit`, or pip).
# Local hooks: they run the tools that `make setup` puts in .venv and `npm ci` in frontend/node_modules, at the
# versions of the lock files, so the hooks and `make quick` / `make test` always agree and nothing is downloaded.
# The unit tests stay in `make quick`.
repos:
  - repo: local
    hooks:
      - id: ruff-check
        name: ruff check
        entry: .venv/bin/ruff check --force-exclude
        language: system
        types_or: [python, pyi]
        files: ^(backend|tests|benchmarks|tools)/
      - id: ruff-format
        name: ruff format
        entry: .venv/bin/ruff format --force-exclude
        language: system
        types_or: [python, pyi]
        files: ^(backend|tests|benchmarks|tools)/
      - id: mypy
        name: mypy (strict; the package and the tests)
        entry: .venv/bin/mypy
        language: system
        types_or: [python, pyi]
        files: ^(backend|tests)/
        pass_filenames: false # the files of pyproject.toml's [tool.mypy], as `make typecheck`
      - id: eslint
        name: eslint (editor)
        # the paths pre-commit passes are the repository's; eslint runs in frontend/ (its config and plugins)
        entry: bash -c 'cd frontend && exec node_modules/.bin/eslint --max-warnings 0 --no-warn-ignored "${@#frontend/}"' --
        language: system
        files: ^frontend/.*\.(ts|tsx|js|mjs)$
      - id: tsc
        name: tsc (editor)
        entry: bash -c 'cd frontend && exec node_modules/.bin/tsc --noEmit -p tsconfig.json'
        language: system
        files: ^(frontend/|shared-schema/)
        pass_filenames: false
