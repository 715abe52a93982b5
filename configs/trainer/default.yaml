defaults:
  - /schema/trainer/default@_here_
  - _self_

max_episodes: 300          # training budget, in episodes
episodes_per_iteration: 5  # episodes between two updates (policy search: its population instead)
eval_every: 1              # evaluate the greedy policy every this many iterations
eval_episodes: 5           # greedy episodes per evaluation, from fixed start states
stop_when_solved: true     # end the run at its first evaluation that solves the task
stop_when_converged: false # end it once the convergence test has fired (with both: once both hold)
eval_success_threshold: 1.0  # the fraction of evaluation episodes that must succeed to solve it
eval_stop_at_failure: false  # end an evaluation once it cannot reach the threshold (same episodes_to_solve, less time)
eval_after_solved: true      # keep evaluating after the solve (false: only at the end of the run; same episodes_to_solve)
checkpoint_every: 1        # iterations between checkpoints
checkpoint_interval_s: 0   # and at least this many seconds of training (the run's last iteration always writes one)
progress: true             # progress bar on the console
torch_threads: 1           # small networks run fastest on one thread
rollout_workers: 2         # processes rolling out a policy-search population (1: in this process)
# The learner's convergence test, which sets episodes_to_converge (Bocsi & Csato count episodes
# until it fires): return_change fires once the mean training return of the last
# convergence_window iterations differs from that of the window before by at most
# convergence_threshold of it; train/<metric> (e.g. train/gradient_norm) once that metric's mean
# over the last window is at most convergence_threshold.
convergence_test: return_change
convergence_window: 10
convergence_threshold: 0.01
