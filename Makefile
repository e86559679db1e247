# OVP Planner. `make demo` and `make test` set themselves up (see tools/setup.sh).
VENV := .venv
PY := $(VENV)/bin/python
OUT ?= demo_out
export QT_QPA_PLATFORM := offscreen

.PHONY: demo test test-core test-qgis lint setup setup-qgis i18n zip bench bench-city bench-greedy clean

setup:
	@tools/setup.sh

setup-qgis:
	@tools/setup.sh --qgis

demo: setup
	$(VENV)/bin/ovp demo --out $(OUT) --overwrite

# Real-QGIS tests run whenever QGIS is there; as root, setup-qgis installs it, and then a
# missing QGIS fails the run instead of skipping (OVP_REQUIRE_QGIS).
test: setup-qgis i18n lint test-core test-qgis

lint: setup
	$(VENV)/bin/ruff check .

test-core: setup
	$(VENV)/bin/pytest -p no:pytest_qgis tests/core

test-qgis: setup
	@if [ "$$(id -u)" = 0 ] || $(PY) -c 'import qgis.core' 2>/dev/null; then \
	  OVP_REQUIRE_QGIS=1 $(VENV)/bin/pytest tests/qgis; \
	else echo "test-qgis: QGIS not installed and not root: real-QGIS tests not run"; fi

i18n:
	@if [ -x i18n/build.sh ]; then i18n/build.sh; fi

zip: i18n
	$(PY) tools/zip_plugin.py

bench: setup
	$(PY) bench/run.py

# the 2.1 km² Qingdao-like district at three scales (about 10 min), and 1 vs 2 Dask workers
bench-city: setup
	$(PY) bench/city.py --scale 0.25 0.5 1
	$(PY) bench/city.py --scale 0.25 --dask-speedup

# the planner's views against a plain literal greedy and its ablations (issue 13; a few minutes)
bench-greedy: setup
	$(PY) bench/greedy.py

clean:
	rm -rf $(VENV) $(OUT) dist build *.egg-info .pytest_cache .ruff_cache
