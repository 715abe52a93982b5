# SARSA: on-policy TD control, Q(s, a) += alpha [r + gamma Q(s', a') - Q(s, a)].
# Tabular, epsilon-greedy; discrete actions. See rlcore/algos/sarsa.py and rlcore/algos/tabular.py.
defaults:
  - /schema/algo/sarsa@_here_
  - _self_

gamma: 0.99
epsilon: 0.1          # epsilon-greedy exploration
initial_q: 0.0        # Q table's starting value
learning_rate: 0.1    # alpha, the TD step size
# State discretizer, for an env with continuous observations (e.g. the cart-pole): bins[i]
# equal intervals of dimension i between low[i] and high[i]; empty for a discrete env.
bins: []
low: []
high: []
