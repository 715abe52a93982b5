# @package _global_
# The hierarchical learner from scratch, searching around the swings it finds and keeping the most
# robust as an option (docs/standup.md): python train.py experiment=hierarchical_standup_search
defaults:
  - hierarchical_standup

algo:
  # a regular grid of sub-goals, as Morimoto & Doya's: hip 0-3 rad in steps of 1.5, knee 0 to -2.6 in steps of 0.65
  subgoal_grid: [[0.0, 1.5, 3.0], [0.0, -0.65, -1.3, -1.95, -2.6]]
  return_probability: 0.5  # Go-Explore's returns in half the trials
  return_height_power: 6  # ... to the higher cells first: weight (1 + height bin)^6 / sqrt(1 + times picked)
  goal_bias: 0.5  # ... and then half the random sub-goals are the upright goal posture (RRT's goal bias)
  retest_probability: 0.5  # once a trial has stood or nearly, half the trials re-test a swing found or a mutant of it
  settle_steps: 10  # the servo holds the sitting posture (the env's nominal start) for 10 steps first
  settle_posture: [2.944, -2.0]
  hold_servo: [2.0, 0.2]  # a soft servo while holding the reached upright posture: the stiff one chatters and rocks the foot

trainer:
  max_episodes: 750  # Morimoto & Doya's figure
