# Value iteration (Bellman optimality sweeps) on the env's known model: needs env=gridworld.
# See rlcore/algos/value_iteration.py.
defaults:
  - /schema/algo/value_iteration@_here_
  - _self_

gamma: 0.99
tolerance: 1.0e-10    # sweeps stop when no value changes by more than this
max_sweeps: 100000
