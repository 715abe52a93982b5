"""What the MuJoCo robots share (envs/mujoco_env.py): offscreen frames from the side camera."""

from __future__ import annotations

import gymnasium as gym
import mujoco
import numpy as np
import pytest

import rlcore.envs  # noqa: F401


@pytest.mark.parametrize("env_id", rlcore.envs.MUJOCO_ENV_IDS)
def test_rgb_array_rendering_offscreen(env_id):
    env = gym.make(env_id, render_mode="rgb_array", width=160, height=120)
    env.reset(seed=0)
    try:
        frame = env.render()
    except (mujoco.FatalError, RuntimeError, AttributeError) as error:  # no usable OpenGL backend
        pytest.skip(f"offscreen OpenGL rendering is not available here: {error}")
    assert frame.shape == (120, 160, 3) and frame.dtype == np.uint8
    assert frame.std() > 1.0  # not a blank image
    env.close()
