"""What the rlcore robots share: loading a MuJoCo model and offscreen frames from its ``side`` camera."""

from pathlib import Path

import gymnasium as gym
import mujoco
import numpy as np


def force_actions(actions: str, discrete_forces, max_force: float) -> tuple[gym.Space, np.ndarray | None]:
    """The action space of a robot pushed by one force of at most ``max_force`` newtons, and the
    motor commands of its discrete actions: a Box(-1, 1) of the command (``continuous``, commands
    None), or Discrete(n) over ``discrete_forces`` (``discrete``)."""
    if actions == "continuous":
        return gym.spaces.Box(-1.0, 1.0, shape=(1,), dtype=np.float32), None
    forces = np.asarray(discrete_forces, dtype=np.float64)
    if forces.ndim != 1 or len(forces) < 2 or np.any(np.abs(forces) > max_force):
        listed = list(discrete_forces)
        raise ValueError(f"discrete_forces={listed} must list at least two forces within +-{max_force:g} N")
    return gym.spaces.Discrete(len(forces)), forces / max_force


def motor_command(action, commands: np.ndarray | None) -> float:
    """The command in [-1, 1] of an action of :func:`force_actions`' space."""
    return min(1.0, max(-1.0, float(action[0]))) if commands is None else float(commands[int(action)])


class MujocoEnv(gym.Env):
    """A gymnasium env on one MuJoCo model, stepped ``frame_skip`` physics steps per action.

    A subclass calls :meth:`load_model` in its ``__init__``; it sets ``model``, ``data`` and ``dt``
    (the control period, s). ``render`` returns ``rgb_array`` frames; the renderer starts at the
    first frame."""

    metadata = {"render_modes": ["rgb_array"]}

    def load_model(
        self,
        path: Path,
        frame_skip: int,
        render_mode: str | None,
        width: int,
        height: int,
        timestep: float | None = None,
    ) -> None:
        """Load the model; ``timestep`` (s) replaces the XML's physics time step."""
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is not one of {self.metadata['render_modes']}")
        if frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip} must be >= 1")
        self.frame_skip = int(frame_skip)
        self.render_mode = render_mode
        self._width, self._height = width, height
        self._renderer = None
        self.model = mujoco.MjModel.from_xml_path(str(path))
        if timestep is not None:
            self.model.opt.timestep = timestep
        self.data = mujoco.MjData(self.model)
        self.dt = self.model.opt.timestep * self.frame_skip

    def render(self):
        if self.render_mode != "rgb_array":
            return None
        if self._renderer is None:
            self._renderer = mujoco.Renderer(self.model, self._height, self._width)
        self._renderer.update_scene(self.data, camera="side")
        return self._renderer.render()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
