# @package _global_
# eNAC on the same DMP weights as PoWER, from the same imitation (a baseline). It explores in
# action space: Gaussian noise on the DMP's joint accelerations at every step, whose score
# vectors follow from the DMP being affine in its weights (rlcore/likelihood.py):
# python train.py experiment=enac_ball_in_cup
defaults:
  - override /algo: enac
  - override /env: ball_in_cup

algo:
  policy: dmp
  exploration: gaussian  # noise on the accelerations at every step (eNAC's default SDE needs a state-feedback policy)
  sigma0: 10.0         # rad/s^2 of acceleration noise (30 with steps of 1000 was slower)
  step_size: 300.0     # in DMP weight units
  learn_sigma: false   # one normalised step for weights ~1000 and log sigma ~2 would swamp sigma

trainer:
  max_episodes: 400
  eval_episodes: 1     # every episode starts from the same state
  rollout_workers: 1
