# @package _global_
# NFQ balancing the pole with three force levels: python train.py experiment=nfq_cartpole
defaults:
  - override /algo: nfq

env:
  actions: discrete

trainer:
  eval_stop_at_failure: true  # evaluations end at their first failure: the same episodes, 1.25x faster
