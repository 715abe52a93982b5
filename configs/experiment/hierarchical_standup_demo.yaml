# @package _global_
# The hierarchical learner bootstrapped by a demonstration (seed 002 p.6-7): its first 20 training
# trials follow the grid's nearest swing (scripts/standup_swings.py), then it learns as usual.
# python train.py experiment=hierarchical_standup_demo
defaults:
  - hierarchical_standup

algo:
  # kick the knee straight, fold it (rolling onto the foot), rise, upright
  demonstration: [[3.0, 0.0], [3.0, -2.6], [3.0, -2.6], [3.0, -1.6], [1.6, -0.5], [1.6, -0.5], [0.0, 0.0]]
  demonstration_trials: 20
