# Every-visit Monte Carlo control: Q(s, a) averages the returns that followed each visit.
# Tabular, epsilon-greedy; discrete actions. See rlcore/algos/mc.py and rlcore/algos/tabular.py.
defaults:
  - /schema/algo/mc@_here_
  - _self_

gamma: 0.99
epsilon: 0.1          # epsilon-greedy exploration
initial_q: 0.0        # Q table's starting value
# State discretizer, for an env with continuous observations (e.g. the cart-pole): bins[i]
# equal intervals of dimension i between low[i] and high[i]; empty for a discrete env.
bins: []
low: []
high: []
