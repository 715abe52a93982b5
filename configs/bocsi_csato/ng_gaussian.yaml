# @package _global_
# NG, the paper's reading (Bocsi & Csato's comparison): Kakade's NPG with the estimated Fisher
# matrix and Gaussian action noise at every step, VP's exploration (bocsi_csato=ng explores with
# SDE, under which a linear policy's Fisher matrix is I / sigma^2).
defaults:
  - override /algo: npg

algo:
  exploration: gaussian
  sigma0: 0.3

trainer:
  max_episodes: 2000
