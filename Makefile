# The project's two commands (see README.md):
#   make demo   — the main job: builds everything in a fresh virtual environment and runs the demo
#   make test   — every check CI runs (Rust and Python)
# Both do all set-up themselves on a fresh machine.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(VENV)/bin/pip
WHEELS := target/wheels
PY_DEPS := "maturin>=1.9.4,<2" "numpy>=1.22" "pytest>=7" "scipy>=1.8" "pandas>=1.5" "matplotlib>=3.5" "control>=0.10" "ruff>=0.6" "mypy>=1.10" "hypothesis>=6"

.PHONY: demo test venv wheel sdist abi3-smoke rust-checks nostd flash-size python-checks bench clean

# The oldest and newest CPython the abi3 wheel is smoke-tested on (found under pyenv or on PATH;
# a missing one is reported as SKIPPED).
ABI3_PYTHONS ?= 3.9 3.13

$(VENV)/.installed: Makefile
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet $(PY_DEPS)
	touch $@

venv: $(VENV)/.installed

# Build the wheel with maturin and install it into the virtual environment.
wheel: venv
	rm -rf $(WHEELS)
	$(VENV)/bin/maturin build --release --quiet --interpreter $(PY) --out $(WHEELS)
	$(PIP) install --quiet --force-reinstall --no-deps $(WHEELS)/marine_dynamics-*.whl

# The sdist must keep building (a pip user without a matching wheel builds from it).
sdist: venv
	$(VENV)/bin/maturin sdist --out $(WHEELS)/sdist

# Install the abi3 wheel into a fresh venv on each of ABI3_PYTHONS and run a smoke test there
# (import, a model derivative, a Simulator run). numpy comes from the local pip cache or index.
abi3-smoke: wheel
	@for v in $(ABI3_PYTHONS); do \
	  py=""; \
	  for c in $$HOME/.pyenv/versions/$$v*/bin/python $$(command -v python$$v 2>/dev/null); do \
	    if [ -x "$$c" ] && "$$c" -c "import sys; sys.exit(sys.version_info[:2] != tuple(map(int, '$$v'.split('.'))))" 2>/dev/null; then py="$$c"; break; fi; \
	  done; \
	  if [ -z "$$py" ]; then echo "SKIPPED abi3 smoke test on CPython $$v: no interpreter found"; continue; fi; \
	  d=target/abi3-venv-$$v; rm -rf $$d; \
	  "$$py" -m venv $$d || exit 1; \
	  $$d/bin/pip install --quiet --disable-pip-version-check $(WHEELS)/marine_dynamics-*abi3*.whl \
	    || { echo "SKIPPED abi3 smoke test on CPython $$v: could not install the wheel and numpy"; rm -rf $$d; continue; }; \
	  echo "abi3 smoke test on $$($$d/bin/python -V)"; \
	  $$d/bin/python python/tests/abi3_smoke.py || exit 1; \
	  rm -rf $$d; \
	done

demo: wheel
	$(PY) -m marine_dynamics demo
	$(PY) -m marine_dynamics run auv --maneuver turn --out out/auv-turn --force
	$(PY) -m marine_dynamics run remus100 --maneuver zigzag --duration 120 --out out/remus100-zigzag --force

rust-checks:
	cargo fmt --all -- --check
	cargo clippy --workspace --all-targets -- -D warnings
	cargo test --workspace
	RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
	RUSTDOCFLAGS="-D warnings" cargo doc -p marine-core --no-deps --all-features
	cargo publish --dry-run -p marine-core --allow-dirty

# The no_std builds (host, and Cortex-M4F with the `libm` maths backend), then the flash-size
# probe (tests/embedded: REMUS 100 in f32 plus one RK4 step), which fails when the flash grows
# past its budget or f64 arithmetic appears in the f32 path.
nostd:
	cargo build -p marine-core --no-default-features --features libm
	@if rustup target list --installed 2>/dev/null | grep -q thumbv7em-none-eabihf \
	    || timeout 180 rustup target add thumbv7em-none-eabihf >/dev/null 2>&1; then \
	  echo "cargo build -p marine-core --no-default-features --features libm --target thumbv7em-none-eabihf"; \
	  cargo build -p marine-core --no-default-features --features libm --target thumbv7em-none-eabihf || exit 1; \
	  echo "tests/embedded/flash_size.sh"; \
	  tests/embedded/flash_size.sh || exit 1; \
	else \
	  echo "SKIPPED no_std target build and flash-size probe: rustup could not install thumbv7em-none-eabihf"; \
	fi

# Flash size of REMUS 100 in f32 plus one RK4 step on thumbv7em-none-eabihf (see README).
flash-size:
	tests/embedded/flash_size.sh

python-checks: wheel sdist abi3-smoke
	$(VENV)/bin/ruff check python examples benches/python
	$(VENV)/bin/ruff format --check python examples benches/python
	$(PY) -m pytest
	$(PY) python/tools/gen_stubs.py --check
	$(PY) -m mypy.stubtest marine_dynamics --allowlist python/stubtest-allowlist.txt

test: rust-checks nostd python-checks

bench: wheel
	cargo bench -p marine-benches
	$(PY) benches/python/bench_simulation.py

clean:
	rm -rf $(VENV) target
