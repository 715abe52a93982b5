# @package _global_
# NG (natural policy gradient): Kakade's NPG with the estimated Fisher matrix, linear policy (Bocsi & Csato's comparison).
# algo=npg explores with SDE (its default); with Gaussian action noise (algo.exploration=gaussian) it failed on all 80 seeds.
defaults:
  - override /algo: npg

trainer:
  max_episodes: 2000
