"""The command line of the generated package: `python -m xfgcu decode` and `dump` (issue 15, section 3).

The packets are the golden vectors (conformance/vectors/packets.yaml); what `decode` prints
for them is checked against the codec's own PACKET dictionary.
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
import xfgcu
from xfgcu import __main__ as tool
from xfgcu.__main__ import main

from conformance.harness import packets

ROOT = Path(__file__).resolve().parent.parent
GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]
HOST = next(p for p in GOLDEN if p[0] == 0xA8)
GCU = next(p for p in GOLDEN if p[0] == 0x8A)


def cli(*args: str) -> list[str]:
    return [sys.executable, "-m", "xfgcu", *args]


def env() -> dict[str, str]:
    return {**os.environ, "PYTHONPATH": str(ROOT / "generated" / "python")}


def test_dump_into_a_closed_pipe_ends_quietly(tmp_path: Path) -> None:
    """`python -m xfgcu dump FILE | head -1`: no BrokenPipeError traceback."""
    log = tmp_path / "uart.bin"
    log.write_bytes(b"".join(GOLDEN) * 40)  # about 2,500 packets: far more output than a pipe buffers
    proc = subprocess.Popen(cli("dump", str(log)), stdout=subprocess.PIPE, stderr=subprocess.PIPE, env=env())
    assert proc.stdout is not None and proc.stderr is not None
    first = proc.stdout.readline()
    proc.stdout.close()  # what `head -1` does after its line
    try:
        err = proc.stderr.read().decode()
        rc = proc.wait(timeout=60)
    finally:
        proc.kill()
    assert first.startswith(b"packet 1: ")
    assert "Traceback" not in err and "BrokenPipeError" not in err, err
    assert rc == 141


def test_dump_through_head(tmp_path: Path) -> None:
    log = tmp_path / "uart.bin"
    log.write_bytes(b"".join(GOLDEN) * 40)
    done = subprocess.run(
        ["sh", "-c", f'"{sys.executable}" -m xfgcu dump "{log}" | head -1'],
        capture_output=True,
        text=True,
        env=env(),
        timeout=60,
        check=False,
    )
    assert done.stdout.startswith("packet 1: ")
    assert "Traceback" not in done.stderr, done.stderr


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("a8e5480", "7 hex digits, an odd number"),
        ("a8e54g00", "character 6 is 'g', not a hex digit"),
        ("a8 e5 48 00 xy", "character 13 is 'x', not a hex digit"),
        ("a8e5.4800", "character 5 is '.', not a hex digit"),
        ("0x", "no hex digits"),
        ("", "no hex digits"),
    ],
)
def test_decode_says_what_is_not_hex(capsys: pytest.CaptureFixture[str], text: str, message: str) -> None:
    assert main(["decode", text]) == 2
    err = capsys.readouterr().err
    assert message in err, err


@pytest.mark.parametrize(
    "spell",
    [
        lambda p: p.hex(),
        lambda p: "0x" + p.hex(),
        lambda p: "0X" + p.hex().upper(),
        lambda p: p.hex(" "),
        lambda p: p.hex(":"),
        lambda p: p.hex("-"),
        lambda p: p.hex(","),
        lambda p: ", ".join(f"0x{b:02X}" for b in p),
        lambda p: " ".join(p[i : i + 16].hex() for i in range(0, len(p), 16)),
    ],
    ids=["plain", "0x", "0X upper", "spaces", "colons", "dashes", "commas", "C array", "od-like groups"],
)
def test_decode_accepts_common_spellings(capsys: pytest.CaptureFixture[str], spell: object) -> None:
    assert callable(spell)
    text = spell(GCU)
    assert tool.parse_hex(text) == GCU
    assert main(["decode", "--json", text]) == 0
    assert json.loads(capsys.readouterr().out) == xfgcu.to_dict(xfgcu.decode(GCU))


def test_decode_takes_each_argument_as_one_packet(capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["decode", HOST.hex(), GCU.hex()]) == 0
    out = capsys.readouterr().out
    assert out.startswith("packet 1: host packet") and "\npacket 2: gcu packet" in out
    assert main(["decode", "--json", HOST.hex(), GCU.hex()]) == 0
    text = capsys.readouterr().out
    first, end = json.JSONDecoder().raw_decode(text)
    second = json.loads(text[end:])
    assert [first, second] == [xfgcu.to_dict(xfgcu.decode(HOST)), xfgcu.to_dict(xfgcu.decode(GCU))]


def test_decode_reports_each_bad_packet_and_goes_on(capsys: pytest.CaptureFixture[str]) -> None:
    bad_crc = HOST[:-1] + bytes([HOST[-1] ^ 1])
    assert main(["decode", bad_crc.hex(), GCU.hex()]) == 1
    captured = capsys.readouterr()
    assert "error: argument 1: bad_crc:" in captured.err
    assert "packet 2: gcu packet" in captured.out
    assert main(["decode", GCU.hex(), "zz"]) == 2
    assert "error: argument 2: not a hex string: character 1 is 'z'" in capsys.readouterr().err


def test_dump_without_any_packet_fails(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    noise = tmp_path / "noise.bin"
    noise.write_bytes(bytes(range(256)) * 4 + HOST[:-1] + bytes([HOST[-1] ^ 1]))
    assert main(["dump", str(noise)]) == 1
    err = capsys.readouterr().err
    assert f"error: no packet found in {noise}" in err and "packets 0," in err
    empty = tmp_path / "empty.bin"
    empty.write_bytes(b"")
    assert main(["dump", str(empty)]) == 1
    assert f"error: no packet found in {empty}" in capsys.readouterr().err
    good = tmp_path / "good.bin"
    good.write_bytes(b"\x00" + HOST + GCU)
    assert main(["dump", str(good)]) == 0
    assert "no packet found" not in capsys.readouterr().err
