"""Command line: `python -m xfgcu decode HEX...` prints packets in readable form, one per argument;
`python -m xfgcu dump FILE` does so for every packet in a raw byte stream (a UART log);
`python -m xfgcu monitor --udp/--tcp/--serial ...` shows a GCU's live state
(the monitor is hand-written: xfgcu/monitor.py).

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from collections.abc import Iterator
from typing import Any, BinaryIO

from . import BY_VERSION
from ._enum import OpenEnum
from .codec import HostPackets, Packet, decode, to_dict
from .errors import DecodeError
from .stream import StreamParser


def describe(packet: Packet) -> str:
    """A multi-line, human-readable rendering: raw values, units and enum names."""
    lines = [f"{packet.DIRECTION} packet, protocol version {packet.version}"]
    version = packet.version
    for title, frame in (("main", packet.main), ("sub", packet.sub)):
        if frame is None:
            lines.append(f"{title}: (none: all zero)")
            continue
        lines.append(f"{title}:")
        for name, kind, _arg, scale, unit, _ranges in frame.FIELDS:
            lines.append(f"  {name:<24} {_value(frame, name, kind, scale, unit, version)}")
    if isinstance(packet, HostPackets):
        cmd = packet.command
        if cmd.NAME is None:
            lines.append(
                f"order 0x{cmd.order:02X} (undefined), parameters {cmd.payload.hex(' ') or '-'}"
            )
        else:
            params = ", ".join(f"{n}={_param(getattr(cmd, n))}" for n, _ in cmd.PARAMS)
            lines.append(f"order 0x{cmd.order:02X} {cmd.NAME}({params})")
    else:
        fb = packet.feedback
        if fb.raw is not None:
            lines.append(
                f"order 0x{fb.order:02X} (undefined), execution state bytes {fb.raw.hex(' ') or '-'}"
            )
        elif fb.state is None:
            lines.append(f"order 0x{fb.order:02X} {fb.command}, no execution state")
        else:
            extra = f", failed cameras 0x{fb.failed_cameras:02X}" if fb.failed_cameras else ""
            lines.append(
                f"order 0x{fb.order:02X} {fb.command}, execution state 0x{fb.state:02X} {fb.state_name or '(unnamed)'}{extra}"
            )
    return "\n".join(lines)


def _param(value: Any) -> str:
    return f"{int(value)} ({value.name.lower()})" if isinstance(value, OpenEnum) else str(value)


def _value(frame: Any, name: str, kind: str, scale: float | None, unit: str, version: int) -> str:
    value = getattr(frame, name)
    if kind == "bytes":
        return str(value.hex(" "))
    if kind == "bits":
        raw = value.to_int()
        names = [b for b, _, _ in value.BITS]
        on = [b for b in names if getattr(value, b) and not b.startswith("reserved")]
        reserved = [
            f"{b}={int(getattr(value, b))}"
            for b in names
            if b.startswith("reserved") and getattr(value, b)
        ]
        return f"0x{raw:0{2 * value.BYTES}X} [{', '.join(on + reserved) or 'all clear'}]"
    if kind == "enum":
        label = BY_VERSION[version].model_name(value) if name == "pod_code" else value.name.lower()
        return f"{int(value)} (0x{int(value):02X} {label or 'unknown'})"
    if scale is not None:
        return f"{value} ({value * scale:.{_digits(scale)}f}{' ' + unit if unit else ''})"
    return str(value)


def _digits(scale: float) -> int:
    digits = 0
    while scale < 1 and digits < 9:
        scale *= 10
        digits += 1
    return digits


_SEPARATORS = frozenset(" \t\r\n:-,")
_HEX_DIGITS = frozenset("0123456789abcdefABCDEF")


def parse_hex(text: str) -> bytes:
    """The bytes of a hex string: `a8e548...`, `A8 E5 48`, `a8:e5:48`, `a8-e5`, `0xa8e548`, `0xA8, 0xE5`.

    Spaces, colons, dashes and commas separate digits; a group of digits may start with 0x.
    Raises ValueError saying which character, at which position (1-based), is not a hex
    digit, or that the number of digits is odd.
    """
    digits: list[str] = []
    group_start = True
    i = 0
    while i < len(text):
        c = text[i]
        if c in _SEPARATORS:
            group_start = True
        elif group_start and c == "0" and text[i + 1 : i + 2] in ("x", "X"):
            group_start = False
            i += 1
        elif c in _HEX_DIGITS:
            group_start = False
            digits.append(c)
        else:
            raise ValueError(f"character {i + 1} is {c!r}, not a hex digit")
        i += 1
    if not digits:
        raise ValueError("no hex digits")
    if len(digits) % 2:
        raise ValueError(f"{len(digits)} hex digits, an odd number: a byte is two digits")
    return bytes.fromhex("".join(digits))


def _decode(texts: list[str], as_json: bool) -> int:
    """Decode each argument as one packet; 2 if one is not hex, else 1 if one does not decode."""
    status = 0
    for k, text in enumerate(texts, 1):
        where = f"argument {k}: " if len(texts) > 1 else ""
        try:
            data = parse_hex(text)
        except ValueError as exc:
            print(f"error: {where}not a hex string: {exc}", file=sys.stderr)
            status = 2
            continue
        try:
            packet = decode(data)
        except DecodeError as exc:
            print(f"error: {where}{exc.kind}: {exc}", file=sys.stderr)
            status = max(status, 1)
            continue
        if as_json:
            print(json.dumps(to_dict(packet), indent=2))
        else:
            print(
                f"{'packet ' + str(k) + ': ' if len(texts) > 1 else ''}{describe(packet)}"
                + ("\n" if k < len(texts) else "")
            )
    return status


def _packets(source: BinaryIO, parser: StreamParser) -> Iterator[bytes]:
    """The packets of `source`, read in chunks, then those finish() gives at its end."""
    for chunk in iter(lambda: source.read(65536), b""):
        yield from parser.feed(chunk)
    yield from parser.finish()


def _dump(path: str, as_json: bool) -> int:
    """Print every packet of a raw byte stream; 1 if there is none or one of them does not decode."""
    parser = StreamParser()
    failed = 0
    try:
        source = sys.stdin.buffer if path == "-" else open(path, "rb")  # noqa: SIM115 - closed below
    except OSError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    with source:
        for count, data in enumerate(_packets(source, parser), 1):
            try:
                packet = decode(data)
            except DecodeError as exc:
                failed += 1
                print(f"error: packet {count}: {exc.kind}: {exc} ({data.hex()})", file=sys.stderr)
                continue
            if as_json:
                print(json.dumps(to_dict(packet)))
            else:
                print(f"packet {count}: {describe(packet)}\n")
    counters = (
        "packets",
        "skipped_bytes",
        "garbage_runs",
        "crc_errors",
        "bad_lengths",
        "incomplete",
    )
    summary = ", ".join(f"{name} {getattr(parser, name)}" for name in counters)
    print(f"{summary}; {failed} of the packets did not decode", file=sys.stderr)
    if parser.packets == 0:
        print(
            f"error: no packet found in {'standard input' if path == '-' else path}",
            file=sys.stderr,
        )
        return 1
    return 1 if failed else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(
        prog="python -m xfgcu", description="GCU Private Protocol tools"
    )
    sub = parser.add_subparsers(dest="cmd", required=True)
    dec = sub.add_parser(
        "decode",
        help="decode packets given in hex, one per argument",
        description="Decode each argument as one packet. Spaces, colons, dashes and commas may separate "
        "the digits, and a group of digits may start with 0x: quote a packet that holds spaces.",
    )
    dec.add_argument(
        "hex", nargs="+", help="one packet's bytes in hex, e.g. a8e54800... or 'A8 E5 48 00 ...'"
    )
    dec.add_argument(
        "--json", action="store_true", help="print the PACKET dictionary as JSON instead"
    )
    dump = sub.add_parser(
        "dump",
        help="decode every packet in a raw byte stream (a UART log), with the stream parser",
        description="Read the bytes of FILE (- for standard input) as one stream, find every packet "
        "as StreamParser does (one byte dropped on a bad header, length or CRC), print each, then the "
        "parser's counters. Exits 1 when no packet is found or one does not decode.",
    )
    dump.add_argument("file", help="the raw bytes; - reads standard input")
    dump.add_argument(
        "--json", action="store_true", help="print one PACKET dictionary per line, as JSON"
    )
    from . import monitor

    mon = sub.add_parser(
        "monitor",
        help="show the live state of a GCU (or python -m xfgcu.sim), updating in place",
        description="Act as a host (null commands at --rate, control values invalid) and show the "
        "GCU's answers: mode, angles, zoom, status bits.",
    )
    monitor.add_arguments(mon)
    args = parser.parse_args(argv)
    try:
        if args.cmd == "monitor":
            return monitor.run(args)
        if args.cmd == "dump":
            return _dump(args.file, args.json)
        return _decode(args.hex, args.json)
    except BrokenPipeError:
        # The reader went away (`... | head -1`): stop quietly. Point stdout at /dev/null so that
        # the interpreter's final flush does not raise again.
        os.dup2(os.open(os.devnull, os.O_WRONLY), sys.stdout.fileno())
        return 128 + 13  # as a program killed by SIGPIPE


def run() -> None:
    """The `xfgcu` console script."""
    sys.exit(main())


if __name__ == "__main__":
    run()
