"""docs/python.md's examples run as written: every ```python block, in order, in one namespace,
in a fresh folder (the autouse fixture of conftest.py), with no ERL2D_SOURCE_DIR set: a build
tree's module finds the checkout it was built from by itself."""
import os
import re

from conftest import SOURCE

DOC = os.path.join(SOURCE, "docs", "python.md")


def test_docs_python_examples_run(monkeypatch):
    monkeypatch.delenv("ERL2D_SOURCE_DIR", raising=False)
    with open(DOC, encoding="utf-8") as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), flags=re.S)
    assert len(blocks) >= 3
    namespace = {"__name__": "docs_python"}
    for i, code in enumerate(blocks):
        exec(compile(code, f"{DOC} (example {i + 1})", "exec"), namespace)
    assert os.path.exists("smoke_fitness.png")
