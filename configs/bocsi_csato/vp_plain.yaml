# @package _global_
# VP, the paper's reading (Bocsi & Csato's comparison): REINFORCE with the optimal baseline and
# plain gradient steps, theta += alpha g, which shrink with the gradient near the optimum (the
# paper's account of VP's failures). alpha chosen on seeds 0-19 (docs/bocsi_csato.md).
defaults:
  - override /algo: reinforce

algo:
  step: plain
  step_size: 0.0005

trainer:
  max_episodes: 2000
