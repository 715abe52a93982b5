# @package _global_
# Optuna search over CMA-ES's population and initial step size on the cart-pole balance task
# (linear policy): python train.py -m hparams_search=cmaes_optuna. See nfqca_optuna.yaml for how the
# trials, the seeds per trial, the stored study and the results are laid out.
defaults:
  - override /algo: cmaes
  - override /hydra/sweeper: optuna
  - override /hydra/sweeper/sampler: tpe
  - override /hydra/launcher: joblib

optimized_metric: episodes_to_solve
seeds_per_job: 3

trainer:
  max_episodes: 1000
  progress: false
  rollout_workers: 1

hydra:
  sweep:
    dir: sweeps/cmaes_optuna
    subdir: ${hydra.job.override_dirname}
  job:
    config:
      override_dirname:
        exclude_keys: [hparams_search]
  sweeper:
    direction: minimize
    study_name: cmaes_cartpole_balance
    storage: sqlite:///${hydra.sweep.dir}/optuna.db
    n_trials: 30
    n_jobs: 2
    sampler:
      seed: 0
      n_startup_trials: 10
    params:
      algo.population: choice(4, 6, 8, 12, 16, 24)
      algo.sigma0: tag(log, interval(0.1, 5.0))
  launcher:
    n_jobs: 2
