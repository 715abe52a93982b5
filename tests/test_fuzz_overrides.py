"""Generated override sets, from a seeded generator over every group, key and type: each one runs
(with a tiny budget) or is refused with exit status 2 and one line. No traceback, no run dir left
behind by a refusal, no child process alive afterwards."""

from __future__ import annotations

import dataclasses
import os
import random
import sys
import uuid

import pytest

from rlcore.algos import ALGORITHMS
from rlcore.api import _override_text
from rlcore.config import ENVIRONMENTS, TrainerConfig

from .conftest import FORKSERVER, ROOT
from .test_processes import tagged_processes, wait_until_gone
from .test_resume import RESUME_SETTINGS

CASES = 12
TINY = ["trainer.max_episodes=2", "trainer.eval_episodes=1", "trainer.progress=false"]
# Values of every type a key can be given on the command line, the edges included (large integers
# are left out: an epoch count of 10**30 is valid and would run for ever within any budget).
VALUES = ["-1", "0", "1", "3", "0.5", "-2.5", "1e-9", "nan", "inf", "-inf", "abc", "''", "[]", "[1,2]", "[0.5]",
          "null", "true", "[[1]]", "{a: 1}"]  # fmt: skip


def schema_fields(schema) -> dict[str, object]:
    """Each settable key of a schema with its default."""
    defaults = {}
    for field in dataclasses.fields(schema):
        if field.name not in ("name", "id"):
            factory = field.default_factory
            defaults[field.name] = factory() if factory is not dataclasses.MISSING else field.default
    return defaults


def nearby(default, rng: random.Random) -> str:
    """A plausible value of the default's type: itself, or a number scaled."""
    if isinstance(default, bool) or not isinstance(default, (int, float)) or rng.random() < 0.5:
        return _override_text(default)
    scaled = default * rng.choice([0.5, 2])
    return str(max(1, round(scaled)) if isinstance(default, int) else scaled)


def override_set(rng: random.Random) -> list[str]:
    """A working setting of a random algorithm, then one to three keys changed: to a plausible
    value or an edge of any type; now and then another env or a key that does not exist."""
    algo = rng.choice(sorted(RESUME_SETTINGS))
    overrides = list(RESUME_SETTINGS[algo])
    if rng.random() < 0.15:
        overrides.append(f"env={rng.choice([*ENVIRONMENTS, 'null'])}")
    fields = {"trainer": schema_fields(TrainerConfig), "algo": schema_fields(ALGORITHMS[algo][1])}
    for _ in range(rng.randint(1, 3)):
        group = rng.choice(sorted(fields))
        key, default = rng.choice(sorted(fields[group].items()))
        if rng.random() < 0.1:
            key = "unknown_key"
        value = nearby(default, rng) if rng.random() < 0.6 else rng.choice(VALUES)
        overrides.append(f"{group}.{key}={value}")
    return overrides


@pytest.mark.parametrize("case", range(CASES))
def test_an_override_set_runs_or_is_refused_in_one_line(case, tmp_path):
    overrides = override_set(random.Random(case))
    run_dir = tmp_path / "run"
    tag = uuid.uuid4().hex
    environment = {**os.environ, "RLCORE_TEST_TAG": tag}
    command = [sys.executable, "train.py", *overrides, *TINY, f"hydra.run.dir={run_dir}"]
    result = FORKSERVER.run(command, ROOT, environment, timeout=120)
    assert "Traceback" not in result.stderr + result.stdout, f"{overrides}:\n{result.stderr}"
    if result.returncode == 0:
        assert (run_dir / "summary.json").exists(), overrides
    else:
        assert result.returncode == 2, f"{overrides}: exit {result.returncode}\n{result.stderr}"
        assert result.stderr.count("\n") == 1 and result.stderr.startswith("error: "), f"{overrides}:\n{result.stderr}"
        assert not run_dir.exists(), overrides
    assert wait_until_gone(tag) == [], f"{overrides}: {tagged_processes(tag)}"
