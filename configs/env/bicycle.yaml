# Randløv & Alstrøm's bicycle, rlcore/Bicycle-v0 (envs/bicycle.py): the papers' equations of
# motion, not a MuJoCo model.
defaults:
  - /schema/env/bicycle@_here_
  - _self_

task: balance            # balance (do not fall) | goal (ride to a goal 1 km away)
actions: discrete        # the only choice: 5 pairs of handlebar torque and rider displacement
max_episode_steps: 72000 # 720 s at 0.01 s per step, Lagoudakis & Parr's evaluation episodes
lean_reward: 1.0         # weight of the reward for a lean closer to upright (Lagoudakis & Parr's bicycle.c)
progress_reward: 0.01    # task=goal: reward per metre towards the goal
# Training episodes of step-based learners: half-widths of the uniform start
# [omega, omega_dot, theta, theta_dot, heading] (empty: upright, at rest) and a shorter time
# limit (0: max_episode_steps). Evaluation episodes start upright, at rest.
train_start_spread: []
train_max_episode_steps: 0
