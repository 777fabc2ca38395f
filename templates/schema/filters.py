"""Jinja filters of the PACKET JSON Schema (generator/render.py loads FILTERS).

`packet_schema(spec)` is the JSON Schema (draft 2020-12) of one protocol version's
PACKET dictionary, as conformance/README.md describes it: every frame field by name
(integers in their type's range, bitfields as objects of every bit, reserved bytes as
lowercase hex of their exact length), `sub` null when absent, and per order the
command name with its parameters (host: named parameters only, within the ranges and
enum values decode enforces) or its execution state (GCU). An order the spec does not
define has a null command, null params (host) or state (GCU), and `raw`.
"""

from __future__ import annotations

import json
from typing import Any

Schema = dict[str, Any]


def _hex(size_min: int, size_max: int | None = None) -> Schema:
    """Lowercase hex of size_min bytes, or of size_min..size_max bytes."""
    count = f"{{{size_min}}}" if size_max is None else f"{{{size_min},{size_max}}}"
    return {"type": "string", "pattern": f"^([0-9a-f]{{2}}){count}$"}


def _integer(lo: int, hi: int) -> Schema:
    return {"type": "integer", "minimum": lo, "maximum": hi}


def _field(f: Any) -> Schema:
    if f.is_bytes:
        return _hex(f.size)
    if f.bits:
        return _object({b.name: _integer(0, b.mask) for b in f.bits})
    lo, hi = f.limits
    return _integer(lo, hi)


def _object(properties: dict[str, Schema]) -> Schema:
    return {"type": "object", "additionalProperties": False, "required": list(properties), "properties": properties}


def _param(p: Any) -> Schema:
    if p.enum is not None:
        return {"enum": [v.value for v in p.enum.values]}
    if p.checked_ranges:
        spans = [_integer(lo, hi) for lo, hi in p.checked_ranges]
        return spans[0] if len(spans) == 1 else {"anyOf": spans}
    lo, hi = p.limits
    return _integer(lo, hi)


def _payload_key(direction: Any) -> str:
    """The PACKET key of what follows the order: params (host) or state (GCU)."""
    return "params" if direction.payload == "parameters" else "state"


def _orders(spec: Any, direction: Any) -> list[Schema]:
    """One alternative per defined order, then one for the orders the spec does not define."""
    out: list[Schema] = []
    for c in spec.commands_by_order:
        alt: Schema = {"properties": {"order": {"const": c.order}, "command": {"const": c.name}}}
        if direction.payload == "parameters":
            alt["properties"]["params"] = _object({p.name: _param(p) for p in c.named_params})
        else:
            alt["properties"]["state"] = {"anyOf": [{"type": "null"}, _integer(0, 255)]} if c.has_state else {"type": "null"}
        alt["not"] = {"required": ["raw"]}
        out.append(alt)
    payload = _payload_key(direction)
    longest = spec.packet.max_payload
    out.append(
        {
            "properties": {
                "order": {"not": {"enum": [c.order for c in spec.commands_by_order]}},
                "command": {"type": "null"},
                payload: {"type": "null"},
                "raw": _hex(0, longest),
            },
            "required": ["raw"],
        }
    )
    return out


def packet_schema(spec: Any, banner: str) -> Schema:
    defs: Schema = {}
    alternatives = []
    for d in spec.directions:
        for fr in (d.main, d.sub):
            defs[fr.name] = _object({f.name: _field(f) for f in fr.fields})
        payload = _payload_key(d)
        properties: dict[str, Schema] = {
            "direction": {"const": d.name},
            "version": {"const": spec.version},
            "main": {"$ref": f"#/$defs/{d.main.name}"},
            "sub": {"anyOf": [{"type": "null"}, {"$ref": f"#/$defs/{d.sub.name}"}]},
            "order": _integer(0, 255),
            "command": {"type": ["string", "null"]},
            payload: {},
            "raw": {},
        }
        defs[f"{d.name}_packet"] = {
            "type": "object",
            "additionalProperties": False,
            "required": [k for k in properties if k != "raw"],
            "properties": properties,
            "oneOf": _orders(spec, d),
        }
        alternatives.append({"$ref": f"#/$defs/{d.name}_packet"})
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "$comment": banner,
        "title": f"PACKET of protocol {spec.meta.protocol_version_name} (document V{spec.meta.document_version})",
        "description": "A decoded packet as to_dict gives it and from_dict takes it, the same in every language (conformance/README.md).",
        "oneOf": alternatives,
        "$defs": defs,
    }


def pretty(obj: Any) -> str:
    return json.dumps(obj, indent=2, ensure_ascii=False)


FILTERS = {"packet_schema": packet_schema, "pretty": pretty}
