# NFQ (Riedmiller 2005): fitted Q iteration with a neural network, discrete actions.
# Needs env.actions=discrete (or experiment=nfq_cartpole). See rlcore/algos/nfq.py.
defaults:
  - /schema/algo/nfq@_here_
  - _self_

gamma: 0.98
hidden: [20, 20]
activation: tanh
epsilon: 0.1          # epsilon-greedy exploration
q_iterations: 10      # fitted-Q iterations (targets + fit) per update
optimizer: rprop      # each fit: full-batch Rprop (Riedmiller's) or lbfgs (rlcore/fitting.py)
max_epochs: 100       # at most this many Rprop epochs (L-BFGS iterations) per fit
tolerance: 1.0e-4     # an Rprop fit stops when the loss has not improved by this fraction ...
patience: 10          # ... for this many epochs
fit_transitions: 0    # 0: fit on every transition; N: on a fresh uniform sample of N per update
input_scale: []       # []: standardise the observation on the data; or a fixed scale per dimension
