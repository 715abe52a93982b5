"""``python train.py ...`` as a user starts it, less the new interpreter's start-up.

A server process imports once what a run imports (torch, MuJoCo, Hydra, rlcore's command line),
then forks one child per command. The child takes the command's working directory, environment,
arguments and standard streams, runs the script as ``__main__``, ends as the interpreter ends (the
threads joined, then the exit handlers) and exits with the script's status, as ``python train.py``
would. Each command is spared the 2.5-3.5 s of CPU that importing torch and the rest costs a new
interpreter. The server has only imported: it has started no thread and touched no tensor, so the
fork is safe.

The tests of start-up itself, of signals sent to a run and of the processes a run leaves behind
start a new interpreter (``subprocess``), as before.
"""

from __future__ import annotations

import atexit
import contextlib
import json
import os
import runpy
import selectors
import signal
import subprocess
import sys
import tempfile
import threading
import traceback
from pathlib import Path

# What a run imports; the server imports it before its first fork.
PRELOADED_MODULES = ("rlcore.cli", "rlcore.run", "rlcore.api", "torch.utils.tensorboard")


def serve() -> None:
    """Read one JSON command per line on stdin, fork a child to run it, write its pid then its exit
    code (``-signal`` if a signal ended it) as JSON lines on stdout. Ends when stdin closes."""
    import importlib

    for module in PRELOADED_MODULES:
        importlib.import_module(module)
    replies = sys.stdout
    for line in sys.stdin:
        command = json.loads(line)
        replies.flush()
        pid = os.fork()
        if pid == 0:
            _run_in_child(command)
        print(json.dumps(pid), file=replies, flush=True)
        _, status = os.waitpid(pid, 0)
        print(json.dumps(os.waitstatus_to_exitcode(status)), file=replies, flush=True)


def _run_in_child(command: dict) -> None:
    """The command's script as ``__main__`` in this forked child; never returns."""
    status = 1
    try:
        signal.signal(signal.SIGINT, signal.default_int_handler)
        os.chdir(command["cwd"])
        os.environ.clear()
        os.environ.update(command["env"])
        os.dup2(os.open(os.devnull, os.O_RDONLY), 0)
        for fd, path in ((1, command["stdout"]), (2, command["stderr"])):
            os.dup2(os.open(path, os.O_WRONLY | os.O_CREAT | os.O_TRUNC), fd)
        script = command["argv"][0]
        sys.argv = list(command["argv"])
        sys.path[0] = str(Path(script).resolve().parent)  # as `python script.py` sets it
        try:
            runpy.run_path(script, run_name="__main__")
            status = 0
        except SystemExit as exit:  # Python's own reading of an exit status
            if exit.code is None or isinstance(exit.code, int):
                status = exit.code or 0
            else:
                print(exit.code, file=sys.stderr)
        except BaseException:
            traceback.print_exc()
        threading._shutdown()  # as the interpreter ends: joins the threads (and runs their exit hooks),
        atexit._run_exitfuncs()  # then the exit handlers
    except BaseException:
        traceback.print_exc()
    finally:
        for stream in (sys.stdout, sys.stderr):
            with contextlib.suppress(OSError, ValueError):  # a closed stream
                stream.flush()
        os._exit(status)


class ForkServer:
    """A client of one server process, started on first use (one per test process)."""

    def __init__(self) -> None:
        self.server: subprocess.Popen | None = None

    def _start(self) -> subprocess.Popen:
        if self.server is None or self.server.poll() is not None:
            root = Path(__file__).resolve().parent.parent
            self.server = subprocess.Popen(
                [sys.executable, "-c", "from tests.forkserver import serve; serve()"],
                cwd=root,
                stdin=subprocess.PIPE,
                stdout=subprocess.PIPE,
                text=True,
                env={**os.environ, "PYTHONHASHSEED": "0"},
            )
            atexit.register(self.server.stdin.close)
        return self.server

    def run(self, argv: list[str], cwd: Path, env: dict[str, str] | None = None, timeout: float | None = None):
        """What ``subprocess.run(argv, cwd=cwd, env=env, capture_output=True, text=True)`` returns,
        for ``argv = [sys.executable, script, *arguments]``."""
        server = self._start()
        with tempfile.TemporaryDirectory() as streams:
            stdout, stderr = Path(streams, "stdout"), Path(streams, "stderr")
            command = {
                "argv": [str(a) for a in argv[1:]],
                "cwd": str(cwd),
                "env": dict(os.environ if env is None else env),
                "stdout": str(stdout),
                "stderr": str(stderr),
            }
            print(json.dumps(command), file=server.stdin, flush=True)
            pid = json.loads(server.stdout.readline())
            with selectors.DefaultSelector() as selector:
                selector.register(server.stdout, selectors.EVENT_READ)
                timed_out = not selector.select(timeout)
            if timed_out:
                os.kill(pid, signal.SIGKILL)
            returncode = json.loads(server.stdout.readline())
            result = subprocess.CompletedProcess(argv, returncode, stdout.read_text(), stderr.read_text())
        if timed_out:
            raise subprocess.TimeoutExpired(argv, timeout, result.stdout, result.stderr)
        return result
