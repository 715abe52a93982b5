"""Command-line front door: check the whole config before Hydra creates a run directory.

``preflight(argv)`` composes the config for the given overrides (every combination, for a
multirun sweep over lists of values) and validates it. Any problem is printed as one line on
stderr -- the key, the bad value, what is allowed -- and the process exits with status 2, before
any run directory or job exists.
"""

from __future__ import annotations

import itertools
import shutil
import sys
from pathlib import Path

from hydra import compose, initialize_config_dir
from hydra._internal.utils import get_args_parser
from hydra.core.global_hydra import GlobalHydra
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.errors import HydraException, MissingConfigException
from omegaconf.errors import OmegaConfBaseException

from rlcore.config import register_schemas, validate
from rlcore.errors import ConfigError, TrainingDiverged, UnknownKeyError
from rlcore.run import build

CONFIG_DIR = Path(__file__).resolve().parent.parent / "configs"
EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
EXIT_INTERRUPTED = 130
MAX_PREFLIGHT_COMBINATIONS = 64
GROUPS = ("algo", "env", "trainer", "experiment")


def fail(message: str, status: int = EXIT_BAD_INPUT) -> None:
    print(f"error: {message}", file=sys.stderr)
    sys.exit(status)


def group_options(group: str) -> list[str]:
    loader = GlobalHydra.instance().config_loader()
    return sorted(loader.get_group_options(group))


def describe(error: Exception, overrides: list[str]) -> str:
    """One line for a composition or validation error."""
    if isinstance(error, ConfigError):
        return str(error)
    if isinstance(error, MissingConfigException):
        for override in OverridesParser.create().parse_overrides(overrides):
            group = override.key_or_group
            if "." not in group and override.value() not in group_options(group) and group_options(group):
                allowed = ", ".join(group_options(group))
                return f"{group}={override.value()} is not available; choose one of: {allowed}"
        return str(error).splitlines()[0]
    for cause in _chain(error):
        if isinstance(cause, OmegaConfBaseException):
            key = getattr(cause, "full_key", None) or ""
            message = str(cause).splitlines()[0]
            if "not in" in message or "Could not override" in message:
                group = key.rsplit(".", 1)[0] if "." in key else ""
                return str(UnknownKeyError(key, None, _keys(group, overrides)))
            if "could not be converted" in message:
                value = getattr(cause, "value", None)
                expected = message.rsplit(" to ", 1)[-1].lower()
                return f"{key}={value!r} is not allowed; expected a value of type {expected}"
            return f"{key}: {message}" if key else message
    return str(error).splitlines()[0]


def _chain(error: BaseException):
    while error is not None:
        yield error
        error = error.__cause__ or error.__context__


def _keys(group: str, overrides: list[str]) -> str:
    """The keys a group (or, for ``group=""``, the top level) accepts."""
    keep = [o for o in overrides if o.split("=")[0] in GROUPS]
    cfg = compose("train", overrides=keep)
    node = cfg[group] if group else cfg
    return ", ".join(key for key in node if key != "name")


def sweep_combinations(overrides: list[str]) -> list[list[str]]:
    """Every combination of a multirun's comma-separated sweeps (at most 64 are checked)."""
    choices = []
    for text, override in zip(overrides, OverridesParser.create().parse_overrides(overrides), strict=True):
        if override.is_sweep_override() and not override.is_hydra_override():
            prefix = text[: len(text) - len(text.lstrip("+~"))]
            choices.append([f"{prefix}{override.key_or_group}={v}" for v in override.sweep_string_iterator()])
        else:
            choices.append([text])
    return [list(c) for c in itertools.islice(itertools.product(*choices), MAX_PREFLIGHT_COMBINATIONS)]


def preflight(argv: list[str]) -> None:
    """Exit with status 2 and one line on stderr if the command line's config is not valid."""
    register_schemas()
    args = get_args_parser().parse_args(argv)
    if args.help or args.hydra_help or args.cfg or args.info or args.shell_completion:
        return
    overrides = args.overrides
    try:
        combinations = sweep_combinations(overrides) if args.multirun else [overrides]
    except HydraException as error:
        fail(str(error).splitlines()[0])
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        for combination in combinations:
            try:
                cfg = compose("train", overrides=combination, return_hydra_config=True)
                env, eval_env, _ = build(validate(cfg))
                env.close()
                eval_env.close()
            except (HydraException, OmegaConfBaseException, ConfigError) as error:
                fail(describe(error, combination))


def run_job(run, cfg, run_dir: Path) -> float:
    """Run one job, turning the errors a user can act on into one line and an exit status."""
    fresh = not any(run_dir.glob("checkpoint.pt*"))
    try:
        return run(cfg, run_dir)
    except ConfigError as error:
        if fresh:
            shutil.rmtree(run_dir, ignore_errors=True)
        fail(str(error))
    except TrainingDiverged as error:
        fail(f"training diverged: {error}; the last good checkpoint is kept in {run_dir}", EXIT_DIVERGED)
    except KeyboardInterrupt:
        fail(f"interrupted; run again with hydra.run.dir={run_dir} to resume", EXIT_INTERRUPTED)
