# @package _global_
# NFQ balancing the pole with three force levels: python train.py experiment=nfq_cartpole
defaults:
  - override /algo: nfq

env:
  actions: discrete
