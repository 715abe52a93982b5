# @package _global_
# LSPI riding Randløv & Alstrøm's bicycle to a goal 1 km away, as Lagoudakis & Parr (2003) set it
# up: 5000 random-action episodes of 20 steps from near upright, their 20 basis functions per
# action, the lean reward of their simulator. Chosen on the tuning seeds 0-9 (docs/bicycle.md):
# discount 0.9 (the paper: 0.8) and 0.03 per metre towards the goal.
# python train.py experiment=lspi_bicycle   (env.task=balance: balancing alone)
defaults:
  - override /env: bicycle
  - override /algo: lspi

env:
  task: goal
  progress_reward: 0.03
  train_start_spread: [0.02, 0.05, 0.02, 0.05, 3.14159]  # lean, its rate, handlebar, its rate, heading
  train_max_episode_steps: 20                             # random episodes cut after 20 steps (0.2 s)

algo:
  basis: bicycle
  gamma: 0.9
  n_random_episodes: 5000
  tolerance: 1.0e-5

trainer:
  episodes_per_iteration: 5000  # one update: policy iteration on the whole random batch
  max_episodes: 5000            # the greedy policy is fixed afterwards; one evaluation decides
  eval_success_threshold: 0.8   # 4 of the 5 evaluation rides: the noise makes even good riders crash
