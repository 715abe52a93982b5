# Policy iteration (exact evaluation by a linear solve + greedy improvement) on the env's known
# model: needs env=gridworld. See rlcore/algos/policy_iteration.py.
defaults:
  - /schema/algo/policy_iteration@_here_
  - _self_

gamma: 0.99           # < 1: the evaluation's linear system is singular at 1
max_iterations: 1000  # evaluation + improvement rounds at most (it stops when the policy is stable)
