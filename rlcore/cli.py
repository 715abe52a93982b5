"""Command-line front door: ``rlcore-train``, ``python -m rlcore`` and ``python train.py``.

``main()`` first checks the whole config, before Hydra creates a run directory: ``preflight(argv)``
composes the config for the given overrides (every combination, for a multirun sweep over lists
of values) and validates it. Any problem is printed as one line on stderr -- the key, the bad
value, what is allowed -- and the process exits with status 2, before any run directory or job
exists. Then Hydra runs the job (or the sweep's jobs) in ``run_job``.
"""

from __future__ import annotations

import contextlib
import copy
import gc
import itertools
import logging
import math
import os
import re
import shutil
import signal
import string
import sys
import tempfile
from collections import defaultdict
from pathlib import Path

import hydra
from hydra import compose, initialize_config_dir
from hydra._internal.callbacks import Callbacks
from hydra._internal.config_loader_impl import ConfigLoaderImpl
from hydra._internal.utils import create_config_search_path, get_args_parser
from hydra.core import utils as hydra_utils
from hydra.core.global_hydra import GlobalHydra
from hydra.core.hydra_config import HydraConfig
from hydra.core.override_parser.overrides_parser import OverridesParser
from hydra.core.override_parser.types import IntervalSweep, RangeSweep
from hydra.errors import HydraException, MissingConfigException
from hydra.plugins.sweeper import Sweeper
from hydra.types import HydraContext, RunMode
from omegaconf import DictConfig, OmegaConf, read_write
from omegaconf.errors import OmegaConfBaseException

import rlcore.configs
from rlcore.config import Experiment, register_schemas, validate
from rlcore.errors import BadInput, ConfigError, TrainingDiverged, UnknownKeyError
from rlcore.run import build, run_seeds

CONFIG_DIR = Path(rlcore.configs.__file__).resolve().parent
CONFIG_NAME = "train"  # configs/train.yaml, the primary config
EXIT_BAD_INPUT = 2
EXIT_DIVERGED = 3
EXIT_FAILED = 1
EXIT_INTERRUPTED = 130
MAX_PREFLIGHT_COMBINATIONS = 64
SWEEPER_PARAMS = "hydra.sweeper.params."
OPTUNA_SWEEPER_INSTALL = "pip install --no-deps hydra-optuna-sweeper==1.3.0"
log = logging.getLogger(__name__)


def fail(message: str, status: int = EXIT_BAD_INPUT) -> None:
    print(f"error: {message}", file=sys.stderr)
    sys.exit(status)


def group_options(group: str) -> list[str]:
    loader = GlobalHydra.instance().config_loader()
    return sorted(loader.get_group_options(group))


PRESET_GROUPS = ("experiment", "hparams_search", "bocsi_csato")  # config groups that set other groups' keys


def describe(error: Exception, overrides: list[str]) -> str:
    """One line for a composition or validation error."""
    if isinstance(error, ConfigError):
        return str(error)
    if isinstance(error, MissingConfigException):
        for override in OverridesParser.create().parse_overrides(overrides):
            group = override.key_or_group
            if "." not in group and override.value() not in group_options(group) and group_options(group):
                allowed = ", ".join(group_options(group))
                return f"{group}={override.value()} is not available; choose one of: {allowed}{_plugin_hint(group)}"
        missing = re.search(r"Could not find '(hydra/(?:launcher|sweeper))/(\w+)'", str(error))
        if missing:
            group, name = missing.groups()
            hint = f" (the Optuna sweeper: {OPTUNA_SWEEPER_INSTALL})" if name == "optuna" else ""
            return f"{group}={name} is not installed; choose one of: {', '.join(group_options(group))}{hint}"
        return str(error).splitlines()[0]

    for cause in _chain(error):
        if isinstance(cause, OmegaConfBaseException):
            key = getattr(cause, "full_key", None) or ""
            message = str(cause).splitlines()[0]
            if ("not in" in message or "Could not override" in message) and not key.startswith("hydra."):
                group = key.rsplit(".", 1)[0] if "." in key else ""
                allowed = _keys(group, overrides)
                chosen = {o.split("=", 1)[0].lstrip("+~"): o for o in overrides}
                presets = [chosen[name] for name in PRESET_GROUPS if name in chosen]
                if key not in chosen and presets:  # set by a preset, for another option of the key's group
                    option = chosen.get(group.split(".")[0], f"this {group or 'config'}")
                    return f"{' '.join(presets)} sets {key}, which {option} does not have; allowed keys: {allowed}"
                return str(UnknownKeyError(key, None, allowed))
            if "could not be converted" in message:
                value = getattr(cause, "value", None)
                expected = message.rsplit(" to ", 1)[-1].lower()
                return f"{key}={value!r} is not allowed; expected a value of type {expected}"
            return f"{key}: {message}" if key else message
    return str(error).splitlines()[0]


def _plugin_hint(group: str) -> str:
    if group in ("hydra/launcher", "hydra/sweeper"):
        return " (other launchers and sweepers are Hydra plugins to install, e.g. hydra-ray-launcher)"
    return ""


def _chain(error: BaseException):
    while error is not None:
        yield error
        error = error.__cause__ or error.__context__


def config_groups() -> list[str]:
    """The config groups of configs/ (algo, env, trainer, experiment, ...), not Hydra's own."""
    return sorted(p.name for p in CONFIG_DIR.iterdir() if p.is_dir() and p.name not in ("hydra", "__pycache__"))


def groups_help() -> str:
    """``group: option, option, ...`` per config group, for ``--help`` (configs/hydra/help/rlcore.yaml)."""
    lines = []
    for group in config_groups():
        options = sorted(p.stem for p in (CONFIG_DIR / group).glob("*.yaml"))
        lines.append(f"{group}: {', '.join(options)}")
    return "\n".join(lines)


def _keys(group: str, overrides: list[str]) -> str:
    """The keys a group (or, for ``group=""``, the top level) accepts."""
    keep = [o for o in overrides if o.split("=")[0] in config_groups()]
    try:
        cfg = compose(CONFIG_NAME, overrides=keep)
    except (HydraException, OmegaConfBaseException):  # a preset sets a key that this group's option lacks
        cfg = compose(CONFIG_NAME, overrides=[o for o in keep if o.split("=")[0] == group.split(".")[0]])
    node = cfg[group] if group else cfg
    return ", ".join(key for key in node if key not in ("name", "id"))


def sweep_choices(key: str, value: str) -> list[str]:
    """The values a preflight tries for one swept key: every choice, a range's or an interval's ends."""
    text = f"{key}={value}"
    override = OverridesParser.create().parse_override(text)
    prefix = text[: len(text) - len(text.lstrip("+~"))]
    name = f"{prefix}{override.key_or_group}"
    if not override.is_sweep_override():
        return [text]
    sweep = override.value()
    if isinstance(sweep, IntervalSweep):  # Optuna samples floats from an interval (ints: range or choice)
        return [f"{name}={sweep.start}", f"{name}={sweep.end}"]
    try:
        values = list(override.sweep_string_iterator())
    except ValueError as error:  # range(0, 10, 0)
        raise BadInput(f"{text} is not a sweep Hydra can expand: {error}") from None
    if not values:
        raise BadInput(f"{text} is a sweep over no values")
    if isinstance(sweep, RangeSweep):
        values = list(dict.fromkeys([values[0], values[-1]]))
    return [f"{name}={v}" for v in values]


def check_group_choices(overrides: list[str]) -> None:
    """A group override names an option (``algo=nfqca``), not null or a number; a key is not empty."""
    groups = config_groups()
    for text, override in zip(overrides, OverridesParser.create().parse_overrides(overrides), strict=True):
        group = override.key_or_group
        if not group:
            raise BadInput(f"{text} is not an override: write key=value, e.g. seed=3")
        is_group = group in groups or group.startswith("hydra/")
        if is_group and not override.is_sweep_override() and not isinstance(override.value(), str):
            options = ", ".join(group_options(group)) if group in groups else "see --hydra-help"
            raise BadInput(f"{text} is not allowed; {group} takes an option's name: choose one of: {options}")


def _into_a_list(overrides: list[str]) -> str | None:
    """The override whose key goes into a list by a name (``algo.critic_hidden.foo=1``), if any."""
    keep = [o for o in overrides if o.split("=")[0] in config_groups()]
    cfg = compose(CONFIG_NAME, overrides=keep)
    for text in overrides:
        parts = text.split("=", 1)[0].lstrip("+~").split(".")
        for depth in range(1, len(parts)):
            node = OmegaConf.select(cfg, ".".join(parts[:depth]), default=None)
            if OmegaConf.is_list(node) and not parts[depth].isdigit():
                parent = ".".join(parts[:depth])
                return f"{text} is not allowed; {parent} is a list: set it whole, e.g. {parent}=[...]"
    return None


def sweep_combinations(swept: dict[str, str], fixed: list[str]) -> list[list[str]]:
    """Combinations of the swept values to check: all of them up to 64; beyond, every value once
    and every pair of options of two swept config groups (``algo`` x ``env``: the pairs that can
    be incompatible), the other keys at their first value."""
    choices = [sweep_choices(key, value) for key, value in swept.items()]
    if math.prod(len(c) for c in choices) <= MAX_PREFLIGHT_COMBINATIONS:
        return [fixed + list(c) for c in itertools.product(*choices)]
    rows = [[c[i % len(c)] for c in choices] for i in range(max(len(c) for c in choices))]
    groups = [i for i, key in enumerate(swept) if key.lstrip("+~") in config_groups() or key.startswith("hydra/")]
    for i, j in itertools.combinations(groups, 2):
        for a, b in itertools.product(choices[i], choices[j]):
            row = [c[0] for c in choices]
            row[i], row[j] = a, b
            rows.append(row)
    return [fixed + list(row) for row in dict.fromkeys(tuple(row) for row in rows)]


def split_overrides(overrides: list[str]) -> tuple[dict[str, str], list[str]]:
    """The command line's sweeps (key -> value text, ``hydra.sweeper.params.<key>`` included) and the rest."""
    swept, fixed = {}, []
    for text, override in zip(overrides, OverridesParser.create().parse_overrides(overrides), strict=True):
        key, _, value = text.partition("=")
        if key.startswith(SWEEPER_PARAMS):
            swept[key.removeprefix(SWEEPER_PARAMS)] = value
        elif override.is_sweep_override() and not override.is_hydra_override():
            swept[key] = value
        else:
            fixed.append(text)
    return swept, fixed


def sweeper_params(hydra_cfg: DictConfig) -> dict[str, str]:
    """The search space a sweeper config declares (``hydra.sweeper.params``: basic or Optuna)."""
    params = OmegaConf.select(hydra_cfg, "sweeper.params", default=None) or {}
    return {str(key): str(value) for key, value in params.items()}


def make_storage_dir(hydra_cfg: DictConfig) -> None:
    """An Optuna study stored in SQLite needs its folder (the sweep dir) before the first trial."""
    storage = OmegaConf.select(hydra_cfg, "sweeper.storage", default=None)
    if isinstance(storage, str) and storage.startswith("sqlite:///"):
        Path(storage.removeprefix("sqlite:///")).parent.mkdir(parents=True, exist_ok=True)


MAX_NAME_BYTES = 255  # the longest file name Linux file systems take


def check_output_dir(cfg: DictConfig, multirun: bool) -> None:
    """The run dir (or a sweep's dir) resolves and can be created: no component is a file or too
    long a name, and its first existing folder takes a new folder, or a new file if it is the run
    dir itself (tried with a temporary one, removed at once)."""
    key = "hydra.sweep.dir" if multirun else "hydra.run.dir"
    HydraConfig.instance().set_config(cfg)
    try:
        text = str(OmegaConf.select(cfg, key, throw_on_resolution_failure=True))
    except OmegaConfBaseException as error:
        raise BadInput(f"{key} cannot be resolved: {str(error).splitlines()[0]}") from None
    path = Path(text).absolute()
    too_long = [part for part in path.parts if len(part.encode()) > MAX_NAME_BYTES]
    if too_long:
        raise BadInput(f"{key}={text} is not allowed; a name in it is longer than {MAX_NAME_BYTES} bytes")
    existing = path
    while not existing.exists():
        existing = existing.parent
    if not existing.is_dir():
        raise BadInput(f"{key}={text} is not allowed; {existing} is a file, not a folder")
    try:
        if existing == path:
            tempfile.TemporaryFile(dir=path).close()
        else:
            tempfile.TemporaryDirectory(dir=existing).cleanup()
    except OSError as error:
        made = "file" if existing == path else "folder"
        raise BadInput(f"{key}={text} is not allowed; no {made} can be made in {existing} ({error.strerror})") from None


def check_optuna_settings(cfg: DictConfig) -> None:
    """The Optuna sweeper's own settings, which it would only check once the sweep has started."""
    sweeper = cfg.hydra.sweeper
    if "optuna" not in str(sweeper.get("_target_", "")):
        return
    for key in ("n_trials", "n_jobs"):
        value = sweeper.get(key)
        if value is not None and (not isinstance(value, int) or value < 1):
            raise BadInput(f"hydra.sweeper.{key}={value!r} is not allowed; {key} >= 1")
    directions = sweeper.direction if OmegaConf.is_list(sweeper.direction) else [sweeper.direction]
    for direction in directions:
        if str(direction).lower() not in ("minimize", "maximize"):
            raise BadInput(f"hydra.sweeper.direction={direction!r} is not allowed; minimize or maximize")


@contextlib.contextmanager
def one_line_errors(overrides: list[str]):
    """Composition and validation errors of these overrides as one :class:`BadInput` line (a
    ``BadInput`` or ``ConfigError`` goes through as it is)."""
    try:
        yield
    except BadInput:
        raise
    except (HydraException, OmegaConfBaseException) as error:
        raise BadInput(describe(error, overrides)) from None
    except ValueError as error:  # e.g. a key into a list by name
        raise BadInput(_into_a_list(overrides) or str(error).splitlines()[0]) from None


def first_combination(overrides: list[str]) -> tuple[dict[str, str], list[str], list[str]]:
    """The overrides' sweeps, the rest, and the first combination (each sweep at its first value),
    once every group override names an option; raises :class:`BadInput`."""
    try:
        swept, fixed = split_overrides(overrides)
        with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
            check_group_choices(overrides)
        return swept, fixed, fixed + [sweep_choices(key, value)[0] for key, value in swept.items()]
    except HydraException as error:
        raise BadInput(str(error).splitlines()[0]) from None


def check(overrides: list[str], multirun: bool) -> DictConfig:
    """The composed config (with its ``hydra`` node) of the overrides' first combination, after
    every combination has been composed, validated and built; raises :class:`BadInput`.

    A multirun is checked for its sweeps on the command line and the search space of its sweeper
    config (``hydra.sweeper.params``) alike. A sweep needs ``multirun`` (``-m``): a preset that
    declares one is refused without it, as Hydra 1.4 does not let a preset switch to multirun.
    """
    register_schemas()
    swept, fixed, first = first_combination(overrides)
    if swept and not multirun:
        key, value = next(iter(swept.items()))
        raise BadInput(
            f"{key}={value} is a sweep: Hydra takes sweeps on the command line only with -m (python train.py -m ...)"
        )
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"):
        with one_line_errors(first):
            cfg = compose(CONFIG_NAME, overrides=first, return_hydra_config=True)
            declared = sweeper_params(cfg.hydra)
            if declared and not multirun:
                raise BadInput(
                    f"this config declares a sweep (hydra.sweeper.params: {', '.join(declared)}); "
                    f"run it with -m: python train.py -m {' '.join(overrides)}"
                )
            experiment = validate(cfg)  # the settings first: a run dir is named after some of them
            check_output_dir(cfg, multirun)
            if not multirun:
                check_builds(experiment)
                return cfg
            check_optuna_settings(cfg)
        composed: dict[tuple, DictConfig] = {}
        seed_blocks: dict[tuple, list[tuple[int, int]]] = defaultdict(list)
        for combination in sweep_combinations(declared | swept, fixed):
            with one_line_errors(combination):
                experiment = validate(compose_combination(combination, composed))
                check_builds(experiment)
            others = tuple(item for item in combination if not item.startswith("seed="))
            seed_blocks[others].append((experiment.seed, experiment.seeds_per_job))
        check_disjoint_seeds(seed_blocks)
    return cfg


def check_disjoint_seeds(seed_blocks: dict[tuple, list[tuple[int, int]]]) -> None:
    """Refuse a sweep whose jobs of ``seeds_per_job`` seeds each would run a seed twice (e.g.
    ``seed=range(1000,1010)`` with ``seeds_per_job=10``): its results would count that seed twice."""
    for blocks in seed_blocks.values():
        blocks.sort()
        for (seed, per_job), (next_seed, _) in zip(blocks, blocks[1:], strict=False):
            if next_seed < seed + per_job:
                raise BadInput(
                    f"seed={next_seed} is not allowed in this sweep: with seeds_per_job={per_job} "
                    f"the job of seed={seed} runs seeds {seed}-{seed + per_job - 1} already; "
                    f"step the swept seeds by seeds_per_job, e.g. seed=range({seed},{seed + 4 * per_job},{per_job})"
                )


def check_builds(experiment: Experiment) -> None:
    """Build the experiment's envs and learner (a learner that does not fit its env raises
    ConfigError), and close the envs."""
    env, eval_env, _ = build(experiment)
    env.close()
    eval_env.close()


def split_group_overrides(overrides: list[str]) -> tuple[list[str], list]:
    """The overrides that choose config-group options (``algo=cmaes``, ``hydra/launcher=joblib``),
    and the others, parsed."""
    groups = config_groups()
    chosen, keys = [], []
    for text, override in zip(overrides, OverridesParser.create().parse_overrides(overrides), strict=True):
        if override.key_or_group in groups or "/" in override.key_or_group:
            chosen.append(text)
        else:
            keys.append(override)
    return chosen, keys


def compose_combination(combination: list[str], composed: dict[tuple, DictConfig]) -> DictConfig:
    """The config of one combination of a sweep, without composing it anew for every seed.

    Hydra composes the group options' defaults, then sets the other keys in order. The options are
    composed once per choice of them (``composed`` keeps each), and the keys are set on a copy
    with Hydra's own code. (Only the settings are checked this way: the copy's ``hydra`` node
    keeps the composed combination's job name and run dir.)
    """
    groups, keys = split_group_overrides(combination)
    if tuple(groups) not in composed:
        composed[tuple(groups)] = compose(CONFIG_NAME, overrides=groups, return_hydra_config=True)
    cfg = copy.deepcopy(composed[tuple(groups)])
    ConfigLoaderImpl._apply_overrides_to_config(keys, cfg)
    return cfg


def parse_command_line(argv: list[str]):
    """Hydra's arguments, with a usage error in one line instead of argparse's usage text."""
    parser = get_args_parser()

    def one_line_error(message: str) -> None:
        fail(f"{message} (usage: python train.py [-m] [key=value ...]; python train.py --help lists them)")

    parser.error = one_line_error
    args = parser.parse_args(argv)
    commands = args.run + (args.cfg is not None) + args.multirun + args.shell_completion + (args.info is not None)
    if commands > 1:  # Hydra raises a ValueError for it, after composing
        one_line_error("only one of --run, --multirun (-m), --cfg, --info and --shell-completion can be given")
    return args


def normalise_command_line(argv: list[str]) -> list[str]:
    """What Hydra's parser would refuse although it is valid: ``-m`` / ``--multirun`` after an
    override goes first; a value with non-ASCII characters (``hydra.run.dir=runs/ünï``), which
    Hydra's override grammar takes only quoted, is quoted; ``--hydra-help`` drops the overrides."""
    if "--hydra-help" in argv:  # Hydra's own help: the app's overrides have no place in it
        return ["--hydra-help"]
    flags = [arg for arg in argv if arg in ("-m", "--multirun")]
    rest = []
    for arg in argv:
        if arg in flags:
            continue
        key, equals, value = arg.partition("=")
        if equals and not arg.startswith("-") and not value.isascii() and value[:1] not in ("'", '"'):
            escaped = value.replace("'", "\\'")
            arg = f"{key}='{escaped}'"
        rest.append(arg)
    return flags + rest


def preflight(argv: list[str]) -> DictConfig | None:
    """Exit with status 2 and one line on stderr if the command line's config is not valid.

    Returns the checked config (with its ``hydra`` node) of a plain single run, which can start
    from it at once, and None for what ``hydra.main`` does itself (a multirun, ``--cfg``, ``--info``,
    ``--hydra-help``, another config path or name). ``--help`` it prints itself, and exits."""
    register_schemas()
    OmegaConf.register_new_resolver("rlcore_groups", groups_help, replace=True)  # for the help template
    args = parse_command_line(argv)
    if args.help and not args.hydra_help:
        try:
            print(app_help(args.overrides), flush=True)
        except BadInput as error:
            fail(str(error))
        except BrokenPipeError:  # python train.py --help | head: the reader has what it wanted
            os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        raise SystemExit(0)
    if args.hydra_help or args.shell_completion:
        return None
    if args.cfg == "hydra" and args.resolve:  # Hydra resolves the hydra node alone, without ${algo.name}
        fail("--cfg hydra --resolve cannot resolve the run dir's ${algo.name} alone; use --cfg all --resolve")
    try:
        cfg = check(args.overrides, args.multirun)
    except BadInput as error:
        fail(str(error))
    make_storage_dir(cfg.hydra)
    hydra_only = (args.cfg, args.info, args.config_path, args.config_name, args.config_dir, args.experimental_rerun)
    if any(value is not None for value in hydra_only):
        return None
    if args.multirun:
        Sweeper.validate_batch_is_legal = combinations_checked_already
        return None
    return cfg


def combinations_checked_already(sweeper: Sweeper, batch) -> None:
    """Hydra's basic sweeper composes every job's config once more before it launches a batch,
    one after the other in the main process: 30 of the 36 s before the first of the 112 jobs of
    ``make bocsi-csato`` started. The preflight has composed and validated every combination."""


def app_help(overrides: list[str]) -> str:
    """``--help``: the template of configs/hydra/help/rlcore.yaml with this command's config (a
    sweep's first combination), as Hydra renders it. Hydra also lists every config group's options
    for a template's ``$APP_CONFIG_GROUPS`` and ``$HYDRA_CONFIG_GROUPS``, which this one does not
    use (it lists the groups with ``${rlcore_groups:}``); that listing copies the config repository
    about 100 times, 3 of the 6.5 s a ``--help`` took."""
    _, _, first = first_combination(overrides)
    with initialize_config_dir(config_dir=str(CONFIG_DIR), version_base="1.3"), one_line_errors(first):
        cfg = compose(CONFIG_NAME, overrides=first, return_hydra_config=True)
        HydraConfig.instance().set_config(cfg)  # for the template's ${hydra:...} interpolations
        job = OmegaConf.masked_copy(cfg, [key for key in cfg if key != "hydra"])
        return string.Template(cfg.hydra.help.template).safe_substitute(CONFIG=OmegaConf.to_yaml(job))


def run_single(cfg: DictConfig) -> None:
    """A single run from the preflight's config, as ``hydra.main`` runs one (Hydra's ``run_job``:
    the run dir, ``.hydra/``, the job's logging, callbacks), without composing the config twice
    more (once to read ``hydra.mode``, once to run; benchmarks/startup.md)."""
    with read_write(cfg.hydra):
        cfg.hydra.mode = RunMode.RUN
        cfg.hydra.overrides.hydra.append("hydra.mode=RUN")  # as hydra.main records it in hydra.yaml
    hydra_utils.configure_log(cfg.hydra.hydra_logging, cfg.hydra.verbose)
    callbacks = Callbacks(cfg)
    callbacks.on_run_start(config=cfg, config_name=CONFIG_NAME)
    loader = ConfigLoaderImpl(config_search_path=create_config_search_path(str(CONFIG_DIR)))
    job = hydra_utils.run_job(
        hydra_context=HydraContext(config_loader=loader, callbacks=callbacks),
        task_function=hydra_job,
        config=cfg,
        job_dir_key="hydra.run.dir",
        job_subdir_key=None,
    )
    callbacks.on_run_end(config=cfg, config_name=CONFIG_NAME, job_return=job)
    _ = job.return_value  # raises what the job raised, as hydra.main does


class JobFailed(Exception):
    """A multirun job that stopped on bad input or divergence; the sweep goes on with the others."""


@contextlib.contextmanager
def removed_on_bad_input(run_dir: Path):
    """A run that bad input stops before its first checkpoint leaves no run directory behind."""
    fresh = not any(run_dir.glob("checkpoint.pt*"))
    try:
        yield
    except ConfigError:
        if fresh:
            shutil.rmtree(run_dir, ignore_errors=True)
        raise


def run_job(run, cfg, run_dir: Path, multirun: bool = False) -> float:
    """Run one job, turning the errors a user can act on into one line and an exit status.

    In a multirun the line is printed and the job fails (Hydra records it and the other jobs go
    on); a single run exits with the status instead.
    """
    try:
        with removed_on_bad_input(run_dir):
            return run(cfg, run_dir)
    except BadInput as error:  # a bad value (its fresh run dir removed), a busy run dir, an unreadable checkpoint
        message, status = str(error), EXIT_BAD_INPUT
    except OSError as error:  # e.g. a full disk while checkpointing: the previous checkpoint is intact
        message = f"{error.strerror or error} ({error.filename or run_dir}); the last checkpoint in {run_dir} is kept"
        status = EXIT_FAILED
    except TrainingDiverged as error:
        checkpoint = run_dir / "checkpoint.pt"
        kept = "the last good checkpoint is kept" if checkpoint.exists() else "no checkpoint was written"
        message = f"training diverged: {error}; {kept} in {run_dir}"
        status = EXIT_DIVERGED
    except KeyboardInterrupt:
        fail(f"interrupted; run again with hydra.run.dir={run_dir} to resume", EXIT_INTERRUPTED)
    if multirun:
        print(f"error: {message}", file=sys.stderr)
        raise JobFailed(message)
    fail(message, status)


def hydra_job(cfg: DictConfig) -> float:
    """One Hydra job: a run (or ``seeds_per_job`` runs) in Hydra's output dir; returns the metric."""
    hydra_cfg = HydraConfig.get()
    run_dir = Path(hydra_cfg.runtime.output_dir)
    objective = run_job(run_seeds, cfg, run_dir, multirun=hydra_cfg.mode == RunMode.MULTIRUN)
    log.info(f"run directory: {run_dir}\nsee the curves with: tensorboard --logdir {run_dir}")
    return objective


def interrupt(signum, frame) -> None:
    """SIGTERM ends a run as Ctrl-C does: its workers are closed and it resumes from its checkpoint."""
    raise KeyboardInterrupt


def main() -> None:
    """``rlcore-train [-m] [key=value ...]``: check the command line, then let Hydra run it."""
    signal.signal(signal.SIGTERM, interrupt)
    sys.argv[1:] = normalise_command_line(sys.argv[1:])
    cfg = preflight(sys.argv[1:])
    if cfg is not None:
        run_single(cfg)
    else:
        hydra.main(version_base="1.3", config_path=str(CONFIG_DIR), config_name=CONFIG_NAME)(hydra_job)()
    # The interpreter's last garbage collections at exit would visit every object of torch's
    # modules, about half a second (benchmarks/startup.md); frozen objects are left to the OS.
    gc.freeze()
