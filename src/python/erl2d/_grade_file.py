"""tools/grade --python FILE.py's Python side (docs/course/python.md): imports FILE.py and grades its
survivors(pop, rng) with erl2d.grade, printing what tools/grade prints for the C++ track.
    python3 -m erl2d._grade_file FILE.py RULES_ONLY GENERATIONS THREADS OUT CONFIG GOLDEN RULES
Exit 0 at full marks only, 1 otherwise."""
import importlib.util
import os
import sys
import traceback

import erl2d


def main(argv):
    path, rules_only, generations, threads, out, config, golden, rules = argv
    try:
        spec = importlib.util.spec_from_file_location(os.path.splitext(os.path.basename(path))[0], path)
        student = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(student)
    except Exception:
        traceback.print_exc()
        print(f"\nFAIL: {path} does not load (the error is above).")
        return 1
    fn = getattr(student, "survivors", None)
    if not callable(fn):
        print(f"FAIL: {path} defines no function survivors(pop, rng) (docs/course/python.md).")
        return 1
    trial = rules_only != "1"
    if trial:
        stop = f" --stop-after {generations}" if generations != "0" else ""
        shown = os.path.relpath(path) if not os.path.relpath(path).startswith("..") else path
        print(f"grade: erl2d.run {config}{stop} (your survivors() of {shown} at work)", flush=True)
    try:
        score = erl2d.grade(fn, rules=rules, golden=golden, config=config, trial=trial,
                            generations=int(generations), threads=int(threads), out=out)
    except erl2d.InputError as e:
        print(f"FAIL: {e}")
        return 1
    except erl2d.RuntimeError as e:
        if os.path.isfile(out + ".log"):
            with open(out + ".log") as f:
                print(f.read())
        print(f"FAIL: the run stopped with an error before it could be compared:\n  {e}")
        print("It comes from your survivors(): it must return ascending indices into pop, at least one of them.")
        return 1
    return 0 if score.full_marks else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
