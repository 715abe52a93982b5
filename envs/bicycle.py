"""The bicycle of Randløv & Alstrøm (1998), as Lagoudakis & Parr (2003) used it for LSPI.

Seed 002 p.72-75: "learn to balance and to ride a bicycle to a target position located 1 km away".
The dynamics are the paper's own equations, not a MuJoCo model: the reproduction is of their
simulator, a rigid bicycle at constant speed whose lean is driven by gravity, the rider's
displacement and the centrifugal force of steering.

Constants (Randløv & Alstrøm 1998, section 6 and their C simulator):
  * speed v = 10/3.6 m/s (10 km/h), gravity g = 9.82 m/s^2, time step dt = 0.01 s (Euler);
  * h = 0.94 m (height of the centre of mass), d_CM = 0.30 m (vertical distance from the centre of
    mass to the rider's), c = 0.66 m (horizontal distance from the front tyre's contact point to
    the centre of mass), l = 1.11 m (distance between the tyres' contact points);
  * masses M_c = 15 kg (bicycle), M_d = 1.7 kg (a tyre), M_p = 60 kg (rider); tyre radius r = 0.34 m;
  * moments of inertia I_bc = 13/3 M_c h^2 + M_p (h + d_CM)^2 (bicycle and rider about the contact
    line), I_dc = M_d r^2, I_dv = 3/2 M_d r^2, I_dl = 1/2 M_d r^2 (a tyre about its axle and its
    diameter); the tyres spin at sigma_dot = v / r.

Equations of motion, with the lean of the common centre of mass phi = omega + atan(d / h)::

    omega_ddot = ( M h g sin(phi) - cos(phi) [ I_dc sigma_dot theta_dot
                   + sign(theta) v^2 ( M_d r (1/r_f + 1/r_b) + M h / r_CM ) ] ) / I_bc
    theta_ddot = ( T - I_dv sigma_dot omega_dot ) / I_dl

where r_f = l / |sin theta|, r_b = l / |tan theta|, r_CM = sqrt((l - c)^2 + l^2 / tan^2 theta) are
the radii the front tyre, back tyre and centre of mass turn on. The handlebar stops at +-80
degrees. The tyres' contact points move along those circles; their positions set the heading.

State: omega (the bicycle's angle from vertical), its first and second derivatives, theta (the
handlebar's angle), its derivative, and the contact points of the tyres on the plane.

Observation (Lagoudakis & Parr's six variables), ``[theta, theta_dot, omega, omega_dot,
omega_ddot, psi]``, where psi in [-pi, pi] is the angle from the bicycle's heading to the line from
its front tyre to the goal (positive: the goal lies to the right).

Actions (Lagoudakis & Parr's Matlab package, ``bicycle_actions.m``): 5 of the 9 pairs of handlebar
torque T in {-2, 0, +2} N m and rider displacement d in {-0.02, 0, +0.02} m, those with one of them
zero: 0: (0, -0.02), 1: (0, 0), 2: (0, +0.02), 3: (+2, 0), 4: (-2, 0). Noise (both papers):
uniform in [-0.02, +0.02] m added to the displacement at every step.

Failure (both papers): the bicycle has fallen when |omega| > pi/15 (12 degrees); the episode
terminates with reward -1.

Tasks (``task=``):
  * ``balance`` -- reward ``lean_reward * ((omega / (pi/15))^2 - (omega' / (pi/15))^2)`` at every
    step, omega and omega' the lean before and after it, and -1 for the fall. The lean term is
    the reward of Lagoudakis & Parr's own simulator (``bicycle.c`` of their Matlab package:
    ``sqr(old_omega*15/mypi) - sqr(omega*15/mypi)``); it pays for every step that brings the
    bicycle closer to upright. ``lean_reward=0``: reward 0 until the fall. Success: the episode
    reaches its time limit without falling.
  * ``goal`` -- the goal is 1 km away, a circle of 10 m radius (Randløv & Alstrøm); it lies to the
    right of the start, at psi = pi/2 (the start of Lagoudakis & Parr's experiment). Reward: the
    lean term of ``balance`` plus ``progress_reward`` per metre the front tyre comes closer to the
    goal's centre (Lagoudakis & Parr's shaping, a reward proportional to the change of the distance
    to the goal), -1 for the fall. Success: reaching the goal at least once (Lagoudakis & Parr's
    ``bicycle_evalpol.m``: the episode rides on after it, and a later fall does not undo the
    success).

Every episode starts upright and at rest (omega = theta = 0 and their derivatives), back tyre at
the origin, heading along +y, the goal at (1000, 0). With ``start_spread`` (the training episodes
of LSPI's random data) omega, omega_dot, theta and theta_dot start uniform in +-start_spread[0..3]
and the heading uniform in +-start_spread[4] from the start's (the goal at psi = pi/2 +- that):
data from the whole region where balancing is decided, as Lagoudakis & Parr's random episodes.

Episodes are cut at ``max_episode_steps`` by gymnasium's ``TimeLimit``. Lagoudakis & Parr's
evaluation episodes last at most 72000 steps (720 s, 2 km of riding).
``info["is_success"]`` says at every step whether the episode would count as a success if it
ended there.
"""

from __future__ import annotations

import math

import gymnasium as gym
import numpy as np

TASKS = ("balance", "goal")
# (handlebar torque T in N m, rider displacement d in m) of each action
ACTIONS = ((0.0, -0.02), (0.0, 0.0), (0.0, 0.02), (2.0, 0.0), (-2.0, 0.0))
DISPLACEMENT_NOISE = 0.02
FALL_ANGLE = math.pi / 15
HANDLEBAR_LIMIT = 80 * math.pi / 180
GOAL = (1000.0, 0.0)
GOAL_RADIUS = 10.0
LEAN_REWARD = 1.0  # weight of the lean term (bicycle.c)
PROGRESS_REWARD = 0.01  # per metre towards the goal
FALL_REWARD = -1.0
STRAIGHT_RADIUS = 1e8  # the turning radii when the handlebar is straight ("just a large number")

DT = 0.01
V = 10.0 / 3.6
G = 9.82
D_CM, C, H, L = 0.30, 0.66, 0.94, 1.11
M_C, M_D, M_P, R = 15.0, 1.7, 60.0, 0.34
M = M_C + M_P
I_BC = 13.0 / 3.0 * M_C * H**2 + M_P * (H + D_CM) ** 2
I_DC = M_D * R**2
I_DV = 1.5 * M_D * R**2
I_DL = 0.5 * M_D * R**2
SIGMA_DOT = V / R


def _sign(x: float) -> float:
    return (x > 0) - (x < 0)


def steer_into_the_lean(obs: np.ndarray, lean_per_goal_angle: float = 0.0) -> int:
    """A hand-written bang-bang controller (the physics tests' and scripts/diagnose_bicycle.py's):
    turn the handlebar towards a target angle that grows with the lean and its rate (and, to ride
    to the goal, with the angle to the goal); it balances for minutes."""
    theta, theta_dot, omega, omega_dot, _, psi = obs
    wanted_lean = lean_per_goal_angle * max(-1.0, min(1.0, psi))
    target = 2 * (omega - wanted_lean) + 0.5 * omega_dot
    push = 2 * (target - theta) - 0.3 * theta_dot
    return 3 if push > 0.05 else 4 if push < -0.05 else 1


class BicycleEnv(gym.Env):
    """Randløv & Alstrøm's bicycle; see the module docstring for the model, tasks and rewards."""

    metadata = {"render_modes": []}

    def __init__(
        self,
        task: str = "balance",
        start_spread: tuple[float, ...] | None = None,
        lean_reward: float = LEAN_REWARD,
        progress_reward: float = PROGRESS_REWARD,
    ):
        if task not in TASKS:
            raise ValueError(f"task={task!r} is not one of {list(TASKS)}")
        if start_spread is not None and (len(start_spread) != 5 or min(start_spread) < 0):
            raise ValueError(f"start_spread={list(start_spread)} must be 5 half-widths >= 0")
        self.task = task
        self.lean_reward, self.progress_reward = lean_reward, progress_reward
        self.start_spread = None if start_spread is None else np.asarray(start_spread, dtype=np.float64)
        high = np.array([HANDLEBAR_LIMIT, np.inf, np.inf, np.inf, np.inf, math.pi])
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float64)
        self.action_space = gym.spaces.Discrete(len(ACTIONS))
        self._reset_state(0.0, 0.0, 0.0, 0.0, 0.0)

    def _reset_state(self, omega, omega_dot, theta, theta_dot, heading) -> None:
        self.omega, self.omega_dot, self.omega_ddot = omega, omega_dot, 0.0
        self.theta, self.theta_dot = theta, theta_dot
        self.x_b, self.y_b = 0.0, 0.0
        self.x_f, self.y_f = -L * math.sin(heading), L * math.cos(heading)
        self.heading = heading  # Randløv's psi: from +y, positive towards -x
        self.distance = self._distance_to_goal()
        self.reached_goal = False

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        if self.start_spread is None:
            self._reset_state(0.0, 0.0, 0.0, 0.0, 0.0)
        else:
            self._reset_state(*(float(x) for x in self.np_random.uniform(-self.start_spread, self.start_spread)))
        return self._observation(), {"is_success": False}

    def step(self, action):
        torque, displacement = ACTIONS[int(action)]
        displacement += float(self.np_random.uniform(-DISPLACEMENT_NOISE, DISPLACEMENT_NOISE))
        lean_before = self.omega
        self._integrate(torque, displacement)
        new_distance = self._distance_to_goal()
        progress, self.distance = self.distance - new_distance, new_distance
        fallen = abs(self.omega) > FALL_ANGLE
        self.reached_goal = self.reached_goal or new_distance < GOAL_RADIUS
        if fallen:
            reward = FALL_REWARD
        else:
            reward = self.lean_reward * ((lean_before / FALL_ANGLE) ** 2 - (self.omega / FALL_ANGLE) ** 2)
            if self.task == "goal":
                reward += self.progress_reward * progress
        success = self.reached_goal if self.task == "goal" else not fallen
        return self._observation(), reward, fallen, False, {"is_success": success}

    def _integrate(self, torque: float, displacement: float) -> None:
        """One Euler step of dt (Randløv & Alstrøm's equations; see the module docstring)."""
        theta = self.theta
        if theta == 0:
            r_f = r_b = r_cm = STRAIGHT_RADIUS
        else:
            r_f = L / abs(math.sin(theta))
            r_b = L / abs(math.tan(theta))
            r_cm = math.sqrt((L - C) ** 2 + L**2 / math.tan(theta) ** 2)
        phi = self.omega + math.atan(displacement / H)
        centrifugal = _sign(theta) * V**2 * (M_D * R * (1 / r_f + 1 / r_b) + M * H / r_cm)
        gyroscopic = I_DC * SIGMA_DOT * self.theta_dot
        self.omega_ddot = (M * H * G * math.sin(phi) - math.cos(phi) * (gyroscopic + centrifugal)) / I_BC
        theta_ddot = (torque - I_DV * SIGMA_DOT * self.omega_dot) / I_DL
        self.omega_dot += self.omega_ddot * DT
        self.omega += self.omega_dot * DT
        self.theta_dot += theta_ddot * DT
        self.theta = max(-HANDLEBAR_LIMIT, min(HANDLEBAR_LIMIT, theta + self.theta_dot * DT))

        # the tyres' contact points move along their circles (chord of the arc v dt)
        heading = self.heading
        front = heading + theta + _sign(heading + theta) * math.asin(min(1.0, V * DT / (2 * r_f)))
        back = heading + _sign(heading) * math.asin(min(1.0, V * DT / (2 * r_b)))
        self.x_f -= V * DT * math.sin(front)
        self.y_f += V * DT * math.cos(front)
        self.x_b -= V * DT * math.sin(back)
        self.y_b += V * DT * math.cos(back)
        length = math.hypot(self.x_f - self.x_b, self.y_f - self.y_b)
        if abs(length - L) > 0.01:  # round-off changes the bicycle's length; restore it
            self.x_b += (self.x_b - self.x_f) * (L - length) / length
            self.y_b += (self.y_b - self.y_f) * (L - length) / length
        self.heading = math.atan2(self.x_b - self.x_f, self.y_f - self.y_b)

    def _distance_to_goal(self) -> float:
        return math.hypot(GOAL[0] - self.x_f, GOAL[1] - self.y_f)

    def angle_to_goal(self) -> float:
        """psi: from the heading to the line front tyre -> goal, positive clockwise (goal to the right)."""
        heading_x, heading_y = self.x_f - self.x_b, self.y_f - self.y_b
        goal_x, goal_y = GOAL[0] - self.x_f, GOAL[1] - self.y_f
        cross = heading_x * goal_y - heading_y * goal_x
        return math.atan2(-cross, heading_x * goal_x + heading_y * goal_y)

    def _observation(self) -> np.ndarray:
        return np.array(
            [self.theta, self.theta_dot, self.omega, self.omega_dot, self.omega_ddot, self.angle_to_goal()],
            dtype=np.float64,
        )
