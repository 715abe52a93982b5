"""Errors that the command line reports as one line and exit code, without a traceback."""

from __future__ import annotations


class BadInput(ValueError):
    """Input that cannot run, described in one line (the CLI prints it and exits with status 2)."""


class ConfigError(BadInput):
    """A configuration value that is not allowed: names the key, the value and what is allowed."""

    def __init__(self, key: str, value, allowed: str):
        self.key, self.value, self.allowed = key, value, allowed
        super().__init__(key, value, allowed)

    def __str__(self) -> str:
        return f"{self.key}={self.value!r} is not allowed; {self.allowed}"

    def under(self, prefix: str) -> ConfigError:
        """The same error with the key written under a config group, e.g. ``algo.gamma``."""
        return type(self)(f"{prefix}.{self.key}", self.value, self.allowed)


class UnknownKeyError(ConfigError):
    """A key that the config schema does not have; ``allowed`` lists the keys it has."""

    def __str__(self) -> str:
        return f"unknown key '{self.key}'; allowed keys: {self.allowed}"


class TrainingDiverged(RuntimeError):
    """A loss or a network weight became NaN or infinite during an update."""


def require(condition: bool, key: str, value, allowed: str) -> None:
    """Raise :class:`ConfigError` unless ``condition`` holds."""
    if not condition:
        raise ConfigError(key, value, allowed)


def check_hidden_layers(key: str, hidden) -> None:
    """Hidden layer widths: a list of positive integers (empty: no hidden layer)."""
    require(all(int(w) > 0 for w in hidden), key, list(hidden), "a list of widths > 0")


def check_input_scale(scale, obs_dim: int | None = None) -> None:
    """Fixed input scales (rlcore/networks.py ``Standardizer``): empty, or one finite scale > 0 per
    observation dimension (checked against ``obs_dim`` once the env is known)."""
    key = "input_scale" if obs_dim is None else "algo.input_scale"
    allowed = "empty (standardise on the data) or scales > 0"
    if obs_dim is not None:
        allowed += f", one per observation dimension ({obs_dim})"
    valid = all(0 < s < float("inf") for s in scale) and (obs_dim is None or len(scale) in (0, obs_dim))
    require(valid, key, list(scale), allowed)


def check_discount(gamma: float) -> None:
    require(0 < gamma <= 1, "gamma", gamma, "0 < gamma <= 1")
