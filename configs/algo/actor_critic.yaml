# RBF actor-critic (Doya 2000; Morimoto & Doya 2001): critic V(s) = w^T phi(s) by TD(lambda),
# actor u = clip(theta^T phi(s) + sigma n), theta moved along delta * n / sigma * phi (traced),
# both after every step; continuous actions. See rlcore/algos/actor_critic.py and rlcore/features.py.
defaults:
  - /schema/algo/actor_critic@_here_
  - _self_

gamma: 0.98
trace_decay: 0.9           # lambda of the eligibility traces of critic and actor (0: TD(0))
critic_learning_rate: 0.5  # alpha_critic
actor_learning_rate: 2.0   # alpha_actor
sigma: 0.5                 # standard deviation of the Gaussian exploration noise
reward: failure            # failure: -1 for the step that fails, else 0 | env: the env's reward
initial_value: 0.0         # the critic's starting V(s)
# Gaussian RBF grid over [x, theta, x_dot, theta_dot]: centres[i] centres from low[i] to high[i]
centres: [3, 3, 3, 3]
low: [-2.4, -0.21, -2.0, -3.0]
high: [2.4, 0.21, 2.0, 3.0]
widths: []                 # per-dimension widths; empty: the spacing of the centres
normalised: true           # divide the features by their sum
constant: false            # append a feature that is always 1
linear: false              # append the state, scaled to [-1, 1] over [low, high]
