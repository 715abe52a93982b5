"""The pole-balancing car (cart-pole) as a MuJoCo gymnasium environment.

A 1.0 kg cart on a 4.8 m rail carries a 0.1 kg, 1.0 m pole on a free hinge and is pushed by a
motor force of at most 10 N (``assets/cartpole.xml``). The agent acts at 50 Hz. The physics
integrates RK4 steps of 20 ms in the balance task and of 2 ms in the swing-up (``PHYSICS``).

Observation (``observation=``):
  * ``angle`` -- ``[x, theta, x_dot, theta_dot]``: cart position (m), pole angle (rad, 0 = upright,
    wrapped to [-pi, pi)), and their velocities;
  * ``sincos`` -- ``[x, cos theta, sin theta, x_dot, theta_dot]``: the angle as a point on the unit
    circle, which is continuous where the wrapped angle jumps from pi to -pi (the hanging pole of
    the swing-up passes there at every swing).

Tasks (``task=``):
  * ``balance`` -- starts near upright (every state variable uniform in +-0.05, or in
    +-``start_spread[i]``, e.g. to collect varied data for LSPI); the episode
    terminates when the pole leaves +-12 degrees or the cart leaves the +-2.4 m rail. Success: the
    episode lasts its full 1000 steps (20 s).
  * ``swingup`` -- starts hanging down; never terminates. Success: the pole is upright
    (within +-12 degrees) for the last 100 steps (2 s) of the episode.

Episodes are cut at 1000 steps by gymnasium's ``TimeLimit`` (``gym.make(..., max_episode_steps=N)``
changes it). ``info["is_success"]`` says at every step whether the episode would count as a
success if it ended there, so the last step's info carries the episode's outcome.

Reward (both tasks), in [0, 1], the smooth upright reward of the dm_control cart-pole::

    r = (1 + cos theta) / 2  *  (1 - (x / 2.4)^2 / 2)  *  (1 - u^2 / 5)  [ * (1 + exp(-theta_dot^2 / 25)) / 2 ]

with ``u`` the normalised action in [-1, 1]; the bracketed velocity term only for ``swingup``.

Actions (``actions=``): ``continuous`` -- a Box(-1, 1) scaled by the motor's 10 N gear;
``discrete`` -- Discrete(n) choosing one of ``discrete_forces`` (newtons).
"""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np

from rlcore.envs.mujoco_env import MujocoEnv, force_actions, motor_command

MODEL_PATH = Path(__file__).parent / "assets" / "cartpole.xml"

TASKS = ("balance", "swingup")
ACTIONS = ("continuous", "discrete")
OBSERVATIONS = ("angle", "sincos")
ANGLE_LIMIT = 12 * math.pi / 180
RAIL_LIMIT = 2.4
UPRIGHT_STEPS_FOR_SWINGUP_SUCCESS = 100
# Physics per task: (RK4 time step in s, steps per 20 ms action). The balance task keeps the pole
# within 12 degrees and the cart on the rail, where one 20 ms step stays within 1.1e-5 of a 0.5 ms
# reference (benchmarks/integration.md); the swing-up's cart runs into the end stops, which need
# the XML's 2 ms.
PHYSICS = {"balance": (0.02, 1), "swingup": (0.002, 10)}


class CartPoleEnv(MujocoEnv):
    """Pole-balancing car; see the module docstring for observation, reward and tasks."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        task: str = "balance",
        actions: str = "continuous",
        discrete_forces: tuple[float, ...] = (-10.0, 0.0, 10.0),
        start_spread: tuple[float, ...] | None = None,
        observation: str = "angle",
        render_mode: str | None = None,
        width: int = 640,
        height: int = 480,
    ):
        if task not in TASKS:
            raise ValueError(f"task={task!r} is not one of {list(TASKS)}")
        if actions not in ACTIONS:
            raise ValueError(f"actions={actions!r} is not one of {list(ACTIONS)}")
        if observation not in OBSERVATIONS:
            raise ValueError(f"observation={observation!r} is not one of {list(OBSERVATIONS)}")
        if start_spread is not None and (len(start_spread) != 4 or min(start_spread) < 0):
            raise ValueError(f"start_spread={list(start_spread)} must be 4 half-widths >= 0")
        self.start_spread = np.full(4, 0.05) if start_spread is None else np.asarray(start_spread, dtype=np.float64)
        self.task = task
        self.actions = actions
        self.observation = observation
        timestep, frame_skip = PHYSICS[task]
        self.load_model(MODEL_PATH, frame_skip, render_mode, width, height, timestep)
        self.max_force = float(self.model.actuator_gear[0, 0])
        # views into the simulation's arrays, read and written at every step
        self._qpos, self._qvel, self._ctrl = self.data.qpos, self.data.qvel, self.data.ctrl

        self.action_space, self._controls = force_actions(actions, discrete_forces, self.max_force)
        if observation == "angle":
            high = np.array([np.inf, np.pi, np.inf, np.inf], dtype=np.float32)
        else:
            high = np.array([np.inf, 1.0, 1.0, np.inf, np.inf], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)

        self._upright_steps = 0

    # -- gymnasium API -----------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        if self.task == "balance":
            x, theta, x_dot, theta_dot = self.np_random.uniform(-self.start_spread, self.start_spread)
        else:
            x, theta, x_dot, theta_dot = 0.01 * self.np_random.standard_normal(4)
            theta += math.pi
        self.data.qpos[:] = (x, theta)
        self.data.qvel[:] = (x_dot, theta_dot)
        mujoco.mj_forward(self.model, self.data)
        self._upright_steps = 0
        return self._observation(), {"is_success": False}

    def step(self, action):
        control = motor_command(action, self._controls)
        self._ctrl[0] = control
        mujoco.mj_step(self.model, self.data, nstep=self.frame_skip)

        x, angle = self._qpos.tolist()  # python floats: cheaper than numpy scalars below
        x_dot, theta_dot = self._qvel.tolist()
        theta = wrap_angle(angle)
        upright = abs(theta) <= ANGLE_LIMIT
        self._upright_steps = self._upright_steps + 1 if upright else 0

        reward = (1 + math.cos(theta)) / 2 * (1 - min(1.0, (x / RAIL_LIMIT) ** 2) / 2) * (1 - control**2 / 5)
        if self.task == "balance":
            terminated = not upright or abs(x) > RAIL_LIMIT
            success = not terminated
        else:
            reward *= (1 + math.exp(-(theta_dot**2) / 25)) / 2
            terminated = False
            success = self._upright_steps >= UPRIGHT_STEPS_FOR_SWINGUP_SUCCESS
        observation = self._observation_of(x, angle, theta, x_dot, theta_dot)
        return observation, reward, terminated, False, {"is_success": success}

    # -- helpers -------------------------------------------------------------------------------
    def _observation(self) -> np.ndarray:
        x, angle = self._qpos.tolist()
        x_dot, theta_dot = self._qvel.tolist()
        return self._observation_of(x, angle, wrap_angle(angle), x_dot, theta_dot)

    def _observation_of(self, x: float, angle: float, theta: float, x_dot: float, theta_dot: float) -> np.ndarray:
        """The observation of the state; ``angle`` is the hinge's, ``theta`` the same angle in [-pi, pi)."""
        if self.observation == "sincos":
            return np.array((x, math.cos(angle), math.sin(angle), x_dot, theta_dot), dtype=np.float32)
        return np.array((x, theta, x_dot, theta_dot), dtype=np.float32)


def wrap_angle(angle: float) -> float:
    """The angle in [-pi, pi)."""
    return (angle + math.pi) % (2 * math.pi) - math.pi
