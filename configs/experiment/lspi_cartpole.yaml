# @package _global_
# LSPI balancing the pole with bang-bang forces, from one batch of 1000 random-action episodes
# that start from a wide spread of states (evaluation starts within +-0.05 as always):
# python train.py experiment=lspi_cartpole
defaults:
  - override /algo: lspi

env:
  actions: discrete
  discrete_forces: [-10.0, 10.0]  # equal magnitudes: the action penalty does not favour one action
  train_start_spread: [2.0, 0.2, 1.0, 1.0]  # random episodes near the start say little about x

algo:
  gamma: 0.96       # 18/20 seeds at 0.95; at 0.97 policy iteration no longer settles in 20 iterations
  n_random_episodes: 1000
  normalised: false  # 3^4 Gaussians and a constant per action, as Lagoudakis & Parr's pendulum ...
  constant: true
  linear: true       # ... and the scaled state: Q(s, +10) - Q(s, -10) gets a linear part, as a linear controller
  low: [-2.4, -0.21, -1.0, -2.0]   # the centres span the velocities the batch holds
  high: [2.4, 0.21, 1.0, 2.0]

trainer:
  episodes_per_iteration: 1000  # one update: policy iteration on the whole random batch
  max_episodes: 1000            # the greedy policy is fixed afterwards; one evaluation decides
