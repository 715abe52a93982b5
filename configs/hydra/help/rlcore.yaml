# python train.py --help (also rlcore-train --help, python -m rlcore --help)
app_name: rlcore-train
header: |
  rlcore: classic continuous reinforcement learning on MuJoCo robots.

  Usage: python train.py [-m] [group=option ...] [key=value ...]
         (the same: rlcore-train ..., python -m rlcore ...)
footer: |
  Examples:
    python train.py algo=nfqca env=cartpole seed=3
    python train.py experiment=nfqca_swingup trainer.max_episodes=100
    python train.py -m algo=fd,cmaes 'seed=range(2)' hydra/launcher=joblib

  A sweep (a list or range of values, or a sweep preset such as hparams_search=nfqca_optuna or
  experiment=bocsi_csato) runs with -m. Print the composed config with --cfg job; Hydra's own
  options: --hydra-help.
template: |
  ${hydra.help.header}
  == Config groups (group=option) ==
  ${rlcore_groups:}

  == Main keys (key=value) ==
  seed=0                        the run's seed: python, numpy, torch and the envs' start states
  optimized_metric=episodes_to_solve
                                what a sweep optimises: episodes_to_solve (minimise; an unsolved run
                                counts as trainer.max_episodes + 1) or final_eval_return (maximise)
  seeds_per_job=1               seeds each job runs (seed, seed + 1, ...); the job returns their mean
  trainer.max_episodes          training budget, in episodes
  trainer.episodes_per_iteration  episodes between two updates (policy search: its population instead)
  trainer.eval_every            evaluate the greedy policy every this many iterations
  trainer.eval_episodes         greedy episodes per evaluation, from fixed start states
  trainer.stop_when_solved      end the run at its first evaluation that solves the task
  trainer.stop_when_converged   end it once the convergence test has fired (with both: once both hold)
  trainer.convergence_test      return_change | train/<metric>: sets episodes_to_converge (see
                                trainer.convergence_window and trainer.convergence_threshold)
  trainer.eval_success_threshold  the fraction of evaluation episodes that must succeed to solve it
  trainer.eval_stop_at_failure  end an evaluation once it cannot reach the threshold (same episodes_to_solve, less time)
  trainer.eval_after_solved     keep evaluating after the solve (false: only at the end of the run; same episodes_to_solve)
  trainer.checkpoint_every      iterations between checkpoints
  trainer.checkpoint_interval_s and at least this many seconds of training (the run's last iteration always writes one)
  trainer.progress              progress bar on the console
  trainer.torch_threads         small networks run fastest on one thread
  trainer.rollout_workers       processes rolling out a policy-search population (1: in this process)
  algo.<key>, env.<key>         the chosen algorithm's and env's settings: see them with
                                python train.py algo=<name> --cfg job
  hydra.run.dir=<dir>           the run directory (an interrupted run resumes there)

  == This command's config ==
  $CONFIG
  ${hydra.help.footer}
