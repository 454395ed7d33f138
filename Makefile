# Gearspace: `make run` and `make test` set everything up themselves on a fresh machine.
PYTHON ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
FRONTEND := frontend
NODE_STAMP := $(FRONTEND)/node_modules/.installed
EDITOR := $(FRONTEND)/dist/index.html
EDITOR_SOURCES := $(shell find $(FRONTEND)/src $(FRONTEND)/public $(FRONTEND)/scripts -type f 2>/dev/null) \
	$(FRONTEND)/index.html $(FRONTEND)/vite.config.ts $(FRONTEND)/tsconfig.json shared-schema/topology.schema.json \
	shared-schema/openapi.json

.PHONY: run demo test quick lint typecheck unit e2e frontend-check editor chromium octave tex bench bench-editor load setup clean openapi generate

setup: $(STAMP)

# Re-install whenever a lock file or the package metadata changes.
$(STAMP): requirements.lock requirements-dev.lock backend/pyproject.toml
	@$(PYTHON) -c 'import sys; assert sys.version_info >= (3, 11), "Python 3.11+ is needed, found " + sys.version'
	test -x $(BIN)/python || $(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --disable-pip-version-check -r requirements-dev.lock
	$(BIN)/python -m pip install --quiet --disable-pip-version-check --no-deps --no-build-isolation -e backend
	touch $(STAMP)

$(NODE_STAMP): $(FRONTEND)/package.json $(FRONTEND)/package-lock.json
	cd $(FRONTEND) && npm ci --no-audit --no-fund
	touch $(NODE_STAMP)

# The editor, built into frontend/dist (served by the service at /).
editor: $(EDITOR)

$(EDITOR): $(NODE_STAMP) $(EDITOR_SOURCES)
	cd $(FRONTEND) && npm run build

# The service and the editor on http://127.0.0.1:8000; GEARSPACE_* variables configure it.
run: setup editor
	$(BIN)/gearspace serve

demo: setup
	$(BIN)/gearspace model shared-schema/examples/paper_fig3.json

lint: setup
	$(BIN)/ruff check backend tests benchmarks tools
	$(BIN)/ruff format --check backend tests benchmarks tools

typecheck: setup
	$(BIN)/mypy

# The service's OpenAPI spec, committed, and the editor's API types generated from it (tests fail
# when either is stale: tests/api/test_endpoints.py, npm run check:types).
openapi: setup $(NODE_STAMP)
	$(BIN)/gearspace openapi -o shared-schema/openapi.json
	cd $(FRONTEND) && npm run gen:api

# Everything generated from shared-schema/topology.schema.json: the engine's component table
# (backend/gearspace/core/component_table.py), the editor's types and component table
# (frontend/src/model/*.generated.ts) and the OpenAPI spec that embeds the schema. Tests fail when
# one is stale: tests/test_component_table.py, npm run check:types, tests/api/test_endpoints.py.
generate: setup $(NODE_STAMP)
	$(BIN)/python tools/gen_component_table.py
	cd $(FRONTEND) && npm run gen:types
	$(MAKE) openapi

frontend-check: $(NODE_STAMP)
	cd $(FRONTEND) && npm run check:types && npm run lint && npm run typecheck && npm test

# GNU Octave and its control package from Debian, for the MATLAB/Octave export's tests (tests/test_export.py runs
# the exported scripts in it; they fail, not skip, without it).
octave:
	@{ command -v octave-cli >/dev/null 2>&1 && octave-cli --no-gui --quiet --no-init-file --eval "pkg load control" >/dev/null 2>&1; } \
		|| { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y octave octave-control; }

# pdfLaTeX and the packages the LaTeX export uses, from Debian, for its tests (tests/test_export_latex.py compiles
# the exported documents; they fail, not skip, without it).
tex:
	@{ command -v pdflatex >/dev/null 2>&1 && kpsewhich amsmath.sty graphicx.sty longtable.sty geometry.sty lmodern.sty >/dev/null 2>&1; } \
		|| { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y texlive-latex-base texlive-latex-recommended lmodern; }

unit: setup octave tex
	$(BIN)/python -m pytest -n 2 --ignore=tests/e2e

# Debian's Chromium for the end-to-end tests (Playwright drives it; it downloads no browser).
chromium:
	@command -v chromium >/dev/null 2>&1 || { apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y chromium; }

e2e: setup editor chromium
	$(BIN)/python -m pytest tests/e2e

test: lint typecheck frontend-check unit e2e

# The edit-test loop, in well under 2 minutes: lint, types, and the unit tests less the slow ones (-m slow: property
# runs, the wheel build, live servers), those needing a tool `make test` installs (-m tools: Octave, pdfLaTeX) and
# the end-to-end ones (Chromium). test_schemathesis.py (slow) is not even collected: schemathesis builds its cases
# at collection, ~20 s before -m could deselect them. The same linters run before each commit: .pre-commit-config.yaml.
quick: lint typecheck
	$(BIN)/python -m pytest -n 2 -q -m "not slow and not tools" --ignore=tests/e2e --ignore=tests/api/test_schemathesis.py

bench: setup
	$(BIN)/python benchmarks/run.py

load: setup
	$(BIN)/python benchmarks/load.py

# The editor opening a layout-less chain of 200 and 1,000 shafts in headless Chromium: open, layout, draw (issue 17).
bench-editor: setup editor chromium
	$(BIN)/python benchmarks/editor_open.py

clean:
	rm -rf $(VENV) .pytest_cache .mypy_cache .ruff_cache .hypothesis $(FRONTEND)/node_modules $(FRONTEND)/dist test-artifacts
