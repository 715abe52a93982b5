"""Ball-in-a-cup on a planar three-joint arm (Kober & Peters 2011; seed 002 p.80) as a gymnasium env.

A shoulder-elbow-wrist arm moving in the x-z plane holds a cup; a 0.03 kg ball hangs from the
cup's bottom on a 0.3 m string (``assets/ball_in_cup.xml``). The task: swing the ball up and
catch it in the cup. The agent acts at 100 Hz; an episode lasts ``max_episode_steps`` steps
(250, 2.5 s).

Tasks (``task=``):
  * ``catch`` -- the easy variant: every episode starts from the same state, the arm at rest in
    its rest pose, the ball hanging still. A deterministic simulation from one state: an open-loop
    swing that catches once catches always.
  * ``catch_noisy`` -- every episode starts from its own state: each joint within
    +-``ARM_ANGLE_NOISE`` rad of the rest pose and turning at up to +-``ARM_VELOCITY_NOISE``
    rad/s, the ball swinging on its taut string, up to +-``BALL_ANGLE_NOISE`` rad from
    vertical at up to +-``BALL_SPEED_NOISE`` m/s (all uniform). The same open-loop swing then
    catches from some starts and misses from others.

Action: the three joint accelerations (rad/s^2, each within +-``MAX_ACCELERATION``). A tracking
controller integrates them into a reference trajectory (exactly, for an acceleration held over
each of the five physics steps of a control step) that the joints' PD servos follow.

Observation: ``[q_shoulder, q_elbow, q_wrist, dq_shoulder, dq_elbow, dq_wrist, ball_x, ball_z]``
-- joint angles (rad) and velocities (rad/s) and the ball's Cartesian position (m).

Reward, after the seed: when the ball passes the rim's height moving downwards (measured in the
cup's frame), its closeness to the rim's centre there is ``exp(-alpha d^2)``, ``d`` its distance
(m) from the centre in the rim's plane (``alpha = REWARD_SHARPNESS``). The reward is the
improvement of the best closeness so far, zero at every other step, so the return is the
closeness of the best pass, in [0, 1]; a ball that ends in the cup has passed inside its walls
(return >= 0.78). ``info["is_success"]`` says whether the ball is inside the cup; the last
step's value is the episode's outcome.
"""

from __future__ import annotations

import math
from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np

from rlcore.envs.mujoco_env import MujocoEnv

MODEL_PATH = Path(__file__).parent / "assets" / "ball_in_cup.xml"

ARM_JOINTS = ("shoulder", "elbow", "wrist")
CONTROL_PERIOD = 0.01  # s: the model's 2 ms timestep times the default frame_skip of 5
MAX_ACCELERATION = 250.0  # rad/s^2 per joint
REWARD_SHARPNESS = 100.0  # alpha in exp(-alpha d^2), 1/m^2: 0.78 at the cup's wall (d = 0.05 m)
CUP_INNER_HALF_WIDTH = 0.05  # m, from the cup's axis to the inside of its wall
CUP_DEPTH = 0.09  # m, from the inside of the bottom to the rim
STRING_LENGTH = 0.3  # m, from the anchor under the cup to the ball's centre
TASKS = ("catch", "catch_noisy")
ARM_ANGLE_NOISE = 0.03  # rad: catch_noisy's start, each joint
ARM_VELOCITY_NOISE = 0.2  # rad/s
BALL_ANGLE_NOISE = 0.1  # rad, the string from vertical
BALL_SPEED_NOISE = 0.2  # m/s, along the ball's circle

# The demonstrations: a hand-written swing of four Gaussian bumps per joint (rad), centred at
# 0.4, 0.65, 0.9 and 1.15 s, 0.12 s wide, that starts and ends in the rest pose; the wrist also
# cancels the shoulder and elbow so that the cup stays upright but for its own bumps. Their
# amplitudes are a fraction of those of a swing that catches (``CATCHING_AMPLITUDES``, found by a
# coarse search while this model was built):
#   * 0.7 (``demonstration()``, for ``catch``): the ball flies above the rim's height twice but
#     passes it 0.21 m and then 0.14 m from the cup's centre (return 0.15);
#   * FAR_DEMONSTRATION_SCALE (``demonstration(FAR_DEMONSTRATION_SCALE)``, for ``catch_noisy``):
#     the ball no longer reaches the rim's height from any of the evaluation starts (return 0).
DEMONSTRATION_DURATION = 2.0  # s: the swing, then 0.4 s at rest
DEMONSTRATION_BUMP_CENTRES = (0.4, 0.65, 0.9, 1.15)  # s
DEMONSTRATION_BUMP_WIDTH = 0.12  # s
CATCHING_AMPLITUDES = np.array(
    [
        [-1.6, 0.3, 1.0, -0.7],  # shoulder
        [0.7, -1.0, -0.9, -0.8],  # elbow
        [-0.4, 1.4, -0.5, 0.7],  # wrist, on top of keeping the cup upright
    ]
)
DEMONSTRATION_SCALE = 0.7
FAR_DEMONSTRATION_SCALE = 0.4


def demonstration(scale: float = DEMONSTRATION_SCALE, dt: float = CONTROL_PERIOD) -> np.ndarray:
    """The demonstrated joint angles every ``dt`` s from 0 to ``DEMONSTRATION_DURATION``, shape
    (K, 3), for bumps of ``scale`` times the catching swing's amplitudes."""
    times = np.arange(round(DEMONSTRATION_DURATION / dt) + 1) * dt
    bumps = np.exp(-0.5 * ((times[:, None] - DEMONSTRATION_BUMP_CENTRES) / DEMONSTRATION_BUMP_WIDTH) ** 2)
    bumps -= bumps[0]  # start in the rest pose
    angles = bumps @ (scale * CATCHING_AMPLITUDES).T
    angles[:, 2] -= angles[:, 0] + angles[:, 1]  # the cup's angle is the sum of the three
    return angles


class BallInCupEnv(MujocoEnv):
    """Ball-in-a-cup; see the module docstring for observation, action, reward and success."""

    metadata = {"render_modes": ["rgb_array"], "render_fps": 100}

    def __init__(
        self,
        task: str = "catch",
        frame_skip: int = 5,
        render_mode: str | None = None,
        width: int = 640,
        height: int = 480,
    ):
        if task not in TASKS:
            raise ValueError(f"task={task!r} is not one of {list(TASKS)}")
        self.task = task
        self.load_model(MODEL_PATH, frame_skip, render_mode, width, height)
        self._arm_qpos = np.array([self.model.joint(name).qposadr[0] for name in ARM_JOINTS])
        self._arm_qvel = np.array([self.model.joint(name).dofadr[0] for name in ARM_JOINTS])
        self._reference_low = self.model.jnt_range[[self.model.joint(n).id for n in ARM_JOINTS], 0]
        self._reference_high = self.model.jnt_range[[self.model.joint(n).id for n in ARM_JOINTS], 1]
        self._ball = self.model.body("ball").id
        self._ball_qpos = np.array([self.model.joint(name).qposadr[0] for name in ("ball_x", "ball_z")])
        self._ball_qvel = np.array([self.model.joint(name).dofadr[0] for name in ("ball_x", "ball_z")])
        self._anchor = self.model.site("anchor").id
        self._cup = self.model.body("cup").id
        self._rim = self.model.site("rim").id
        self.initial_arm_angles = np.zeros(len(ARM_JOINTS))  # the rest pose every episode starts in

        self.action_space = gym.spaces.Box(-MAX_ACCELERATION, MAX_ACCELERATION, shape=(3,), dtype=np.float32)
        self.observation_space = gym.spaces.Box(-np.inf, np.inf, shape=(8,), dtype=np.float32)

        self._reference = np.zeros(3)
        self._reference_velocity = np.zeros(3)
        self._lateral_before, self._height_above_rim = 0.0, 0.0
        self._best_closeness = 0.0

    # -- gymnasium API -----------------------------------------------------------------------
    def reset(self, *, seed: int | None = None, options: dict | None = None):
        super().reset(seed=seed)
        mujoco.mj_resetData(self.model, self.data)
        self.data.qpos[self._arm_qpos] = self.initial_arm_angles
        if self.task == "catch_noisy":
            self._perturb_start()
        self._reference = self.data.qpos[self._arm_qpos].copy()
        self._reference_velocity = np.zeros(3)
        self._set_servo_targets()
        mujoco.mj_forward(self.model, self.data)
        self._lateral_before, self._height_above_rim = self.ball_in_cup_frame()
        self._best_closeness = 0.0
        return self._observation(), {"is_success": False}

    def step(self, action):
        acceleration = np.clip(np.asarray(action, dtype=np.float64), -MAX_ACCELERATION, MAX_ACCELERATION)
        h = self.model.opt.timestep
        for _ in range(self.frame_skip):
            # The reference under a constant acceleration, exactly; the servos follow it.
            self._reference += self._reference_velocity * h + 0.5 * acceleration * h * h
            self._reference_velocity += acceleration * h
            np.clip(self._reference, self._reference_low, self._reference_high, out=self._reference)
            self._set_servo_targets()
            mujoco.mj_step(self.model, self.data)

        lateral, height = self.ball_in_cup_frame()
        reward = 0.0
        if self._height_above_rim > 0 >= height:
            # The ball passed the rim's height downwards during this step: where did it pass?
            fraction = self._height_above_rim / (self._height_above_rim - height)
            crossing = self._lateral_before + fraction * (lateral - self._lateral_before)
            closeness = math.exp(-REWARD_SHARPNESS * crossing**2)
            reward = max(0.0, closeness - self._best_closeness)  # the return is the best pass's closeness
            self._best_closeness = max(self._best_closeness, closeness)
        self._height_above_rim, self._lateral_before = height, lateral
        success = abs(lateral) < CUP_INNER_HALF_WIDTH and -CUP_DEPTH < height < 0
        return self._observation(), reward, False, False, {"is_success": success}

    # -- helpers -------------------------------------------------------------------------------
    def _perturb_start(self) -> None:
        """catch_noisy's start: the arm near its rest pose and moving a little, the ball swinging."""
        uniform = self.np_random.uniform
        self.data.qpos[self._arm_qpos] += uniform(-ARM_ANGLE_NOISE, ARM_ANGLE_NOISE, 3)
        self.data.qvel[self._arm_qvel] = uniform(-ARM_VELOCITY_NOISE, ARM_VELOCITY_NOISE, 3)
        mujoco.mj_kinematics(self.model, self.data)
        anchor = self.data.site_xpos[self._anchor][[0, 2]]
        angle, speed = uniform(-BALL_ANGLE_NOISE, BALL_ANGLE_NOISE), uniform(-BALL_SPEED_NOISE, BALL_SPEED_NOISE)
        ball = anchor + STRING_LENGTH * np.array([math.sin(angle), -math.cos(angle)])
        self.data.qpos[self._ball_qpos] = ball - self.model.body_pos[self._ball][[0, 2]]
        self.data.qvel[self._ball_qvel] = speed * np.array([math.cos(angle), math.sin(angle)])

    def ball_in_cup_frame(self) -> tuple[float, float]:
        """The ball's centre relative to the rim's centre, along the cup's x and z axes (m)."""
        offset = self.data.xpos[self._ball] - self.data.site_xpos[self._rim]
        cup_axes = self.data.xmat[self._cup].reshape(3, 3)  # columns: the cup's axes in the world
        local = cup_axes.T @ offset
        return float(local[0]), float(local[2])

    def _set_servo_targets(self) -> None:
        self.data.ctrl[:3] = self._reference
        self.data.ctrl[3:] = self._reference_velocity

    def _observation(self) -> np.ndarray:
        ball = self.data.xpos[self._ball]
        return np.concatenate(
            [self.data.qpos[self._arm_qpos], self.data.qvel[self._arm_qvel], (ball[0], ball[2])]
        ).astype(np.float32)
