"""The generated sigrok protocol decoder (generated/sigrok/xfgcu), run by sigrok-cli.

The conformance vectors are sent as UART frames (8N1, 115200 baud, 8 samples a
bit) on one logic channel, with random bytes between them, a packet with a bad CRC
and the same packets as protocol V0.1. sigrok-cli decodes the capture with its
UART decoder and ours stacked on it. For every vector, what ours shows must be
what the document states (`expect`), field by field; every packet must be found,
in order, after garbage and after the bad one; the bytes outside any packet must
be reported, all of them.

Without sigrok-cli the tests skip locally and fail in CI (CI=true):
.ci/setup.d/sigrok.sh installs it.
"""

from __future__ import annotations

import binascii
import os
import random
import re
import subprocess
from pathlib import Path
from typing import Any

from hypothesis import given
from hypothesis import strategies as st

from conformance.harness import packets, seal, subset_mismatches
from generator.render import ROOT
from tests.tools import installed

DECODERS = ROOT / "generated" / "sigrok"
VECTORS = packets()
BAUD = 115200
SAMPLES_PER_BIT = 8
SUMMARY = re.compile(r"(host -> GCU|GCU -> host), (V0\.\d): (\S+) \((\d+) bytes\)")
BITS = re.compile(r"0x[0-9A-F]+ \{(.*)\}")
BYTES = re.compile(r"([0-9A-F]*) \(\d+ bytes\)")


def sigrok_cli() -> str:
    return installed("sigrok-cli", "Debian package sigrok-cli; .ci/setup.d/sigrok.sh installs it")


def uart(data: bytes) -> bytes:
    """One logic channel, one byte per sample: idle high, then each byte as start bit, 8 data bits (LSB first), stop bit."""
    out = bytearray(b"\x01" * (16 * SAMPLES_PER_BIT))
    for byte in data:
        for bit in (0, *((byte >> i) & 1 for i in range(8)), 1):
            out += bytes((bit,)) * SAMPLES_PER_BIT
    out += b"\x01" * (16 * SAMPLES_PER_BIT)
    return bytes(out)


def decode(tmp_path: Path, stream: bytes, lines: str = "rx=0") -> list[str]:
    capture = tmp_path / "uart.bin"
    capture.write_bytes(uart(stream))
    done = subprocess.run(
        [
            sigrok_cli(),
            "-i",
            str(capture),
            "-I",
            f"binary:numchannels=1:samplerate={BAUD * SAMPLES_PER_BIT}",
            "-P",
            f"uart:{lines}:baudrate={BAUD},xfgcu",
            "-A",
            "xfgcu",
        ],
        capture_output=True,
        text=True,
        check=False,
        env={**os.environ, "SIGROKDECODE_DIR": str(DECODERS)},
    )
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr and "rror" not in done.stderr, done.stderr
    lines = []
    for line in done.stdout.splitlines():
        assert line.startswith("xfgcu-1: "), line
        lines.append(line.removeprefix("xfgcu-1: "))
    return lines


def value_of(text: str) -> Any:
    """A shown value in the shape of a vector's `expect`: an int, a dict of bit fields, or lowercase hex."""
    raw = BYTES.fullmatch(text)
    if raw:
        return raw[1].lower()
    bits = BITS.fullmatch(text)
    if bits:
        return {k: int(v) for k, v in (part.split("=") for part in bits[1].split(", "))}
    head = text.split(" (", 1)[0]
    if re.fullmatch(r"-?\d+", head):
        return int(head)
    if re.fullmatch(r"0x[0-9A-F]+", head):
        return int(head, 16)
    return head.lower()


def packets_shown(lines: list[str]) -> tuple[list[dict[str, Any]], list[str]]:
    """The packets the decoder showed, each in the shape of `expect` (plus `version`, `length`), and the error lines."""
    shown: list[dict[str, Any]] = []
    errors: list[str] = []
    for line in lines:
        summary = SUMMARY.fullmatch(line)
        if summary:
            shown.append({"version": summary[2], "command": summary[3], "length": int(summary[4]), "params": {}})
            continue
        name, sep, text = line.partition(" = ")
        if not sep or not shown:
            errors.append(line)
            continue
        packet = shown[-1]
        if name.startswith(("main.", "sub.")):
            role, field = name.split(".", 1)
            packet.setdefault(role, {})[field] = value_of(text)
        elif name == f"{packet['command']}.{name.split('.', 1)[-1]}":
            packet["params"][name.split(".", 1)[1]] = value_of(text)
        elif name in ("order", "state"):
            packet[name] = value_of(text)
    return shown, errors


def test_every_vector_shows_what_the_document_states(tmp_path: Path) -> None:
    rng = random.Random(7)
    stream = bytearray()
    garbage = 0
    for v in VECTORS:
        noise = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 6)))
        stream += noise + bytes.fromhex(v["hex"])
        garbage += len(noise)
    shown, errors = packets_shown(decode(tmp_path, bytes(stream)))
    assert len(shown) == len(VECTORS), errors
    for v, packet in zip(VECTORS, shown, strict=True):
        assert packet["version"] == "V0.2" and packet["length"] == len(bytes.fromhex(v["hex"])), v["id"]
        expect = dict(v["expect"])
        if not expect.get("params"):
            expect.pop("params", None)
        problems = subset_mismatches(expect, packet)
        assert not problems, (v["id"], problems)
    reported = sum(int(e.split(" ", 1)[0]) for e in errors if "outside any packet" in e)
    assert reported == garbage
    assert all("outside any packet" in e for e in errors), errors


def test_a_bad_crc_is_shown_and_the_next_packet_still_decodes(tmp_path: Path) -> None:
    good = bytes.fromhex(VECTORS[0]["hex"])
    bad = bytearray(good)
    bad[20] ^= 0x01
    after = bytes.fromhex(VECTORS[1]["hex"])
    shown, errors = packets_shown(decode(tmp_path, good + bytes(bad) + after + good))
    assert [p["command"] for p in shown] == [
        VECTORS[0]["expect"]["command"],
        VECTORS[1]["expect"]["command"],
        VECTORS[0]["expect"]["command"],
    ]
    want = binascii.crc_hqx(bytes(bad[:-2]), 0)
    assert f"bad CRC 0x{bad[-2]:02X}{bad[-1]:02X}: the bytes give 0x{want:04X}" in errors
    assert f"{len(bad)} byte(s) outside any packet: " + " ".join(f"{b:02X}" for b in bad[:8]) + " ..." in errors


def test_bad_lengths_and_parameters_are_errors(tmp_path: Path) -> None:
    zoom = next(v for v in VECTORS if v["expect"]["command"] == "zoom_to")
    data = bytearray(bytes.fromhex(zoom["hex"])[:-2])
    data[2:4] = (len(data) + 3).to_bytes(2, "little")  # one parameter byte more than zoom_to takes
    data += b"\x00"
    long_zoom = seal(data)
    end = bytes.fromhex(VECTORS[0]["hex"])
    shown, errors = packets_shown(decode(tmp_path, b"\xa8\xe5\x00\x02" + long_zoom + end))
    assert [p["command"] for p in shown] == ["zoom_to", VECTORS[0]["expect"]["command"]]
    assert "bad length 512: not in [72, 257]" in errors
    assert "bad parameters: zoom_to takes 3 byte(s), got 4" in errors


def test_an_undefined_order_keeps_its_bytes(tmp_path: Path) -> None:
    body = bytearray(bytes.fromhex(VECTORS[0]["hex"])[:-2])
    body[2:4] = (len(body) + 4).to_bytes(2, "little")
    body[69] = 0x77  # no command has this order
    body += b"\x01\x02"
    lines = decode(tmp_path, seal(body) + bytes.fromhex(VECTORS[0]["hex"]))
    for line in ("host -> GCU, V0.2: order 0x77 (74 bytes)", "order = 0x77 (undefined)", "parameters = 0102 (undefined order)"):
        assert line in lines, line


def test_rx_and_tx_are_scanned_apart(tmp_path: Path) -> None:
    """The same line decoded as RX and as TX: each packet twice, none lost to the other direction's state."""
    stream = b"".join(bytes.fromhex(v["hex"]) for v in VECTORS[:5])
    shown, errors = packets_shown(decode(tmp_path, b"\xa8" + stream, lines="rx=0:tx=0"))
    assert [p["command"] for p in shown] == [v["expect"]["command"] for v in VECTORS[:5] for _ in (0, 1)]
    assert errors == ["1 byte(s) outside any packet: A8"] * 2


def test_a_long_run_of_garbage_is_shown_in_pieces(tmp_path: Path) -> None:
    noise = bytes(range(0x10, 0x50)) * 10  # 640 bytes, none of them a header byte
    shown, errors = packets_shown(decode(tmp_path, noise + bytes.fromhex(VECTORS[0]["hex"])))
    assert len(shown) == 1
    assert [int(e.split(" ", 1)[0]) for e in errors] == [257, 257, 126]


def test_protocol_v0_1_packets_use_the_v0_1_layout(tmp_path: Path) -> None:
    """The same packets with version byte 1 (V0.1 has no example of its own): the V0.1 tables decode them."""
    stream = bytearray()
    sent = []
    for v in [v for v in VECTORS if "main" in v["expect"]][:4]:
        body = bytearray(bytes.fromhex(v["hex"])[:-2])
        body[4] = 1
        stream += seal(body)
        sent.append(v)
    shown, errors = packets_shown(decode(tmp_path, bytes(stream)))
    assert not errors and len(shown) == len(sent)
    for v, packet in zip(sent, shown, strict=True):
        assert packet["version"] == "V0.1"
        main = {k: x for k, x in v["expect"]["main"].items() if isinstance(x, int)}  # V0.1 names some bitfields otherwise
        assert not subset_mismatches(main, packet["main"]), v["id"]


def test_units_and_names_read_as_the_document_gives_them(tmp_path: Path) -> None:
    """Appendix 1 and 2 state these in units: roll -11.32 deg, head follow mode, 589.4 m to the target, D-90AI."""
    a1 = next(v for v in VECTORS if v["id"] == "a1-host-example")
    a2 = next(v for v in VECTORS if v["id"] == "a2-gcu-example")
    lines = decode(tmp_path, bytes.fromhex(a1["hex"]) + bytes.fromhex(a2["hex"]))
    for line in (
        "host -> GCU, V0.2: null (72 bytes)",
        "main.carrier_roll = -1132 (-11.32 deg)",
        "main.status = 0x05 {ins_valid=1, reserved_b1=0, control_valid=1, reserved_b3_7=0}",
        "GCU -> host, V0.2: shutter (73 bytes)",
        "main.mode = 18 (HEAD_FOLLOW)",
        "sub.target_distance = 5894 (589.4 m)",
        "sub.pod_code = 41 (D-90AI)",
        "order = 0x20 (shutter)",
        "state = 0 (success)",
    ):
        assert line in lines, line


class _FakeSrd:
    """A stand-in for libsigrokdecode's module, to run the decoder class in this interpreter."""

    OUTPUT_ANN = 1
    OUTPUT_PYTHON = 2

    class Decoder:
        def register(self, output_type: int, meta: Any = None) -> int:
            return output_type

        def put(self, startsample: int, endsample: int, output_id: int, data: list[Any]) -> None:
            assert 0 <= startsample <= endsample, (startsample, endsample)
            if output_id == _FakeSrd.OUTPUT_PYTHON:
                kind, rxtx, packet = data
                assert kind == "PACKET" and rxtx in (0, 1) and binascii.crc_hqx(packet, 0) == 0, data
                self.packets.append(packet)  # type: ignore[attr-defined]
                return
            cls, texts = data
            assert isinstance(cls, int) and texts and all(isinstance(t, str) and t for t in texts), data
            self.shown.append((startsample, endsample, cls, texts[0]))  # type: ignore[attr-defined]


def _decoder_class() -> Any:
    import importlib.util
    import sys

    sys.modules.setdefault("sigrokdecode", _FakeSrd)  # type: ignore[arg-type]
    spec = importlib.util.spec_from_file_location("_xfgcu_sigrok_pd", DECODERS / "xfgcu" / "pd.py")
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module.Decoder


def _run(stream: bytes, packets: list[bytes] | None = None) -> list[tuple[int, int, int, str]]:
    decoder = _decoder_class()()
    decoder.shown = []
    decoder.packets = [] if packets is None else packets
    decoder.start()
    for i, byte in enumerate(stream):
        decoder.decode(10 * i, 10 * i + 9, ("DATA", 0, (byte, [])))
    return list(decoder.shown)


@given(st.lists(st.sampled_from(range(len(VECTORS))), max_size=4), st.binary(max_size=40), st.data())
def test_any_bytes_and_any_crc_valid_packet_are_shown_without_a_crash(picks: list[int], noise: bytes, data: st.DataObject) -> None:
    """Random bytes, and golden packets with random bytes changed and the CRC made good again: no exception, and every good packet is shown."""
    stream = bytearray(noise)
    packets = 0
    for i in picks:
        body = bytearray(bytes.fromhex(VECTORS[i]["hex"])[:-2])
        for _ in range(data.draw(st.integers(0, 3))):
            body[data.draw(st.integers(4, len(body) - 1))] = data.draw(st.integers(0, 255))
        stream += seal(body)
        packets += 1
    out: list[bytes] = []
    shown = _run(bytes(stream), out)
    assert sum(1 for *_, cls, _ in shown if cls == 0) >= packets  # Ann.PACKET: a stray header in the noise may add one
    assert len(out) == sum(1 for *_, cls, _ in shown if cls == 0)  # each shown packet is passed on to stacked decoders
