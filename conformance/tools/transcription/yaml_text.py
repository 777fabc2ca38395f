"""YAML emission, hand-rolled to keep hex integers and comments."""

import json
from collections.abc import Mapping, Sequence


def scalar(value: object, key: str | None = None) -> str:
    if value is None:
        return "null"
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        if key in ("order", "crc"):
            return f"0x{value:04X}" if key == "crc" else f"0x{value:02X}"
        return str(value)
    if isinstance(value, list):
        return "[" + ", ".join(scalar(v) for v in value) + "]"
    if isinstance(value, dict):
        return "{" + ", ".join(f"{k}: {scalar(v, k)}" for k, v in value.items()) + "}"
    return json.dumps(value, ensure_ascii=False)


def emit_mapping(d: Mapping[str, object], indent: int, flow_depth: int) -> list[str]:
    """Block mapping.  Down to flow_depth levels, a nested dict that holds
    dicts or more than 6 keys is written in block style; others in flow style."""
    lines: list[str] = []
    pad = " " * indent
    for k, v in d.items():
        if isinstance(v, dict) and flow_depth > 0 and (len(v) > 6 or any(isinstance(x, dict) for x in v.values())):
            lines.append(f"{pad}{k}:")
            lines.extend(emit_mapping(v, indent + 2, flow_depth - 1))
        elif isinstance(v, list) and v and isinstance(v[0], dict):
            lines.append(f"{pad}{k}:")
            for item in v:
                sub = emit_mapping(item, indent + 4, 0)
                sub[0] = pad + "  - " + sub[0].lstrip()
                lines.extend(sub)
        else:
            lines.append(f"{pad}{k}: {scalar(v, k)}")
    return lines


def emit_list_file(header: str, sections: Sequence[tuple[str, Sequence[object]]]) -> str:
    lines = [header.rstrip("\n")]
    for name, items in sections:
        lines.append(f"{name}:")
        for item in items:
            lines.append("  - " + scalar(item))
    return "\n".join(lines) + "\n"
