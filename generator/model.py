"""The typed intermediate model that templates render.

Nothing here knows about YAML (see loader.py) or about any target language
(see templates/<lang>/language.yaml and generator/render.py).
"""

from __future__ import annotations

import calendar
from collections.abc import Iterable, Sequence
from dataclasses import dataclass, field
from decimal import Decimal

INT_TYPES: dict[str, tuple[int, bool]] = {
    # name: (size in bytes, signed)
    "u8": (1, False),
    "s8": (1, True),
    "u16": (2, False),
    "s16": (2, True),
    "u32": (4, False),
    "s32": (4, True),
}


def type_limits(type_name: str) -> tuple[int, int]:
    size, signed = INT_TYPES[type_name]
    bits = size * 8
    return (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)


# The struct format character of each integer type (little-endian packing is the caller's "<");
# a bytes field of size n is "{n}s".
STRUCT_FORMATS: dict[str, str] = {"u8": "B", "s8": "b", "u16": "H", "s16": "h", "u32": "I", "s32": "i"}


def storage_type(width: int) -> str:
    """The smallest unsigned integer type that holds `width` bits (a bitfield member's value)."""
    for name in ("u8", "u16", "u32"):
        if width <= INT_TYPES[name][0] * 8:
            return name
    raise ValueError(f"no integer type holds {width} bits")


def span(offset: int, size: int) -> str:
    """Byte offsets as the document numbers them: '12', or '12-13' for two bytes."""
    return str(offset) if size == 1 else f"{offset}-{offset + size - 1}"


def place(offset: int, size: int) -> str:
    """Where bytes are, as running text: 'byte 5', or 'bytes 12-13' (see span)."""
    return f"byte{'s' if size > 1 else ''} {span(offset, size)}"


def epoch_seconds(date: Sequence[int]) -> int:
    """Seconds since 1970 of [Y, M, D, h, m, s] (UTC, no leap seconds)."""
    y, mo, d, h, mi, s = (int(v) for v in date)
    return calendar.timegm((y, mo, d, h, mi, s, 0, 0, 0))


def scale_decimals(scale: float | None) -> int:
    """The decimals a value in units shows: those of its resolution (0.01 -> 2, 0.1 -> 1, 1e-07 -> 7, none -> 0)."""
    if scale is None:
        return 0
    exponent = Decimal(str(scale)).normalize().as_tuple().exponent
    assert isinstance(exponent, int)
    return max(0, -exponent)


@dataclass(frozen=True)
class EnumValue:
    name: str
    value: int
    doc: str = ""
    model: str = ""  # pod codes only: the model name as the document spells it


@dataclass(frozen=True)
class Enum:
    name: str
    type: str
    values: tuple[EnumValue, ...]
    doc: str = ""

    def by_value(self, value: int) -> EnumValue | None:
        return next((v for v in self.values if v.value == value), None)

    @property
    def layout(self) -> EnumLayout:
        """The enum without its documentation: name, type, and each value with its name."""
        return EnumLayout(self.name, self.type, tuple((v.value, v.name) for v in self.values))

    @property
    def accepted(self) -> tuple[str, tuple[int, ...]]:
        """What a check of this enum accepts: its type and its values (names aside)."""
        return (self.type, tuple(sorted(v.value for v in self.values)))


@dataclass(frozen=True)
class EnumLayout:
    name: str
    type: str
    values: tuple[tuple[int, str], ...]  # (value, name), in spec order


@dataclass(frozen=True)
class Bit:
    name: str
    lsb: int
    width: int
    reserved: bool
    doc: str = ""

    @property
    def mask(self) -> int:
        return (1 << self.width) - 1

    @property
    def storage_type(self) -> str:
        """The smallest unsigned type that holds the member's value (u8, u16 or u32)."""
        return storage_type(self.width)

    @property
    def layout(self) -> tuple[str, int, int, bool]:
        return (self.name, self.lsb, self.width, self.reserved)


class _Bytes:
    """What a field, a parameter and a frame say about the bytes `offset` .. `offset + size - 1` they take."""

    offset: int
    size: int

    @property
    def span(self) -> str:
        """The bytes as the document numbers them: '12', '12-13' (relative for a parameter)."""
        return span(self.offset, self.size)

    @property
    def place(self) -> str:
        """The bytes as running text: 'byte 5', 'bytes 12-13'."""
        return place(self.offset, self.size)


@dataclass(frozen=True)
class Field(_Bytes):
    """A frame field or a command parameter.

    `offset` is absolute for frame fields and relative to the first parameter
    byte for command parameters. A parameter with `const` set is a fixed byte
    that has no name in the typed API.
    """

    name: str
    offset: int
    type: str  # u8 s8 u16 s16 u32 s32 bytes
    size: int
    doc: str = ""
    ranges: tuple[tuple[int, int], ...] = ()
    scale: float | None = None
    unit: str = ""
    enum: Enum | None = None
    bits: tuple[Bit, ...] = ()
    reserved: bool = False
    const: int | None = None
    camera_mask: bool = False
    erratum: str = ""
    # Where `range` comes from when the document does not state it. A frame field keeps it
    # in `ranges` (frame ranges are never enforced on decode); a command parameter keeps it
    # only in `documented_ranges`, so that no codec enforces it.
    range_source: str = ""
    documented_ranges: tuple[tuple[int, int], ...] = ()

    @property
    def is_bytes(self) -> bool:
        return self.type == "bytes"

    @property
    def is_bitfield(self) -> bool:
        return bool(self.bits)

    @property
    def limits(self) -> tuple[int, int]:
        """The values the integer type holds; (0, 255) per byte for a bytes field."""
        return (0, 255) if self.is_bytes else type_limits(self.type)

    @property
    def min(self) -> int:
        """The smallest value of the integer type (0 for a bytes field)."""
        return self.limits[0]

    @property
    def max(self) -> int:
        """The largest value of the integer type (255, per byte, for a bytes field)."""
        return self.limits[1]

    @property
    def type_label(self) -> str:
        """Its wire type as a caption writes it: 's16', or 'bytes[6]' for a byte run."""
        return f"{self.type}[{self.size}]" if self.is_bytes else self.type

    @property
    def resolution_label(self) -> str:
        """'resolution 0.01 deg' (the unit only if it has one); "" without a scale."""
        return f"resolution {self.scale}" + (f" {self.unit}" if self.unit else "") if self.scale else ""

    @property
    def unit_label(self) -> str:
        """'in h' for a unit without a scale (a raw value in that unit); "" otherwise."""
        return f"in {self.unit}" if self.unit and not self.scale else ""

    @property
    def ranges_label(self) -> str:
        """The ranges to enforce as a caption writes them, '[-9000, 9000]' or '[a, b] or [c, d]'; "" when
        the type's own limits suffice (checked_ranges) and for a byte run."""
        if self.is_bytes or not self.checked_ranges:
            return ""
        return " or ".join(str([lo, hi]) for lo, hi in self.checked_ranges)

    def caption_parts(self, *, place: bool = True, unit: bool = False) -> tuple[str, ...]:
        """The pieces of the caption that every target writes, in order, empty ones left out:
        the bytes ('Bytes 12-13'; place=False leaves them out, as for a parameter, whose offset is
        relative), the wire type, the resolution (or, with unit=True, 'in <unit>' for a unit
        without a scale) and the documented range ('range [-18000, 18000]')."""
        parts = [self.place[0].upper() + self.place[1:]] if place else []
        parts.append(self.type_label)
        parts.append(self.resolution_label or (self.unit_label if unit else ""))
        parts.append(f"range {self.ranges_label}" if self.ranges_label else "")
        return tuple(p for p in parts if p)

    @property
    def caption(self) -> str:
        """The head of the one-line description the targets write for a frame field:
        'Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 18000]' (the doc follows it)."""
        return ", ".join(self.caption_parts())

    def describe(self, *extra: str, place: bool = True, unit: bool = False, doc: str | None = None) -> str:
        """The whole one-line description: caption_parts, then a target's own `extra` parts (its
        name of the enum type, a camera-mask note), '. ', the doc (`doc` replaces the field's own,
        e.g. escaped for the target) and the erratum it follows:
        'Bytes 12-13, s16, resolution 0.01 deg. Roll. See erratum E-X.'"""
        text = ", ".join((*self.caption_parts(place=place, unit=unit), *(e for e in extra if e)))
        text += ". " + (self.doc if doc is None else doc)
        return text + (f" See erratum {self.erratum}." if self.erratum else "")

    @property
    def struct_format(self) -> str:
        """Its Python struct format character: 'h' for s16, '6s' for a 6-byte run."""
        return f"{self.size}s" if self.is_bytes else STRUCT_FORMATS[self.type]

    @property
    def checked_ranges(self) -> tuple[tuple[int, int], ...]:
        """The ranges to enforce; empty when the type's own limits suffice."""
        if len(self.ranges) == 1 and self.ranges[0] == self.limits:
            return ()
        return self.ranges

    @property
    def bits_layout(self) -> tuple[str, tuple[tuple[str, int, int, bool], ...]]:
        """A bitfield's type without the field: its integer type and its bits (name, lsb, width, reserved)."""
        return (self.type, tuple(b.layout for b in self.bits))

    @property
    def layout(self) -> FieldLayout:
        """The field without its documentation and its validity (see FieldLayout)."""
        return FieldLayout(
            name=self.name,
            offset=self.offset,
            type=self.type,
            size=self.size,
            const=self.const,
            scale=self.scale,
            unit=self.unit,
            enum=self.enum.name if self.enum else None,
            bits=tuple(b.layout for b in self.bits),
            reserved=self.reserved,
            camera_mask=self.camera_mask,
        )

    @property
    def accepts(self) -> Accepts:
        """What a decoder accepts in the field besides what its type holds (see Accepts)."""
        return Accepts(self.ranges, tuple(v.value for v in self.enum.values) if self.enum else None)


@dataclass(frozen=True)
class FieldLayout:
    """A field or parameter without its documentation: its bytes, its name and what its value
    means (type, scale and unit, the enum it names, its bits). Two frames are the same layout
    (same_layout) when their fields' are equal; two commands when their parameters' layouts and
    what they accept are. The wire fingerprints and the release digest are hashes over these
    (compat.py).
    """

    name: str
    offset: int
    type: str
    size: int
    const: int | None
    scale: float | None
    unit: str
    enum: str | None  # the enum's name: its values are the enum's own (Enum.layout)
    bits: tuple[tuple[str, int, int, bool], ...]  # (name, lsb, width, reserved)
    reserved: bool
    camera_mask: bool

    @property
    def wire(self) -> tuple[int, str, int, int | None]:
        """Only what decides the bytes: offset, type, size and a constant value."""
        return (self.offset, self.type, self.size, self.const)


@dataclass(frozen=True)
class Accepts:
    """The values a field's or parameter's ranges and enum admit.

    Decoders enforce them on command parameters only; a frame field's ranges and enum values are
    documentation and strict encoding (a decoder keeps any value its type holds), so they are not
    part of a frame's layout, and an older frame that names an enum with other values is the same
    frame (the enum itself differs).
    """

    ranges: tuple[tuple[int, int], ...]
    enum_values: tuple[int, ...] | None  # in spec order


@dataclass(frozen=True)
class Frame(_Bytes):
    name: str
    direction: str  # host | gcu
    role: str  # main | sub
    offset: int
    size: int
    fields: tuple[Field, ...]
    doc: str = ""

    @property
    def layout(self) -> tuple[str, str, int, int, tuple[FieldLayout, ...]]:
        """The frame without its documentation: direction, role, place and its fields' layouts (its name aside)."""
        return (self.direction, self.role, self.offset, self.size, tuple(f.layout for f in self.fields))


@dataclass(frozen=True)
class State:
    name: str
    value: int
    doc: str = ""


@dataclass(frozen=True)
class Command:
    name: str
    order: int
    group: str
    title: str
    params: tuple[Field, ...]
    states: tuple[State, ...]
    failed_cameras: bool = False
    doc: str = ""
    enters_mode: str = ""
    control: dict[str, str] = field(default_factory=dict)
    erratum: str = ""

    @property
    def param_size(self) -> int:
        return sum(p.size for p in self.params)

    @property
    def named_params(self) -> tuple[Field, ...]:
        return tuple(p for p in self.params if p.const is None)

    @property
    def const_params(self) -> tuple[Field, ...]:
        """The fixed parameter bytes (const set): written by encode, checked by decode."""
        return tuple(p for p in self.params if p.const is not None)

    @property
    def has_state(self) -> bool:
        return bool(self.states) or self.failed_cameras

    @property
    def params_layout(self) -> tuple[tuple[FieldLayout, Accepts], ...]:
        """The parameters without their documentation, with what decode accepts in each (the command's name and order aside)."""
        return tuple((p.layout, p.accepts) for p in self.params)

    @property
    def states_layout(self) -> tuple[tuple[tuple[int, str], ...], bool]:
        """The execution states (value, name) and whether a failed-camera mask is one."""
        return (tuple((s.value, s.name) for s in self.states), self.failed_cameras)


@dataclass(frozen=True)
class Direction:
    name: str  # host | gcu
    header: tuple[int, int]
    main: Frame
    sub: Frame
    payload: str  # parameters | execution_state
    doc: str = ""


@dataclass(frozen=True)
class Crc:
    name: str
    poly: int
    init: int
    reflect_in: bool
    reflect_out: bool
    xor_out: int
    check: int
    byte_order: str
    nibble_table: tuple[int, ...]
    table: tuple[int, ...]  # the 256-entry byte table, derived from poly
    covers: str  # the bytes the CRC covers (the loader accepts only loader.CRC_COVERS)

    @property
    def is_xmodem(self) -> bool:
        """True when binascii.crc_hqx computes this CRC (poly 0x1021, MSB first, no xor-out)."""
        return self.poly == 0x1021 and not self.reflect_in and not self.reflect_out and self.xor_out == 0

    @property
    def zero_residue(self) -> bool:
        """True when the CRC over a packet's bytes including its CRC field is 0, so a check needs no slice.

        That holds for an unreflected CRC with no xor-out whose value follows the
        bytes it covers, high byte first.
        """
        return not self.reflect_in and not self.reflect_out and self.xor_out == 0 and self.byte_order == "big"


@dataclass(frozen=True)
class SupportRow:
    command: Command
    supported: tuple[bool, ...]  # one per model, in Support.models order
    inferred: dict[str, str]


@dataclass(frozen=True)
class Support:
    rule: str
    reading_rule: str
    models: tuple[EnumValue, ...]  # pod_code values, in matrix column order
    rows: tuple[SupportRow, ...]


@dataclass(frozen=True)
class Erratum:
    id: str
    kind: str
    title: str
    readings: tuple[tuple[str, str], ...]
    evidence: str
    resolution: str
    affects: tuple[str, ...]
    unknown: str = ""  # a reconstructed revision: why the erratum may not apply to it


@dataclass(frozen=True)
class AxisInput:
    axis: str  # x | y | z
    symbol: str  # the document's name: AngleX
    doc: str = ""


@dataclass(frozen=True)
class EulerOutput:
    """One Euler angle of Appendix 4: sign * angle_<axis> (+ offset, reduced into [0, wrap)).

    `offset_raw` and `wrap_raw` are in the raw unit of `field` (0.01 deg); `field` is the
    frame field that carries the angle, `frame.field`.
    """

    name: str  # roll | pitch | yaw
    symbol: str  # CamPhi
    field: str
    axis: str
    sign: int
    offset: float = 0.0  # degrees
    wrap: float | None = None  # degrees
    offset_raw: int = 0
    wrap_raw: int | None = None


@dataclass(frozen=True)
class Attitude:
    doc: str
    mounting: tuple[str, ...]
    rotation_order: tuple[str, ...]
    inputs: tuple[AxisInput, ...]
    outputs: tuple[EulerOutput, ...]
    formulas: tuple[str, ...]
    assumptions: tuple[str, ...]
    scale: float  # degrees per raw unit of the inputs and outputs
    unknown: str = ""


# ---- the spec's plain sections (meta, packet, transport, camera mask, control values, GPS time) ----


@dataclass(frozen=True)
class HistoryEntry:
    """One row of the document's revision history."""

    document_version: str
    protocol_version_name: str
    summary: str
    date: str | None = None


@dataclass(frozen=True)
class Unknown:
    """What a reconstructed revision could not place at all (meta.unknowns)."""

    about: str
    why: str


@dataclass(frozen=True)
class Meta:
    title: str
    vendor: str
    document_version: str
    document_date: str
    protocol_version: int
    protocol_version_name: str
    source: str
    history: tuple[HistoryEntry, ...]
    unknowns: tuple[Unknown, ...] | None = None  # only in a reconstructed revision


@dataclass(frozen=True)
class SubFrame:
    header_offset: int
    header: int
    absent: str


@dataclass(frozen=True)
class Packet:
    """The framing: where the length, version, order and payload are, and the length bounds.

    The spec's packet.directions are Spec.directions (with their frames). The loader checks
    that these offsets tile the packet (header, length, version, main frame, sub frame, order,
    payload, CRC) and that every revision of a spec set shares them (loader.load_revisions).
    """

    byte_order: str
    length_offset: int
    version_offset: int
    order_offset: int
    payload_offset: int
    min_length: int
    max_length: int
    sub_frame: SubFrame

    @property
    def crc_size(self) -> int:
        """The CRC's bytes at the end of every packet (a packet without payload is payload_offset + CRC)."""
        return self.min_length - self.payload_offset

    @property
    def max_payload(self) -> int:
        """The most parameter or execution-state bytes a packet may carry."""
        return self.max_length - self.min_length


@dataclass(frozen=True)
class RateHz:
    min: float
    max: float
    doc: str = ""


@dataclass(frozen=True)
class Uart:
    level: str
    data_bits: int
    stop_bits: int
    parity: str
    duplex: str
    baud_rates: tuple[int, ...]
    doc: str = ""


@dataclass(frozen=True)
class Udp:
    source_port: int
    destination_port: int
    destination: str


@dataclass(frozen=True)
class Tcp:
    role: str
    port: int
    doc: str = ""


@dataclass(frozen=True)
class Transport:
    mode: str
    doc: str
    repeat_rule: str
    rate_hz: RateHz
    uart: Uart
    udp: Udp
    tcp: Tcp


@dataclass(frozen=True)
class Camera:
    bit: int
    name: str
    doc: str = ""


@dataclass(frozen=True)
class CameraMask:
    doc: str
    cameras: tuple[Camera, ...]


@dataclass(frozen=True)
class ControlValue:
    """How a host control value (bytes 5-10) reads under one meaning; `invalid` has no range or scale."""

    doc: str
    range: tuple[int, int] | None = None
    scale: float | None = None
    unit: str = ""


@dataclass(frozen=True)
class GpsTime:
    doc: str
    gps_epoch: tuple[int, int, int, int, int, int]  # [Y, M, D, h, m, s]
    min_year: int
    max_year: int
    max_week: int
    seconds_per_week: int

    @property
    def epoch_seconds(self) -> int:
        """The GPS epoch in seconds since 1970."""
        return epoch_seconds(self.gps_epoch)


@dataclass(frozen=True)
class Spec:
    file: str  # path of the spec file, relative to the repository root
    meta: Meta
    crc: Crc
    packet: Packet
    directions: tuple[Direction, ...]
    transport: Transport
    camera_mask: CameraMask
    control_values: dict[str, ControlValue]  # meaning (angular_velocity, ..., invalid) -> how it reads
    enums: tuple[Enum, ...]
    frames: tuple[Frame, ...]
    commands: tuple[Command, ...]
    gps_time: GpsTime
    support: Support
    errata: tuple[Erratum, ...]
    # the per-item `unknown` notes of a reconstructed revision: (dotted place, note)
    unknowns: tuple[tuple[str, str], ...] = ()
    attitude: Attitude | None = None  # Appendix 4

    @property
    def version(self) -> int:
        return self.meta.protocol_version

    @property
    def max_param_size(self) -> int:
        return max(c.param_size for c in self.commands)

    def enum(self, name: str) -> Enum:
        return next(e for e in self.enums if e.name == name)

    def direction(self, name: str) -> Direction:
        return next(d for d in self.directions if d.name == name)

    def command(self, name: str) -> Command:
        return next(c for c in self.commands if c.name == name)

    @property
    def frame_enums(self) -> tuple[Enum, ...]:
        """The enums that frame fields use, in spec order."""
        used = {f.enum.name for fr in self.frames for f in fr.fields if f.enum}
        return tuple(e for e in self.enums if e.name in used)

    @property
    def command_enums(self) -> tuple[Enum, ...]:
        """The enums that command parameters use, in spec order."""
        used = {p.enum.name for c in self.commands for p in c.params if p.enum}
        return tuple(e for e in self.enums if e.name in used)

    @property
    def commands_by_order(self) -> tuple[Command, ...]:
        return tuple(sorted(self.commands, key=lambda c: c.order))

    # ---- the same layout in another revision (see same_layout) ----------------------------------
    def frame_like(self, fr: Frame) -> Frame | None:
        """This revision's frame with the layout of `fr` (of another revision), or None."""
        return next((n for n in self.frames if same_layout(n, fr)), None)

    def command_like(self, c: Command) -> Command | None:
        """This revision's command whose parameters have the layout of those of `c`, or None.

        A command with the same order comes first, then one with the same name, then any
        (the typed parameter struct is what is shared). None for a command without parameters.
        """
        if not c.params:
            return None
        found = [n for n in self.commands_by_order if same_layout(n, c)]
        found.sort(key=lambda n: (n.order != c.order, n.name != c.name))
        return found[0] if found else None

    def bitfield_like(self, f: Field) -> tuple[Frame, Field] | None:
        """(frame, field) of this revision's bitfield with the bits of `f`, one at the same offset first, or None."""
        found = [(fr, g) for fr in self.frames for g in fr.fields if g.bits and g.bits_layout == f.bits_layout]
        found.sort(key=lambda pair: pair[1].offset != f.offset)
        return found[0] if found else None

    def enum_accepting(self, e: Enum) -> Enum | None:
        """This revision's command enum that accepts the same values as `e` (its check can be shared), or None."""
        return next((n for n in self.command_enums if n.accepted == e.accepted), None)

    # ---- the same type in another revision: what a typed API (Python) can share ----------------
    # Stricter than the same layout: a shared class also carries its names (class, repr, error
    # messages), an enum's member names and a frame's documented ranges (strict encoding), so each
    # of those must be equal too. Documentation is still not compared.
    def enum_like(self, e: Enum) -> Enum | None:
        """This revision's enum with the layout of `e` (name, type, every value and its name), or None."""
        return next((n for n in self.enums if n.layout == e.layout), None)

    def frame_same(self, fr: Frame) -> Frame | None:
        """This revision's frame whose class can stand for `fr` (of another revision), or None.

        The same name and layout, the same documented ranges in every field, and every enum a
        field names the same enum (enum_like): a packet decodes to the same values, members
        and bitfields under either revision.
        """
        n = next((n for n in self.frames if n.name == fr.name and same_layout(n, fr)), None)
        if n is None or any(a.ranges != b.ranges for a, b in zip(fr.fields, n.fields, strict=True)):
            return None
        return n if all(self.enum_like(f.enum) for f in fr.fields if f.enum) else None

    def bitfield_same(self, fr: Frame, f: Field) -> Field | None:
        """This revision's bitfield whose class can stand for field `f` of frame `fr`, or None.

        The field of the same name in the frame of the same name, with the same bits (type, names,
        places, widths); a renamed one (bitfield_like finds it) has another class name.
        """
        n = next((n for n in self.frames if n.name == fr.name), None)
        g = next((g for g in n.fields if g.name == f.name), None) if n else None
        return g if g is not None and f.bits and g.bits_layout == f.bits_layout else None

    def command_same(self, c: Command) -> Command | None:
        """This revision's command whose class can stand for `c` (of another revision), or None.

        The same name, order and parameters (same_layout, with what decode accepts), and every
        enum a parameter names the same enum (enum_like), so that its ORDER, NAME, FINGERPRINT
        and decoded members are the same. A command without parameters qualifies too. Execution
        states are not compared: they are a revision's table, not part of the command's class.
        """
        n = next((n for n in self.commands if n.name == c.name and n.order == c.order), None)
        if n is None or not same_layout(n, c):
            return None
        return n if all(self.enum_like(p.enum) for p in c.params if p.enum) else None

    def sharing(self, older: Spec) -> Sharing:
        """What revision `older` can take from this (the newest) revision unchanged, by the rules above.

        Empty when `older` is of this protocol version: a version shares nothing with itself.
        """
        if older.version == self.version:
            return Sharing((), (), (), (), False)
        frames = tuple(fr for fr in older.frames if self.frame_same(fr))
        pod = older.enum("pod_code")
        new_pod = self.enum_like(pod)
        return Sharing(
            enums=tuple(e for e in older.enums if self.enum_like(e)),
            frames=frames,
            bits=tuple(
                (fr, f) for fr in older.frames if fr not in frames for f in fr.fields if f.is_bitfield and self.bitfield_same(fr, f)
            ),
            commands=tuple(c for c in older.commands if self.command_same(c)),
            models=new_pod is not None and [v.model for v in pod.values] == [v.model for v in new_pod.values],
        )


@dataclass(frozen=True)
class Sharing:
    """What an older protocol version takes from the newest unchanged (Spec.sharing)."""

    enums: tuple[Enum, ...]  # enum_like
    frames: tuple[Frame, ...]  # frame_same
    bits: tuple[tuple[Frame, Field], ...]  # bitfield_same, of the frames not shared whole
    commands: tuple[Command, ...]  # command_same
    models: bool  # the pod codes' model names are the same (MODEL_NAMES can be shared)


def same_layout(a: Field | Frame | Command, b: Field | Frame | Command) -> bool:
    """True when two fields, frames or commands (usually of two revisions) are the same layout.

    The one rule for every target and for compat.py: equal when everything but the documentation
    is equal (Field.layout: name, place, type, constant, scale and unit, the enum's name, bits).
    A frame's name is not compared. A command's parameters are, with what decode accepts in each
    (Field.accepts: ranges, enum values); not its name, order or execution states.
    """
    if isinstance(a, Field) and isinstance(b, Field):
        return a.layout == b.layout
    if isinstance(a, Frame) and isinstance(b, Frame):
        return a.layout == b.layout
    if isinstance(a, Command) and isinstance(b, Command):
        return a.params_layout == b.params_layout
    return False


def protocols(revisions: Iterable[Spec]) -> tuple[Spec, ...]:
    """The newest revision of each protocol version, oldest version first (`revisions` oldest first)."""
    newest = {r.version: r for r in revisions}
    return tuple(newest[v] for v in sorted(newest))
