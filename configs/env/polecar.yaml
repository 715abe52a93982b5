# The pole-balancing car on a floor, rlcore/PoleCar-v0 (envs/polecar.py, envs/assets/polecar.xml):
# Bocsi & Csato's robot, a car with a pole on top, driven by its wheel motors; no rail.
defaults:
  - /schema/env/polecar@_here_
  - _self_

task: balance          # its one task: keep the pole up for 20 s without leaving the +-2.4 m arena
actions: continuous    # continuous (wheel torque in [-1, 1] of the motors' limit: at most 10 N of traction) | discrete (one of discrete_forces)
discrete_forces: [-10.0, 0.0, 10.0]  # newtons of traction
max_episode_steps: 1000
timestep: 0.01         # s per physics step (implicit-fast Euler), 2 per action; any that divides 0.02, e.g. 0.002 (5x the physics per action)
