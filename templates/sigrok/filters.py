"""Jinja filters of the sigrok protocol decoder (generator/render.py loads FILTERS).

The common filters (decimals, hex, ...) come from generator/render.py.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

from generator import model as m


def pylit(value: Any) -> str:
    """A Python literal for a str, int, float or None."""
    return repr(value)


@dataclass
class FrameTables:
    """The distinct field tables of the frames of every protocol version, each written once.

    A frame with the same layout in several versions (generator/model.py same_layout: the host
    frames of V0.1 and V0.2) shares one table; its enum is named, and looked up in the packet's
    own version.
    """

    tables: list[tuple[str, m.Frame]] = field(default_factory=list)  # (constant, a frame with that table)
    by_frame: dict[tuple[int, str], str] = field(default_factory=dict)  # (version, frame name) -> constant

    def const(self, version: int, frame: str) -> str:
        return self.by_frame[(version, frame)]


def frame_tables(protocols: Any) -> FrameTables:
    variants: dict[str, dict[Any, list[tuple[m.Spec, m.Frame]]]] = {}  # frame name -> layout -> (spec, frame)
    for p in protocols:
        for fr in p.frames:
            variants.setdefault(fr.name, {}).setdefault(fr.layout, []).append((p, fr))
    out = FrameTables()
    for name, tables in variants.items():
        for users in tables.values():
            versions = (p.meta.protocol_version_name.replace(".", "_") for p, _ in users)  # V0_1
            const = name.upper() + ("" if len(tables) == 1 else "_" + "_".join(versions))
            out.tables.append((const, users[-1][1]))
            out.by_frame.update({(p.version, name): const for p, _ in users})
    return out


FILTERS = {"pylit": pylit, "frame_tables": frame_tables}
