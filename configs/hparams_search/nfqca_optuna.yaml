# @package _global_
# Optuna search over NFQCA's settings on the cart-pole balance task:
#   python train.py -m hparams_search=nfqca_optuna                   (20 trials, 3 seeds each)
#   python train.py -m hparams_search=nfqca_optuna hydra.sweeper.n_trials=5  (5 more: the study continues)
# Each trial is one job that runs `seeds_per_job` seeds in <trial dir>/seed<k> and returns their
# mean episodes to solve (an unsolved seed counts as trainer.max_episodes + 1). The study lives in
# <sweep dir>/optuna.db; the best parameters go to <sweep dir>/optimization_results.yaml.
defaults:
  - override /algo: nfqca
  - override /hydra/sweeper: optuna
  - override /hydra/sweeper/sampler: tpe
  - override /hydra/launcher: joblib

optimized_metric: episodes_to_solve
seeds_per_job: 3

trainer:
  max_episodes: 200
  progress: false

hydra:
  sweep:
    dir: sweeps/nfqca_optuna
    subdir: ${hydra.job.override_dirname}
  job:
    config:
      override_dirname:
        exclude_keys: [hparams_search]
  sweeper:
    direction: minimize
    study_name: nfqca_cartpole_balance
    storage: sqlite:///${hydra.sweep.dir}/optuna.db
    n_trials: 20
    n_jobs: 2
    sampler:
      seed: 0
      n_startup_trials: 8
    params:
      algo.gamma: interval(0.9, 0.995)
      algo.exploration_noise: interval(0.05, 0.5)
      algo.critic_epochs: choice(10, 30, 60)
      algo.q_iterations: choice(5, 10, 20)
  launcher:
    n_jobs: 2
