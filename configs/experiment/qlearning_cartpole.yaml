# @package _global_
# Tabular Q-learning balancing the pole on a grid of state boxes (the Q-learning baseline of
# seed 001): python train.py experiment=qlearning_cartpole
defaults:
  - override /algo: qlearning

env:
  actions: discrete

algo:
  # boxes over [x, theta, x_dot, theta_dot]: values beyond a range fall into its outer boxes
  bins: [3, 6, 3, 6]
  low: [-2.4, -0.21, -1.0, -2.0]
  high: [2.4, 0.21, 1.0, 2.0]
  initial_q: 100.0   # optimistic: 1 / (1 - gamma), the most 1000 steps of reward <= 1 can be worth
