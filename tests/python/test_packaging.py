"""pip install of erl2d from the checkout into a fresh venv (--system-site-packages, for Debian's
numpy), as docs/python.md's "Install" says, then from another folder: data_dir() is the
package's own data, simulate's hash is the command's, and docs/python.md's examples run.
This fast version reuses the build's CMake folder (ERL2D_PIP_BUILD_DIR), so the install only
packages; `ctest -L pip` (tests/python/pip_from_scratch.sh) builds from nothing as a user's does."""
import os
import re
import subprocess
import sys

import pytest

from conftest import CLI, SOURCE

BUILD = os.path.dirname(os.path.dirname(os.path.dirname(CLI)))  # BUILD/src/cli/erl2d


def test_pyproject_version_is_cmakes():
    with open(os.path.join(SOURCE, "CMakeLists.txt")) as f:
        cmake = re.search(r"project\(erl2d VERSION (\S+)", f.read()).group(1)
    with open(os.path.join(SOURCE, "pyproject.toml")) as f:
        assert f'version = "{cmake}"' in f.read()


def test_pip_install_into_a_venv_gives_the_commands_bits(tmp_path):
    if not os.path.exists(os.path.join(BUILD, "CMakeCache.txt")):
        pytest.skip(f"no CMake build at {BUILD}")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--system-site-packages", str(venv)], check=True)
    py = str(venv / "bin" / "python")
    env = {k: v for k, v in os.environ.items() if k not in ("PYTHONPATH", "ERL2D_SOURCE_DIR")}
    env["ERL2D_PIP_BUILD_DIR"] = BUILD
    p = subprocess.run([py, "-m", "pip", "install", "--no-build-isolation", "--no-deps", "--no-index", "-q", SOURCE],
                       capture_output=True, text=True, env=env, cwd=tmp_path)
    assert p.returncode == 0, p.stdout + p.stderr
    work = tmp_path / "elsewhere"
    work.mkdir()
    script = f"""
import os, sys, re, erl2d
assert erl2d.__file__.startswith({str(venv)!r}), erl2d.__file__
d = erl2d.data_dir()
assert d == os.path.join(os.path.dirname(erl2d.__file__), "data"), d
h = erl2d.simulate(os.path.join(d, "morphologies", "antwalker.xml"), steps=3000, actions="random", seed=7)["hash"]
print(h)
doc = open({os.path.join(SOURCE, "docs", "python.md")!r}).read()
ns = {{"__name__": "docs_python"}}
for i, code in enumerate(re.findall(r"```python\\n(.*?)```", doc, flags=re.S)):
    exec(compile(code, f"docs/python.md (example {{i + 1}})", "exec"), ns)
print("docs ok")
"""
    run = subprocess.run([py, "-c", script], capture_output=True, text=True, env=env, cwd=work)
    assert run.returncode == 0, run.stdout + run.stderr
    lines = run.stdout.split()
    cli = subprocess.run([CLI, "simulate", os.path.join(SOURCE, "morphologies", "antwalker.xml"), "--steps", "3000",
                          "--actions", "random", "--seed", "7", "--json"], capture_output=True, text=True)
    assert f'"hash": "{lines[0]}"' in cli.stdout
    assert lines[-1] == "ok" and "docs" in lines
