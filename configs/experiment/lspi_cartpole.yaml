# @package _global_
# LSPI balancing the pole with bang-bang forces, from one batch of 200 random-action episodes:
# python train.py experiment=lspi_cartpole
defaults:
  - override /algo: lspi

env:
  actions: discrete
  discrete_forces: [-10.0, 10.0]  # equal magnitudes: the action penalty does not favour one action

algo:
  n_random_episodes: 200

trainer:
  episodes_per_iteration: 200  # one update: policy iteration on the whole random batch
  max_episodes: 200            # the greedy policy is fixed afterwards; one evaluation decides
