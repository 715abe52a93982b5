# REINFORCE (Williams 1992) with the optimal baseline. See rlcore/algos/reinforce.py.
defaults:
  - /schema/algo/reinforce@_here_
  - _self_

policy: linear          # linear (a = W s + b, no hidden layer) | mlp | dmp (motor primitives)
hidden: [16]            # hidden widths of the mlp policy (tanh)
basis_functions: 31          # Gaussian basis functions per joint of the dmp policy
demonstration: ball_in_cup   # the trajectory the dmp policy's weights are fitted to (imitation)
population: 10          # episodes of the stochastic policy per gradient estimate
exploration: gaussian   # gaussian (noise on every action) | sde (state-dependent, redrawn per episode)
sigma0: 0.3             # initial exploration std, in action units
step_size: 0.7          # length of each normalised step of [theta, log sigma]; alpha of a plain one
step: normalised        # normalised (fixed length step_size) | plain (step_size * gradient: small near an optimum)
learn_sigma: true       # adapt sigma along the gradient too
