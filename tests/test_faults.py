"""Faults in a run directory: a second process, unreadable files, a full disk. Each ends in one
line and keeps what was there; none ends in a traceback."""

from __future__ import annotations

import errno
import shutil
import subprocess
import sys
import time
from pathlib import Path

import pytest
import torch

from .conftest import ROOT, compose_train, evaluate_script, read_summary, train, train_command, train_in_process

SHORT = ["algo=cmaes", "trainer.max_episodes=24", "trainer.rollout_workers=1"]


def without_wall_time(summary: dict) -> dict:
    return {key: value for key, value in summary.items() if key != "wall_time_s"}


def one_error_line(result: subprocess.CompletedProcess) -> str:
    assert "Traceback" not in result.stderr, result.stderr
    lines = [line for line in result.stderr.splitlines() if line.startswith("error: ")]
    assert len(lines) == 1, result.stderr
    return lines[0]


@pytest.fixture(scope="module")
def finished_template(tmp_path_factory) -> Path:
    """One short finished run per test process, for the tests to damage copies of."""
    run_dir = tmp_path_factory.mktemp("finished") / "run"
    train_in_process(run_dir, *SHORT)
    return run_dir


@pytest.fixture
def finished_run(finished_template, run_dir):
    """A short finished run of its own: its summary, then the dir ready to be started again."""
    shutil.copytree(finished_template, run_dir)
    return run_dir, read_summary(run_dir)


def test_a_second_process_in_the_same_run_dir_is_refused(run_dir):
    long_run = ["algo=cmaes", "trainer.max_episodes=100000", "trainer.stop_when_solved=false"]
    first = subprocess.Popen(train_command(run_dir, *long_run, "trainer.rollout_workers=1"), cwd=ROOT)
    try:
        deadline = time.monotonic() + 60
        while not (run_dir / "checkpoint.pt").exists():
            assert first.poll() is None and time.monotonic() < deadline
            time.sleep(0.1)
        second = train(run_dir, *long_run, check=False)
        assert second.returncode == 2
        assert f"another process (pid {first.pid}) is training in {run_dir}" in one_error_line(second)
        assert first.poll() is None  # the first one goes on
    finally:
        first.kill()
        first.wait()
    train_in_process(run_dir, "algo=cmaes", "trainer.max_episodes=24")  # the lock went: it resumes


@pytest.mark.parametrize("damage", ["truncated", "garbage"])
def test_an_unreadable_checkpoint_is_set_aside_and_the_next_start_is_afresh(finished_run, damage):
    run_dir, summary = finished_run
    (run_dir / "summary.json").unlink()
    checkpoint = run_dir / "checkpoint.pt"
    content = checkpoint.read_bytes()
    checkpoint.write_bytes(content[: len(content) // 2] if damage == "truncated" else b"\x00garbage" * 100)
    bad = checkpoint.read_bytes()

    refused = train(run_dir, *SHORT, check=False)
    assert refused.returncode == 2
    assert (
        "checkpoint.pt cannot be read" in one_error_line(refused)
        and "kept as checkpoint.pt.unreadable" in refused.stderr
    )
    assert (run_dir / "checkpoint.pt.unreadable").read_bytes() == bad  # kept, not deleted

    train(run_dir, *SHORT)  # afresh: the same seed gives the same run
    assert without_wall_time(read_summary(run_dir)) == without_wall_time(summary)


def test_an_unreadable_summary_is_set_aside_and_written_again_from_the_checkpoint(finished_run):
    run_dir, summary = finished_run
    (run_dir / "summary.json").write_text("{not json")
    again = train(run_dir, *SHORT)
    assert "summary.json cannot be read" in again.stdout
    assert (run_dir / "summary.json.unreadable").read_text() == "{not json"
    assert without_wall_time(read_summary(run_dir)) == without_wall_time(summary)


def test_a_garbage_row_in_metrics_csv_is_dropped_on_resume(finished_run):
    run_dir, _ = finished_run
    (run_dir / "summary.json").unlink()
    with open(run_dir / "metrics.csv", "a") as f:
        f.write("12,x,rollout/ep_rew_mean,oops\n\x00\x01cut off")
    train(run_dir, *SHORT)
    text = (run_dir / "metrics.csv").read_text()
    assert "oops" not in text and "cut off" not in text and "eval/mean_reward" in text


def test_evaluate_on_a_corrupted_run_is_one_line(finished_run, monkeypatch, capsys):
    run_dir, _ = finished_run
    (run_dir / ".hydra" / "config.yaml").write_text("algo: [unclosed\n")
    monkeypatch.setattr(sys, "argv", ["evaluate.py", f"run_dir={run_dir}", "video=false"])
    with pytest.raises(SystemExit) as exit_info:
        evaluate_script().main()
    assert exit_info.value.code == 2
    assert capsys.readouterr().err == f"error: {run_dir / '.hydra' / 'config.yaml'} cannot be read (ParserError)\n"


def test_a_corrupted_hydra_config_is_written_again_on_the_next_start(finished_run):
    run_dir, summary = finished_run
    config = run_dir / ".hydra" / "config.yaml"
    written = config.read_text()
    (run_dir / "summary.json").unlink()
    config.write_text("algo: [unclosed\n")
    train(run_dir, *SHORT)
    assert config.read_text() == written
    assert without_wall_time(read_summary(run_dir)) == without_wall_time(summary)


def read_only(folder: Path, command: list[str]) -> list[str]:
    """``command`` run where ``folder`` is mounted read-only: in a user and mount namespace of its
    own, as a root user (who ignores file modes) could not be stopped by a chmod."""
    return ["unshare", "--user", "--map-root-user", "--mount", "sh", "-c",
            'mount --bind -o ro "$0" "$0" && exec "$@"', str(folder), *command]  # fmt: skip


@pytest.fixture
def read_only_mounts(tmp_path):
    probe = subprocess.run(read_only(tmp_path, ["touch", str(tmp_path / "x")]), capture_output=True, text=True)
    if "Read-only file system" not in probe.stderr:
        pytest.skip(f"no read-only mount can be made here: {probe.stderr.strip() or 'touch succeeded'}")


@pytest.mark.usefixtures("read_only_mounts")
@pytest.mark.parametrize("where", ["the run dir", "its parent"])
def test_a_read_only_run_dir_is_refused_in_one_line_before_anything_is_written(finished_run, where):
    run_dir, _ = finished_run
    (run_dir / "summary.json").unlink()
    folder = run_dir if where == "the run dir" else run_dir.parent
    target = run_dir if where == "the run dir" else run_dir.parent / "new_run"
    before = sorted(path.name for path in folder.iterdir())
    command = read_only(folder, train_command(target, *SHORT))
    refused = subprocess.run(command, cwd=ROOT, capture_output=True, text=True)
    assert refused.returncode == 2
    made = "file" if where == "the run dir" else "folder"
    expected = f"hydra.run.dir={target} is not allowed; no {made} can be made in {folder} (Read-only file system)"
    assert one_error_line(refused) == f"error: {expected}"
    assert sorted(path.name for path in folder.iterdir()) == before


def test_a_full_disk_while_checkpointing_keeps_the_previous_checkpoint(tmp_path, monkeypatch, capsys):
    from rlcore.cli import run_job
    from rlcore.run import run
    from rlcore.trainer import read_checkpoint

    real_save, saves = torch.save, []

    def save_until_the_disk_is_full(state, f):
        saves.append(1)
        if len(saves) == 3:
            f.write(b"partial")
            raise OSError(errno.ENOSPC, "No space left on device", f.name)
        real_save(state, f)

    monkeypatch.setattr(torch, "save", save_until_the_disk_is_full)
    cfg = compose_train(*SHORT, "trainer.progress=false")
    run_dir = tmp_path / "run"
    run_dir.mkdir()
    with pytest.raises(SystemExit) as exit_info:
        run_job(run, cfg, run_dir)
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and err.startswith("error: No space left on device (")
    assert read_checkpoint(run_dir / "checkpoint.pt")["progress"]["iterations"] == 2  # the last good one
    assert not list(run_dir.glob("*.tmp"))
