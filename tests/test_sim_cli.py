"""`python -m xfgcu.sim` and `python -m xfgcu monitor` as a newcomer runs them, in two processes."""

from __future__ import annotations

import argparse
import io
import os
import selectors
import signal
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from pathlib import Path

import pytest
from xfgcu import PodCode, monitor
from xfgcu.sim import Simulator

ROOT = Path(__file__).resolve().parent.parent
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "generated" / "python")}
WAIT = 10.0


def python(*args: str, timeout: float = WAIT) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=ENV, timeout=timeout, check=False)


def test_help() -> None:
    sim = python("-m", "xfgcu.sim", "--help")
    assert sim.returncode == 0 and "--pty" in sim.stdout and "--corrupt" in sim.stdout
    mon = python("-m", "xfgcu", "monitor", "--help")
    assert mon.returncode == 0 and "--udp" in mon.stdout and "--serial" in mon.stdout
    models = python("-m", "xfgcu.sim", "--list-models")
    assert models.returncode == 0 and " 41  D-90AI" in models.stdout
    assert python("-m", "xfgcu.sim", "--model", "Z-99").returncode == 2


@pytest.fixture
def sim_process() -> Iterator[tuple[subprocess.Popen[bytes], dict[str, str]]]:
    args = ["-m", "xfgcu.sim", "--model", "D-90Pro(TA)", "--udp-port", "0", "--udp-reply", "source", "--tcp-port", "0", "--pty"]
    proc = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    assert proc.stdout is not None
    out = b""
    deadline = time.monotonic() + WAIT
    with selectors.DefaultSelector() as sel:
        sel.register(proc.stdout, selectors.EVENT_READ)
        while b"ready" not in out:
            assert sel.select(deadline - time.monotonic()), f"the simulator did not start: {out!r}"
            chunk = os.read(proc.stdout.fileno(), 4096)
            assert chunk, f"the simulator exited: {out!r}"
            out += chunk
    where = {}
    for line in out.decode().splitlines():
        kind, _, rest = line.partition(" ")
        where[kind.rstrip(";")] = rest.split(" ")[0]
    yield proc, where
    if proc.poll() is None:
        proc.kill()
    proc.communicate(timeout=WAIT)


def test_sim_and_monitor_in_two_processes(sim_process: tuple[subprocess.Popen[bytes], dict[str, str]]) -> None:
    proc, where = sim_process
    assert where["virtual"] == "GCU:"
    for flag in ("--udp", "--tcp", "--serial"):
        target = where["pty"] if flag == "--serial" else where[flag[2:]]
        shown = python("-m", "xfgcu", "monitor", flag, target, "--count", "2", "--interval", "0.05")
        assert shown.returncode == 0, shown.stderr
        assert "mode      head_follow" in shown.stdout and "D-90Pro(TA) (pod code 45)" in shown.stdout
        assert "thermal   temp_measure_available" in shown.stdout
    proc.send_signal(signal.SIGINT)
    out, _ = proc.communicate(timeout=WAIT)
    assert proc.returncode == 0 and b"stopped:" in out


class _Terminal(io.StringIO):
    def isatty(self) -> bool:
        return True


def _args(**kw: object) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    monitor.add_arguments(parser)
    argv = [f"--{k.replace('_', '-')}={v}" for k, v in kw.items()]
    return parser.parse_args(argv)


def test_the_monitor_updates_in_place_on_a_terminal() -> None:
    with Simulator(PodCode.D_90AI, udp_port=0, udp_reply="source", tcp_port=None).start() as sim:
        host, port = sim.udp_address
        screen = _Terminal()
        assert monitor.run(_args(udp=f"{host}:{port}", count=3, interval=0.01), out=screen) == 0
    text = screen.getvalue()
    assert text.count("XF GCU monitor") == 3
    height = text.split("\x1b[J")[0].count("\n")
    assert text.count(f"\x1b[{height}F") == 2  # back up over the previous screen, twice


def test_the_monitor_says_when_there_is_no_gcu() -> None:
    screen = io.StringIO()
    with Simulator(udp_port=None, tcp_port=0).bind() as closed:
        port = closed.tcp_address[1]
    assert monitor.run(_args(tcp=f"127.0.0.1:{port}", count=1, stale=0.1), out=screen) == 0
    assert "(connecting ...)" in screen.getvalue()


@pytest.mark.parametrize(
    ("args", "message"),
    [
        (["--udp-port", "70000"], "argument --udp-port: 70000 is not a port number (0-65535)"),
        (["--tcp-port", "-1"], "-1 is not a port number (0-65535)"),
        (["--tcp-clients", "0"], "0 is less than 1"),
        (["--udp-reply", "broadcast"], "invalid choice: 'broadcast'"),
        (["--drop", "2"], "2 is not a rate in [0, 1]"),
        (["--tcp-idle-timeout", "nan"], "nan is not a number of seconds"),
        (["--udp-host-port", "0"], "argument --udp-host-port: 0 is not a port number (1-65535)"),
    ],
)
def test_bad_arguments_exit_2_with_a_message(args: list[str], message: str) -> None:
    done = python("-m", "xfgcu.sim", *args)
    assert done.returncode == 2 and message in done.stderr, done.stderr
    assert "Traceback" not in done.stderr


def test_a_busy_port_names_the_protocol_and_the_port() -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as udp, socket.socket() as tcp:
        udp.bind(("127.0.0.1", 0))
        tcp.bind(("127.0.0.1", 0))
        tcp.listen(1)
        busy_udp, busy_tcp = udp.getsockname()[1], tcp.getsockname()[1]
        done = python("-m", "xfgcu.sim", "--udp-port", str(busy_udp), "--tcp-port", "0")
        assert done.returncode == 2 and "Traceback" not in done.stderr
        assert f"UDP 127.0.0.1:{busy_udp} is already in use" in done.stderr
        done = python("-m", "xfgcu.sim", "--no-udp", "--tcp-port", str(busy_tcp))
        assert done.returncode == 2 and f"TCP 127.0.0.1:{busy_tcp} is already in use" in done.stderr
    done = python("-m", "xfgcu.sim", "--host", "192.0.2.1", "--udp-port", "0", "--no-tcp")
    assert done.returncode == 2 and "'192.0.2.1' is not an address of this machine" in done.stderr


def test_a_host_that_does_not_resolve_is_named_as_such() -> None:
    """bind() resolves in C, past socket.getaddrinfo: the resolver's error is given directly,
    so that the test asks no name server."""
    from xfgcu.sim import _bind_error

    exc = socket.gaierror(socket.EAI_NONAME, "Name or service not known")
    message = str(_bind_error("UDP", "gcu.invalid", 2337, exc))
    assert message == "UDP gcu.invalid:2337: cannot resolve host 'gcu.invalid' (Name or service not known)"


def test_the_status_line_counts_what_was_dropped() -> None:
    from xfgcu import HostMain, HostPacket, Null, encode

    args = ["-m", "xfgcu.sim", "--udp-port", "0", "--udp-reply", "source", "--no-tcp", "--status", "0.1"]
    proc = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=ENV)
    assert proc.stdout is not None
    try:
        out = b""
        deadline = time.monotonic() + WAIT
        with selectors.DefaultSelector() as sel, socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as host:
            sel.register(proc.stdout, selectors.EVENT_READ)
            good = encode(HostPacket(HostMain(), command=Null()))
            sent = False
            while b"1 bad_crc" not in out:
                assert sel.select(deadline - time.monotonic()), f"no status line: {out!r}"
                chunk = os.read(proc.stdout.fileno(), 4096)
                assert chunk, f"the simulator exited: {out!r}"
                out += chunk
                if b"ready" in out and not sent:
                    port = int(out.split(b"udp 127.0.0.1:")[1].split(b" ")[0])
                    host.sendto(good[:-1] + bytes([good[-1] ^ 1]), ("127.0.0.1", port))
                    host.sendto(good, ("127.0.0.1", port))
                    sent = True
        status = next(line for line in out.decode().splitlines() if "1 bad_crc" in line)
        assert status.startswith("status: 1 packets, 1 answers") and "peers udp 1" in status
    finally:
        proc.kill()
        proc.communicate(timeout=WAIT)


def test_the_monitor_on_the_host_port_reads_the_default_virtual_gcu() -> None:
    """The real roles: the GCU answers to port 2338 of the sender; the monitor listens there."""
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as probe:  # a free port standing for 2338
        probe.bind(("127.0.0.1", 0))
        host_port = probe.getsockname()[1]
    with Simulator(PodCode.D_90AI, udp_port=0, udp_host_port=host_port, tcp_port=None).start() as sim:
        host, port = sim.udp_address
        screen = io.StringIO()
        args = _args(udp=f"{host}:{port}", local_port=host_port, count=2, interval=0.01)
        assert monitor.run(args, out=screen) == 0
    assert "mode      head_follow" in screen.getvalue()


def test_answers_never_go_to_port_0() -> None:
    with pytest.raises(ValueError, match="udp_host_port 0 is not a port number"):
        Simulator(udp_port=0, udp_host_port=0, tcp_port=None)
