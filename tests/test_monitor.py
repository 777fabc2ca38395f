"""`python -m xfgcu monitor`: bad arguments, links that cannot open, and hostile peers.

A bad argument ends with exit status 2 and a message, a link that can never open with
exit status 1; a link that is down, or a GCU that sends garbage, is described on the
screen. Loopback only; every run is bounded by --count and a subprocess timeout.
"""

from __future__ import annotations

import argparse
import io
import os
import socket
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest
from xfgcu import monitor
from xfgcu.__main__ import main

from tests.test_client import OK, UdpStub, _bad_crc, _unresolvable, free_port

ROOT = Path(__file__).resolve().parent.parent
ENV = {**os.environ, "PYTHONPATH": str(ROOT / "generated" / "python")}
WAIT = 20.0


def python(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run([sys.executable, *args], capture_output=True, text=True, env=ENV, timeout=WAIT, check=False)


def _args(**kw: object) -> argparse.Namespace:
    parser = argparse.ArgumentParser()
    monitor.add_arguments(parser)
    argv = [f"--{k.replace('_', '-')}={v}" for k, v in kw.items()]
    return parser.parse_args(argv)


def test_serial_without_pyserial_exits_1_with_the_cause() -> None:
    code = "import sys; sys.modules['serial'] = None; from xfgcu.__main__ import main; sys.exit(main(sys.argv[1:]))"
    done = python("-c", code, "monitor", "--serial", "/dev/ttyUSB-none", "--count", "1", "--stale", "0.1")
    assert done.returncode == 1, (done.stdout, done.stderr)
    assert "serial links need pyserial" in done.stderr and "Traceback" not in done.stderr
    assert "(connecting ...)" not in done.stdout


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["--rate", "0"], "argument --rate: '0' is not a positive number"),
        (["--rate", "-5"], "argument --rate: '-5' is not a positive number"),
        (["--rate", "nan"], "argument --rate: 'nan' is not a positive number"),
        (["--rate", "fast"], "argument --rate: 'fast' is not a positive number"),
        (["--stale", "0"], "argument --stale"),
        (["--interval", "-1"], "argument --interval"),
        (["--count", "-1"], "argument --count"),
        (["--local-port", "70000"], "argument --local-port"),
        (["--baud", "0"], "argument --baud"),
    ],
)
def test_bad_numbers_exit_2_with_a_message(argv: list[str], message: str, capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(["monitor", "--udp", "127.0.0.1", "--count", "1", "--stale", "0.1", *argv])
    assert info.value.code == 2
    assert message in capsys.readouterr().err


def test_bad_numbers_in_a_namespace_exit_2(capsys: pytest.CaptureFixture[str]) -> None:
    args = _args(udp="127.0.0.1", count=1)
    args.rate = 0.0  # built by hand, past argparse's checks
    assert monitor.run(args) == 2
    assert "argument --rate: '0.0' is not a positive number" in capsys.readouterr().err


@pytest.mark.parametrize(
    ("where", "message"),
    [
        ("--udp=bad host", "host 'bad host'"),
        ("--udp=127.0.0.1:99999", "port 99999"),
        ("--udp=127.0.0.1:0", "port 0"),
        ("--udp=127.0.0.1:x", "the port 'x' must be a number"),
        ("--tcp=999.1.1.1", "not an IPv4 address"),
        ("--tcp=[::1", "expected [IPv6 address]"),
        ("--serial=", "serial device ''"),
    ],
)
def test_bad_addresses_exit_2_with_a_message(where: str, message: str, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["monitor", where, "--count", "1"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("error: ") and message in err, err


def test_an_unresolvable_host_exits_2(monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    _unresolvable(monkeypatch, "gcu.invalid")
    assert monitor.run(_args(tcp="gcu.invalid", count=1)) == 2
    assert "cannot resolve host 'gcu.invalid'" in capsys.readouterr().err


def test_a_taken_local_port_exits_1(capsys: pytest.CaptureFixture[str]) -> None:
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as taken:
        taken.bind(("", 0))
        port = taken.getsockname()[1]
        assert monitor.run(_args(udp="127.0.0.1", local_port=port, count=1)) == 1
    assert f"cannot bind UDP port {port}" in capsys.readouterr().err


def test_a_refused_tcp_port_is_shown_with_its_cause() -> None:
    screen = io.StringIO()
    assert monitor.run(_args(tcp=f"127.0.0.1:{free_port()}", count=1, stale=0.2), out=screen) == 0
    text = screen.getvalue()
    assert "(connecting ...)" in text and "connection refused" in text, text


def test_garbage_is_shown_instead_of_silence() -> None:
    def hostile(data: bytes) -> list[bytes]:
        return [_bad_crc(OK), data]

    screen = io.StringIO()
    with UdpStub(hostile) as gcu:
        host, port = gcu.address
        assert monitor.run(_args(udp=f"{host}:{port}", local_port=0, count=1, stale=0.3), out=screen) == 0
    text = screen.getvalue()
    assert "packets with a bad CRC" in text and "host-direction packet" in text, text


def test_ipv6_loopback(capsys: pytest.CaptureFixture[str]) -> None:
    if not socket.has_ipv6:
        pytest.skip("no IPv6")
    try:
        with socket.socket(socket.AF_INET6, socket.SOCK_DGRAM) as probe:
            probe.bind(("::1", 0))
    except OSError:
        pytest.skip("no IPv6 loopback")

    answered: list[Any] = []

    def answer(data: bytes) -> list[bytes]:
        answered.append(data)
        return [OK]

    stub = UdpStub(answer, host="::1")
    with stub:
        screen = io.StringIO()
        port = stub.address[1]
        assert monitor.run(_args(udp=f"[::1]:{port}", local_port=0, count=1, stale=2.0), out=screen) == 0
    assert answered and "answer    head_lock: success" in screen.getvalue(), screen.getvalue()
