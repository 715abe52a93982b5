"""Config composition, schema defaults, and the one-line errors for bad input."""

from __future__ import annotations

import dataclasses
import sys

import pytest
from hydra import compose, initialize_config_dir
from omegaconf import OmegaConf

from rlcore.algos import ALGORITHMS
from rlcore.cli import CONFIG_DIR, normalise_command_line, preflight
from rlcore.config import ENVIRONMENTS, TrainerConfig, register_schemas, validate
from rlcore.run import build

from .conftest import FORKSERVER, ROOT

register_schemas()

VALID = [
    ["algo=nfqca", "env=cartpole"],
    ["algo=nfqca", "env=cartpole", "env.task=swingup"],
    ["algo=nfq", "env=cartpole", "env.actions=discrete"],
    ["experiment=nfq_cartpole"],
    ["algo=fd"],
    ["algo=pgpe", "algo.policy=mlp"],
    ["algo=cmaes", "env.task=swingup", "algo.policy=mlp", "algo.hidden=[8,8]"],
    ["algo=reinforce", "algo.exploration=sde"],
    ["algo=enac"],
    ["algo=npg", "algo.policy=mlp"],
    *[
        [f"algo={algo}", "env=gridworld"]
        for algo in ("value_iteration", "policy_iteration", "mc", "sarsa", "qlearning")
    ],
    ["algo=qlearning", "env=gridworld", "env.size=3", "env.slip=0.2", "env.task=anywhere"],
    ["experiment=qlearning_cartpole"],
    *[["experiment=qlearning_cartpole", f"algo={algo}"] for algo in ("mc", "sarsa")],
    ["experiment=lspi_cartpole"],
    ["experiment=actor_critic_cartpole"],
    ["algo=actor_critic"],
    ["experiment=hierarchical_standup"],
    ["experiment=hierarchical_standup_demo"],
    ["experiment=cmaes_standup"],
    ["experiment=nfqca_standup"],
    ["algo=nfqca", "env=standup"],
    ["algo=cmaes", "env=standup", "algo.policy=mlp"],
    *[[f"experiment={algo}_ball_in_cup"] for algo in ("power", "cmaes", "fd", "enac")],
    *[[f"algo={algo}", "env=ball_in_cup", "algo.policy=dmp"] for algo in ("fd", "cmaes", "pgpe", "reinforce", "enac")],
    ["algo=power", "algo.policy=linear"],
    ["experiment=lspi_bicycle"],
    *[[f"experiment={algo}_ball_in_cup_noisy"] for algo in ("power", "cmaes", "fd", "enac")],
    ["experiment=lspi_bicycle", "env.task=balance"],
]


def composed(overrides: list[str]):
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        return compose("train", overrides=overrides)


@pytest.mark.parametrize("overrides", VALID)
def test_every_algo_env_pair_composes_and_builds(overrides):
    experiment = validate(composed(overrides))
    env, eval_env, algo = build(experiment)
    obs, _ = env.reset(seed=0)
    if algo.kind == "episodic":  # episodic policy search: a population of parameter vectors
        assert all(task.theta.shape == (algo.layout.size,) for task in algo.ask())
    else:
        env.step(algo.act(obs, explore=True))


def test_default_experiment_is_nfqca_on_the_balance_task():
    experiment = validate(composed([]))
    assert experiment.algo.name == "nfqca"
    assert (experiment.env.name, experiment.env.task, experiment.env.actions) == ("cartpole", "balance", "continuous")


def yaml_values(group: str, name: str) -> dict:
    node = OmegaConf.load(CONFIG_DIR / group / f"{name}.yaml")
    return {key: value for key, value in OmegaConf.to_container(node).items() if key != "defaults"}


SCHEMAS = [("algo", name, config) for name, (_, config) in ALGORITHMS.items()]
SCHEMAS += [("env", name, config) for name, config in ENVIRONMENTS.items()]
SCHEMAS += [("trainer", "default", TrainerConfig)]


@pytest.mark.parametrize("group,name,schema", SCHEMAS)
def test_yaml_files_state_the_schema_defaults(group, name, schema):
    """The YAML files document the defaults; they must not drift from the dataclasses."""
    defaults = dataclasses.asdict(schema())
    values = yaml_values(group, name)
    assert values == {key: defaults[key] for key in values}
    assert set(defaults) - set(values) <= {"name", "id"}


BAD_INPUT = [
    (["algo=foo"], "algo=foo is not available; choose one of: actor_critic, cmaes, "),
    (["env=bar"], "env=bar is not available; choose one of: ball_in_cup, bicycle, cartpole, gridworld, polecar,"),
    (["experiment=nope"], "experiment=nope is not available"),
    (["algo.foo=1"], "unknown key 'algo.foo'; allowed keys: gamma,"),
    (["+algo.foo=1"], "unknown key 'algo.foo'; allowed keys: gamma,"),
    (["foo=1"], "unknown key 'foo'; allowed keys: algo, env, trainer, seed"),
    (["--cfg", "hydra", "--resolve"], "--cfg hydra --resolve cannot resolve the run dir's ${algo.name}"),
    (  # a preset's key that the chosen env lacks (it ended in a traceback)
        ["experiment=lspi_cartpole", "env=polecar"],
        "experiment=lspi_cartpole sets env.train_start_spread, which env=polecar does not have; allowed keys: task,",
    ),
    (["experiment=nfqca_swingup", "env=standup"], "sets env.observation, which env=standup does not have"),
    (["algo.gamma=abc"], "algo.gamma='abc' is not allowed; expected a value of type float"),
    (["trainer.max_episodes=1.5"], "trainer.max_episodes=1.5 is not allowed; expected a value of type integer"),
    (["algo.gamma=1.5"], "algo.gamma=1.5 is not allowed; 0 < gamma <= 1"),
    (["env=polecar", "env.timestep=0.003"], "env.timestep=0.003 is not allowed; a physics step in s that divides"),
    (["algo.gamma=0"], "algo.gamma=0.0 is not allowed; 0 < gamma <= 1"),
    (["algo.critic_epochs=0"], "algo.critic_epochs=0 is not allowed; critic_epochs >= 1"),
    (["algo.exploration_noise=-0.1"], "algo.exploration_noise=-0.1 is not allowed"),
    (["experiment=nfq_cartpole", "algo.epsilon=2"], "algo.epsilon=2.0 is not allowed; 0 <= epsilon <= 1"),
    (["experiment=nfq_cartpole", "algo.optimizer=adam"], "algo.optimizer='adam' is not allowed; one of ['rprop',"),
    (["trainer.max_episodes=-1"], "trainer.max_episodes=-1 is not allowed; max_episodes >= 1"),
    (["seed=-3"], "seed=-3 is not allowed; seed >= 0"),
    (["env.task=fly"], "env.task='fly' is not allowed; one of ['balance', 'swingup']"),
    (
        ["algo=nfq"],
        "env.actions='continuous' is not allowed; algo=nfq needs discrete actions: use env.actions=discrete",
    ),
    (["env.actions=discrete"], "algo=nfqca needs continuous actions"),
    (["env.actions=discrete", "env.discrete_forces=[20,0]"], "forces within the motor's +-10 N"),
    (["-m", "seed=1,2", "algo=nfqca,foo"], "algo=foo is not available"),
    (["seed=1,2"], "seed=1,2 is a sweep: Hydra takes sweeps on the command line only with -m"),
    (["-m", "seed=range(3)", "algo.gamma=0.9,1.5"], "algo.gamma=1.5 is not allowed; 0 < gamma <= 1"),
    (["hparams_search=nope"], "hparams_search=nope is not available; choose one of: cmaes_optuna, nfqca_optuna"),
    (["bocsi_csato=xx"], "bocsi_csato=xx is not available; choose one of: ea, fd, ng, ng_gaussian, ql, vp, vp_plain"),
    (
        ["-m", "hparams_search=cmaes_optuna", "hydra.sweeper.params.algo.foo=interval(1,2)"],
        "unknown key 'algo.foo'; allowed keys: policy, hidden,",
    ),
    (["-m", "hparams_search=nfqca_optuna", "algo=fd"], "unknown key 'algo.gamma'; allowed keys: policy, hidden,"),
    (["hparams_search=nfqca_optuna"], "this config declares a sweep (hydra.sweeper.params: algo.gamma,"),
    (["experiment=bocsi_csato"], "run it with -m: python train.py -m experiment=bocsi_csato"),
    (["-m", "hparams_search=nfqca_optuna", "hydra.sweeper.params.algo.gamma=interval(0.5,2)"], "algo.gamma=2.0 is"),
    (["-m", "hparams_search=cmaes_optuna", "hydra.sweeper.params.algo.population=interval(4,8)"], "type integer"),
    (["hydra/launcher=ray"], "hydra/launcher=ray is not available; choose one of: basic, joblib, slurm,"),
    (["-m", "hydra/sweeper=ax"], "hydra/sweeper=ax is not available; choose one of: basic, optuna"),
    (["experiment=bocsi_csato", "hydra.sweeper.params.bocsi_csato=ql,xx"], "is a sweep"),
    (  # jobs of 10 seeds each that would run seeds 1001-1009 twice
        ["-m", "experiment=bocsi_csato", "bocsi_csato=ql", "env=polecar", "seed=1000,1001"],
        "seed=1001 is not allowed in this sweep: with seeds_per_job=10 the job of seed=1000 runs seeds 1000-1009 "
        "already; step the swept seeds by seeds_per_job, e.g. seed=range(1000,1040,10)",
    ),
    (["-m", "experiment=bocsi_csato", "hydra.sweeper.params.bocsi_csato=ql,xx"], "bocsi_csato=xx is not available"),
    (["seeds_per_job=0"], "seeds_per_job=0 is not allowed; seeds_per_job >= 1"),
    # the edges: seeds numpy cannot take, empty sweeps, group overrides that are no names, keys set
    # by the group files, settings into a list by name, non-finite numbers, argparse's errors
    (["seed=4294967296"], "seed=4294967296 is not allowed; seed + seeds_per_job - 1 <= 4294967295"),
    (["seed=4294967295", "seeds_per_job=2"], "seed + seeds_per_job - 1 <= 4294967295"),
    (["seed=" + "9" * 2000], "(numpy's seed range)"),
    (["trainer.torch_threads=" + "9" * 30], "trainer.torch_threads=" + "9" * 30 + " is not allowed; at most the"),
    (["trainer.rollout_workers=100000"], "trainer.rollout_workers=100000 is not allowed; at most 1024"),
    (["-m", "seed=range(0)"], "seed=range(0) is a sweep over no values"),
    # 68 combinations, beyond the 64 checked one by one: the pairs off the diagonal are checked too
    (["-m", "seed=range(17)", "env=cartpole,gridworld", "algo=cmaes,value_iteration"], "is not allowed; algo="),
    (["-m", "seed=range(0,10,0)"], "seed=range(0,10,0) is not a sweep Hydra can expand"),
    (["algo=null"], "algo=null is not allowed; algo takes an option's name: choose one of: actor_critic,"),
    (["env=1"], "env=1 is not allowed; env takes an option's name"),
    (["=1"], "=1 is not an override: write key=value"),
    (["algo.critic_hidden.foo=1"], "algo.critic_hidden is a list: set it whole"),
    (["env.id=foo"], "env.id='foo' is not allowed; env=cartpole is rlcore/CartPole-v0"),
    (["env.id=CartPole-v1"], "env.id='CartPole-v1' is not allowed"),
    (["env.name=gridworld"], "env.name='gridworld' is not allowed; choose the env with env=<name>"),
    (["algo.name=nfq"], "algo.name='nfq' is not allowed; choose the algorithm with algo=<name>"),
    (["--cfg", "job", "algo=foo"], "algo=foo is not available"),
    (["-m", "algo=cmaes", "--cfg", "job"], "only one of --run, --multirun (-m), --cfg, --info and --shell-completion"),
    (["--foo"], "unrecognized arguments: --foo (usage: python train.py [-m] [key=value ...]"),
    (["algo=cmaes", "algo.sigma0=inf"], "algo.sigma0=inf is not allowed; a finite number"),
    (["algo=actor_critic", "algo.actor_learning_rate=inf"], "algo.actor_learning_rate=inf is not allowed"),
    (["algo=qlearning", "env=gridworld", "algo.initial_q=nan"], "algo.initial_q=nan is not allowed"),
    (["algo=actor_critic", "algo.low=[-inf,-1,-1,-1]"], "algo.low=[-inf, -1.0, -1.0, -1.0] is not allowed"),
    (["algo=lspi", "env.actions=discrete", "algo.widths=[inf,inf,inf,inf]"], "algo.widths=[inf, inf, inf, inf]"),
    (["algo=nfq", "env=gridworld"], "algo=nfq needs continuous observations; rlcore/GridWorld-v0 has discrete"),
    (["algo=lspi", "env=gridworld"], "algo=lspi needs continuous observations"),
    (["trainer.eval_success_threshold=0"], "trainer.eval_success_threshold=0.0 is not allowed; 0 < eval_success"),
    (["trainer.eval_success_threshold=1.5"], "trainer.eval_success_threshold=1.5 is not allowed; 0 < eval_success"),
    (
        ["algo=lspi", "env=bicycle"],
        "algo.centres=[3, 3, 3, 3] is not allowed; one centre count per observation dimension (6)",
    ),
    (
        ["experiment=lspi_cartpole", "algo.basis=bicycle"],
        "the bicycle's features need its 6 observations (env=bicycle)",
    ),
    (["experiment=lspi_bicycle", "algo.basis=tiles"], "algo.basis='tiles' is not allowed; one of ['rbf', 'bicycle']"),
    (["env=bicycle", "env.actions=continuous"], "env.actions='continuous' is not allowed; the bicycle has discrete"),
    (["env=bicycle", "env.task=swingup"], "env.task='swingup' is not allowed; one of ['balance', 'goal']"),
    (["experiment=lspi_bicycle", "env.train_start_spread=[1,2]"], "env.train_start_spread=[1.0, 2.0] is not allowed"),
    (["experiment=lspi_bicycle", "env.train_max_episode_steps=-1"], "train_max_episode_steps >= 0"),
    # run and sweep dirs that cannot be made, checked before anything is written; Optuna's settings
    (["hydra.run.dir=${oops}"], "hydra.run.dir cannot be resolved: Interpolation key 'oops' not found"),
    (
        ["hydra.run.dir=/proc/rlcore/run"],
        "hydra.run.dir=/proc/rlcore/run is not allowed; no folder can be made in /proc",
    ),
    (["-m", "seed=0,1", "hydra.sweep.dir=/proc/rlcore"], "hydra.sweep.dir=/proc/rlcore is not allowed; no folder"),
    (["hydra.run.dir=pyproject.toml/run"], "pyproject.toml is a file, not a folder"),
    (["hydra.run.dir=runs/" + "a" * 300], "a name in it is longer than 255 bytes"),
    (["-m", "hparams_search=nfqca_optuna", "hydra.sweeper.n_trials=-1"], "hydra.sweeper.n_trials=-1 is not allowed"),
    (["-m", "hparams_search=cmaes_optuna", "hydra.sweeper.direction=sideways"], "minimize or maximize"),
    # beyond 64 combinations every pair of two swept groups' options is still checked
    (
        ["-m", "seed=range(17)", "env=gridworld,cartpole", "algo=value_iteration,nfqca"],
        "algo=nfqca needs continuous actions",
    ),
    # sizes the machine cannot hold, estimated before anything is allocated
    (["algo=nfqca", "algo.critic_hidden=[100000,100000]"], "algo.critic_hidden=[100000, 100000] is not allowed; with"),
    (["experiment=qlearning_cartpole", "algo.bins=[100000,100000,100000,100000]"], "algo.bins=[100000, 100000,"),
    (["algo=lspi", "env.actions=discrete", "algo.centres=[1000,1000,1000,1000]"], "algo.centres=[1000, 1000,"),
    (["algo=value_iteration", "env=gridworld", "env.size=100000"], "env.size=100000 is not allowed; with the other"),
    (["algo=cmaes", "algo.population=1000000000000"], "algo.population=1000000000000 is not allowed; with"),
    (["experiment=power_ball_in_cup", "algo.population=" + "1" * 30], "1" * 30 + " is not allowed; with the"),
    (["experiment=power_ball_in_cup", "algo.basis_functions=100000"], "about 671 GiB, more than the"),
    (["algo=cmaes", "algo.policy=mlp", "algo.hidden=[100000,100000]"], "algo.hidden=[100000, 100000] is not allowed"),
    (["hparams_search=cmaes_optuna", "hydra/launcher=basic"], "Key 'n_jobs' not in 'BasicLauncherConf'"),
    (["algo=cmaes", "algo.population=1"], "algo.population=1 is not allowed; population >= 2"),
    (["algo=cmaes", "algo.sigma0=0"], "algo.sigma0=0.0 is not allowed; sigma0 > 0"),
    (["algo=pgpe", "algo.population=7"], "algo.population=7 is not allowed; an even number >= 2 (symmetric pairs)"),
    (["algo=pgpe", "algo.sigma0=-1"], "algo.sigma0=-1.0 is not allowed; sigma0 > 0"),
    (["algo=fd", "algo.perturbation=0"], "algo.perturbation=0.0 is not allowed; perturbation > 0"),
    (["algo=fd", "env.actions=discrete"], "algo=fd needs continuous actions"),
    (["algo=reinforce", "algo.sigma0=0"], "algo.sigma0=0.0 is not allowed; sigma0 > 0"),
    (["algo=enac", "algo.exploration=ou"], "algo.exploration='ou' is not allowed; one of ['gaussian', 'sde']"),
    (["algo=enac", "algo.estimator=fisher"], "unknown key 'algo.estimator'; allowed keys: policy, hidden"),
    (["algo=npg", "algo.population=1"], "algo.population=1 is not allowed; population >= 2"),
    (["trainer.rollout_workers=0"], "trainer.rollout_workers=0 is not allowed; rollout_workers >= 1"),
    (
        ["algo=qlearning", "env.actions=discrete"],
        "algo.bins=[] is not allowed; algo=qlearning needs a discrete observation space or a state discretizer: "
        "set algo.bins, algo.low and algo.high (4 values each)",
    ),
    (["algo=sarsa", "env=gridworld", "algo.bins=[0]", "algo.low=[0]", "algo.high=[1]"], "algo.bins=[0] is not allowed"),
    (["experiment=qlearning_cartpole", "algo.bins=[3,0,3,6]"], "at least 1 bin per state dimension"),
    (["experiment=qlearning_cartpole", "algo.low=[0]"], "algo.low=[0.0] is not allowed; one value per entry of bins"),
    (["algo=mc", "env=gridworld", "algo.bins=[3]", "algo.low=[0]", "algo.high=[1]"], "no discretizer for a discrete"),
    (["algo=qlearning", "env=cartpole"], "algo=qlearning needs discrete actions: use env.actions=discrete"),
    (["algo=value_iteration"], "algo=value_iteration needs the env's transition tables: use env=gridworld"),
    (["algo=policy_iteration", "env=gridworld", "algo.gamma=1"], "0 < gamma < 1"),
    (["algo=qlearning", "env=gridworld", "algo.learning_rate=0"], "algo.learning_rate=0.0 is not allowed"),
    (
        ["algo=mc", "env=gridworld", "algo.step_size=average"],
        "algo.step_size='average' is not allowed; one of ['forgetting', 'constant', 'sample_average']",
    ),
    (["env=gridworld", "env.slip=1.5"], "env.slip=1.5 is not allowed; 0 <= slip <= 1"),
    (["env=gridworld", "env.actions=continuous"], "the gridworld has discrete actions only"),
    (["algo=lspi"], "algo=lspi needs discrete actions: use env.actions=discrete"),
    (["algo=actor_critic", "env.actions=discrete"], "algo=actor_critic needs continuous actions"),
    (["experiment=lspi_cartpole", "algo.centres=[3,0,3,3]"], "at least 1 centre per state dimension"),
    (["algo=actor_critic", "algo.widths=[1,1,0,1]"], "algo.widths=[1.0, 1.0, 0.0, 1.0] is not allowed; widths > 0"),
    (["algo=actor_critic", "algo.centres=[3,3]"], "algo.low=[-2.4, -0.21, -2.0, -3.0] is not allowed; one value per"),
    (["experiment=lspi_cartpole", "algo.ridge=-1"], "algo.ridge=-1.0 is not allowed; ridge >= 0"),
    (["env=standup", "env.task=balance"], "env.task='balance' is not allowed; the stand-up leg has one task"),
    (["experiment=hierarchical_standup", "algo.subgoal_steps=0"], "algo.subgoal_steps=0 is not allowed"),
    (["experiment=hierarchical_standup", "algo.subgoal_reward=0.5"], "0 <= subgoal_reward < 0.5"),
    (["experiment=hierarchical_standup", "algo.bins=[4,4]", "algo.low=[0,0]", "algo.high=[1,1]"], "algo.bins=[4, 4]"),
    (["experiment=hierarchical_standup", "algo.subgoal_grid=[[0.0]]"], "one non-empty list of angles per joint (2)"),
    (
        ["experiment=hierarchical_standup", "algo.joints=[1,9]"],
        "algo.joints=[1, 9] is not allowed; observation indices",
    ),
    (
        ["algo=hierarchical"],
        "algo.bins=[1, 4, 4, 2, 1, 1, 4] is not allowed; one bin count per observation dimension (4)",
    ),
    (["experiment=hierarchical_standup", "algo.goal_posture=[0.5,0.0]"], "(the goal is a sub-goal)"),
    (["experiment=hierarchical_standup", "algo.servo_ramp_steps=0"], "servo_ramp_steps >= 1"),
    (
        ["experiment=hierarchical_standup", "algo.demonstration=[[2.0,0.0]]"],
        "algo.demonstration=[[2.0, 0.0]] is not allowed; sub-goal postures: one angle per joint, each in its list",
    ),
    (
        ["experiment=hierarchical_standup", "algo.demonstration_trials=5"],
        "algo.demonstration_trials=5 is not allowed; 0 without a demonstration",
    ),
    (["experiment=hierarchical_standup_demo", "algo.demonstration_trials=-1"], "demonstration_trials >= 0"),
    (["experiment=hierarchical_standup", "algo.return_probability=1.5"], "0 <= return_probability <= 1"),
    (["experiment=hierarchical_standup_search", "algo.return_height_power=-1"], "return_height_power >= 0"),
    (["experiment=hierarchical_standup_search", "algo.goal_bias=1.5"], "0 <= goal_bias <= 1"),
    (["experiment=hierarchical_standup_search", "algo.hold_servo=[2.0]"], "algo.hold_servo=[2.0] is not allowed"),
    (
        ["experiment=hierarchical_standup", "algo.balance_index=9"],
        "algo.balance_index=9 is not allowed; the observation",
    ),
    (["algo=power"], "algo.demonstration='ball_in_cup' is not allowed; it is a demonstration for env=ball_in_cup"),
    (["experiment=power_ball_in_cup", "algo.sigma=0"], "algo.sigma=0.0 is not allowed; sigma > 0"),
    (["experiment=power_ball_in_cup", "algo.n_best=0"], "algo.n_best=0 is not allowed; n_best >= 1"),
    (["experiment=power_ball_in_cup", "algo.basis_functions=1"], "basis_functions >= 2"),
    (["experiment=power_ball_in_cup", "algo.demonstration=juggle"], "one of ['ball_in_cup', 'ball_in_cup_far']"),
    (["experiment=power_ball_in_cup", "env.max_episode_steps=100"], "at least 200 (the demonstration's length)"),
    (
        ["experiment=power_ball_in_cup", "env.task=balance"],
        "env.task='balance' is not allowed; one of ['catch', 'catch_noisy']",
    ),
    (
        ["algo=power", "algo.demonstration=ball_in_cup_far"],
        "it is a demonstration for env=ball_in_cup, not env=cartpole",
    ),
    (["algo=fd", "algo.policy=rbf"], "algo.policy='rbf' is not allowed; one of ['linear', 'mlp', 'dmp']"),
    (["env.observation=pixels"], "env.observation='pixels' is not allowed; one of ['angle', 'sincos']"),
    (["algo.input_scale=[1,0]"], "algo.input_scale=[1.0, 0.0] is not allowed; empty (standardise on the data) or"),
    (
        ["algo.input_scale=[1,1]"],
        "algo.input_scale=[1.0, 1.0] is not allowed; empty (standardise on the data) or scales > 0, one per "
        "observation dimension (4)",
    ),
    (["experiment=nfq_swingup", "algo.fit_transitions=-1"], "algo.fit_transitions=-1 is not allowed"),
    (
        ["env.train_start_spread=[1,1]"],
        "env.train_start_spread=[1.0, 1.0] is not allowed; empty (the task's start) or 4",
    ),
]


@pytest.mark.parametrize("argv,message", BAD_INPUT)
def test_bad_input_is_one_line_naming_the_key(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        preflight(argv)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: ")
    assert message in err


def test_good_input_passes_preflight(capsys, tmp_path):
    preflight(["algo=nfqca", "seed=3", "trainer.max_episodes=10"])
    preflight(["-m", "seed=1,2", "algo=nfq", "env.actions=discrete"])
    preflight(["-m", "experiment=bocsi_csato"])
    preflight(["-m", "hparams_search=nfqca_optuna", "hydra.sweep.dir=" + str(tmp_path / "sweep")])
    assert (tmp_path / "sweep").is_dir()  # the Optuna study's SQLite file needs its folder
    preflight(["seed=4294967295"])  # numpy's largest seed
    preflight(normalise_command_line(["hydra/launcher=joblib", "-m", "seed=0,1"]))  # -m after an override
    assert capsys.readouterr().err == ""


def test_the_command_line_hydra_would_refuse_is_normalised():
    assert normalise_command_line(["a=1", "-m", "b=1,2"]) == ["-m", "a=1", "b=1,2"]
    assert normalise_command_line(["--multirun", "a=1"]) == ["--multirun", "a=1"]
    assert normalise_command_line(["a=1", "hydra.run.dir=runs/ünï"]) == ["a=1", "hydra.run.dir='runs/ünï'"]
    assert normalise_command_line(["hydra.run.dir=runs/d'ünï"]) == ["hydra.run.dir='runs/d\\'ünï'"]
    assert normalise_command_line(["hydra.run.dir='runs/ünï'"]) == ["hydra.run.dir='runs/ünï'"]
    assert normalise_command_line(["--hydra-help", "algo=cmaes"]) == ["--hydra-help"]


def test_a_run_dir_with_non_ascii_characters_is_valid(tmp_path):
    run_dir = tmp_path / "ünï"
    command = [sys.executable, "train.py", f"hydra.run.dir={run_dir}", "algo=cmaes", "trainer.max_episodes=2"]
    result = FORKSERVER.run([*command, "trainer.progress=false", "trainer.rollout_workers=1"], ROOT)
    assert result.returncode == 0, result.stderr
    assert (run_dir / "summary.json").exists()


def test_bad_input_exits_2_with_no_traceback_and_no_run_dir(tmp_path):
    run_dir = tmp_path / "run"
    result = FORKSERVER.run([sys.executable, "train.py", f"hydra.run.dir={run_dir}", "algo.gamma=-1"], ROOT)
    assert result.returncode == 2
    assert result.stderr == "error: algo.gamma=-1.0 is not allowed; 0 < gamma <= 1\n"
    assert "Traceback" not in result.stdout
    assert not run_dir.exists()


@pytest.mark.parametrize(
    "preset,sweep_dir",
    [
        ("experiment=bocsi_csato", "experiments/bocsi_csato_pole_balancing/runs"),
        ("hparams_search=nfqca_optuna", "sweeps/nfqca_optuna"),
        ("hparams_search=cmaes_optuna", "sweeps/cmaes_optuna"),
    ],
)
def test_sweep_presets_keep_their_fixed_sweep_dir(preset, sweep_dir):
    """A fixed sweep dir is what lets a rerun skip finished runs and an Optuna study continue."""
    register_schemas()
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        hydra_cfg = compose("train", overrides=[preset], return_hydra_config=True).hydra
    assert hydra_cfg.sweep.dir == sweep_dir
    assert hydra_cfg.sweeper.params  # a sweep, which takes -m on the command line (Hydra 1.4 refuses hydra.mode)


@pytest.mark.parametrize(
    "combination",
    [
        ["experiment=bocsi_csato", "bocsi_csato=ql", "env=polecar", "seed=1003"],
        ["algo=cmaes", "algo.sigma0=0.25", "trainer.max_episodes=7", "seed=2"],
        ["algo=nfqca", "algo.critic_hidden=[8,4]", "env.task=swingup", "hydra/launcher=joblib"],
        ["experiment=nfq_swingup", "trainer.eval_success_threshold=0.8"],
    ],
)
def test_a_sweeps_combination_set_on_a_composed_copy_is_the_config_compose_gives(combination):
    from rlcore.cli import compose_combination

    register_schemas()
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        composed: dict = {}
        fast = compose_combination(combination, composed)
        again = compose_combination(combination, composed)  # from the kept composition
        full = compose("train", overrides=combination, return_hydra_config=True)
    settings = [OmegaConf.to_container(cfg, resolve=False) for cfg in (fast, again, full)]
    for setting in settings:
        setting.pop("hydra")
    assert settings[0] == settings[1] == settings[2]
    assert len(composed) == 1


HUGE = 10**30  # beyond every integer type numpy and torch take


@pytest.mark.parametrize("algo", sorted(ALGORITHMS))
def test_every_integer_key_set_huge_is_refused_in_one_line_or_builds(algo):
    """Sizes, counts and seeds far beyond the machine are refused before anything is allocated
    (a huge budget or epoch count is valid: it builds, and would run for ever)."""
    from rlcore.cli import compose_combination
    from rlcore.errors import BadInput

    from .test_resume import RESUME_SETTINGS

    register_schemas()
    outcomes = {}
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        composed: dict = {}
        for group, schema in (("algo", ALGORITHMS[algo][1]), ("trainer", TrainerConfig)):
            for field in dataclasses.fields(schema):
                if field.type not in ("int", int):
                    continue
                override = f"{group}.{field.name}={HUGE}"
                try:
                    env, eval_env, _ = build(
                        validate(compose_combination([*RESUME_SETTINGS[algo], override], composed))
                    )
                except BadInput as error:
                    assert "\n" not in str(error)
                    outcomes[override] = "refused"
                else:
                    env.close()
                    eval_env.close()
                    outcomes[override] = "builds"
    assert outcomes  # every learner has integer keys, the trainer's at least
    assert outcomes["trainer.torch_threads=" + str(HUGE)] == "refused"
