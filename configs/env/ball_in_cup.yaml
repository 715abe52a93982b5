# Ball-in-a-cup on a planar three-joint arm, rlcore/BallInCup-v0 (envs/ball_in_cup.py,
# envs/assets/ball_in_cup.xml).
defaults:
  - /schema/env/ball_in_cup@_here_
  - _self_

task: catch            # catch (the easy variant: one deterministic start) | catch_noisy (noisy starts)
actions: continuous    # joint accelerations (rad/s^2), tracked by the arm's PD servos
max_episode_steps: 250 # 2.5 s at 100 Hz
