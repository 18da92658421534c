#!/usr/bin/env bash
# Builds the Python package for users without Rust, into target/wheels: one abi3 wheel
# (CPython >= 3.9) for manylinux2014 (glibc 2.17, any Linux since 2014), linked by zig (PyPI's
# ziglang) against glibc 2.17's symbols instead of this machine's, checked by `auditwheel show`;
# and the sdist, which builds with a Rust toolchain. The tools come from the venv of
# scripts/python-setup.sh (target/py-build: maturin, ziglang, auditwheel, pinned in
# crates/py/requirements-build.txt).
#
#   bash scripts/python-setup.sh && bash scripts/build-wheel.sh
#   pip install target/wheels/roadchaos-*-cp39-abi3-manylinux*.whl
set -euo pipefail
cd "$(dirname "$0")/.."
venv=${ROADCHAOS_BUILD_VENV:-$PWD/target/py-build}
out=$PWD/target/wheels
for tool in maturin auditwheel python; do
  [ -x "$venv/bin/$tool" ] || { echo "build-wheel: $venv/bin/$tool missing: run scripts/python-setup.sh first" >&2; exit 1; }
done
rm -rf "$out"
mkdir -p "$out"
start=$(date +%s)
# maturin finds zig as `python -m ziglang` of the python on PATH: the venv's
(cd crates/py && PATH="$venv/bin:$PATH" CARGO_TARGET_DIR="$PWD/../../target/py" \
  maturin build -q --release --zig --compatibility manylinux2014 --out "$out")
built=$(( $(date +%s) - start ))
(cd crates/py && PATH="$venv/bin:$PATH" maturin sdist --out "$out" > "$out/sdist.log" 2>&1) \
  || { cat "$out/sdist.log"; exit 1; }
wheel=$(ls "$out"/roadchaos-*.whl)
case "$(basename "$wheel")" in
  roadchaos-*-cp39-abi3-manylinux2014_x86_64.manylinux_2_17_x86_64.whl) ;;
  *) echo "build-wheel: $(basename "$wheel") is not the abi3 manylinux2014 wheel" >&2; exit 1 ;;
esac
"$venv/bin/auditwheel" show "$wheel" > "$out/auditwheel.txt"
cat "$out/auditwheel.txt"
grep -q '"manylinux_2_17_x86_64"' "$out/auditwheel.txt" \
  || { echo "build-wheel: auditwheel does not place the wheel in manylinux_2_17" >&2; exit 1; }
echo "build-wheel: $(basename "$wheel"), $(( $(stat -c %s "$wheel") / 1024 )) kB, built in ${built} s; $(basename "$(ls "$out"/roadchaos-*.tar.gz)")"
