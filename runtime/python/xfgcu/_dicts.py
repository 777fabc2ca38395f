# SPDX-License-Identifier: MIT OR Apache-2.0
"""Packets as plain dictionaries (the conformance PACKET shape, JSON-ready), for any protocol version.

Hand-written runtime (runtime/python/xfgcu/_dicts.py, copied into the package with a banner).
The conversion is the same in every protocol version; what differs is the version's tables,
which each version's `dicts` module passes in (its frame, command and packet classes and the
integer limits of the spec's wire types). Nothing of the spec is typed here.

The shape follows the spec mechanically, the same in every language:
  {"direction": "host"|"gcu", "version": INT,
   "main": {FIELD: INT | {BIT: INT} | HEX, ...}, "sub": {...} | null,
   "order": INT, "command": NAME | null,
   host: "params": {PARAM: INT, ...} | null      (null for an undefined order)
   gcu:  "state": INT | null
   "raw": HEX}                                    (only for an undefined order)
Enum values are raw integers, bits are integers, reserved bytes are hex strings.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

from . import _check
from .errors import InvalidValue, MissingField, UnknownField


class Dicts:
    """to_dict and from_dict over one protocol version's classes.

    `frames` maps a direction name to its (main, sub) frame classes; `limits` maps a wire type
    name (u8, s16, ...) to its (lo, hi). The byte fields of a packet (version, order, state) are
    u8; a parameter is checked against the widest limits here and then by its command class.
    """

    def __init__(
        self,
        *,
        frames: Mapping[str, tuple[Any, Any]],
        commands: Mapping[int, Any],
        unknown_command: Any,
        feedback: Any,
        host_packet: Any,
        gcu_packet: Any,
        limits: Mapping[str, tuple[int, int]],
    ) -> None:
        self._frames = dict(frames)
        self._commands = commands
        self._unknown = unknown_command
        self._feedback = feedback
        self._host = host_packet
        self._gcu = gcu_packet
        self._limits = dict(limits)
        self._byte = self._limits["u8"]
        self._widest = (
            min(lo for lo, _ in self._limits.values()),
            max(hi for _, hi in self._limits.values()),
        )

    def to_dict(self, packet: Any) -> dict[str, Any]:
        """The PACKET dictionary of `packet`."""
        out: dict[str, Any] = {
            "direction": packet.DIRECTION,
            "version": packet.version,
            "main": _frame_to_dict(packet.main),
            "sub": None if packet.sub is None else _frame_to_dict(packet.sub),
        }
        if isinstance(packet, self._host):
            cmd: Any = packet.command
            out["order"] = cmd.order
            out["command"] = cmd.NAME
            if isinstance(cmd, self._unknown):
                out["params"] = None
                out["raw"] = cmd.payload.hex()
            else:
                out["params"] = {name: int(getattr(cmd, name)) for name, _ in cmd.PARAMS}
        else:
            fb = packet.feedback
            out["order"] = fb.order
            out["command"] = fb.command
            out["state"] = fb.state
            if fb.raw is not None:
                out["raw"] = fb.raw.hex()
        return out

    def from_dict(self, obj: Any) -> Any:
        """The packet a PACKET dictionary describes; raises an EncodeError naming the field."""
        d = _mapping(obj, "packet")
        direction = _take(d, "direction", "packet")
        if not isinstance(direction, str) or direction not in self._frames:
            raise InvalidValue(f"direction: {direction!r} is not 'host' or 'gcu'")
        common = {"direction", "version", "main", "sub", "order", "command", "raw"}
        extra = "params" if direction == "host" else "state"
        _no_unknown(d, common | {extra}, "packet")
        main_cls, sub_cls = self._frames[direction]
        main = self._frame_from_dict(main_cls, _take(d, "main", "packet"), "main")
        sub_obj = d.get("sub")
        sub = None if sub_obj is None else self._frame_from_dict(sub_cls, sub_obj, "sub")
        version = _int(_take(d, "version", "packet"), "version", *self._byte)
        order = _int(_take(d, "order", "packet"), "order", *self._byte)
        name = _take(d, "command", "packet")
        cls = self._commands.get(order)
        if name != (cls.NAME if cls else None):
            raise InvalidValue(
                f"command: {name!r} does not match order 0x{order:02X} ({cls.NAME if cls else 'undefined'})"
            )
        raw = d.get("raw")
        if cls is not None and raw is not None:
            raise UnknownField(
                f"raw: only an undefined order carries raw bytes (order 0x{order:02X} is {cls.NAME})"
            )
        if cls is None and raw is None:
            raise MissingField(
                f"raw: order 0x{order:02X} is undefined, its bytes must be given as raw"
            )
        payload = None if raw is None else _hex(raw, "raw")
        if direction == "host":
            params = _take(d, "params", "packet")
            if cls is None:
                if params is not None:
                    raise InvalidValue("params: must be null for an undefined order")
                assert payload is not None
                command: Any = self._unknown(order, payload)
            else:
                p = _mapping(params, "params")
                _no_unknown(p, {n for n, _ in cls.PARAMS}, "params")
                values: dict[str, Any] = {}
                for pname, enum_cls in cls.PARAMS:
                    v = _int(_take(p, pname, "params"), f"params.{pname}", *self._widest)
                    if enum_cls is not None:
                        v = _enum(enum_cls, v, f"params.{pname}")
                    values[pname] = v
                command = cls(**values)
                command.validate(InvalidValue)
            return self._host(main, sub, command, version)
        state = _take(d, "state", "packet")
        if state is not None:
            state = _int(state, "state", *self._byte)
        feedback = self._feedback(order, state, payload)
        feedback.validate(InvalidValue)
        return self._gcu(main, sub, feedback, version)

    def _frame_from_dict(self, cls: Any, obj: Any, where: str) -> Any:
        d = _mapping(obj, where)
        _no_unknown(d, {f[0] for f in cls.FIELDS}, where)
        values: dict[str, Any] = {}
        for name, kind, arg, _scale, _unit, _ranges in cls.FIELDS:
            path = f"{where}.{name}"
            v = _take(d, name, where)
            if kind == "bytes":
                values[name] = _hex(v, path, arg)
            elif kind == "bits":
                bits = _mapping(v, path)
                names = [b for b, _, _ in arg.BITS]
                _no_unknown(bits, set(names), path)
                for b in names:
                    _int(_take(bits, b, path), f"{path}.{b}", 0, self._widest[1])
                values[name] = arg(**bits)  # the setters raise InvalidValue naming the bit
            elif kind == "enum":
                values[name] = _enum(arg, _int(v, path, *arg._bounds()), path)
            else:
                values[name] = _int(v, path, *self._limits[arg])
        return cls(**values)


def _frame_to_dict(frame: Any) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for name, kind, _arg, _scale, _unit, _ranges in frame.FIELDS:
        value = getattr(frame, name)
        if kind == "bytes":
            out[name] = value.hex()
        elif kind == "bits":
            out[name] = {b: int(getattr(value, b)) for b, _, _ in value.BITS}
        else:
            out[name] = int(value)
    return out


def _mapping(obj: Any, where: str) -> dict[str, Any]:
    if not isinstance(obj, dict):
        raise InvalidValue(f"{where}: expected an object, got {type(obj).__name__}")
    return obj


def _take(d: dict[str, Any], key: str, where: str) -> Any:
    if key not in d:
        raise MissingField(f"{where}.{key}: missing")
    return d[key]


def _no_unknown(d: dict[str, Any], known: set[str], where: str) -> None:
    for key in d:
        if key not in known:
            raise UnknownField(f"{where}.{key}: no such field")


def _int(v: Any, path: str, lo: int, hi: int) -> int:
    return _check.integer(InvalidValue, path, v, lo, hi)


def _enum(cls: Any, v: int, path: str) -> Any:
    try:
        return cls(v)
    except ValueError:
        raise InvalidValue(f"{path}: {v} does not fit {cls.__name__}") from None


def _hex(v: Any, path: str, size: int | None = None) -> bytes:
    if not isinstance(v, str):
        raise InvalidValue(f"{path}: expected a hex string, got {type(v).__name__}")
    try:
        data = bytes.fromhex(v)
    except ValueError:
        raise InvalidValue(f"{path}: not a hex string") from None
    if size is not None and len(data) != size:
        raise InvalidValue(f"{path}: expected {size} bytes, got {len(data)}")
    return data
