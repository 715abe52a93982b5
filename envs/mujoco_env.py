"""What the rlcore robots share: loading a MuJoCo model and offscreen frames from its ``side`` camera."""

from pathlib import Path

import gymnasium as gym
import mujoco


class MujocoEnv(gym.Env):
    """A gymnasium env on one MuJoCo model, stepped ``frame_skip`` physics steps per action.

    A subclass calls :meth:`load_model` in its ``__init__``; it sets ``model``, ``data`` and ``dt``
    (the control period, s). ``render`` returns ``rgb_array`` frames; the renderer starts at the
    first frame."""

    metadata = {"render_modes": ["rgb_array"]}

    def load_model(self, path: Path, frame_skip: int, render_mode: str | None, width: int, height: int) -> None:
        if render_mode is not None and render_mode not in self.metadata["render_modes"]:
            raise ValueError(f"render_mode={render_mode!r} is not one of {self.metadata['render_modes']}")
        if frame_skip < 1:
            raise ValueError(f"frame_skip={frame_skip} must be >= 1")
        self.frame_skip = int(frame_skip)
        self.render_mode = render_mode
        self._width, self._height = width, height
        self._renderer = None
        self.model = mujoco.MjModel.from_xml_path(str(path))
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
