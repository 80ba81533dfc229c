"""erl2d in Python: the deterministic planar walker with Gymnasium's API, and erl2d's commands.

    import erl2d
    env = erl2d.WalkerEnv("morphologies/antwalker.xml")
    obs, info = env.reset(seed=7)
    obs, reward, terminated, truncated, info = env.step(env.action_space.sample())

Every number is computed by erl2d's C++ libraries (the native part, erl2d._erl2d), so
observations, rewards and hashes are the same bits as the erl2d command's on any x86-64 machine.
See docs/python.md.
"""
import json as _json
import os as _os

import numpy as _np

from . import _erl2d
from ._erl2d import Body, Individual, InputError, RuntimeError, SelectionStream, random_actions  # noqa: A004

__all__ = ["ActionStream", "Body", "Box", "Policy", "CourseScore", "Individual", "InputError", "RuntimeError", "SelectionStream", "Stopped",
           "VectorWalkerEnv", "WalkerEnv", "load_body", "random_actions", "read_run", "resume", "run", "simulate", "train", "main",
           "data_dir", "grade", "serve", "Server"]
__version__ = _erl2d.__version__
build = _erl2d.build


class Stopped(KeyboardInterrupt):
    """erl2d.run or erl2d.resume stopped by Ctrl-C (or SIGTERM, SIGUSR1): every running
    evaluation finished its episode and the snapshots are written. `erl2d.resume(run_dir)` (or
    the command in the message) continues bit-identically. Attributes: message, run_dir."""

    def __init__(self, message, run_dir):
        super().__init__(message)
        self.message = message
        self.run_dir = run_dir


def _path(p):
    return "" if p is None else _os.fspath(p)


def data_dir():
    """The folder holding morphologies/, configs/, seeds/ and golden/: the package's own data
    (pip install), share/erl2d of the prefix it is installed in (cmake --install), $ERL2D_SOURCE_DIR,
    or the checkout this build was made from; None when none of them holds it."""
    here = _os.path.dirname(_os.path.abspath(__file__))
    # PREFIX/lib/pythonX.Y/dist-packages/erl2d -> PREFIX/share/erl2d
    installed = _os.path.normpath(_os.path.join(here, "..", "..", "..", "..", "share", "erl2d"))
    for d in (_os.path.join(here, "data"), installed, _os.environ.get("ERL2D_SOURCE_DIR"), _erl2d._source_dir):
        if d and _os.path.isdir(_os.path.join(d, "morphologies")):
            return d
    return None


def load_body(path, config=None):
    """Reads a morphology (planar MJCF) and compiles it with a config (a TOML file's path; the
    defaults when None). Raises erl2d.InputError naming FILE:LINE for a bad file."""
    return _erl2d.load_body(_path(path), _path(config))


class Box:
    """The shape of a Gymnasium Box space without Gymnasium: shape, low, high, dtype, sample()."""

    def __init__(self, low, high, shape, dtype=_np.float32):
        self.shape = tuple(shape)
        self.dtype = _np.dtype(dtype)
        self.low = _np.full(self.shape, low, dtype=self.dtype)
        self.high = _np.full(self.shape, high, dtype=self.dtype)
        self._rng = _np.random.default_rng()

    def seed(self, seed=None):
        self._rng = _np.random.default_rng(seed)

    def sample(self):
        lo = _np.where(_np.isfinite(self.low), self.low, -1.0)
        hi = _np.where(_np.isfinite(self.high), self.high, 1.0)
        return self._rng.uniform(lo, hi).astype(self.dtype)

    def contains(self, x):
        x = _np.asarray(x)
        return x.shape == self.shape and bool(_np.all(x >= self.low) and _np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low.min()}, {self.high.max()}, {self.shape}, {self.dtype})"


def _box(low, high, shape):
    """Gymnasium's Box when Gymnasium is importable (Stable-Baselines3 and Gymnasium's wrappers
    check the space's type), erl2d's own Box otherwise."""
    try:
        import gymnasium
    except ImportError:
        return Box(low, high, shape, _np.float32)
    return gymnasium.spaces.Box(low, high, shape, _np.float32)


def _baseline():
    d = data_dir()
    if d is None:
        raise InputError("WalkerEnv: no body given, and no erl2d data folder (erl2d.data_dir()) holds the baseline "
                         "morphologies/antwalker.xml: pass a morphology file's path")
    return _os.path.join(d, "morphologies", "antwalker.xml")


class WalkerEnv:
    """The walker task on a body, with Gymnasium's API (Gymnasium itself is optional).

    WalkerEnv(body=None, config=None, render_mode=None): body is an erl2d.Body or a morphology
    file's path (None: the baseline, morphologies/antwalker.xml); config a TOML file ([sim],
    [env], [morph]) or None for the defaults; render_mode None or "rgb_array".

    reset(seed=None, options=None) -> (obs, info). With a seed, the reset noise is the stream
    `erl2d simulate --seed SEED` resets with; without, the next episode of the last seed (0 at first).
    step(action) -> (obs, reward, terminated, truncated, info): obs a float32 array of
    observation_space.shape, reward a float (a float32 value), terminated True when the health
    rule ends the episode ([env] terminate_when_unhealthy with a healthy_*_range; always False
    without one, the thesis' task), truncated True on the last step of env.episode_steps; info
    holds the torso's x, the steps done and whether the torso is healthy after the step.
    After terminated or truncated, call reset() (Gymnasium's contract).
    render(): with render_mode="rgb_array", the scene now as an H x W x 3 uint8 array, drawn as
    `erl2d replay`'s videos are (the camera follows the torso; its path, the time); None otherwise.
    trajectory_hash and episode_return are `erl2d simulate`'s hash and return of the episode so far.
    """

    metadata = {"render_modes": ["rgb_array"], "render_fps": 60}

    def __init__(self, body=None, config=None, render_mode=None):
        if render_mode not in (None, "rgb_array"):
            raise InputError(f"WalkerEnv: render_mode {render_mode!r}: None or 'rgb_array'")
        if body is None:
            body = _baseline()
        if not isinstance(body, Body):
            body = load_body(body, config)
        elif config is not None:
            raise InputError("WalkerEnv: give config to erl2d.load_body, or pass the morphology's path")
        self.body = body
        self.render_mode = render_mode
        self._env = _erl2d._Env(body, render_mode == "rgb_array")
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": round(self._env.fps)}
        self.observation_space = _box(-_np.inf, _np.inf, (self._env.obs_dim,))
        self.action_space = _box(-1.0, 1.0, (self._env.act_dim,))
        self.spec = None

    def reset(self, seed=None, options=None):
        if seed is not None:
            seed = int(seed)
            if seed < 0:
                raise InputError(f"WalkerEnv.reset: seed {seed} is negative (0 .. 2**64-1)")
            self.action_space.seed(seed)
        obs = self._env.reset(seed)
        return obs, {"x": self._env.x, "steps": 0}

    def step(self, action):
        return self._env.step(action)

    def render(self):
        return self._env.render()

    def close(self):
        pass

    @property
    def unwrapped(self):
        return self

    episode_steps = property(lambda self: self._env.episode_steps)
    steps = property(lambda self: self._env.steps)
    x = property(lambda self: self._env.x, doc="torso x, m (the fitness at an episode's end)")
    trajectory_hash = property(lambda self: self._env.trajectory_hash)
    episode_return = property(lambda self: self._env.episode_return)

    def __repr__(self):
        return f"erl2d.WalkerEnv({self.body.path!r}, obs {self.observation_space.shape}, act {self.action_space.shape})"


class VectorWalkerEnv:
    """n walker environments stepped together in C++ threads, with Gymnasium 1.0's vector API.

    VectorWalkerEnv(body=None, n=None, config=None, threads=None): body an erl2d.Body, a
    morphology's path (None: the baseline) or a list of them (one env each; n then defaults to
    its length); threads: how many stepping threads (default: one per env, at most the machine's
    cores). Every env computes exactly the bits of a single WalkerEnv on its body with its seed.

    reset(seed=None, options=None) -> (obs, infos): obs n x obs_dim float32; env i resets with
    seed[i] from a list, or seed + i from an int (Gymnasium's rule), or the next episode of its
    last seed with None. step(actions) -> (obs, rewards, terminated, truncated, infos), actions
    n x act_dim, rewards float32, the flags bool arrays, infos {"x", "steps", "healthy"} arrays.
    Autoreset as Gymnasium 1.0's default ("next step"): an env whose episode ended on one call
    is reset by the next, which ignores its action and returns its first observation with reward
    0 and both flags False. trajectory_hashes and episode_returns: each env's, as WalkerEnv's.
    """

    metadata = {"render_modes": [], "autoreset_mode": "NextStep"}

    def __init__(self, body=None, n=None, config=None, threads=None):
        bodies = list(body) if isinstance(body, (list, tuple)) else [body] * int(1 if n is None else n)
        if isinstance(body, (list, tuple)) and n is not None and int(n) != len(bodies):
            raise InputError(f"VectorWalkerEnv: n={n} and {len(bodies)} bodies")
        loaded, cache = [], {}
        for b in bodies:
            if b is None:
                b = _baseline()
            if not isinstance(b, Body):
                key = (_path(b), _path(config))
                if key not in cache:
                    cache[key] = load_body(b, config)
                b = cache[key]
            loaded.append(b)
        self.num_envs = len(loaded)
        t = threads if threads is not None else min(self.num_envs, _os.cpu_count() or 1)
        self._env = _erl2d._VectorEnv(loaded, int(t))
        self.single_observation_space = _box(-_np.inf, _np.inf, (self._env.obs_dim,))
        self.single_action_space = _box(-1.0, 1.0, (self._env.act_dim,))
        self.observation_space = _box(-_np.inf, _np.inf, (self.num_envs, self._env.obs_dim))
        self.action_space = _box(-1.0, 1.0, (self.num_envs, self._env.act_dim))

    def reset(self, seed=None, options=None):
        if seed is None:
            seeds = [None] * self.num_envs
        elif isinstance(seed, (list, tuple)):
            if len(seed) != self.num_envs:
                raise InputError(f"VectorWalkerEnv.reset: {len(seed)} seeds for {self.num_envs} envs")
            seeds = [None if s is None else int(s) for s in seed]
        else:
            seeds = [int(seed) + i for i in range(self.num_envs)]
        if any(s is not None and s < 0 for s in seeds):
            raise InputError("VectorWalkerEnv.reset: a seed is negative (0 .. 2**64-1)")
        obs = self._env.reset(seeds)
        return obs, {"steps": _np.zeros(self.num_envs, _np.int64)}

    def step(self, actions):
        return self._env.step(_np.asarray(actions, _np.float32))

    def close(self):
        pass

    trajectory_hashes = property(lambda self: self._env.trajectory_hashes)
    episode_returns = property(lambda self: self._env.episode_returns)

    def __repr__(self):
        return f"erl2d.VectorWalkerEnv({self.num_envs} envs, obs {self._env.obs_dim}, act {self._env.act_dim})"


class ActionStream:
    """The stream Policy.act(..., deterministic=False, rng=...) draws its actions from: erl2d's
    counter-based stream for action sampling, keyed by `seed` (the same seed, the same draws, on
    any machine)."""

    def __init__(self, seed):
        seed = int(seed)
        if seed < 0:
            raise InputError(f"ActionStream: seed {seed} is negative (0 .. 2**64-1)")
        self._native = _erl2d._ActionStream(seed)


class Policy:
    """A trained controller: generation G's individual from a run (Policy.load) or a policy file
    (Policy.load_file, written by save() or `erl2d export-policy`).

    Policy.load(run_dir, generation, individual=None, controller=None, trial=0): the controller as
    it stands at the end of generation G's evaluation (the state `erl2d replay` shows), recomputed
    from the run's snapshot of the start of G and checked: its learner hash equals the trial's
    record bit for bit (erl2d.RuntimeError if not). individual None: G's best.
    act(obs, deterministic=True): the mean action for a float32 observation of obs_dim values (the
    observation normalised with the learner's stored statistics, which stay frozen), bit for bit
    what the C++ learner computes; deterministic=False samples as the learner does, from
    rng=erl2d.ActionStream(seed). weights: the actor's and critic's layers as (W, b) arrays (W out
    x in), log_std, and the normaliser's obs_mean, obs_var and obs_count.
    """

    def __init__(self, native):
        self._native = native

    @classmethod
    def load(cls, run_dir, generation, individual=None, controller=None, trial=0):
        d = _path(run_dir)
        if not _os.path.exists(_os.path.join(d, "manifest.json")):
            d = _os.path.join(d, f"trial_{int(trial):02d}")
        return cls(_erl2d._Policy.from_run(d, int(generation), -1 if individual is None else int(individual),
                                           -1 if controller is None else int(controller)))

    @classmethod
    def load_file(cls, path):
        return cls(_erl2d._Policy.from_file(_path(path)))

    def save(self, path):
        """Writes the policy file (crash-safe); Policy.load_file reads it back bit for bit."""
        self._native.save(_path(path))

    def act(self, obs, deterministic=True, rng=None):
        return self._native.act(obs, bool(deterministic), None if rng is None else rng._native)

    weights = property(lambda self: self._native.weights)
    learner_hash = property(lambda self: self._native.learner_hash, doc="the learner hash of the results files")
    source = property(lambda self: self._native.source)
    individual = property(lambda self: self._native.individual)
    controller = property(lambda self: self._native.controller)
    obs_dim = property(lambda self: self._native.obs_dim)
    act_dim = property(lambda self: self._native.act_dim)
    episodes = property(lambda self: self._native.episodes, doc="episodes (PPO updates) it has learned from")
    config_toml = property(lambda self: self._native.config_toml)

    def __repr__(self):
        return f"erl2d.Policy({self.source!r}, obs {self.obs_dim}, act {self.act_dim}, hash {self.learner_hash})"


def simulate(body_path, steps=3000, actions="random", seed=7, config=None):
    """`erl2d simulate BODY --steps STEPS --actions ACTIONS --seed SEED --json`: the same dictionary
    (final_x, return, steps, hash, actions, seed), the same hash."""
    return _json.loads(_erl2d._simulate_json(_path(body_path), int(steps), str(actions), int(seed), _path(config)))


def train(body_path, episodes=10, seed=1, config=None, out=None):
    """`erl2d train BODY --episodes EPISODES --seed SEED --json`: the same dictionary (per episode
    the return, final_x and learner_hash; final_learner_hash). out=DIR keeps, as `--out DIR`
    does, DIR/train.csv and DIR/policy.bin, the learner (erl2d.Policy.load_file(DIR/policy.bin)
    acts with it), both rewritten after every episode."""
    return _json.loads(_erl2d._train_json(_path(body_path), int(episodes), int(seed), _path(config), _path(out)))


def _label(fn):
    """How errors name a Python function: "survivors() (tournament.py:20)"."""
    code = getattr(fn, "__code__", None)
    name = getattr(fn, "__name__", None)
    if code is None or name is None:
        return repr(fn)
    path = code.co_filename
    try:
        rel = _os.path.relpath(path)
        path = rel if not rel.startswith("..") else path
    except ValueError:
        pass
    return f"{name}() ({path}:{code.co_firstlineno})"


def _with_overrides(selection_override, call):
    """call() with the Python selections of selection_override standing in for the registered ones
    (an exception in one, or a bad return, is chained as the RuntimeError's __cause__)."""
    overrides = []
    try:
        for name, fn in dict(selection_override or {}).items():
            if not callable(fn):
                raise InputError(f"selection_override[{name!r}]: {fn!r} is not callable (a function survivors(pop, rng))")
            overrides.append(_erl2d._SelectionOverride(str(name), fn, _label(fn)))
        try:
            return call()
        except RuntimeError as e:
            cause = next((o.error for o in overrides if o.error is not None), None)
            if cause is None:
                raise
            raise RuntimeError(str(e)) from cause
    finally:
        for o in overrides:
            o.close()


def _finish(outcome):
    """The run folder of a run or resume, or erl2d.Stopped when a signal stopped it."""
    run_dir, complete, total, by_signal, message = outcome
    if complete < total and by_signal:
        raise Stopped(message, run_dir)
    return run_dir


def _count(name, value):
    if value is None:
        return None
    if isinstance(value, bool) or not isinstance(value, int):
        raise InputError(f"{name}={value!r}: must be a whole number")
    return value


def run(config, trials="0-1", threads=2, out=None, force=False, set=(), stop_after=None,  # noqa: A002
        stop_after_episodes=None, stop_after_seconds=None, parallel_trials=None, selection_override=None,
        resume=False, progress=None):
    """What `erl2d run CONFIG --trials TRIALS --threads THREADS [--out OUT] ...` does, through the
    library (exp/run.h) in this process with the GIL released. Returns the run folder (OUT, default
    runs/<config's name>). Ctrl-C stops it as it stops the command (every evaluation finishes its
    episode, snapshots written) and raises erl2d.Stopped; erl2d.resume(run_folder) continues. A
    stop asked for by stop_after* returns the run folder with the trials resumable.

    force=True deletes the trials' folders when they hold results; resume=True continues those with
    a snapshot and starts the others. progress: a function called with each event of the run, a
    dict with "event" one of "trial_started", "progress" (after every episode: trial, generation,
    episodes_done, episodes_total, trial_eta_s, run_eta_s, ...), "trial_finished" (complete,
    stopped, best_fitness, ...), "warning", "note"; an exception in it stops the run (snapshots
    written) and is raised.

    selection_override: {registered selection name: function survivors(pop, rng)}: for this run the
    function stands in for the C++ operator of that name, config unchanged (docs/course/python.md).
    It gets the population (erl2d.Individual: id, age, fitness) and the generation's selection stream
    (erl2d.SelectionStream: below(n)), and returns ascending indices into pop; an exception in it, or
    a bad return value, stops the run with erl2d.RuntimeError naming the function (the exception
    chained as its __cause__)."""
    overrides = [set] if isinstance(set, str) else [str(s) for s in set]
    return _finish(_with_overrides(selection_override, lambda: _erl2d._run(
        _path(config), str(trials), _count("threads", threads), _path(out), bool(force), bool(resume), overrides,
        _count("stop_after", stop_after), _count("stop_after_episodes", stop_after_episodes),
        _count("stop_after_seconds", stop_after_seconds), _count("parallel_trials", parallel_trials), progress)))


def resume(run_dir, threads=2, stop_after_seconds=None, selection_override=None, stop_after=None,
           stop_after_episodes=None, parallel_trials=None, progress=None):
    """What `erl2d resume RUN_DIR --threads THREADS` does, through the library in this process (as
    erl2d.run; a run made with a selection_override needs the same one to resume it the same).
    Returns RUN_DIR."""
    return _finish(_with_overrides(selection_override, lambda: _erl2d._resume(
        _path(run_dir), _count("threads", threads), _count("stop_after", stop_after),
        _count("stop_after_episodes", stop_after_episodes), _count("stop_after_seconds", stop_after_seconds),
        _count("parallel_trials", parallel_trials), progress)))


class CourseScore:
    """erl2d.grade's result: earned and points (of 100 for rules and trial), lost (the keys of the
    rules that lost points, then "trial"), report (the text `erl2d grade` prints), full_marks."""

    def __init__(self, report, earned, points, lost):
        self.report, self.earned, self.points, self.lost = report, earned, points, list(lost)

    @property
    def full_marks(self):
        return self.earned == self.points

    def __repr__(self):
        return f"CourseScore({self.earned}/{self.points}, lost={self.lost})"


def _course_file(*parts):
    """A course file of the checkout ($ERL2D_SOURCE_DIR), the installed data or the current folder
    (None when none has it)."""
    for root in (_os.environ.get("ERL2D_SOURCE_DIR"), data_dir(), _os.getcwd()):
        if root and _os.path.isfile(_os.path.join(root, *parts)):
            return _os.path.join(root, *parts)
    return None


def grade(survivors, rules=None, golden=None, config=None, trial=True, generations=None, threads=2,
          out=_os.path.join("out", "grade"), log=None, verbose=True, handout=None):
    """The course's grading (docs/course/python.md) of a Python tournament selection
    survivors(pop, rng): erl2d grade's rules and trial parts, computed by the same C++ grader.

    The rules (rules: docs/course/rules/tournament.csv by default): survivors runs on each synthetic
    population. The trial (unless trial=False): config (configs/course-assignment.toml, unchanged)
    runs as trial 0 into `out` with survivors standing in for the selection "tournament" (its
    output goes to `log`, default OUT.log), then is compared with golden
    (golden/course/tournament.csv); generations=N compares generations 0..N-1 only.
    Prints the report (unless verbose=False) and returns an erl2d.CourseScore. A run that fails
    (an exception in survivors, a bad return) raises erl2d.RuntimeError, as erl2d.run does, after
    printing the rules part's score per rule. The rules' words and advice are the Python track's
    (handout_python.csv beside the rules file) unless handout= names another table."""
    if not callable(survivors):
        raise InputError(f"erl2d.grade: {survivors!r} is not callable (a function survivors(pop, rng))")
    rules = _path(rules) if rules is not None else _course_file("docs", "course", "rules", "tournament.csv")
    if rules is None:
        raise InputError("erl2d.grade: no rules file found (docs/course/rules/tournament.csv): give rules=PATH, "
                         "run from the checkout or set ERL2D_SOURCE_DIR to it")
    # The rules' words and advice in Python's terms (the C++ track's are handout.csv).
    if handout is None:
        beside = _os.path.join(_os.path.dirname(rules), "handout_python.csv")
        handout = beside if _os.path.isfile(beside) else None
    trial_dir = ""
    run_error = None
    if trial:
        golden = _path(golden) if golden is not None else _course_file("golden", "course", "tournament.csv")
        config = _path(config) if config is not None else _course_file("configs", "course-assignment.toml")
        if golden is None or config is None:
            raise InputError("erl2d.grade: golden/course/tournament.csv or configs/course-assignment.toml not "
                             "found: give golden= and config=, run from the checkout or set ERL2D_SOURCE_DIR to it")
        out = _path(out)
        parent = _os.path.dirname(_os.path.abspath(out))
        _os.makedirs(parent, exist_ok=True)
        log = _path(log) or out + ".log"
        import sys
        sys.stdout.flush()
        sys.stderr.flush()
        saved = (_os.dup(1), _os.dup(2))
        try:
            with open(log, "w") as f:
                _os.dup2(f.fileno(), 1)
                _os.dup2(f.fileno(), 2)
                try:
                    run(config, trials="0", threads=threads, out=out, force=True,
                        stop_after=generations if generations else None,
                        selection_override={"tournament": survivors})
                except RuntimeError as e:
                    run_error = e
                finally:
                    sys.stdout.flush()
                    sys.stderr.flush()
                    _os.dup2(saved[0], 1)
                    _os.dup2(saved[1], 2)
        finally:
            _os.close(saved[0])
            _os.close(saved[1])
        trial_dir = _os.path.join(out, "trial_00")
    if run_error is not None:
        # The trial cannot be compared, but the rules can: their score per rule still comes first.
        report, _, _, _ = _erl2d._grade_course(survivors, _label(survivors), rules, "", "", 0, _path(handout))
        if verbose:
            print(report.rsplit("SCORE:", 1)[0], end="", flush=True)
        raise run_error
    report, earned, points, lost = _erl2d._grade_course(survivors, _label(survivors), rules, trial_dir,
                                                        _path(golden) if trial else "", int(generations or 0),
                                                        _path(handout))
    if verbose:
        print(report, end="", flush=True)
    return CourseScore(report, earned, points, lost)


def main(argv=None):
    """The erl2d command line in this process (python3 -m erl2d ARGS...); returns its exit code."""
    import sys
    return _erl2d._main(list(sys.argv[1:] if argv is None else argv))


class RunTables:
    """read_run's result: generations and episodes, pandas DataFrames with a trial column first."""

    def __init__(self, generations, episodes):
        self.generations = generations
        self.episodes = episodes

    def __iter__(self):
        return iter((self.generations, self.episodes))

    def __repr__(self):
        return f"RunTables(generations: {len(self.generations)} rows, episodes: {len(self.episodes)} rows)"


def read_run(run_dir):
    """generations.csv and episodes.csv of a run folder (every trial_KK/) or of one trial folder,
    as pandas DataFrames (RunTables: .generations, .episodes; unpacks as a pair), read by erl2d's
    own reader: fitness and final_x float32 and the returns float64 with the bits erl2d computed,
    hashes as their 16 hex digits, a `trial` column first. Needs pandas (python3-pandas)."""
    import pandas as pd
    trials = _erl2d._trial_folders(_path(run_dir))  # [(trial, folder)]: erl2d's own test of a trial folder

    def frame(reader, file_name, k, folder):
        path = _os.path.join(folder, file_name)
        if not _os.path.isfile(path):
            return None
        cols = reader(path)
        n = len(cols[0][1]) if cols else 0
        return pd.DataFrame({"trial": _np.full(n, k, dtype=_np.int64), **{name: values for name, values in cols}})

    def concat(frames):
        frames = [f for f in frames if f is not None]
        return pd.concat(frames, ignore_index=True) if frames else pd.DataFrame()

    return RunTables(concat(frame(_erl2d._read_generations, "generations.csv", k, d) for k, d in trials),
                     concat(frame(_erl2d._read_episodes, "episodes.csv", k, d) for k, d in trials))


def _libm_routed_calls():
    return _erl2d._libm_routed_calls()


# Gymnasium, when it is importable: gymnasium.make("erl2d/Walker-v0", body=PATH_OR_BODY, config=None).
try:
    import gymnasium as _gymnasium
except ImportError:
    _gymnasium = None
if _gymnasium is not None:
    from . import _gym  # noqa: F401  (registers erl2d/Walker-v0)


class Server:
    """A running `erl2d serve` page (erl2d.serve returns one): `url` (with the token when one
    is needed), `port`, `token`, and `stop()`. Also a context manager that stops on exit."""

    def __init__(self, native):
        self._native = native

    @property
    def url(self):
        return self._native.url

    @property
    def port(self):
        return self._native.port

    @property
    def token(self):
        return self._native.token

    @property
    def running(self):
        return self._native.running

    def stop(self):
        """Stops the server (a request being answered finishes first)."""
        self._native.stop()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.stop()

    def __repr__(self):
        return f"erl2d.Server({self.url!r})" if self.running else "erl2d.Server(stopped)"


def serve(run_dirs, port=8080, host="127.0.0.1", labels=None, token=False):
    """Starts erl2d serve's read-only page over run folders in the background and returns a
    Server: open `server.url` in a browser; `server.stop()` ends it. run_dirs: a folder or a
    list of them; labels: {NAME: DIR} groups for the comparison (erl2d serve --label NAME=DIR);
    port=0 picks a free port; a host other than 127.0.0.1 (or token=True) makes every request
    need the random token in `url`. The page only reads the folders (docs/serve.md); a run can
    go on in the same Python session (erl2d.run) while it is served."""
    if isinstance(run_dirs, (str, _os.PathLike)):
        run_dirs = [run_dirs]
    pairs = [(str(name), _path(d)) for name, d in (labels or {}).items()]
    return Server(_erl2d._Server([_path(d) for d in run_dirs], pairs, str(host), int(port), bool(token)))
