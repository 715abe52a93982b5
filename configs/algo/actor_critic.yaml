# RBF actor-critic (Doya 2000; Morimoto & Doya 2001): critic V(s) = w^T phi(s) by TD(0), Gaussian
# actor with mean theta^T phi(s), both updated with the TD error after every step; continuous
# actions. See rlcore/algos/actor_critic.py and rlcore/features.py.
defaults:
  - /schema/algo/actor_critic@_here_
  - _self_

gamma: 0.98
critic_learning_rate: 0.1  # alpha_critic
actor_learning_rate: 0.01  # alpha_actor
sigma: 0.3                 # standard deviation of the Gaussian exploration
initial_value: 50.0        # the critic's starting V(s): 1 / (1 - gamma), never falling with rewards near 1
# Gaussian RBF grid over [x, theta, x_dot, theta_dot]: centres[i] centres from low[i] to high[i]
centres: [3, 3, 3, 3]
low: [-2.4, -0.21, -2.0, -3.0]
high: [2.4, 0.21, 2.0, 3.0]
widths: []                 # per-dimension widths; empty: the spacing of the centres
normalised: true           # divide the features by their sum
constant: false            # append a feature that is always 1
