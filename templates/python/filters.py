"""Jinja filters of the Python target (generator/render.py loads FILTERS): the view model.

The templates print the Python names and spellings computed here instead of
building them with macros: the class and the value table of a bitfield, the
kind a frame's FIELDS table records for a field and the type hint of a field;
and `version`, what one protocol version's modules print: their names, what
they import, and which classes an older version takes from the newest.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from generator import model as m
from generator.render import Language, camel, protocol_name, scale_expr, version_view

_LANGUAGE = Language("python")


def bits_class(f: Any, fr: Any) -> str:
    """The class of bitfield `f` of frame `fr`: HostMainStatus."""
    return f"{camel(fr.name)}{camel(f.name)}"


def bits_table(f: Any, fr: Any) -> str:
    """The tuple of every value of a byte-wide bitfield, which decode indexes: _HOST_MAIN_STATUS_VALUES."""
    return f"_{fr.name.upper()}_{f.name.upper()}_VALUES"


def converter(f: Any, fr: Any) -> str:
    """What decode turns field `f`'s raw integer into its typed value with ('' for a raw field): the value
    table of a byte-wide bitfield (indexed), the class of a wider one (int.__new__), or the enum's lookup."""
    if f.is_bitfield:
        return bits_table(f, fr) if f.size == 1 else bits_class(f, fr)
    return f"_{f.enum.name.upper()}" if f.enum else ""


def bit_place(b: m.Bit) -> str:
    """The bits of bitfield member `b`, as the document writes them: B3, or B1~B6."""
    return f"B{b.lsb}" + (f"~B{b.lsb + b.width - 1}" if b.width > 1 else "")


@dataclass(frozen=True)
class Unit:
    """The engineering-unit property of a scaled field or parameter: <name>_<suffix>."""

    name: str  # the property: zoom_x, lat_deg
    op: str  # / or *: raw -> units
    k: str  # the operand
    inverse: str  # * or /: units -> raw (then rounded)


def unit(f: Any) -> Unit:
    """The Python view of the unit property of scaled field or parameter `f`."""
    op, k = scale_expr(f.scale)
    return Unit(name=f"{f.name}_{_LANGUAGE.unit_suffix(f.unit)}", op=op, k=k, inverse="*" if op == "/" else "/")


def euler_expr(o: Any, raw: bool) -> str:
    """The expression of attitude output `o` from angle_x/y/z: in raw units (integers, the
    generated <NAME>_OFFSET_RAW and <NAME>_WRAP_RAW constants) or in degrees (the spec's figures)."""
    term = ("-" if o.sign < 0 else "") + "angle_" + o.axis
    if raw:
        offset, wrap = f"{o.name.upper()}_OFFSET_RAW", f"{o.name.upper()}_WRAP_RAW"
    else:
        offset = f"{o.offset:g}"
        wrap = f"{o.wrap:g}" if o.wrap is not None else ""
    if o.wrap is not None:
        return f"({term} + {offset}) % {wrap}" if raw else f"_reduce({term} + {offset}, {wrap})"
    return f"{term} + {offset}" if o.offset else term


def enum_default(e: m.Enum) -> str:
    """The default of a field or parameter of enum `e`: its member of value 0, else `E(0)`."""
    zero = e.by_value(0)
    return f"{camel(e.name)}.{zero.name.upper()}" if zero else f"{camel(e.name)}(0)"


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


def bits_classes(spec: m.Spec) -> list[str]:
    """The class of every bitfield of the spec's frames, frame by frame: HostMainStatus, ..."""
    return [bits_class(f, fr) for fr in spec.frames for f in fr.fields if f.is_bitfield]


@dataclass(frozen=True)
class Version:
    """What the modules of one protocol version print (v0_1/enums.py, frames.py, commands.py, packet.py).

    An older version takes the newest version's class wherever the typed model says the two are the
    same (generator/model.py Spec.enum_like, frame_same, bitfield_same, command_same), and defines only
    the ones that differ; the newest version shares nothing.
    """

    spec: m.Spec
    newest: m.Spec
    older: bool
    newest_module: str  # v0_2
    alias: str  # _v0_2: the name an older version imports the newest's module as
    enums: tuple[m.Enum, ...]  # defined here
    shared_enums: tuple[m.Enum, ...]  # the newest version's
    models_shared: bool  # MODEL_NAMES and model_name are the newest version's
    frames: tuple[m.Frame, ...]  # defined here
    shared_frames: tuple[m.Frame, ...]
    shared_bits: tuple[tuple[m.Frame, m.Field], ...]  # bitfields of the frames defined here that are the newest's
    commands: tuple[m.Command, ...]  # parameter classes defined here
    shared_commands: tuple[m.Command, ...]
    command_enums: tuple[m.Enum, ...]  # the enums a command class defined here checks its parameters against

    @property
    def enum_bases(self) -> list[str]:
        """The OpenEnum classes of the enums defined here: OpenU8Enum, ..."""
        return [f"Open{t.upper()}Enum" for t in sorted({e.type for e in self.enums})]

    @property
    def shares_frames(self) -> bool:
        """True when a frame or a bitfield class here is the newest version's."""
        return bool(self.shared_frames or self.shared_bits)

    def own_bits(self, fr: m.Frame) -> list[m.Field]:
        """The bitfields of frame `fr` (one defined here) whose class is defined here too."""
        return [f for f in fr.fields if f.is_bitfield and (fr, f) not in self.shared_bits]

    @property
    def wide_bits(self) -> bool:
        """True when a frame has a bitfield wider than a byte (decode builds it with _int_new, not a table)."""
        return any(f.is_bitfield and f.size > 1 for fr in self.spec.frames for f in fr.fields)

    @property
    def has_params(self) -> bool:
        """True when a command class defined here has parameters."""
        return any(c.params for c in self.commands)


def _version(spec: m.Spec, newest: m.Spec) -> Version:
    older = spec.version != newest.version
    share = newest.sharing(spec)
    shared_enums, models_shared, shared_frames, shared_bits, shared_commands = (
        share.enums,
        share.models,
        share.frames,
        share.bits,
        share.commands,
    )
    frames = tuple(fr for fr in spec.frames if fr not in shared_frames)
    commands = tuple(c for c in spec.commands if c not in shared_commands)
    checked = {p.enum.name for c in commands for p in c.params if p.enum}
    return Version(
        spec=spec,
        newest=newest,
        older=older,
        newest_module=protocol_name(newest),
        alias="_" + protocol_name(newest),
        enums=tuple(e for e in spec.enums if e not in shared_enums),
        shared_enums=shared_enums,
        models_shared=models_shared,
        frames=frames,
        shared_frames=shared_frames,
        shared_bits=shared_bits,
        commands=commands,
        shared_commands=shared_commands,
        command_enums=tuple(e for e in spec.command_enums if e.name in checked),
    )


version = version_view(_version)
"""The view of protocol version `spec` among `protocols` (oldest first): `spec | version(protocols)`."""


# The names xfgcu/__init__.py exports that do not come from the spec's tables
# (CONTROL, ENTERS_MODE: the newest version's control-value table and mode transitions, for xfgcu.pod).
_RUNTIME_EXPORTS = [
    "BY_VERSION",
    "COMMANDS",
    "CONTROL",
    "ENTERS_MODE",
    "DOCUMENT_REVISION",
    "FINGERPRINT",
    "PROTOCOL_VERSION",
    "STATES",
    "MODEL_NAMES",
    "VERSION",
    "VERSIONS",
    "CameraMask",
    "Command",
    "Feedback",
    "Order",
    "UnknownCommand",
    "OpenEnum",
    "BadCrc",
    "BadHeader",
    "BadLength",
    "BadParams",
    "DecodeError",
    "EncodeError",
    "GcuError",
    "InvalidValue",
    "MissingField",
    "Truncated",
    "UnknownField",
    "UnsupportedVersion",
    "GcuPacket",
    "HostPacket",
    "Packet",
    "StreamParser",
    "crc16",
    "crc16_table",
    "decode",
    "decode_gcu",
    "decode_host",
    "encode",
    "epoch2time",
    "from_dict",
    "gpst2time",
    "model_name",
    "supports",
    "time2gps",
    "to_dict",
]


def exports(spec: m.Spec, protocols: Any) -> list[str]:
    """xfgcu.__all__, sorted: the runtime names, every version's module, and the newest version's
    commands, enums, frames and bitfields."""
    names = list(_RUNTIME_EXPORTS)
    names += [protocol_name(p) for p in protocols]
    names += [camel(c.name) for c in spec.commands]
    names += [camel(e.name) for e in spec.enums]
    names += [camel(fr.name) for fr in spec.frames]
    return sorted(names + bits_classes(spec))


FILTERS = {
    "enum_default": enum_default,
    "unit": unit,
    "euler_expr": euler_expr,
    "bit_place": bit_place,
    "exports": exports,
    "bits_classes": bits_classes,
    "version": version,
    "bits_class": bits_class,
    "bits_table": bits_table,
    "converter": converter,
    "field_kind": field_kind,
    "field_hint": field_hint,
}
