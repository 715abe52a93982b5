"""rlcore: classic continuous reinforcement learning methods on MuJoCo robots, in PyTorch.

    import rlcore
    result = rlcore.train("algo=nfqca", "env=cartpole", seed=3)   # the CLI's overrides and checks
    policy = rlcore.load(result.run_dir)                            # the trained greedy policy

``import rlcore.envs`` registers the environments (``rlcore/CartPole-v0``, ...) with gymnasium.
The API is imported on first use, so that importing ``rlcore.envs`` (as the rollout workers do)
stays light.
"""

from importlib.metadata import PackageNotFoundError, version

from rlcore.errors import BadInput, ConfigError

try:
    __version__ = version("rlcore")
except PackageNotFoundError:  # a source tree that was not installed
    __version__ = "unknown"

__all__ = ["BadInput", "ConfigError", "Result", "__version__", "load", "train"]


def __getattr__(name: str):
    if name in ("train", "load", "Result"):
        from rlcore import api

        return getattr(api, name)
    raise AttributeError(f"module 'rlcore' has no attribute {name!r}")
