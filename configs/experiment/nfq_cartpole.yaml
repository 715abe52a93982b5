# @package _global_
# NFQ balancing the pole with three force levels: python train.py experiment=nfq_cartpole
defaults:
  - override /algo: nfq

algo:
  optimizer: lbfgs  # each fit 15 full-batch L-BFGS iterations, not up to 100 Rprop epochs: the same
  max_epochs: 15    # episodes to solve at about 4x less wall time (docs/benchmarks.md, "The cost of a run")

env:
  actions: discrete

trainer:
  eval_stop_at_failure: true  # evaluations end at their first failure: the same episodes, 1.25x faster
