"""Conformance driver for the generated Python codec (see conformance/README.md)."""

from __future__ import annotations

import json
import sys
from typing import Any

import xfgcu


def answer(req: Any) -> dict[str, Any]:
    if not isinstance(req, dict) or not isinstance(req.get("op"), str):
        return {"ok": False, "error": "bad_request", "message": "a request is an object with an 'op'"}
    op = req["op"]
    try:
        if op == "decode":
            return {"ok": True, "packet": xfgcu.to_dict(xfgcu.decode(_hex(req["data"])))}
        if op == "encode":
            return {"ok": True, "data": xfgcu.encode(xfgcu.from_dict(req["packet"])).hex()}
        if op == "crc16":
            return {"ok": True, "crc": xfgcu.crc16(_hex(req["data"]))}
        if op == "epoch2time":
            return {"ok": True, "time": xfgcu.epoch2time(_list(req["ep"]))}
        if op == "gpst2time":
            return {"ok": True, "time": xfgcu.gpst2time(req["week"], req["sec"])}
        if op == "time2gps":
            week, msec = xfgcu.time2gps(req["time"])
            return {"ok": True, "week": week, "msec": msec}
        if op == "stream":
            return stream(_hex(req["data"]), req.get("chunks"))
        if op == "fingerprint":
            commands = {cls.NAME: cls.FINGERPRINT for cls in xfgcu.COMMANDS.values()}
            return {"ok": True, "revision": xfgcu.FINGERPRINT, "commands": commands}
        if op == "supports":
            pod, order = req["pod"], req["order"]
            if not all(isinstance(v, int) and not isinstance(v, bool) and 0 <= v <= 255 for v in (pod, order)):
                return {"ok": False, "error": "invalid_value", "message": "pod and order are integers 0..255"}
            return {"ok": True, "supported": xfgcu.supports(pod, order)}
    except xfgcu.GcuError as exc:
        return {"ok": False, "error": exc.kind, "message": str(exc)}
    except KeyError as exc:
        return {"ok": False, "error": "bad_request", "message": f"missing {exc.args[0]!r}"}
    return {"ok": False, "error": "bad_request", "message": f"unknown op {op!r}"}


def stream(data: bytes, chunks: Any) -> dict[str, Any]:
    sizes = [] if chunks is None else chunks
    if not isinstance(sizes, list) or not all(isinstance(n, int) and not isinstance(n, bool) and n >= 0 for n in sizes):
        return {"ok": False, "error": "bad_request", "message": "chunks: a list of non-negative integers"}
    parser = xfgcu.StreamParser()
    frames: list[bytes] = []
    pos = 0
    for n in sizes:
        frames += parser.feed(data[pos : pos + n])
        pos += n
    frames += parser.feed(data[pos:])
    frames += parser.finish()
    return {"ok": True, "frames": [f.hex() for f in frames], "skipped_bytes": parser.skipped_bytes, "crc_errors": parser.crc_errors}


def _hex(value: Any) -> bytes:
    if not isinstance(value, str):
        raise xfgcu.InvalidValue("data: expected a hex string")
    try:
        return bytes.fromhex(value)
    except ValueError:
        raise xfgcu.InvalidValue("data: not a hex string") from None


def _list(value: Any) -> list[Any]:
    if not isinstance(value, list):
        raise xfgcu.InvalidValue("ep: expected a list")
    return value


def main() -> int:
    for line in sys.stdin:
        line = line.strip()
        if not line:
            continue
        try:
            req = json.loads(line)
        except json.JSONDecodeError as exc:
            reply: dict[str, Any] = {"ok": False, "error": "bad_request", "message": f"not JSON: {exc.msg}"}
        else:
            reply = answer(req)
        sys.stdout.write(json.dumps(reply, separators=(",", ":")) + "\n")
        sys.stdout.flush()
    return 0


if __name__ == "__main__":
    sys.exit(main())
