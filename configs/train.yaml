# python train.py [algo=nfqca|nfq] [env=cartpole] [experiment=...] [key=value ...]   (--help: the options)
# _self_ comes before the groups, so that a preset (experiment, hparams_search) can override
# the values below, the hydra.sweep.dir of a sweep included.
defaults:
  - /schema/train@_here_
  - _self_
  - algo: nfqca
  - env: cartpole
  - trainer: default
  - experiment: null
  - bocsi_csato: null     # one method of the Bocsi & Csato comparison (-m experiment=bocsi_csato)
  - hparams_search: null  # an Optuna sweep, e.g. python train.py -m hparams_search=nfqca_optuna
  - override hydra/job_logging: rlcore  # run messages on the console and in <run dir>/train.log
  - override hydra/help: rlcore         # python train.py --help

seed: 0
# what the task function returns, for sweeps: episodes_to_solve (minimise; an unsolved run
# counts as trainer.max_episodes + 1) or final_eval_return (maximise)
optimized_metric: episodes_to_solve
# seeds each job runs (seed, seed + 1, ...; in <run dir>/seed<k> when more than one); the job
# returns their mean metric, so that one sweep trial averages several seeds
seeds_per_job: 1

hydra:
  run:
    dir: runs/${algo.name}-${env.name}-${env.task}/seed${seed}-${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: runs/multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.override_dirname}
  job:
    name: train  # the log file: <run dir>/train.log
    chdir: false
