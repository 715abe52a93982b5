# Quick start:  make train   (set-up + the default experiment)
#               make test    (set-up + the test suite)
VENV ?= .venv
PYTHON := $(VENV)/bin/python
# The CPU build of torch goes in first, so that the project's "torch>=..." installs nothing more.
TORCH_VERSION ?= 2.13.0
# The Optuna sweeper declares optuna<3 but runs with today's optuna: installed without its dependencies.
OPTUNA_SWEEPER_VERSION ?= 1.3.0
STAMP := $(VENV)/.installed
# The test suite runs on this many processes (pytest-xdist; 0: all in one process).
TEST_PROCESSES ?= 2

.PHONY: setup train test lint bench peers bocsi-csato clean

setup: $(STAMP)

# uv installs what pip would, in parallel: the set-up takes about half as long.
UV_VERSION ?= 0.13.15
UV := $(VENV)/bin/uv
UV_INSTALL := $(UV) pip install --quiet --python $(PYTHON)
# Python's bytecode is written when a module is first imported, not for all 11000 files of the venv
# up front (which took longer than the rest of the set-up); also where the environment sets
# PYTHONDONTWRITEBYTECODE, which would make every process compile its imports anew.
unexport PYTHONDONTWRITEBYTECODE
# What a run, the scripts and the tests import, compiled once at set-up for commands started
# outside make where PYTHONDONTWRITEBYTECODE is set.
WARM_IMPORTS := rlcore.cli, rlcore.api, rlcore.envs, torch.utils.tensorboard, scipy.stats, matplotlib.pyplot, \
	optuna, hydra_plugins.hydra_joblib_launcher.joblib_launcher, pytest, xdist
# The CPU build of torch lies where pip's find-links point (PIP_FIND_LINKS); uv looks there only when
# told. Where it is not set, pip installs torch as it would without uv.
ifeq ($(strip $(PIP_FIND_LINKS)),)
INSTALL_TORCH := $(PYTHON) -m pip install --quiet "torch==$(TORCH_VERSION)"
else
INSTALL_TORCH := $(UV_INSTALL) $(addprefix --find-links ,$(PIP_FIND_LINKS)) "torch==$(TORCH_VERSION)"
endif

$(STAMP): pyproject.toml
	test -x $(PYTHON) || python3 -m venv $(VENV)
	$(PYTHON) -m pip install --quiet "uv==$(UV_VERSION)"
	$(INSTALL_TORCH)
	$(UV_INSTALL) -e ".[dev,sweeps]"
	$(UV_INSTALL) --no-deps "hydra-optuna-sweeper==$(OPTUNA_SWEEPER_VERSION)"
	$(PYTHON) -c "import $(WARM_IMPORTS)"
	touch $(STAMP)

train: $(STAMP)
	$(PYTHON) train.py $(ARGS)

test: $(STAMP)
	$(PYTHON) -m ruff check .
	$(PYTHON) -m pytest -q -n $(TEST_PROCESSES) $(PYTEST_ARGS)

lint: $(STAMP)
	$(PYTHON) -m ruff check .
	$(PYTHON) -m ruff format --check .

# Every benchmark of the README and docs/, one run at a time (about three hours on 2 cores); the peers'
# comparison needs the [peers] extra: make peers.
bench: $(STAMP)
	$(PYTHON) scripts/bench_env.py
	$(PYTHON) scripts/bench_rollouts.py
	$(PYTHON) scripts/bench_learning.py algo=nfqca
	$(PYTHON) scripts/bench_learning.py experiment=nfq_cartpole --first-seed 1000 --seeds 10
	for preset in nfqca_swingup nfq_swingup; do \
		$(PYTHON) scripts/bench_learning.py experiment=$$preset --first-seed 1000 --seeds 10 || exit 1; \
	done
	$(PYTHON) scripts/bench_fit.py
	for algo in cmaes pgpe; do \
		$(PYTHON) scripts/bench_learning.py algo=$$algo algo.policy=mlp env.task=swingup env.observation=sincos \
			trainer.max_episodes=2000 trainer.eval_every=5 trainer.rollout_workers=1 --first-seed 1000 --seeds 10 || exit 1; \
	done
	for algo in cmaes pgpe fd reinforce; do \
		$(PYTHON) scripts/bench_learning.py algo=$$algo trainer.max_episodes=2000 --seeds 20 || exit 1; \
	done
	for algo in enac npg; do \
		$(PYTHON) scripts/bench_learning.py algo=$$algo trainer.max_episodes=2000 trainer.rollout_workers=1 --seeds 20 || exit 1; \
	done
	$(PYTHON) scripts/bench_gridworld.py --seeds 20 --episodes 5000
	$(PYTHON) scripts/bench_learning.py experiment=qlearning_cartpole trainer.max_episodes=3000 --seeds 20
	for algo in power cmaes fd enac; do \
		$(PYTHON) scripts/bench_learning.py experiment=$${algo}_ball_in_cup --seeds 10 || exit 1; \
	done
	$(PYTHON) scripts/bench_learning.py experiment=lspi_cartpole --seeds 20
	$(PYTHON) scripts/bench_learning.py experiment=actor_critic_cartpole --seeds 20
	$(PYTHON) scripts/bench_table.py

# rlcore's swing-up presets against Stable-Baselines3 SAC, TD3 and PPO, seed by seed (benchmarks/peers.md).
peers: $(STAMP)
	$(PYTHON) -m pip install --quiet -e ".[peers]"
	$(PYTHON) scripts/bench_peers.py

# The Bocsi & Csato comparison (experiments/bocsi_csato_pole_balancing/): 7 methods x 80 seeds x 2
# robots on both cores, then per robot its tables and box plots (episodes to solve, episodes to
# converge) and its learning curves (training episode length). Rerunning skips the finished runs.
BOCSI := experiments/bocsi_csato_pole_balancing
BOCSI_ORDER := ql,fd,vp,vp_plain,ng,ng_gaussian,ea
bocsi-csato: $(STAMP)
	-$(PYTHON) train.py -m experiment=bocsi_csato $(ARGS)
	for robot in cartpole polecar; do \
		for metric in episodes_to_solve episodes_to_converge; do \
			$(PYTHON) scripts/aggregate.py $(BOCSI)/runs/*,env=$$robot,* --group-by bocsi_csato --order $(BOCSI_ORDER) \
				--metric $$metric --out $(BOCSI)/$$robot --title "$$robot: $$metric" || exit 1; \
		done; \
		$(PYTHON) scripts/plot.py $(BOCSI)/runs/*,env=$$robot,* --tag rollout/ep_len_mean --group-by bocsi_csato \
			--out $(BOCSI)/$$robot/learning_curves.png || exit 1; \
	done

clean:
	rm -rf runs .pytest_cache build dist
