# python train.py [algo=nfqca|nfq] [env=cartpole] [experiment=...] [key=value ...]
defaults:
  - /schema/train@_here_
  - algo: nfqca
  - env: cartpole
  - trainer: default
  - experiment: null
  - _self_

seed: 0
# what the task function returns, for sweeps: episodes_to_solve (minimise; an unsolved run
# counts as trainer.max_episodes + 1) or final_eval_return (maximise)
optimized_metric: episodes_to_solve

hydra:
  run:
    dir: runs/${algo.name}-${env.name}-${env.task}/seed${seed}-${now:%Y-%m-%d_%H-%M-%S}
  sweep:
    dir: runs/multirun/${now:%Y-%m-%d_%H-%M-%S}
    subdir: ${hydra.job.override_dirname}
  job:
    chdir: false
