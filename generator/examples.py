"""The document's example packets (conformance/vectors/packets.yaml), for templates that show them.

Only what a reader needs: caption, direction, order and hex of each
CRC-verified vector. The codecs never see these.

The order is the vector's `expect.order`, the value its bytes give (the
conformance tests decode every vector and compare), so nothing here knows
where a packet keeps its order byte: the templates read the bytes with the
revision's packet layout (templates/docs/filters.py checks that the two agree).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from pathlib import Path

import yaml

VECTORS = Path(__file__).resolve().parent.parent / "conformance" / "vectors" / "packets.yaml"


@dataclass(frozen=True)
class Example:
    id: str
    source: str
    caption: str
    direction: str
    order: int
    hex: str


@cache
def examples() -> tuple[Example, ...]:
    if not VECTORS.exists():
        return ()
    data = yaml.load(VECTORS.read_text(encoding="utf-8"), Loader=getattr(yaml, "CSafeLoader", yaml.SafeLoader))
    out = []
    for v in data["vectors"]:
        if v.get("hex"):
            out.append(Example(v["id"], v["source"], v["caption"], v["direction"], int(v["expect"]["order"]), v["hex"]))
    return tuple(out)


def by_order(direction: str) -> dict[int, list[Example]]:
    """direction -> {order: [examples]} in document order."""
    out: dict[int, list[Example]] = {}
    for e in examples():
        if e.direction == direction:
            out.setdefault(e.order, []).append(e)
    return out
