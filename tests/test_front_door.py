"""The front door: the installed wheel and its commands, the Python API, --help, the run's log,
and the learner contract that run.build, the trainer and evaluation read."""

from __future__ import annotations

import ast
import os
import re
import subprocess
import sys
import sysconfig
from pathlib import Path

import gymnasium as gym
import numpy as np
import pytest
import threadpoolctl
import yaml
from omegaconf import OmegaConf

import rlcore
from rlcore.algos import ALGORITHMS
from rlcore.algos.base import EpisodicLearner, StepLearner, check_learner_fits_env
from rlcore.config import ENVIRONMENTS, register_schemas, validate
from rlcore.episode import run_episode
from rlcore.errors import ConfigError
from rlcore.run import build
from rlcore.trainer import EVAL_SEED_OFFSET

from .conftest import ROOT, read_summary, train, train_in_process

TINY_CMAES = ["algo=cmaes", "trainer.max_episodes=16", "trainer.rollout_workers=1", "trainer.progress=false"]


# -- the installed wheel -----------------------------------------------------------------------
def test_the_wheel_installs_and_trains_from_any_directory(tmp_path):
    """``pip install <wheel>`` (no editable source tree), then ``rlcore-train`` and ``python -m
    rlcore`` from a directory whose own ``envs/`` package would shadow a top-level one."""
    subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "-q",
            "--no-deps",
            "--no-build-isolation",
            "-w",
            tmp_path / "wheel",
            ROOT,
        ],
        check=True,
        capture_output=True,
    )
    (wheel,) = (tmp_path / "wheel").glob("rlcore-*.whl")
    venv = tmp_path / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", venv], check=True)
    python = venv / "bin" / "python"
    site = subprocess.run(
        [python, "-c", "import sysconfig; print(sysconfig.get_paths()['purelib'])"], capture_output=True, text=True
    ).stdout.strip()
    # The dependencies (and pip) come from this environment, after the new venv's own packages.
    Path(site, "_dependencies.pth").write_text(sysconfig.get_paths()["purelib"] + "\n")
    subprocess.run([python, "-m", "pip", "install", "-q", "--no-deps", "--no-index", wheel], check=True)

    elsewhere = tmp_path / "elsewhere"
    (elsewhere / "envs").mkdir(parents=True)
    (elsewhere / "envs" / "__init__.py").write_text("raise ImportError('a user package named envs')\n")
    environment = {key: value for key, value in os.environ.items() if key != "PYTHONPATH"}
    for name, command in (("script", [venv / "bin" / "rlcore-train"]), ("module", [python, "-m", "rlcore"])):
        run_dir = elsewhere / name
        result = subprocess.run(
            [*command, *TINY_CMAES, f"hydra.run.dir={run_dir}"],
            cwd=elsewhere,
            capture_output=True,
            text=True,
            env=environment,
        )
        assert result.returncode == 0, result.stderr
        summary = read_summary(run_dir)
        assert summary["total_episodes"] == 16 and summary["commit"] == "unknown"  # not a source tree
        assert "final greedy return" in (run_dir / "train.log").read_text()
    where = subprocess.run(
        [python, "-c", "import rlcore.envs, rlcore.configs; print(rlcore.envs.__file__, rlcore.configs.__file__)"],
        cwd=elsewhere,
        capture_output=True,
        text=True,
    ).stdout.split()
    assert all(path.startswith(site) for path in where)


# -- the Python API ----------------------------------------------------------------------------
def greedy_returns(policy, experiment, episodes: int) -> list[float]:
    """The trainer's evaluation, replayed: greedy episodes from its fixed start states."""
    env = gym.make(experiment.env.id, **experiment.env.make_kwargs())
    returns = []
    for k in range(episodes):
        policy.reset()
        returns.append(run_episode(env, policy, experiment.seed + EVAL_SEED_OFFSET + k).episode_return)
    env.close()
    return returns


@pytest.mark.parametrize(
    "overrides",
    [
        ["algo=cmaes", "trainer.max_episodes=24", "trainer.rollout_workers=1"],  # episodic
        ["algo=qlearning", "env=gridworld", "env.size=5", "trainer.max_episodes=30"],  # step-based
    ],
)
def test_train_then_load_replays_the_final_evaluation(overrides, tmp_path):
    result = rlcore.train(*overrides, "trainer.progress=false", seed=2, run_dir=tmp_path / "run")
    assert result.run_dir == tmp_path / "run"
    assert result.summary["seed"] == 2 and result.summary["rlcore_version"] == rlcore.__version__
    assert result.summary["total_episodes"] == read_summary(result.run_dir)["total_episodes"]
    assert "final greedy return" in (result.run_dir / "train.log").read_text()
    saved = yaml.safe_load((result.run_dir / ".hydra" / "overrides.yaml").read_text())
    assert "seed=2" in saved and not any(o.startswith("hydra.") for o in saved)

    # trainer.torch_threads=1 holds numpy's BLAS to one thread too (its default here: one per CPU)
    assert all(pool["num_threads"] == 1 for pool in threadpoolctl.threadpool_info())

    policy = rlcore.load(result.run_dir)
    experiment, _ = rlcore.api.load_run(str(result.run_dir))  # a str path as well as a Path
    returns = greedy_returns(policy, experiment, experiment.trainer.eval_episodes)
    assert np.mean(returns) == pytest.approx(result.summary["final_eval_return"], abs=1e-9)


@pytest.mark.parametrize(
    "overrides",
    [
        ["algo=cmaes", "trainer.max_episodes=24", "trainer.rollout_workers=1"],  # numpy, cma
        ["experiment=nfq_cartpole", "algo.q_iterations=2", "algo.max_epochs=20", "trainer.max_episodes=20"],  # torch
    ],
    ids=["episodic", "step-based"],
)
def test_the_api_makes_the_cli_run_number_for_number(overrides, tmp_path):
    """Same seed, same numbers: in two processes, and whether the run starts from the CLI (users,
    the benchmarks) or from the API in a process that has run other tests before (the learning
    tests, conftest.train_in_process)."""
    train(tmp_path / "cli", *overrides, "seed=2")
    train_in_process(tmp_path / "api", *overrides, "seed=2")
    keys = ("episodes_to_solve", "total_episodes", "total_steps", "final_eval_return")
    cli, api = read_summary(tmp_path / "cli"), read_summary(tmp_path / "api")
    assert {k: api[k] for k in keys} == {k: cli[k] for k in keys}

    def learning_rows(run_dir):
        rows = (run_dir / "metrics.csv").read_text().splitlines()
        return [row for row in rows if ",time/fps," not in row]  # the one wall-clock metric

    assert learning_rows(tmp_path / "api") == learning_rows(tmp_path / "cli")


def test_train_takes_keyword_overrides_and_resumes_nothing_twice(tmp_path):
    kwargs = {"algo": "cmaes", "trainer.max_episodes": 8, "trainer.rollout_workers": 1, "trainer.progress": False}
    first = rlcore.train(run_dir=tmp_path / "run", **kwargs)
    again = rlcore.train(run_dir=tmp_path / "run", **kwargs)  # finished: summary.json is read, not rerun
    assert again.summary == first.summary and first.summary["total_episodes"] == 8


@pytest.mark.parametrize(
    "overrides,error,message",
    [
        (["algo.gamma=2"], ConfigError, "algo.gamma=2.0 is not allowed; 0 < gamma <= 1"),
        (["algo=foo"], rlcore.BadInput, "algo=foo is not available; choose one of: actor_critic,"),
        (["seed=0,1"], rlcore.BadInput, "seed=0,1 is a sweep"),
        (["hparams_search=cmaes_optuna"], rlcore.BadInput, "run it with -m"),
        (["algo=nfq", "env=gridworld"], ConfigError, "algo=nfq needs continuous observations"),
        ([42], rlcore.BadInput, "42 is not an override; write key=value strings"),
        (["-m", "seed=0,1"], rlcore.BadInput, "-m is a flag of train.py, not an override"),
        (["--help"], rlcore.BadInput, "--help is a flag of train.py"),
    ],
)
def test_train_raises_the_cli_one_line_error_and_writes_nothing(overrides, error, message, tmp_path):
    with pytest.raises(error) as raised:
        rlcore.train(*overrides, run_dir=tmp_path / "run")
    assert message in str(raised.value) and "\n" not in str(raised.value)
    assert not (tmp_path / "run").exists()


def test_load_names_what_a_run_dir_lacks(tmp_path):
    with pytest.raises(rlcore.BadInput, match="has no .hydra/config.yaml"):
        rlcore.load(tmp_path)
    for call in (rlcore.load, lambda run_dir: rlcore.train("algo=cmaes", run_dir=run_dir)):
        with pytest.raises(rlcore.BadInput, match="run_dir=123 is not allowed; a path"):
            call(123)
    assert not (Path.cwd() / "123").exists()


# -- the command line ----------------------------------------------------------------------------
def test_help_lists_groups_main_keys_and_examples():
    result = subprocess.run([sys.executable, "train.py", "--help"], cwd=ROOT, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    help_text = result.stdout
    for group in ("algo", "env", "trainer", "experiment", "hparams_search", "bocsi_csato"):
        options = sorted(p.stem for p in (ROOT / "configs" / group).glob("*.yaml"))
        assert f"{group}: {', '.join(options)}" in help_text
    assert "schema" not in help_text.split("== Main keys")[0]
    trainer_yaml = (ROOT / "configs" / "trainer" / "default.yaml").read_text()
    for key, comment in re.findall(r"^(\w+): \S+ +# (.*)$", trainer_yaml, re.M):
        assert re.search(rf"trainer\.{key} +{re.escape(comment)}", help_text), key
    for key in ("seed", "optimized_metric", "seeds_per_job"):
        assert f"{key}=" in help_text
    assert len(re.findall(r"^ +python train\.py ", help_text, re.M)) >= 3


def test_help_shows_this_commands_config_and_refuses_bad_input_in_one_line(capsys):
    from rlcore.cli import preflight

    for argv, algo in (
        (["algo=cmaes", "env=standup", "--help"], "cmaes"),
        (["-m", "algo=fd,cmaes", "env=standup", "-h"], "fd"),
    ):
        with pytest.raises(SystemExit) as exit_info:
            preflight(argv)  # a sweep's help shows its first combination
        assert exit_info.value.code == 0
        shown = capsys.readouterr().out.split("== This command's config ==")[1].split("Examples:")[0]
        config = yaml.safe_load(shown)
        assert (config["algo"]["name"], config["env"]["id"]) == (algo, "rlcore/StandUp-v0")
    for bad, message in (
        ("algo=nope", "algo=nope is not available"),
        ("algo=3", "algo takes an option's name"),
        ("=3", "=3 is not an override"),
        ("algo=[a", "no viable alternative"),
        ("algo.critic_hidden.foo=1", "algo.critic_hidden is a list"),
    ):
        with pytest.raises(SystemExit) as exit_info:
            preflight([bad, "--help"])
        assert exit_info.value.code == 2
        err = capsys.readouterr().err
        assert err.count("\n") == 1 and err.startswith("error: ") and message in err, err


def test_run_messages_go_to_train_log_and_plainly_to_the_console(run_dir):
    result = train(run_dir, *TINY_CMAES)
    assert "not solved; final greedy return" in result.stdout or "solved after" in result.stdout
    assert "[INFO]" not in result.stdout  # the console shows the messages as they are
    log = (run_dir / "train.log").read_text()
    assert re.search(r"\]\[rlcore\.run\]\[INFO\] - (not )?solved", log)
    summary = read_summary(run_dir)
    assert summary["rlcore_version"] == rlcore.__version__
    assert re.fullmatch(r"[0-9a-f]{7,}(-dirty)?", summary["commit"])


def test_no_preset_switches_to_multirun():
    """Hydra 1.4 refuses ``hydra.mode`` in a preset: a sweep takes -m on the command line."""
    for path in (ROOT / "configs").rglob("*.yaml"):
        node = yaml.safe_load(path.read_text()) or {}
        assert "mode" not in (node.get("hydra") or {}), path


# -- the learner contract ----------------------------------------------------------------------
@pytest.mark.parametrize("name", sorted(ALGORITHMS))
def test_every_learner_declares_its_kind_and_needs(name):
    learner, _ = ALGORITHMS[name]
    assert issubclass(learner, (StepLearner, EpisodicLearner))
    assert learner.kind in ("step", "episodic")
    assert learner.actions in ("discrete", "continuous")
    assert learner.observations in ("continuous", "any")
    assert learner.env_model in ("required", "optional", "none")


def test_nothing_probes_a_learner_for_methods():
    """The declarations are read, not guessed: no hasattr / getattr on a learner's methods."""
    for path in [*(ROOT / "rlcore").rglob("*.py"), ROOT / "scripts" / "evaluate.py"]:
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) in ("hasattr", "getattr"):
                probed = node.args[1].value if isinstance(node.args[1], ast.Constant) else None
                assert probed not in ("ask", "tell", "start_episode", "uses_env_model"), f"{path}: {probed}"


ENV_SETTINGS = [["env=cartpole"], ["env=cartpole", "env.actions=discrete"], ["env=gridworld"], ["env=standup"]]


@pytest.mark.parametrize("env_overrides", ENV_SETTINGS, ids=lambda o: "-".join(o))
def test_every_learner_env_pair_builds_or_is_refused_by_its_declaration(env_overrides):
    """Every algorithm on every env: it builds, or one ConfigError says why -- never another error.
    Where the declarations rule the env out, that is the error."""
    from hydra import compose, initialize_config_dir

    from rlcore.cli import CONFIG_DIR

    register_schemas()
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        for name in sorted(ALGORITHMS):
            cfg = compose("train", overrides=[f"algo={name}", *env_overrides])
            try:
                experiment = validate(cfg)
                train_env, eval_env, _ = build(experiment)
                train_env.close()
                eval_env.close()
                built = True
            except ConfigError as error:
                assert "\n" not in str(error)
                built = False
            env = gym.make(cfg.env.id, **OmegaConf.to_object(cfg.env).make_kwargs())
            try:
                check_learner_fits_env(ALGORITHMS[name][0], name, env)
                declared_fit = True
            except ConfigError:
                declared_fit = False
            env.close()
            assert built <= declared_fit, name  # nothing the declarations refuse gets built


def test_environments_keep_their_ids():
    assert {config().id for config in ENVIRONMENTS.values()} <= set(gym.registry)
