# @package _global_
# Bocsi & Csato's comparison on the pole-balancing car (seed 001, sec. 3): QL, FD, VP, NG and EA,
# linear policies, episodes until a good policy is found, 80 seeds each, two jobs at a time:
#   make bocsi-csato   (= python train.py -m experiment=bocsi_csato, then scripts/aggregate.py on its runs)
# A rerun skips the runs that have a summary.json. Fewer seeds or methods: a sweep on the command
# line replaces the preset's, e.g. python train.py -m experiment=bocsi_csato 'seed=range(10)' bocsi_csato=vp,ng
defaults:
  - override /hydra/launcher: joblib

trainer:
  rollout_workers: 1   # the two cores run two jobs; each rolls its populations out in-process
  progress: false      # 400 progress bars would interleave
  eval_stop_at_failure: true  # only episodes_to_solve is compared: evaluations end at their first failure

hydra:
  sweep:
    dir: experiments/bocsi_csato_pole_balancing/runs
    subdir: ${hydra.job.override_dirname}
  sweeper:
    params:
      bocsi_csato: ql,fd,vp,ng,ea
      seed: range(80)
  launcher:
    n_jobs: 2
  job:
    config:
      override_dirname:
        exclude_keys: [experiment]
