"""Jinja filters of the Python target (generator/render.py loads FILTERS): the view model.

The templates print the Python names and spellings computed here instead of
building them with macros: the class and the value table of a bitfield, the
kind a frame's FIELDS table records for a field and the type hint of a field.
"""

from __future__ import annotations

from typing import Any

from generator.render import camel


def bits_class(f: Any, fr: Any) -> str:
    """The class of bitfield `f` of frame `fr`: HostMainStatus."""
    return f"{camel(fr.name)}{camel(f.name)}"


def bits_table(f: Any, fr: Any) -> str:
    """The tuple of every value of a byte-wide bitfield, which decode indexes: _HOST_MAIN_STATUS_VALUES."""
    return f"_{fr.name.upper()}_{f.name.upper()}_VALUES"


def field_kind(f: Any) -> str:
    """What a frame's FIELDS table says a field holds: bytes, bits, enum or int."""
    return "bytes" if f.is_bytes else "bits" if f.is_bitfield else "enum" if f.enum else "int"


def field_hint(f: Any, fr: Any) -> str:
    """The type hint of field `f` of frame `fr`: bytes, its bitfield class, its enum class, or int."""
    if f.is_bytes:
        return "bytes"
    if f.is_bitfield:
        return bits_class(f, fr)
    return camel(f.enum.name) if f.enum else "int"


FILTERS = {
    "bits_class": bits_class,
    "bits_table": bits_table,
    "field_kind": field_kind,
    "field_hint": field_hint,
}
