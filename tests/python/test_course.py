"""The course's Python track (docs/course/python.md): a Python function as a registered selection
(erl2d.run's selection_override), its error handling, and erl2d.grade's rules part."""
import importlib.util
import math
import os

import pytest

import erl2d
from conftest import SOURCE, cli

SMOKE = os.path.join(SOURCE, "configs", "smoke.toml")
KBH = ["experiment.selection=keep-best-half"]


def keep_best_half(pop, rng):
    """evo/keep_best_half_selection.cpp in Python: the same ranking, so the same run."""
    def key(i):
        f = pop[i].fitness
        return (-(-math.inf if math.isnan(f) else f), pop[i].age, pop[i].id, i)
    return sorted(sorted(range(len(pop)), key=key)[:(len(pop) + 1) // 2])


def generations_csv(run_dir):
    with open(os.path.join(run_dir, "trial_00", "generations.csv")) as f:
        return f.read()


def smoke(out, fn, name="keep-best-half"):
    return erl2d.run(SMOKE, trials="0", threads=2, out=out, set=KBH, selection_override={name: fn})


def test_a_python_selection_runs_as_the_registered_one(tmp_path):
    seen = []

    def spy(pop, rng):
        seen.append([(type(i.id), type(i.age), type(i.fitness)) for i in pop])
        assert isinstance(pop[0], erl2d.Individual) and isinstance(rng, erl2d.SelectionStream)
        return keep_best_half(pop, rng)

    cxx = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "cxx", set=KBH)
    python = smoke(tmp_path / "python", spy)
    assert generations_csv(python) == generations_csv(cxx)
    assert len(seen) == 2 and all(t == [(int, int, float)] * 4 for t in seen)  # 3 generations of 4
    # The override ends with the run: the same config runs the C++ operator again.
    again = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "again", set=KBH)
    assert generations_csv(again) == generations_csv(cxx)


def test_a_trial_run_with_a_python_selection_resumes_only_with_one(tmp_path):
    cxx = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "cxx", set=KBH)
    run = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "py", set=KBH, stop_after=1,
                    selection_override={"keep-best-half": keep_best_half})
    marker = os.path.join(run, "trial_00", "selection_override.txt")
    assert "keep_best_half()" in open(marker).read()
    # The command line would go on with the C++ operator: refused, naming the record and the remedy.
    code, _, err = cli("resume", run, check=False)
    assert code == 2 and "selection_override.txt" in err and "erl2d.resume" in err
    erl2d.resume(run, threads=2, selection_override={"keep-best-half": keep_best_half})
    assert generations_csv(run) == generations_csv(cxx)
    # A run without a stand-in writes no record.
    assert not os.path.exists(os.path.join(cxx, "trial_00", "selection_override.txt"))


def test_an_exception_in_the_function_stops_the_run_naming_it(tmp_path):
    def boom(pop, rng):
        return 1 / 0

    with pytest.raises(erl2d.RuntimeError) as e:
        smoke(tmp_path / "boom", boom)
    msg = str(e.value)
    assert "selection 'keep-best-half'" in msg and "boom() (" in msg, msg
    assert "raised ZeroDivisionError: division by zero, at " in msg and "test_course.py line" in msg, msg
    assert isinstance(e.value.__cause__, ZeroDivisionError)
    # Nothing stays overridden after a failed run.
    smoke(tmp_path / "after", keep_best_half)


@pytest.mark.parametrize("ret, words", [
    ([], "at least one survivor"),
    ([2, 1], "ascending indices into the population of 4"),
    ([0, 0], "ascending indices"),
    ([0, 4], "ascending indices into the population of 4 (each in 0..3"),
    ([-1], "it holds -1; the survivors are indices into pop, 0 to 3"),
    ([0.0, 1.0], "it holds 0.0 (a float)"),
    ([True], "it holds True (a bool)"),
    (None, "return a list of ints"),
    ("01", "return a list of ints"),
])
def test_a_bad_return_value_stops_the_run_naming_the_function(tmp_path, ret, words):
    def bad(pop, rng):
        return ret

    with pytest.raises(erl2d.RuntimeError) as e:
        smoke(tmp_path / "bad", bad)
    msg = str(e.value)
    assert f"selection 'keep-best-half': bad() ({os.path.basename(__file__)}" in msg or "bad() (" in msg, msg
    assert f"returned {ret!r}: " in msg and words in msg, msg


def test_numpy_ints_and_tuples_are_indices(tmp_path):
    import numpy as np
    cxx = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "cxx", set=KBH)
    as_numpy = smoke(tmp_path / "np", lambda pop, rng: np.array(keep_best_half(pop, rng), dtype=np.int64))
    as_tuple = smoke(tmp_path / "tuple", lambda pop, rng: tuple(keep_best_half(pop, rng)))
    assert generations_csv(as_numpy) == generations_csv(cxx) == generations_csv(as_tuple)


def test_rng_draws_only_inside_the_call(tmp_path):
    kept = []

    def keeps_rng(pop, rng):
        if kept:
            kept[0].below(2)  # the previous generation's stream
        kept.append(rng)
        return keep_best_half(pop, rng)

    with pytest.raises(erl2d.RuntimeError, match="raised RuntimeError: rng.below: this rng was lent to one"):
        smoke(tmp_path / "kept", keeps_rng)

    with pytest.raises(erl2d.RuntimeError, match=r"raised InputError: rng.below\(0\): n must be at least 1"):
        smoke(tmp_path / "zero", lambda pop, rng: [rng.below(0)])


def test_override_arguments_are_checked(tmp_path):
    with pytest.raises(erl2d.InputError, match="unknown selection 'no-such'"):
        smoke(tmp_path / "x", keep_best_half, name="no-such")
    with pytest.raises(erl2d.InputError, match="is not callable"):
        smoke(tmp_path / "y", 3)


def test_grade_rules_of_the_stub_as_the_handout_shows():
    spec = importlib.util.spec_from_file_location("stub", os.path.join(SOURCE, "docs", "course", "python", "tournament.py"))
    stub = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(stub)
    score = erl2d.grade(stub.survivors, trial=False, verbose=False)
    # The placeholder returns the first half: the right count, in order, and no selection, so it
    # earns count and sorted and none of the rules of who survives.
    assert (score.earned, score.points, score.full_marks) == (14, 60, False)
    assert score.lost == ["size", "fitness", "replacement", "removal", "tie-age", "tie-index", "nan"]
    assert score.report.startswith("rules (43 populations of ") and "SCORE: 14/60 (rules only" in score.report
    assert "rng.below(len(remaining))" in score.report  # the Python track's words and advice

    def raises(pop, rng):
        raise ValueError("not yet")

    score = erl2d.grade(raises, trial=False, verbose=False)
    # Every rule loses its points, sorted too: a function that raises shows no order.
    assert score.lost == ["count", "size", "fitness", "replacement", "removal", "tie-age", "tie-index", "nan",
                          "sorted"]
    assert (score.earned, score.full_marks) == (0, False)
    assert "your survivors() threw: selection 'tournament': raises() (" in score.report
    assert "raised ValueError: not yet" in score.report


def test_a_grade_whose_trial_fails_still_reports_the_rules(tmp_path, capsys):
    def raises(pop, rng):
        raise ValueError("not yet")

    with pytest.raises(erl2d.RuntimeError):
        erl2d.grade(raises, generations=2, out=str(tmp_path / "grade"))
    out = capsys.readouterr().out
    assert "rules (43 populations of " in out
    assert " 0/8  count: " in out and " 0/6  sorted: " in out  # every rule's line, before the error
    assert "SCORE:" not in out


def test_docs_course_python_examples_run(monkeypatch, capsys):
    """docs/course/python.md's ```python blocks run as written, survivors being the stub's."""
    import re
    monkeypatch.setenv("ERL2D_SOURCE_DIR", SOURCE)
    doc = os.path.join(SOURCE, "docs", "course", "python.md")
    with open(doc, encoding="utf-8") as f:
        blocks = re.findall(r"```python\n(.*?)```", f.read(), flags=re.S)
    spec = importlib.util.spec_from_file_location("stub", os.path.join(SOURCE, "docs", "course", "python", "tournament.py"))
    stub = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(stub)
    namespace = {"__name__": "docs_course_python", "survivors": stub.survivors}
    for i, code in enumerate(blocks):
        if code.lstrip().startswith("def survivors"):
            continue  # the signature, not an example
        exec(compile(code, f"{doc} (example {i + 1})", "exec"), namespace)
    assert namespace["score"].earned == 14
    assert "SCORE: 14/60 (rules only" in capsys.readouterr().out
