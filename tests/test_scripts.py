"""The scripts of scripts/ import, and refuse a count below its least value before they run or write
anything (``bench_learning.py --seeds 0`` wrote an empty benchmark table; ``bench_env.py --steps 0``
ended in a ZeroDivisionError)."""

from __future__ import annotations

import importlib.util
import json
import sys

import pytest

from .conftest import ROOT

SCRIPTS = sorted((ROOT / "scripts").glob("*.py"))
# (script, option, a value below its least) for every script that takes counts
ZERO_COUNTS = [
    ("ball_in_cup_luck", "--samples", "0"),
    ("bench_bicycle", "--tests", "0"),
    ("bench_env", "--steps", "0"),
    ("bench_fit", "--uncapped-up-to", "-1"),
    ("bench_gridworld", "--seeds", "0"),
    ("bench_integration", "--rounds", "0"),
    ("bench_learning", "--seeds", "0"),
    ("bench_learning", "--first-seed", "-1"),
    ("bench_peers", "--jobs", "0"),
    ("bench_rollouts", "--workers", "0"),
    ("bench_startup", "--rounds", "0"),
    ("diagnose_bicycle", "--seeds", "0"),
    ("diagnose_natural_gradient", "--repeats", "0"),
    ("standup_swings", "--starts", "0"),
]


def load(name: str, monkeypatch):
    """scripts/<name>.py as a module (its ``main`` not run), with scripts/ importable as they expect."""
    monkeypatch.syspath_prepend(str(ROOT / "scripts"))
    spec = importlib.util.spec_from_file_location(f"script_{name}", ROOT / "scripts" / f"{name}.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


@pytest.mark.parametrize("path", SCRIPTS, ids=[path.stem for path in SCRIPTS])
def test_every_script_imports(path, monkeypatch):
    assert callable(load(path.stem, monkeypatch).main)


@pytest.mark.parametrize("name,option,value", ZERO_COUNTS)
def test_a_count_below_its_least_is_refused_before_anything_is_written(name, option, value, monkeypatch, capsys):
    main = load(name, monkeypatch).main
    benchmarks = {path: path.stat().st_mtime_ns for path in (ROOT / "benchmarks").rglob("*")}
    monkeypatch.setattr(sys, "argv", [f"{name}.py", option, value])
    with pytest.raises(SystemExit) as exit_info:
        main()
    assert exit_info.value.code == 2
    assert f"argument {option}: {value} is not allowed; at least" in capsys.readouterr().err
    assert {path: path.stat().st_mtime_ns for path in (ROOT / "benchmarks").rglob("*")} == benchmarks


def fake_run(run_dir, overrides: list[str], summary: str | None) -> None:
    (run_dir / ".hydra").mkdir(parents=True)
    (run_dir / ".hydra" / "overrides.yaml").write_text("".join(f"- {o}\n" for o in overrides))
    (run_dir / "metrics.csv").write_text("step,episodes,tag,value\n1,5,eval/mean_reward,10.0\n")
    if summary is not None:
        (run_dir / "summary.json").write_text(summary)


def test_runs_with_an_unreadable_summary_count_as_unfinished_and_a_group_key_must_exist(tmp_path, caplog):
    from rlcore.errors import BadInput
    from rlcore.results import find_runs, group

    fake_run(tmp_path / "a", ["algo=cmaes", "seed=0"], json.dumps({"episodes_to_solve": 40}))
    fake_run(tmp_path / "b", ["algo=cmaes", "seed=1"], "garbage{")
    fake_run(tmp_path / "c", ["algo=fd", "seed=0"], None)
    runs = find_runs([tmp_path])
    assert [r.summary for r in runs] == [{"episodes_to_solve": 40}, None, None]
    assert "b/summary.json cannot be read (JSONDecodeError): the run counts as unfinished" in caplog.text
    assert {label: len(members) for label, members in group(runs, "algo").items()} == {"cmaes": 2, "fd": 1}
    with pytest.raises(BadInput, match="--group-by algo.gama: no run has that override; theirs: algo, seed"):
        group(runs, "algo.gama")


@pytest.mark.parametrize(
    "flags,machine",
    [
        ("fpu sse2 avx2 avx512f avx512vl", "AMD EPYC (AVX-512)"),
        ("fpu sse2 avx2", "AMD EPYC (AVX2)"),
        ("fpu", "AMD EPYC"),
    ],
)
def test_the_machine_names_its_widest_vector_extension(tmp_path, flags, machine):
    """Kernels of two vector widths round differently, so a result names the one its CPU has."""
    from rlcore.provenance import cpu_model

    cpuinfo = tmp_path / "cpuinfo"
    cpuinfo.write_text(f"processor\t: 0\nmodel name\t: AMD EPYC\nflags\t\t: {flags}\n")
    assert cpu_model(cpuinfo) == machine
