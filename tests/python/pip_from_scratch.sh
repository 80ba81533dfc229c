#!/usr/bin/env bash
# `pip install` of erl2d as a Python user does it, from nothing: a fresh venv with Debian's
# packages visible (--system-site-packages: numpy, pandas, matplotlib, pybind11's headers come
# from tools/install-deps), `pip install --no-build-isolation .` (CMake builds the native part
# in a fresh folder: minutes), then from another folder the docs' examples and simulate's hash.
# ctest -L pip; exit 0 pass, 1 fail.
set -euo pipefail
src=$1
cli=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
python3=/usr/bin/python3
"$python3" -m venv --system-site-packages "$tmp/venv"
( cd "$tmp" && env -u PYTHONPATH -u ERL2D_SOURCE_DIR ERL2D_PIP_BUILD_DIR="$tmp/build" \
    "$tmp/venv/bin/pip" install --no-build-isolation --no-deps --no-index -q "$src" )
mkdir "$tmp/elsewhere"
cd "$tmp/elsewhere"
hash=$(env -u PYTHONPATH -u ERL2D_SOURCE_DIR "$tmp/venv/bin/python" - "$src" <<'PY'
import os, re, sys, erl2d
d = erl2d.data_dir()
assert d == os.path.join(os.path.dirname(erl2d.__file__), "data"), d
doc = open(os.path.join(sys.argv[1], "docs", "python.md")).read()
ns = {"__name__": "docs_python"}
for i, code in enumerate(re.findall(r"```python\n(.*?)```", doc, flags=re.S)):
    exec(compile(code, f"docs/python.md (example {i + 1})", "exec"), ns)
print(erl2d.simulate(os.path.join(d, "morphologies", "antwalker.xml"), steps=3000, actions="random", seed=7)["hash"])
PY
)
hash=$(printf '%s\n' "$hash" | tail -n1)  # the examples print too; the hash is the last line
want=$("$cli" simulate "$src/morphologies/antwalker.xml" --steps 3000 --actions random --seed 7 --json |
       sed -n 's/.*"hash": "\([0-9a-f]*\)".*/\1/p')
echo "pip_from_scratch: package hash $hash, command hash $want"
[ "$hash" = "$want" ]
