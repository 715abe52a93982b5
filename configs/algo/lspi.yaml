# LSPI (Lagoudakis & Parr 2003): LSTDQ policy iteration on a fixed batch of random-action
# episodes, Q(s, a) = w^T [RBF(s) in the block of action a]. Needs env.actions=discrete
# (or experiment=lspi_cartpole). See rlcore/algos/lspi.py and rlcore/features.py.
defaults:
  - /schema/algo/lspi@_here_
  - _self_

basis: rbf              # rbf (the Gaussian grid below) | bicycle (Lagoudakis & Parr's 20 bicycle features)
gamma: 0.95
n_random_episodes: 100  # random-action episodes collected before policy iteration
max_iterations: 20      # at most this many LSTDQ solves ...
tolerance: 1.0e-3       # ... stopping when ||w_new - w|| falls below this
ridge: 1.0e-3           # added to the diagonal of A
# Gaussian RBF grid over [x, theta, x_dot, theta_dot]: centres[i] centres from low[i] to high[i]
centres: [3, 3, 3, 3]
low: [-2.4, -0.21, -2.0, -3.0]
high: [2.4, 0.21, 2.0, 3.0]
widths: []              # per-dimension widths; empty: the spacing of the centres
normalised: true        # divide the features by their sum
constant: false         # append a feature that is always 1
linear: false           # append the state, scaled to [-1, 1] over [low, high]
