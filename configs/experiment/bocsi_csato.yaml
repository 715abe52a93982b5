# @package _global_
# Bocsi & Csato's comparison (seed 001, sec. 3) on two robots, the cart-pole on its rail and the
# pole-balancing car on a floor (env=polecar, the paper's robot): QL, FD, VP, NG and EA,
# and the paper's readings of VP (plain gradient steps) and NG (Gaussian action noise); linear
# policies; episodes until a good policy is found and until the learner's convergence test fires;
# 80 fresh seeds each (1000-1079: no default was chosen on them), two jobs at a time, each job
# 10 seeds in turn (seed, seed+1, ..., seed+9; one config composed per job, not per run):
#   make bocsi-csato   (= python train.py -m experiment=bocsi_csato, then scripts/aggregate.py on its runs)
# A rerun skips the runs that have a summary.json. Fewer seeds or methods: a sweep on the command
# line replaces the preset's, e.g. python train.py -m experiment=bocsi_csato 'seed=range(1000,1020,10)' bocsi_csato=vp,ng
defaults:
  - override /hydra/launcher: joblib

seeds_per_job: 10  # the runs of a job go to <job dir>/seed<k>

trainer:
  rollout_workers: 1   # the two cores run two jobs; each rolls its populations out in-process
  progress: false      # 400 progress bars would interleave
  eval_stop_at_failure: true  # only episodes_to_solve is compared: evaluations end at their first failure
  eval_after_solved: false    # and no evaluations between the solve and the end of the run
  checkpoint_interval_s: 30   # runs of seconds: a checkpoint at the end, or after 30 s (an interruption replays at most that)
  stop_when_converged: true   # a run ends once it has solved the task and its convergence test has fired
  convergence_test: return_change  # the paper's counting: the training return stops changing,
  convergence_window: 5            # over two windows of 5 iterations,
  convergence_threshold: 0.02      # by at most 2%

hydra:
  sweep:
    dir: experiments/bocsi_csato_pole_balancing/runs
    subdir: ${hydra.job.override_dirname}
  sweeper:
    params:
      bocsi_csato: ql,fd,vp,ng,ea,vp_plain,ng_gaussian
      env: cartpole,polecar
      seed: range(1000,1080,10)  # jobs of seeds 1000-1009, 1010-1019, ..., 1070-1079
  launcher:
    n_jobs: 2
  job:
    config:
      override_dirname:
        exclude_keys: [experiment]
