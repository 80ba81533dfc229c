"""erl2d.run, erl2d.resume and read_run: the smoke trials, exact floats, and Ctrl-C."""
import os
import signal
import subprocess
import sys
import textwrap
import time

import numpy as np
import pytest

import erl2d
from conftest import SOURCE

SMOKE = os.path.join(SOURCE, "configs", "smoke.toml")
GOLDEN = os.path.join(SOURCE, "golden", "trial-smoke-erl.csv")
GAIT_FLOATS = ("torso_height", "torso_contact", "upright")
GAIT_COUNTS = ("falls", "terminations")


def test_run_matches_the_golden_and_read_run_is_exact(tmp_path):
    out = erl2d.run(SMOKE, trials="0-1", threads=2, out=tmp_path / "smoke")
    assert out == str(tmp_path / "smoke")
    assert erl2d.main(["verify", out, "--golden", GOLDEN]) == 0
    # Python's own SIGINT handling is back after the run.
    assert signal.getsignal(signal.SIGINT) is signal.default_int_handler
    with pytest.raises(KeyboardInterrupt):
        os.kill(os.getpid(), signal.SIGINT)
        time.sleep(1)
    gens, eps = erl2d.read_run(out)
    assert sorted(gens["trial"].unique()) == [0, 1] and len(eps) > 0
    assert gens["fitness"].dtype == np.float32 and gens["last_return"].dtype == np.float64
    assert eps["final_x"].dtype == np.float32 and eps["episode_return"].dtype == np.float64
    # Every id column one integer type (parent -1: an initial body).
    assert gens["individual"].dtype == np.int64 and gens["parent"].dtype == np.int64
    assert eps["individual"].dtype == np.int64
    # Every float has the bits of the text erl2d wrote (its shortest round-trip decimal).
    import csv
    for k in (0, 1):
        with open(os.path.join(out, f"trial_{k:02d}", "generations.csv")) as f:
            rows = list(csv.DictReader(f))
        mine = gens[gens["trial"] == k].reset_index(drop=True)
        assert len(rows) == len(mine)
        for i, row in enumerate(rows):
            assert np.float32(row["fitness"]).tobytes() == mine["fitness"][i].tobytes()
            assert float(row["last_return"]) == mine["last_return"][i]
            assert row["learner_hash"] == mine["learner_hash"][i]
            assert int(row["individual"]) == mine["individual"][i]
    # The gait measures (generations.csv and episodes.csv version 2) come through erl2d's reader.
    for table in (gens, eps):
        for name in GAIT_FLOATS:
            assert table[name].dtype == np.float64 and table[name].notna().all()
        for name in GAIT_COUNTS:
            assert table[name].dtype == np.int64 and (table[name] >= 0).all()
        assert ((table["torso_contact"] >= 0) & (table["torso_contact"] <= 1)).all()
        assert ((table["upright"] >= 0) & (table["upright"] <= 1)).all()
    assert (eps["terminations"] == 0).all()  # smoke has no health rule
    for k in (0, 1):
        with open(os.path.join(out, f"trial_{k:02d}", "episodes.csv")) as f:
            rows = list(csv.DictReader(f))
        mine = eps[eps["trial"] == k].reset_index(drop=True)
        for i, row in enumerate(rows):
            assert float(row["torso_height"]) == mine["torso_height"][i]
            assert int(row["falls"]) == mine["falls"][i]
    one_trial = erl2d.read_run(os.path.join(out, "trial_01"))
    assert one_trial.generations.drop(columns="trial").equals(
        gens[gens["trial"] == 1].drop(columns="trial").reset_index(drop=True))


def test_read_run_has_the_terminations_of_a_health_rule(tmp_path):
    with open(SMOKE) as f:
        text = f.read()
    text = text.replace('"../', '"' + SOURCE + '/').replace(
        "[env]\n", "[env]\nterminate_when_unhealthy = true\nhealthy_angle_range = [-0.3, 0.3]\n")
    config = tmp_path / "falls.toml"
    config.write_text(text)
    out = erl2d.run(str(config), trials="0", threads=2, out=tmp_path / "falls")
    gens, eps = erl2d.read_run(out)
    assert list(gens.columns[-5:]) == list(GAIT_FLOATS + GAIT_COUNTS)
    assert eps["terminations"].sum() > 0 and (eps["falls"] >= 0).all()


def test_read_run_of_a_folder_without_trials_raises(tmp_path):
    with pytest.raises(erl2d.InputError, match="not a trial folder"):
        erl2d.read_run(tmp_path)


def test_ctrl_c_stops_with_snapshots_and_resume_is_exact(tmp_path):
    sets = ["experiment.generations=12"]
    child = textwrap.dedent(f"""
        import sys, erl2d
        try:
            erl2d.run({SMOKE!r}, trials="0", threads=1, out={str(tmp_path / 'stopped')!r}, set={sets!r})
        except erl2d.Stopped as e:
            print("STOPPED", e.run_dir, flush=True)
            sys.exit(75)
        print("FINISHED", flush=True)
    """)
    p = subprocess.Popen([sys.executable, "-c", child], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    snapshot = tmp_path / "stopped" / "trial_00" / "snapshot.bin"
    deadline = time.time() + 60
    while not snapshot.exists() and time.time() < deadline and p.poll() is None:
        time.sleep(0.02)
    p.send_signal(signal.SIGINT)
    out, err = p.communicate(timeout=60)
    assert p.returncode == 75 and "\nSTOPPED " in out, (out, err)
    assert snapshot.exists()
    erl2d.resume(tmp_path / "stopped", threads=2)
    whole = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "whole", set=sets)
    a = (tmp_path / "stopped" / "trial_00" / "generations.csv").read_text()
    b = (tmp_path / "whole" / "trial_00" / "generations.csv").read_text()
    assert a == b and a.count("\n") > 12


def test_stop_after_returns_the_run_folder_resumable(tmp_path):
    out = erl2d.run(SMOKE, trials="0-1", threads=2, out=tmp_path / "part", stop_after=1)
    assert (tmp_path / "part" / "trial_00" / "snapshot.bin").exists()
    assert erl2d.resume(out, threads=1) == out
    assert erl2d.main(["verify", out, "--golden", GOLDEN]) == 0


def test_progress_callback_sees_every_event_in_order(tmp_path):
    events = []
    out = erl2d.run(SMOKE, trials="0-1", threads=2, out=tmp_path / "events", parallel_trials=1,
                    progress=events.append)
    assert erl2d.main(["verify", out, "--golden", GOLDEN]) == 0  # a callback changes no bit
    for k in (0, 1):
        mine = [e for e in events if e.get("trial") == k]
        assert mine[0]["event"] == "trial_started" and not mine[0]["resumed"]
        assert mine[-1]["event"] == "trial_finished" and mine[-1]["complete"]
        steps = [e for e in mine if e["event"] == "progress"]
        done = [e["episodes_done"] for e in steps]
        assert done == list(range(1, steps[0]["episodes_total"] + 1))
        assert all(e["trials_total"] == 2 and e["trial_eta_s"] >= 0 for e in steps)
    assert [e["event"] for e in events].count("trial_finished") == 2


def test_an_exception_in_the_progress_callback_stops_the_run_resumably(tmp_path):
    class Enough(Exception):
        pass

    def stop_at_third(event):
        if event["event"] == "progress" and event["episodes_done"] == 3:
            raise Enough("three episodes are enough")

    with pytest.raises(Enough):
        erl2d.run(SMOKE, trials="0", threads=1, out=tmp_path / "cb", progress=stop_at_third)
    assert (tmp_path / "cb" / "trial_00" / "snapshot.bin").exists()
    events = []
    erl2d.resume(tmp_path / "cb", threads=2, progress=events.append)
    assert events[0]["event"] == "trial_started" and events[0]["resumed"]
    assert erl2d.main(["verify", str(tmp_path / "cb" / "trial_00"), "--golden", GOLDEN]) == 0


def test_refusals_name_the_python_keywords(tmp_path):
    out = erl2d.run(SMOKE, trials="0", threads=2, out=tmp_path / "twice", stop_after=1)
    with pytest.raises(erl2d.InputError, match=r"erl2d\.resume\(.*\)` \(or run with resume=True\), or pass force=True"):
        erl2d.run(SMOKE, trials="0", threads=2, out=out)
    with pytest.raises(erl2d.InputError, match="force=True and resume=True exclude each other"):
        erl2d.run(SMOKE, trials="0", out=out, force=True, resume=True)
    # Python's names, not the command line's: trials=, not --trials.
    with pytest.raises(erl2d.InputError, match=r"^trials='99': trial 99 does not exist"):
        erl2d.run(SMOKE, trials="99", out=out)
    with pytest.raises(erl2d.InputError, match="threads=0: must be in"):
        erl2d.run(SMOKE, trials="0", threads=0, out=out)
    assert erl2d.run(SMOKE, trials="0", threads=2, out=out, resume=True) == out
    assert erl2d.main(["verify", os.path.join(out, "trial_00"), "--golden", GOLDEN]) == 0
