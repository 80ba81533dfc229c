#!/usr/bin/env python3
"""The build's half of the layering (cmake/Layering.cmake): compiled with the exact command the
build uses for a file of module M (from compile_commands.json), a header of a module M links
compiles, and one of a module M does not link is not found.

    build_refuses_unlinked_include.py SOURCE_DIR BUILD_DIR
"""
import json
import os
import shlex
import subprocess
import sys
import tempfile

src, build = sys.argv[1], sys.argv[2]
commands = {}
with open(os.path.join(build, "compile_commands.json")) as f:
    for e in json.load(f):
        commands[os.path.relpath(e["file"], src)] = e
        # A unity build's batch (CMake's Unity/unity_N_cxx.cxx) includes its sources by absolute
        # path: each of them is compiled with the batch's command.
        if "/Unity/unity_" in e["file"]:
            with open(os.path.join(e["directory"], e["file"])) as u:
                for line in u:
                    if line.startswith('#include "'):
                        commands.setdefault(os.path.relpath(line.split('"')[1], src), e)

# (file whose command is used, header it may include, header it may not)
CASES = [
    ("src/morph/morphology.cpp", "core/error.h", "exp/config.h"),
    ("src/morph/morphology.cpp", "morph/validate.h", "sim/model.h"),
    ("src/viz/body_svg.cpp", "sim/model.h", "rl/ppo_learner.h"),
    ("src/evo/generation.cpp", "morph/morphology.h", "io/trial_snapshot.h"),
    ("src/core/hash.cpp", "core/rng.h", "morph/morphology.h"),
]

failures = 0
with tempfile.TemporaryDirectory() as tmp:
    for file, allowed, refused in CASES:
        entry = commands.get(file)
        if entry is None:
            print(f"FAIL: {file} is not in {build}/compile_commands.json")
            failures += 1
            continue
        args = shlex.split(entry["command"]) if "command" in entry else list(entry["arguments"])
        # Drop the output and the source; compile a one-line file instead, syntax only.
        keep, skip = [], False
        for a in args:
            if skip:
                skip = False
                continue
            if a in ("-o", "-c"):
                skip = a == "-o"
                continue
            if a == entry["file"] or a.endswith(os.path.basename(file)):
                continue
            keep.append(a)
        for header, should_compile in ((allowed, True), (refused, False)):
            probe = os.path.join(tmp, "probe.cpp")
            with open(probe, "w") as p:
                p.write(f'#include "{header}"\n')
            r = subprocess.run(keep + ["-fsyntax-only", probe], cwd=entry["directory"], capture_output=True, text=True)
            ok = (r.returncode == 0) == should_compile
            if not should_compile and r.returncode != 0 and "No such file" not in r.stderr + r.stdout:
                ok = False  # failed, but not because the header was unreachable
            verdict = "compiles" if r.returncode == 0 else "is not found"
            print(f"{'ok' if ok else 'FAIL'}: {header} from {file}'s module {verdict}")
            if not ok:
                failures += 1
                print(r.stderr[-2000:])
sys.exit(1 if failures else 0)
