# Every-visit Monte Carlo control: Q(s, a) follows the returns observed after each visit.
# Tabular, epsilon-greedy; discrete actions. See rlcore/algos/mc.py and rlcore/algos/tabular.py.
defaults:
  - /schema/algo/mc@_here_
  - _self_

gamma: 0.99
epsilon: 0.2                   # epsilon-greedy exploration at the start ...
epsilon_decay_episodes: 500.0  # ... decaying as epsilon / (1 + episodes / this); 0: constant
step_size: forgetting          # forgetting | constant | sample_average (1 / N(s, a)); see mc.py
learning_rate: 0.005           # forgetting: the old Q fades by 1 - this per episode; constant: alpha
initial_q: 0.0                 # Q table's starting value
# State discretizer, for an env with continuous observations (e.g. the cart-pole): bins[i]
# equal intervals of dimension i between low[i] and high[i]; empty for a discrete env.
bins: []
low: []
high: []
