#!/usr/bin/env bash
# The whole test suite: the Rust workspace, then the Python package as users install it (the
# abi3 wheel `maturin build` makes, installed with pip into a virtual environment of its own,
# .venv, made on the first run and reused) and its pytest suite.
# Needs cargo and python3 (with venv and pip); everything else comes from the registries.
set -euo pipefail
cd "$(dirname "$0")"

cargo test --workspace

# The Python side. Downloads are cached in the checkout (.cache/, ignored by git).
export PIP_CACHE_DIR="$PWD/.cache/pip" PIP_DISABLE_PIP_VERSION_CHECK=1
requirements="maturin>=1.7,<2 numpy pytest scipy pandas pyarrow dask[dataframe] distributed matplotlib shapely playwright"
if [ ! -x .venv/bin/python ] || [ "$(cat .venv/.polygrasp-requirements 2>/dev/null)" != "$requirements" ]; then
    python3 -m venv .venv
    # pip's notes on the way (`Ignoring dask: markers ...`) go to a log, shown only on failure.
    # shellcheck disable=SC2086
    if ! .venv/bin/pip install -q $requirements > .venv/install.log 2>&1; then
        cat .venv/install.log >&2
        exit 1
    fi
    echo "$requirements" > .venv/.polygrasp-requirements
fi
cargo build --release -q --bin polygrasp
# The wheel and the sdist a user would install, the wheel installed with pip (not maturin develop).
rm -rf target/wheels
mkdir -p target/wheels
if ! { .venv/bin/maturin build --release -m python/Cargo.toml --out target/wheels &&
       .venv/bin/maturin sdist -m python/Cargo.toml --out target/wheels; } > target/wheels/build.log 2>&1; then
    cat target/wheels/build.log >&2
    exit 1
fi
.venv/bin/pip install -q --force-reinstall --no-deps target/wheels/polygrasp-*.whl
POLYGRASP_BIN="$PWD/target/release/polygrasp" POLYGRASP_WHEELS="$PWD/target/wheels" \
    .venv/bin/python -m pytest -q python/tests
