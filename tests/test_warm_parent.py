"""The warm parent (tests/warm_parent.py) the suite's servers and CLI runs fork from: a child prints,
exits and signals as a process started afresh does, in its own environment, session and folder."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import api_support
import pytest
import warm_parent
from api_support import cli, command_path, service_env, start_server

pytestmark = pytest.mark.server  # starts a real `auvsim serve`


def cold(data_dir: Path, *args: str) -> subprocess.CompletedProcess[str]:
    """``auvsim ARGS`` in a Python started afresh, as a user runs it."""
    return subprocess.run(
        [sys.executable, "-m", "auvsim_cli", *args],
        env=service_env(data_dir),
        capture_output=True,
        text=True,
        timeout=120,
    )


def stat(pid: int) -> list[str]:
    """The fields of ``/proc/PID/stat`` after the command's name: state, ppid, pgrp, session, …"""
    return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()


def test_the_suite_forks_its_processes_from_the_warm_parent() -> None:
    assert api_support.WARM, "tests/conftest.py turns the warm parent on unless AUVSIM_TEST_COLD=1"


def test_a_warm_run_prints_and_exits_as_a_cold_one(tmp_path: Path) -> None:
    for args in (("stability", "fig5-myring"), ("stability", "no-such-design")):
        warm, afresh = cli(tmp_path, *args), cold(tmp_path, *args)
        assert (warm.returncode, warm.stdout, warm.stderr) == (
            afresh.returncode,
            afresh.stdout,
            afresh.stderr,
        )
    assert afresh.returncode == 2 and "no-such-design: no such file" in afresh.stderr


def test_each_child_has_its_own_environment(tmp_path: Path) -> None:
    made = cli(tmp_path / "a", "keys", "create", "--team", "alpha")
    assert made.returncode == 0, made.stderr
    assert "alpha" in cli(tmp_path / "a", "keys", "list").stdout
    assert "alpha" not in cli(tmp_path / "b", "keys", "list").stdout  # another AUVSIM_DATA_DIR


def test_a_warm_server_is_a_process_of_its_own(tmp_path: Path) -> None:
    server = start_server(tmp_path)
    pid = server.process.pid
    try:
        fields = stat(pid)
        assert int(fields[1]) == warm_parent.parent().process.pid != os.getpid()  # forked by the parent
        assert int(fields[2]) == int(fields[3]) == pid  # its own session and process group
        with server.client() as client:
            assert client.get("/designs").status_code == 200
        assert server.process.poll() is None
        os.killpg(pid, signal.SIGKILL)
        assert server.process.wait(timeout=30) == -signal.SIGKILL  # as Popen reports a signal
    finally:
        server.stop()


def test_the_shells_auvsim_passes_streams_and_status(tmp_path: Path) -> None:
    env = {**service_env(tmp_path), "PATH": command_path()}
    script = "auvsim stability fig5-myring | head -3; auvsim stability no-such-design; echo status $?"
    done = subprocess.run(["bash", "-c", script], env=env, capture_output=True, text=True, timeout=120)
    expected = cold(tmp_path, "stability", "fig5-myring").stdout.splitlines()[:3]
    assert done.stdout.splitlines() == [*expected, "status 2"]
    assert "auvsim: error: no-such-design: no such file" in done.stderr


def test_a_variable_read_at_start_takes_a_cold_start(tmp_path: Path) -> None:
    env = service_env(tmp_path)
    assert warm_parent.parent().serves(env)
    read_at_start = {"PYTHONPATH": str(tmp_path), "AUVSIM_PLUGINS": "toy_maneuver", "NUMBA_OPT": "0"}
    for name, value in read_at_start.items():
        assert not warm_parent.parent().serves({**env, name: value}), name
