#!/usr/bin/env bash
# Makes the virtual environment the Python package's tests run in: target/py-venv, fresh, with
# crates/py/requirements-test.txt from PyPI (maturin, numpy, pandas, pytest, and the peers
# pyunicorn and AccRQA). Exits 0 when it is ready; otherwise prints why not and exits 3, so that
# .ci/run can skip the Python step with that reason.
set -uo pipefail
cd "$(dirname "$0")/.."

skip() { echo "python package check skipped: $*" >&2; exit 3; }

venv=target/py-venv
command -v python3 > /dev/null || skip "no python3"
rm -rf "$venv"
python3 -m venv "$venv" > /dev/null 2>&1 || skip "python3 -m venv failed (the venv module missing?)"
"$venv/bin/python" -m pip install -q --disable-pip-version-check --no-compile -r crates/py/requirements-test.txt \
  > target/py-venv.log 2>&1 || skip "pip install -r crates/py/requirements-test.txt failed (no PyPI?): see target/py-venv.log"
echo "python package check: $("$venv/bin/python" --version), $("$venv/bin/maturin" --version)"
