# @package _global_
# The hierarchical learner bootstrapped by a demonstration (seed 002 p.6-7): its first 20 training
# trials follow the swing of envs/standup_swing.py, then it learns as usual.
# python train.py experiment=hierarchical_standup_demo
defaults:
  - hierarchical_standup

algo:
  # kick the knee straight, fold it twice (rolling onto the foot), rise in three steps, upright
  demonstration: [[3.0, 0.0], [3.0, -2.6], [3.0, -2.6], [3.0, -1.6], [2.6, -1.0], [1.6, -0.5], [0.0, 0.0]]
  demonstration_trials: 20
  # the default grid and the swing's two postures off it, hip 2.6 and knee -1.0: 20 sub-goals
  subgoal_grid: [[0.0, 1.6, 2.6, 3.0], [0.0, -0.5, -1.0, -1.6, -2.6]]
  # less velocity feedback than the default 0.3, which limit-cycles upright (docs/standup.md, the results)
  servo_damping: 0.25
