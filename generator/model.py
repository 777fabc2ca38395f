"""The typed intermediate model that templates render.

Nothing here knows about YAML (see loader.py) or about any target language
(see templates/<lang>/language.yaml and generator/render.py).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from decimal import Decimal
from typing import Any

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


@dataclass(frozen=True)
class Field:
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
    def checked_ranges(self) -> tuple[tuple[int, int], ...]:
        """The ranges to enforce; empty when the type's own limits suffice."""
        if len(self.ranges) == 1 and self.ranges[0] == self.limits:
            return ()
        return self.ranges


@dataclass(frozen=True)
class Frame:
    name: str
    direction: str  # host | gcu
    role: str  # main | sub
    offset: int
    size: int
    fields: tuple[Field, ...]
    doc: str = ""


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
    def has_state(self) -> bool:
        return bool(self.states) or self.failed_cameras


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


@dataclass(frozen=True)
class Spec:
    file: str  # path of the spec file, relative to the repository root
    meta: dict[str, Any]
    crc: Crc
    packet: dict[str, Any]
    directions: tuple[Direction, ...]
    transport: dict[str, Any]
    camera_mask: dict[str, Any]
    control_values: dict[str, Any]
    enums: tuple[Enum, ...]
    frames: tuple[Frame, ...]
    commands: tuple[Command, ...]
    gps_time: dict[str, Any]
    support: Support
    errata: tuple[Erratum, ...]
    # the per-item `unknown` notes of a reconstructed revision: (dotted place, note)
    unknowns: tuple[tuple[str, str], ...] = ()
    attitude: Attitude | None = None  # Appendix 4

    @property
    def version(self) -> int:
        return int(self.meta["protocol_version"])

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
