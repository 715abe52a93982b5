# @package _global_
# NG (natural policy gradient): Kakade's NPG with the estimated Fisher matrix, linear policy (Bocsi & Csato's comparison).
# algo=npg's defaults explore with SDE since commit 084feb1; the published comparison ran its Gaussian action noise.
defaults:
  - override /algo: npg

trainer:
  max_episodes: 2000
