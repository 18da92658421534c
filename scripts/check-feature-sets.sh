#!/usr/bin/env bash
# The README's two commands build once: every package that `cargo xtask reproduce` compiles
# must have the features `cargo test --workspace` gives it (else it, and all that depends on
# it, is compiled a second time). Compares the two feature sets from `cargo tree -e features`;
# prints each package that differs and exits 1 if any does.
set -euo pipefail
cd "$(dirname "$0")/.."
tree() { cargo tree -q "$@" -f '{p} [{f}]' --prefix none | sed 's/ (\*)$//; s/ (proc-macro)//' | sort -u; }
python3 - <(tree -p xtask -e normal,build) <(tree --workspace -e normal,build,dev) <<'PY'
import sys

def load(path):
    sets = {}
    for line in open(path):
        line = line.strip()
        if not line:
            continue
        name, features = line.rsplit(' [', 1)
        # a path package prints its folder after the version: the name and version identify it
        key = ' '.join(name.split(' ')[:2])
        sets.setdefault(key, set()).add(features.rstrip(']'))
    return sets

xtask, workspace = load(sys.argv[1]), load(sys.argv[2])
differ = [k for k in sorted(xtask) if workspace.get(k) != xtask[k]]
for k in differ:
    print(f"{k}: cargo xtask builds it with [{' | '.join(sorted(xtask[k]))}], "
          f"cargo test --workspace with [{' | '.join(sorted(workspace.get(k, {'(absent)'})))}]")
print(f"feature sets: {len(xtask)} packages in xtask's graph, {len(differ)} built with other features by the tests")
sys.exit(1 if differ else 0)
PY
