#!/usr/bin/env bash
# Makes the two virtual environments of the Python package, fresh, from PyPI, side by side:
# target/py-build with crates/py/requirements-build.txt (maturin, ziglang, auditwheel: what
# scripts/build-wheel.sh needs) and target/py-venv with crates/py/requirements-test.txt (numpy,
# pandas, pytest and the peers pyunicorn and AccRQA: a user's venv, into which the wheel goes).
# Exits 0 when both are ready; otherwise prints why not and exits 3, so that .ci/run can skip
# the Python step with that reason.
set -uo pipefail
cd "$(dirname "$0")/.."

skip() { echo "python package check skipped: $*" >&2; exit 3; }

command -v python3 > /dev/null || skip "no python3"
make_venv() { # venv requirements
  rm -rf "$1"
  python3 -m venv "$1" > /dev/null 2>&1 || return 10
  "$1/bin/python" -m pip install -q --disable-pip-version-check --no-compile -r "$2" > "$1.log" 2>&1
}
mkdir -p target
make_venv target/py-build crates/py/requirements-build.txt &
build=$!
make_venv target/py-venv crates/py/requirements-test.txt
tests=$?
wait "$build"
built=$?
for r in "$built target/py-build crates/py/requirements-build.txt" "$tests target/py-venv crates/py/requirements-test.txt"; do
  set -- $r
  [ "$1" = 10 ] && skip "python3 -m venv failed (the venv module missing?)"
  [ "$1" = 0 ] || skip "pip install -r $3 failed (no PyPI?): see $2.log"
done
echo "python package check: $(target/py-venv/bin/python --version), $(target/py-build/bin/maturin --version), zig $(target/py-build/bin/python -m ziglang version)"
