"""MuJoCo environments of rlcore, registered with gymnasium on import.

``import rlcore.envs`` makes ``gymnasium.make("rlcore/CartPole-v0", task=..., actions=...)`` and
``gymnasium.make("rlcore/PoleCar-v0", actions=...)`` (the pole-balancing car on a floor) and
``gymnasium.make("rlcore/GridWorld-v0", size=..., slip=..., task=...)`` and
``gymnasium.make("rlcore/StandUp-v0")`` and ``gymnasium.make("rlcore/BallInCup-v0")`` available, and
``gymnasium.make("rlcore/Bicycle-v0", task=...)``: Randløv & Alstrøm's bicycle, the one env that is
not a MuJoCo model (its reproduction needs the papers' own equations of motion).
"""

import os

import gymnasium as gym

# Offscreen rendering needs an OpenGL backend; without a display, use EGL unless told otherwise.
if "DISPLAY" not in os.environ:
    os.environ.setdefault("MUJOCO_GL", "egl")

# These step in tight loops and pass gymnasium's env checker in the tests, so the passive checker
# and order-enforcing wrappers are left off and only TimeLimit remains.
for env_id, entry_point, max_episode_steps in (
    ("rlcore/CartPole-v0", "rlcore.envs.cartpole:CartPoleEnv", 1000),
    ("rlcore/PoleCar-v0", "rlcore.envs.polecar:PoleCarEnv", 1000),
    ("rlcore/StandUp-v0", "rlcore.envs.standup:StandUpEnv", 250),
    ("rlcore/BallInCup-v0", "rlcore.envs.ball_in_cup:BallInCupEnv", 250),
    ("rlcore/Bicycle-v0", "rlcore.envs.bicycle:BicycleEnv", 72000),
):
    gym.register(
        id=env_id,
        entry_point=entry_point,
        max_episode_steps=max_episode_steps,
        disable_env_checker=True,
        order_enforce=False,
    )
gym.register(id="rlcore/GridWorld-v0", entry_point="rlcore.envs.gridworld:GridWorldEnv", max_episode_steps=200)

# these render rgb_array frames offscreen
MUJOCO_ENV_IDS = ("rlcore/CartPole-v0", "rlcore/PoleCar-v0", "rlcore/StandUp-v0", "rlcore/BallInCup-v0")
