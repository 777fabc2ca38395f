"""Talk to conformance drivers, and load the vectors.

A Driver runs `conformance/driver LANG` once and sends it batches of
requests; answers come back in order, one JSON line each. `seal` and
`as_version` make CRC-valid variants of packets for the tests.
"""

from __future__ import annotations

import binascii
import json
import subprocess
import threading
from functools import cache
from pathlib import Path
from typing import Any

import yaml

ROOT = Path(__file__).resolve().parent.parent
DRIVER = ROOT / "conformance" / "driver"
VECTORS = ROOT / "conformance" / "vectors"


def languages() -> list[str]:
    out = subprocess.run([str(DRIVER), "--list"], capture_output=True, text=True, check=True).stdout
    return out.split()


class Driver:
    def __init__(self, lang: str) -> None:
        self.lang = lang
        self.proc = subprocess.Popen([str(DRIVER), lang], stdin=subprocess.PIPE, stdout=subprocess.PIPE, text=True, bufsize=1)

    def ask(self, requests: list[dict[str, Any]]) -> list[dict[str, Any]]:
        """Send `requests` and return one answer for each, in order.

        A writer thread feeds stdin while this thread reads stdout, so neither pipe can fill up
        and block the other, whatever the size of the requests.
        """
        assert self.proc.stdin is not None and self.proc.stdout is not None
        stdin = self.proc.stdin
        failure: list[BaseException] = []

        def write() -> None:
            try:
                for r in requests:
                    stdin.write(json.dumps(r) + "\n")
                stdin.flush()
            except BaseException as exc:  # reported by the reader below
                failure.append(exc)

        writer = threading.Thread(target=write, daemon=True)
        writer.start()
        answers = []
        for _ in requests:
            line = self.proc.stdout.readline()
            if not line:
                raise RuntimeError(f"driver {self.lang} exited (code {self.proc.poll()}) {failure}")
            answers.append(json.loads(line))
        writer.join()
        return answers

    def one(self, request: dict[str, Any]) -> dict[str, Any]:
        return self.ask([request])[0]

    def close(self) -> None:
        if self.proc.stdin:
            self.proc.stdin.close()
        self.proc.wait(timeout=30)


@cache
def vectors(name: str) -> Any:
    return yaml.safe_load((VECTORS / f"{name}.yaml").read_text(encoding="utf-8"))


def packets() -> list[dict[str, Any]]:
    return list(vectors("packets")["vectors"])


def seal(body: bytes | bytearray) -> bytes:
    """`body` (a packet without its CRC field) followed by its CRC-16/XMODEM, high byte first."""
    return bytes(body) + binascii.crc_hqx(bytes(body), 0).to_bytes(2, "big")


def crc_ok(packet: bytes | bytearray) -> bool:
    """True when the packet's last two bytes are the CRC-16/XMODEM of the rest, high byte first (as `seal` writes)."""
    return len(packet) >= 2 and binascii.crc_hqx(bytes(packet[:-2]), 0) == int.from_bytes(packet[-2:], "big")


@cache
def newest_spec() -> Any:
    """The newest spec revision as the generator's model (loaded once per process)."""
    from generator.__main__ import spec_files
    from generator.loader import load_spec

    return load_spec(spec_files()[-1])


def version_offset() -> int:
    """Where the version byte sits, from the newest spec's packet layout (the model)."""
    offset: int = newest_spec().packet.version_offset
    return offset


def framing() -> tuple[tuple[bytes, ...], int, int, int]:
    """The newest spec's framing: the two header bytes of each direction, where the length sits,
    and the shortest and longest packet."""
    spec = newest_spec()
    headers = tuple(bytes(d.header) for d in spec.directions)
    return headers, spec.packet.length_offset, spec.packet.min_length, spec.packet.max_length


def as_version(packet: bytes | bytearray, version: int) -> bytes:
    """`packet` with version byte `version` and its CRC made right again."""
    body = bytearray(packet[:-2])
    body[version_offset()] = version
    return seal(body)


def subset_mismatches(expected: Any, actual: Any, path: str = "") -> list[str]:
    """Where `actual` differs from `expected`, reading `expected` as a subset."""
    if isinstance(expected, dict):
        if not isinstance(actual, dict):
            return [f"{path or '.'}: expected an object, got {actual!r}"]
        out = []
        for key, value in expected.items():
            if key not in actual:
                out.append(f"{path}.{key}: missing")
            else:
                out.extend(subset_mismatches(value, actual[key], f"{path}.{key}"))
        return out
    return [] if expected == actual else [f"{path}: expected {expected!r}, got {actual!r}"]


def decode_mismatches(vec: dict[str, Any], answer: dict[str, Any]) -> list[str]:
    """What a driver's decode `answer` gets wrong against a vector's `direction` and `expect`."""
    if not answer["ok"]:
        return [f"{vec['id']}: {answer['error']}: {answer['message']}"]
    packet = answer["packet"]
    out = [f"{vec['id']}: direction {packet['direction']}"] if packet["direction"] != vec["direction"] else []
    return out + [f"{vec['id']}: {m}" for m in subset_mismatches(vec["expect"], packet)]
