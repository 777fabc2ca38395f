"""Jinja filters of the inspector page: the spec as the JSON tables its script reads."""

from __future__ import annotations

import json
from typing import Any


def _field(f: Any) -> dict[str, Any]:
    return {
        "name": f.name,
        "offset": f.offset,
        "type": f.type,
        "size": f.size,
        "scale": f.scale,
        "unit": f.unit,
        "enum": f.enum.name if f.enum else None,
        "bits": [{"name": b.name, "lsb": b.lsb, "width": b.width, "reserved": b.reserved, "doc": b.doc} for b in f.bits],
        "ranges": [list(r) for r in f.checked_ranges],
        "reserved": f.reserved,
        "const": f.const,
        "cameraMask": f.camera_mask,
        "doc": f.doc,
    }


def _protocol(spec: Any) -> dict[str, Any]:
    return {
        "version": spec.version,
        "name": spec.meta.protocol_version_name,
        "document": spec.meta.document_version,
        "frames": {
            fr.name: {"offset": fr.offset, "size": fr.size, "doc": fr.doc, "fields": [_field(f) for f in fr.fields]} for fr in spec.frames
        },
        "directions": {d.name: {"header": list(d.header), "main": d.main.name, "sub": d.sub.name} for d in spec.directions},
        "commands": [
            {
                "order": c.order,
                "name": c.name,
                "title": c.title,
                "params": [_field(p) for p in c.params],
                "states": {str(s.value): s.name for s in c.states},
                "failedCameras": c.failed_cameras,
                "hasState": c.has_state,
            }
            for c in spec.commands_by_order
        ],
        "enums": {e.name: {str(v.value): v.name for v in e.values} for e in spec.enums},
        "models": {str(v.value): v.model for v in spec.enum("pod_code").values},
    }


def inspector_model(protocols: Any, spec: Any) -> str:
    """Everything the page needs, as one JSON object (sorted keys: deterministic)."""
    pk = spec.packet
    model = {
        "packet": {
            k: getattr(pk, k) for k in ("length_offset", "version_offset", "order_offset", "payload_offset", "min_length", "max_length")
        },
        "crc": {"poly": spec.crc.poly, "init": spec.crc.init, "xor_out": spec.crc.xor_out, "name": spec.crc.name},
        "protocols": [_protocol(p) for p in protocols],
    }
    return json.dumps(model, sort_keys=True, separators=(",", ":"), ensure_ascii=True).replace("</", "<\\/")


FILTERS = {"inspector_model": inspector_model}
