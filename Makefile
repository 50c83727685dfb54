# Knotwork: `make run` starts the program, `make test` runs the whole test suite (on every core, one
# virtual display per worker), `make check` the fast loop (core, architecture and GUI smoke tests),
# `make lint` ruff and mypy (pinned in the test extra). All create .venv and install the project
# (with its test extra) when needed.
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
# System libraries a headless Debian/Ubuntu machine lacks for Qt (xcb) and VTK under Xvfb, and
# xdotool (the tests that drag with the X server's own pointer).
APT_PACKAGES := xvfb xauth libgl1-mesa-dri libegl1 libegl-mesa0 libdbus-1-3 libfontconfig1 \
	libglib2.0-0 libxkbcommon0 libxkbcommon-x11-0 libxcb-cursor0 libxcb-icccm4 libxcb-image0 \
	libxcb-keysyms1 libxcb-render-util0 libxcb-render0 libxcb-shape0 libxcb-util1 libxcb-xkb1 \
	xdotool

.PHONY: run test check bench lint system-deps clean

$(STAMP): pyproject.toml
	test -x $(VENV)/bin/python || $(PYTHON) -m venv $(VENV)
	$(VENV)/bin/python -m pip install --quiet --upgrade pip
	$(VENV)/bin/python -m pip install --quiet -e '.[test]'
	touch $(STAMP)

system-deps:
	@missing=""; for p in $(APT_PACKAGES); do \
		dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
		if [ "$$(id -u)" = 0 ]; then \
			export DEBIAN_FRONTEND=noninteractive; \
			apt-get install -y -q $$missing || { apt-get update -q && apt-get install -y -q $$missing; }; \
		else \
			echo "Missing system packages; install them with:"; \
			echo "  sudo apt-get install -y$$missing"; exit 1; \
		fi; \
	fi

run: $(STAMP)
	$(VENV)/bin/knotwork

# pytest-xdist: one worker per core (each starts its own Xvfb through pytest-xvfb); tests are handed
# out one by one and an idle worker takes queued tests from a busy one (a long parametrized walk is shared).
PYTEST_PARALLEL := -n auto --dist worksteal

test: system-deps $(STAMP)
	@$(VENV)/bin/python -m pytest $(PYTEST_PARALLEL); rc=$$?; \
	if [ $$rc = 5 ]; then echo "pytest collected no tests: failing"; exit 1; fi; exit $$rc

# The fast loop: everything that needs no window (the core, the command line, the architecture rules),
# then the editor's smoke tests (start-up imports, the action table's tooltips and shortcuts, a point drag and a camera drag).
CHECK_GUI := tests/app/window/test_start_up.py \
	tests/app/actions/test_action_table.py::test_every_action_has_a_tooltip_that_names_its_shortcut \
	tests/app/actions/test_action_table.py::test_no_two_actions_share_a_shortcut \
	tests/app/interaction/test_point_drag_and_camera.py::test_dragging_a_point_moves_it_updates_the_mesh_and_keeps_the_camera \
	tests/app/interaction/test_point_drag_and_camera.py::test_drag_on_empty_space_rotates_the_camera_and_changes_nothing
check: system-deps $(STAMP)
	$(VENV)/bin/python -m pytest $(PYTEST_PARALLEL) -q -m "not gui and not packaging and not slow"
	$(VENV)/bin/python -m pytest $(PYTEST_PARALLEL) -q $(CHECK_GUI)

bench: system-deps $(STAMP)
	$(VENV)/bin/python benchmarks/bench_core.py
	$(VENV)/bin/python benchmarks/bench_ops.py
	$(VENV)/bin/python benchmarks/bench_io.py
	$(VENV)/bin/python benchmarks/bench_fit_file.py
	$(VENV)/bin/python benchmarks/bench_editor.py
	$(VENV)/bin/python benchmarks/bench_overlays.py
	$(VENV)/bin/python benchmarks/bench_drag.py

lint: $(STAMP)
	$(VENV)/bin/ruff check .
	$(VENV)/bin/mypy

clean:
	rm -rf $(VENV) build *.egg-info

# Long run of the loader and importer fuzz tests (the suite runs 400 loader, 40 importer and 10 STEP/IGES
# cases per family; this runs 20,000, 2,000 and 1,000).
.PHONY: fuzz
fuzz: $(STAMP)
	KNOTWORK_FUZZ_CASES=$${KNOTWORK_FUZZ_CASES:-20000} KNOTWORK_IMPORT_FUZZ_CASES=$${KNOTWORK_IMPORT_FUZZ_CASES:-2000} \
	KNOTWORK_STEP_FUZZ_CASES=$${KNOTWORK_STEP_FUZZ_CASES:-1000} \
		$(VENV)/bin/python -m pytest tests/core/test_fuzz_loader.py tests/core/test_fuzz_step_iges.py -q -p no:cacheprovider
