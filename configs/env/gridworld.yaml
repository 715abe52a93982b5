# The gridworld with a goal and a fire pit, rlcore/GridWorld-v0 (envs/gridworld.py).
defaults:
  - /schema/env/gridworld@_here_
  - _self_

task: corner           # corner (start bottom-left) | anywhere (exploring starts)
actions: discrete      # the only choice: up, right, down, left
size: 15               # size x size cells (225 states)
slip: 0.0              # probability of moving sideways instead (0: deterministic)
max_episode_steps: 200
