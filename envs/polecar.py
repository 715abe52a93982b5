"""The pole-balancing car of Bocsi & Csato (seed 001, Fig. 1(a)): a car on a floor with a pole on top.

A four-wheeled 1.0 kg car drives on a floor through wheel contact with friction; a 0.1 kg, 1.0 m
pole stands on a free hinge on its top and falls forward or backward (``assets/polecar.xml``).
Each wheel has a motor of at most 0.125 N m, which on 0.05 m wheels gives at most 10 N of traction
in all, the cart-pole's force. There is no rail: the car may leave its line, and the episode fails
when it leaves the square arena of +-2.4 m. The agent acts at 50 Hz.

The physics steps ``timestep`` seconds (implicit-fast Euler), 10 ms by default, the step of
gymnasium's HalfCheetah and Ant, which also drive on contacts: two physics steps per action.
A finer step (any that divides the 20 ms control period, e.g. 0.002) costs more per action and
keeps the car closer to a converged integration; docs/bocsi_csato.md measures both.

The interface is the cart-pole's (envs/cartpole.py), so that every method and preset of the
cart-pole runs here with ``env=polecar``:

  * observation ``[x, theta, x_dot, theta_dot]``: the car's position along the floor's x axis (its
    heading at the start), the pole's angle from the vertical in the car's plane (0 = upright,
    positive towards the car's front), and their velocities;
  * task ``balance``: starts near upright (each of the four uniform in +-0.05, the wheels rolling
    with the car); fails when the pole leaves +-12 degrees or the car leaves the arena
    (|x| or |y| > 2.4 m). Success: the full 1000 steps (20 s);
  * reward in [0, 1], the smooth upright reward of the cart-pole with the car's distance from the
    centre, d = max(|x|, |y|)::

        r = (1 + cos theta) / 2  *  (1 - (d / 2.4)^2 / 2)  *  (1 - u^2 / 5)

  * actions: ``continuous`` -- a Box(-1, 1): the torque of all four wheel motors, as a fraction of
    their limit; ``discrete`` -- Discrete(n) choosing one of ``discrete_forces`` (newtons of
    traction, within +-10 N).

``info["is_success"]`` says at every step whether the episode would count as a success if it ended
there.
"""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np

from rlcore.envs.mujoco_env import MujocoEnv, force_actions, motor_command

MODEL_PATH = Path(__file__).parent / "assets" / "polecar.xml"

ACTIONS = ("continuous", "discrete")
ANGLE_LIMIT = 12 * math.pi / 180
ARENA_LIMIT = 2.4  # m, half the side of the square arena
MAX_TRACTION = 10.0  # N: four wheel motors of 0.125 N m on wheels of 0.05 m
START_SPREAD = 0.05
CONTROL_PERIOD = 0.02  # s: the agent acts at 50 Hz


def steps_per_action(timestep: float) -> int:
    """Physics steps of ``timestep`` s in one action's 20 ms; 0 where ``timestep`` does not divide it."""
    steps = round(CONTROL_PERIOD / timestep) if timestep > 0 else 0
    return steps if steps >= 1 and abs(steps * timestep - CONTROL_PERIOD) < 1e-9 else 0


class PoleCarEnv(MujocoEnv):
    """Pole-balancing car on a floor; see the module docstring for observation, reward and task."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 50}

    def __init__(
        self,
        task: str = "balance",
        actions: str = "continuous",
        discrete_forces: tuple[float, ...] = (-10.0, 0.0, 10.0),
        timestep: float = 0.01,
        render_mode: str | None = None,
        width: int = 640,
        height: int = 480,
    ):
        if task != "balance":
            raise ValueError(f"task={task!r} is not one of ['balance']")
        if actions not in ACTIONS:
            raise ValueError(f"actions={actions!r} is not one of {list(ACTIONS)}")
        frame_skip = steps_per_action(timestep)
        if not frame_skip:
            raise ValueError(
                f"timestep={timestep!r} must divide the control period of {CONTROL_PERIOD} s (e.g. 0.01, 0.002)"
            )
        self.task, self.actions = task, actions
        self.load_model(MODEL_PATH, frame_skip, render_mode, width, height, timestep)
        model = self.model
        self._hinge_qpos = int(model.joint("hinge").qposadr[0])
        self._hinge_qvel = int(model.joint("hinge").dofadr[0])
        self._wheel_qvel = [int(model.joint(f"wheel_{w}").dofadr[0]) for w in ("fl", "fr", "bl", "br")]
        self._wheel_radius = float(model.geom("wheel_fl").size[0])
        # views into the simulation's arrays, read and written at every step
        self._qpos, self._qvel, self._ctrl = self.data.qpos, self.data.qvel, self.data.ctrl
        self._pole_axis = self.data.xmat[model.body("pole").id].reshape(3, 3)[:, 2]
        self._car_heading = self.data.xmat[model.body("car").id].reshape(3, 3)[:, 0]
        self._rest_height = self._settled_height()

        self.action_space, self._controls = force_actions(actions, discrete_forces, MAX_TRACTION)
        high = np.array([np.inf, np.pi, np.inf, np.inf], dtype=np.float32)
        self.observation_space = gym.spaces.Box(-high, high, dtype=np.float32)

    def _settled_height(self) -> float:
        """The car's height once its wheels rest on the floor (1 s of settling from the model's pose)."""
        data = mujoco.MjData(self.model)
        mujoco.mj_step(self.model, data, nstep=round(1.0 / self.model.opt.timestep))
        return float(data.qpos[2])

    # -- gymnasium API -----------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        x, theta, x_dot, theta_dot = self.np_random.uniform(-START_SPREAD, START_SPREAD, size=4)
        self.data.qpos[0], self.data.qpos[2] = x, self._rest_height
        self.data.qpos[self._hinge_qpos] = theta
        self.data.qvel[0] = x_dot
        self.data.qvel[self._wheel_qvel] = x_dot / self._wheel_radius  # rolling, not sliding
        self.data.qvel[self._hinge_qvel] = theta_dot
        mujoco.mj_forward(self.model, self.data)
        return self._observation(), {"is_success": False}

    def step(self, action):
        control = motor_command(action, self._controls)
        self._ctrl.fill(control)
        mujoco.mj_step(self.model, self.data, nstep=self.frame_skip)

        x, y, theta, x_dot, theta_dot = self._state()
        distance = max(abs(x), abs(y))
        reward = (1 + math.cos(theta)) / 2 * (1 - min(1.0, (distance / ARENA_LIMIT) ** 2) / 2) * (1 - control**2 / 5)
        terminated = abs(theta) > ANGLE_LIMIT or distance > ARENA_LIMIT
        observation = np.array((x, theta, x_dot, theta_dot), dtype=np.float32)
        return observation, reward, terminated, False, {"is_success": not terminated}

    # -- helpers -------------------------------------------------------------------------------
    def _observation(self) -> np.ndarray:
        x, _, theta, x_dot, theta_dot = self._state()
        return np.array((x, theta, x_dot, theta_dot), dtype=np.float32)

    def _state(self) -> tuple[float, float, float, float, float]:
        """x, y, theta, x_dot, theta_dot: theta from the pole's axis in the car's vertical plane."""
        axis_x, axis_y, axis_z = self._pole_axis.tolist()
        heading_x, heading_y, _ = self._car_heading.tolist()
        theta = math.atan2(axis_x * heading_x + axis_y * heading_y, axis_z)
        qpos, qvel = self._qpos.tolist(), self._qvel.tolist()  # python floats: cheaper than numpy scalars
        pitch_rate = qvel[4]  # the free joint's angular velocity about the car's y axis
        return qpos[0], qpos[1], theta, qvel[0], qvel[self._hinge_qvel] + pitch_rate
