# Hierarchical RL (Morimoto & Doya 2001): upper-level Q-learning over sub-goal postures, lower-level
# RBF actor-critics reaching them; continuous actions. See rlcore/algos/hierarchical.py.
defaults:
  - /schema/algo/hierarchical@_here_
  - _self_

# upper level: boxes over the observation (bins[i] intervals from low[i] to high[i]; 1 = ignored)
# (hip, knee, theta_m, and the pitch velocity: at rest or rolling forward onto the foot)
bins: [1, 4, 4, 2, 1, 1, 4]
low: [-1.0, 0.0, -2.6, -1.0, -10.0, -10.0, -1.2]
high: [1.0, 3.0, 0.0, 3.0, 10.0, 10.0, 1.2]
joints: [1, 2]                 # observation indices of the joint angles a sub-goal sets (hip, knee)
joint_velocities: [4, 5]       # ... and of their velocities
subgoal_grid: [[0.0, 1.6, 3.0], [0.0, -0.5, -1.6, -2.6]]  # sub-goals: every (hip, knee) pair
subgoal_steps: 8               # env steps per sub-goal (0.16 s)
subgoal_tolerance: 0.3         # rad: a joint this close to its sub-goal angle has reached it
balance_index: 6               # observation index of theta_m: a sub-goal puts the centre of mass over the foot
balance_tolerance: 0.5         # rad: |theta_m| at most this for a reached sub-goal
subgoal_reward: 0.4            # upper reward at a reached sub-goal: subgoal_reward * Y / L (< 0.5)
goal_posture: [0.0, 0.0]       # joint angles of the final goal, upright (with theta_m 0; upper reward 1)
upper_gamma: 0.98              # discount per sub-goal
upper_learning_rate: 0.3       # alpha of the upper Q-learning
replay_sweeps: 1               # backward replays of the last episode's sub-goal transitions (0: none)
epsilon: 0.0                   # epsilon-greedy choice of sub-goals (0: greedy, optimism explores)
initial_q: 1.0                 # optimistic Q(s, g)
demonstration: []              # sub-goal postures [hip, knee] the first demonstration_trials training trials follow
demonstration_trials: 0        # (seed 002 p.6-7, a demonstration as a bootstrap; 0: learn from scratch)
return_probability: 0.0        # Go-Explore: a training trial first returns to a cell of its archive, then explores at random (0: never)
return_height_power: 0.0       # ... a cell picked with weight (1 + its height bin)^this / sqrt(1 + times picked) (0: the count weight alone)
goal_bias: 0.0                 # ... then its random sub-goals are the goal posture with this probability (0: drawn uniformly)
# the search around the swings found (0: none): re-tests of the sub-goal prefixes of standing trials and near misses, and of their mutants
retest_probability: 0.0        # fraction of training trials that re-test a candidate, once there is one
mutation_probability: 0.5      # ... of which play a mutant of it (a sub-goal repeated, deleted, replaced or inserted)
candidate_length: 11           # the most sub-goals in a candidate
option_tries: 10               # a candidate tried this often ...
option_rate: 0.8               # ... standing at least this fraction of them may become the option (one more upper choice)
success_height: 0.9            # a trial stands when the reward Y / L is at least this ...
success_steps: 150             # ... for its last this many steps (the env's success test)
candidate_steps: 60            # a trial that fell after this many steps in a row at that height is a near miss: a candidate too
settle_steps: 0                # steps at each episode's start in which the servo alone holds settle_posture (0: none)
settle_posture: []             # joint angles held while settling
# lower level: one actor-critic per sub-goal on Gaussian RBF features (rlcore/features.py)
centres: [3, 3, 3, 1, 1, 1, 3]
rbf_low: [-1.0, 0.0, -2.6, -5.0, -10.0, -10.0, -1.2]
rbf_high: [1.0, 3.0, 0.0, 5.0, 10.0, 10.0, 1.2]
widths: []                     # per-dimension widths; empty: the spacing of the centres
normalised: true               # divide the features by their sum
gamma: 0.95                    # discount of the lower critics
critic_learning_rate: 0.1
actor_learning_rate: 0.001
sigma: 0.02                    # std of the Gaussian exploration on the torques
servo_gain: 10.0               # u = servo_gain * (q_ref - q) - servo_damping * q_dot + theta^T phi(s)
servo_damping: 0.3
servo_ramp_steps: 4            # the servo's reference reaches the sub-goal in this many steps (1: at once)
hold_servo: []                 # [gain, damping] of the servo while it holds the reached goal posture ([]: servo_gain, servo_damping)
