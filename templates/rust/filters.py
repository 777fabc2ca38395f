"""Jinja filters of the Rust target (loaded by generator/render.py as FILTERS)."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

from generator import model as m
from generator.render import Language, camel, protocol_name, scale_expr, version_view

_LANG = yaml.safe_load((Path(__file__).parent / "language.yaml").read_text(encoding="utf-8"))
_TYPES: dict[str, dict[str, str]] = _LANG["types"]
_LANGUAGE = Language("rust")


def rs_type(f: Any) -> str:
    """The Rust type of a field's raw value (spec type name or Field)."""
    name = f if isinstance(f, str) else f.type
    size = 0 if isinstance(f, str) else f.size
    return _TYPES[name]["rust"].format(size=size)


def rs_float(f: Any) -> str:
    """The float type of a field's engineering-unit accessor."""
    return _TYPES[f.type]["float"]


def bits_type(width: int) -> str:
    """The smallest unsigned Rust type that holds a bitfield member of `width` bits."""
    return "bool" if width == 1 else rs_type(m.storage_type(width))


def lit(value: int) -> str:
    """An integer literal; hex for unsigned values, with `_` separators rustc and clippy like."""
    if value < 0:
        return str(value)
    digits = f"{value:X}"
    if len(digits) % 2:
        digits = "0" + digits
    if len(digits) > 4:
        groups = [digits[max(0, i - 4) : i] for i in range(len(digits), 0, -4)][::-1]
        digits = "_".join(groups)
    return "0x" + digits


def dec(value: int) -> str:
    """A decimal literal with `_` separators every three digits (clippy::unreadable_literal)."""
    sign = "-" if value < 0 else ""
    digits = str(abs(value))
    if len(digits) > 4:
        groups = [digits[max(0, i - 3) : i] for i in range(len(digits), 0, -3)][::-1]
        digits = "_".join(groups)
    return sign + digits


def rs_str(text: str) -> str:
    """A Rust string literal."""
    return json.dumps(text, ensure_ascii=False)


def rdoc(text: str) -> str:
    """Text made safe for a rustdoc comment: no HTML tags, links or code blocks by accident."""
    out = " ".join(str(text).split())
    for ch in ("\\", "[", "]", "<", ">", "*", "_", "`"):
        out = out.replace(ch, "\\" + ch)
    return out


def shifted(mask: int, lsb: int) -> int:
    return mask << lsb


def epoch_seconds(ep: list[int]) -> int:
    """Seconds since 1970 of [Y, M, D, h, m, s] (the spec's GPS epoch), computed here once."""
    return m.epoch_seconds(ep)


def float_lit(value: float) -> str:
    """A float literal of an exact scale factor, e.g. 100.0 or 1e7."""
    text = repr(float(value))
    return text if ("." in text or "e" in text) else text + ".0"


def unit_example(f: Any) -> dict[str, str]:
    """A raw value of the field's type and its exact engineering value, for a doctest."""
    from decimal import Decimal

    size = m.INT_TYPES[f.type][0]
    raw = {1: 123, 2: 1234, 4: 123456789}[size]
    value = Decimal(raw) * Decimal(repr(f.scale))
    text = format(value.normalize(), "f")
    return {"raw": str(raw), "value": text if "." in text else text + ".0"}


def caption(f: m.Field) -> str:
    """The doc line of a frame field: the model's (generator/model.py Field.describe), caption, doc, erratum."""
    return f.describe()


def param_caption(p: m.Field) -> str:
    """The doc line of a command parameter: the model's without the bytes (a parameter's offset is
    relative to the first parameter byte), with Rust's note of a camera mask."""
    return p.describe("camera mask" if p.camera_mask else "", place=False)


def checks_params(c: m.Command) -> bool:
    """True when a command's parameter check tests anything: an enum or a range narrower than the type."""
    return any(p.enum or p.checked_ranges for p in c.named_params)


def bits_name(fr: m.Frame, f: m.Field) -> str:
    """The newtype of bitfield `f` of frame `fr`: HostMainStatus."""
    return camel(fr.name) + camel(f.name)


@dataclass(frozen=True)
class Member:
    """How one member of a bitfield is read and written in Rust."""

    name: str  # the member's spec name (the setter is set_<name>)
    ident: str  # the getter's name
    type: str  # bool, or the smallest unsigned type that holds it
    mask: str  # its bits in place in the raw value, as a literal
    width_mask: str  # its value's mask before the shift, as a literal
    get: str  # the getter's body
    set: str  # for a multi-bit member: the new raw value from `value` (checked before)
    doc: str  # "B1~B6 (reserved): ..."
    path: str  # frame.field.member, for errors


def member(b: m.Bit, fr: m.Frame, f: m.Field) -> Member:
    """The Rust view of member `b` of bitfield `f` of frame `fr`."""
    raw, kind = rs_type(f), bits_type(b.width)
    mask, width_mask = lit(shifted(b.mask, b.lsb)), lit(b.mask)
    value = f"(self.0 >> {b.lsb})" if b.lsb else "self.0"
    if kind == "bool":
        get = f"self.0 & {mask} != 0"
    elif kind == raw:
        get = f"{value} & {width_mask}"
    else:
        get = f"({value} & {width_mask}) as {kind}"
    widened = "value" if kind == raw else f"{raw}::from(value)"
    place = f"B{b.lsb}" + (f"~B{b.lsb + b.width - 1}" if b.width > 1 else "") + (" (reserved)" if b.reserved else "")
    return Member(
        name=b.name,
        ident=_LANGUAGE.ident(b.name),
        type=kind,
        mask=mask,
        width_mask=width_mask,
        get=get,
        set=f"(self.0 & !{mask}) | {widened}.wrapping_shl({b.lsb})",
        doc=f"{place}: {rdoc(b.doc)}",
        path=f"{fr.name}.{f.name}.{b.name}",
    )


@dataclass(frozen=True)
class Unit:
    """The engineering-unit getter and setter of a scaled field or parameter."""

    name: str  # <field>_<suffix>: the getter; the setter is set_<name>
    float: str  # f32 or f64
    op: str  # / or *: raw -> units
    k: str  # the operand
    get: str  # the getter's body
    scaled: str  # the setter's raw value (before rounding) from `value`
    example_raw: str
    example_value: str


def unit(f: m.Field) -> Unit:
    """The Rust view of the unit accessors of scaled field `f`."""
    op, k = scale_expr(float(f.scale or 1))
    ft = rs_float(f)
    value = "value" if ft == "f64" else "f64::from(value)"
    raw = f"{ft}::from(self.{_LANGUAGE.ident(f.name)})"
    example = unit_example(f)
    return Unit(
        name=f"{f.name}_{_LANGUAGE.unit_suffix(f.unit)}",
        float=ft,
        op=op,
        k=k,
        get=f"{raw} / {k}.0" if op == "/" else f"{raw} * {k}",
        scaled=f"{value} * {k}.0" if op == "/" else f"{value} / {k}",
        example_raw=example["raw"],
        example_value=example["value"],
    )


def endian(byte_order: str) -> str:
    """`le` or `be`: the suffix of Rust's to_/from_<..>_bytes for a byte order of the spec."""
    return "le" if byte_order == "little" else "be"


@dataclass(frozen=True)
class Version:
    """What the templates of one protocol version print: its names and which of its types it shares.

    An older version uses (`pub use`) the newest version's type wherever the typed model says the
    two are the same (generator/model.py Spec.enum_like, frame_same, bitfield_same, command_same),
    and defines only the types that differ.
    """

    spec: m.Spec
    module: str  # v0_1
    path: str  # xfgcu::v0_1, for doctests
    newest_module: str  # v0_2 (the module itself for the newest version)
    older: bool
    endian: str  # le | be: the packet's integers
    crc_endian: str  # le | be: the CRC field
    enums: tuple[m.Enum, ...]  # defined here
    shared_enums: tuple[m.Enum, ...]  # the newest version's
    camera_mask_shared: bool
    frames: tuple[m.Frame, ...]  # defined here
    shared_frames: tuple[m.Frame, ...]
    bits: tuple[tuple[m.Frame, m.Field], ...]  # bitfields defined here
    shared_bits: tuple[tuple[m.Frame, m.Field], ...]  # bitfields of the frames defined here that are the newest's
    structs: tuple[m.Command, ...]  # parameter structs defined here
    shared_structs: tuple[m.Command, ...]
    states: tuple[str, ...]  # the execution states of every order, in first-seen order
    failed_cameras: bool  # an order's failure names cameras
    uncovered: tuple[str, ...]  # commands whose parameters leave bytes undescribed

    @property
    def variant(self) -> str:
        """The variant of `AnyPacket` that holds a packet of this version: V0_1."""
        return self.module.upper()

    @property
    def shares(self) -> bool:
        return bool(self.shared_enums or self.camera_mask_shared or self.shared_frames or self.shared_bits or self.shared_structs)

    def uses(self, names: list[str] | tuple[str, ...]) -> str:
        """`pub use crate::v0_2::{A, B};` for names of the newest version, "" for none."""
        if not names:
            return ""
        inner = names[0] if len(names) == 1 else "{" + ", ".join(sorted(names)) + "}"
        return f"pub use crate::{self.newest_module}::{inner};"

    @property
    def checks_bit_widths(self) -> bool:
        """True when a bitfield defined here has a member wider than one bit (its setter checks the value)."""
        return any(b.width > 1 for _, f in self.bits for b in f.bits)

    @property
    def reflects_bits(self) -> bool:
        """True when a frame defined here has a bitfield (its reflection lists the members)."""
        return any(f.is_bitfield for fr in self.frames for f in fr.fields)

    @property
    def reads_params(self) -> bool:
        """True when this version's code reads parameter bytes: a struct defined here, or a constant byte."""
        return bool(self.structs) or any(c.const_params for c in self.spec.commands)

    @property
    def shared_enum_names(self) -> list[str]:
        names = [camel(e.name) for e in self.shared_enums]
        if self.camera_mask_shared:
            names.append("CameraMask")
        if any(e.name == "pod_code" for e in self.shared_enums):
            names.append("model_name")
        return names

    @property
    def shared_frame_names(self) -> list[str]:
        names = [camel(fr.name) for fr in self.shared_frames]
        names += [bits_name(fr, f) for fr in self.shared_frames for f in fr.fields if f.is_bitfield]
        return names + [bits_name(fr, f) for fr, f in self.shared_bits]

    @property
    def shared_struct_names(self) -> list[str]:
        return [camel(c.name) for c in self.shared_structs]


def versions(protocols: Any) -> tuple[Version, ...]:
    """The view of every protocol version, oldest first."""
    return tuple(version(p, protocols) for p in protocols)


def _version(spec: m.Spec, newest: m.Spec) -> Version:
    older = spec.version != newest.version
    cameras = tuple((c.bit, c.name) for c in spec.camera_mask.cameras)
    mask_shared = older and cameras == tuple((c.bit, c.name) for c in newest.camera_mask.cameras)
    share = newest.sharing(spec)
    shared_enums, shared_frames, shared_bits = share.enums, share.frames, share.bits
    own_frames = tuple(fr for fr in spec.frames if fr not in shared_frames)
    bits = tuple((fr, f) for fr in own_frames for f in fr.fields if f.is_bitfield and (fr, f) not in shared_bits)

    def struct_shared(c: m.Command) -> bool:
        # the struct's fields are the newest's types: its enums (command_same) and its camera mask
        return older and newest.command_same(c) is not None and (mask_shared or not any(p.camera_mask for p in c.params))

    with_params = tuple(c for c in spec.commands if c.named_params)
    states: list[str] = []
    for c in spec.commands:
        states += [s.name for s in c.states if s.name not in states]
    return Version(
        spec=spec,
        module=protocol_name(spec),
        path=f"xfgcu::{protocol_name(spec)}",
        newest_module=protocol_name(newest),
        older=older,
        endian=endian(spec.packet.byte_order),
        crc_endian=endian(spec.crc.byte_order),
        enums=tuple(e for e in spec.enums if e not in shared_enums),
        shared_enums=shared_enums,
        camera_mask_shared=mask_shared,
        frames=own_frames,
        shared_frames=shared_frames,
        bits=bits,
        shared_bits=shared_bits,
        structs=tuple(c for c in with_params if not struct_shared(c)),
        shared_structs=tuple(c for c in with_params if struct_shared(c)),
        states=tuple(states),
        failed_cameras=any(c.failed_cameras for c in spec.commands),
        uncovered=tuple(c.name for c in spec.commands if _leaves_gaps(c)),
    )


version = version_view(_version)
"""The view of protocol version `spec` among `protocols` (oldest first): `spec | version(protocols)`."""


def _leaves_gaps(c: m.Command) -> bool:
    """True when some parameter byte of `c` belongs to no parameter (encode writes in place)."""
    at = 0
    for p in sorted(c.params, key=lambda p: p.offset):
        if p.offset != at:
            return True
        at = p.offset + p.size
    return False


def most_params(protocols: Any) -> int:
    """The most named parameters of any command of any protocol version (reflect::MAX_PARAMS)."""
    return max((len(c.named_params) for p in protocols for c in p.commands), default=0)


@dataclass(frozen=True)
class SupportExample:
    """What the doctest of `supports` asserts: the table's first command, a model that supports it
    and one that does not (None where there is none), and a command the table does not list."""

    order: str  # the Order variant of the table's first row, "" for an empty table
    supported: int | None
    unsupported: int | None
    unlisted: str  # the Order variant of the first command (by order) the table does not list, ""


def support_example(spec: m.Spec) -> SupportExample:
    sup = spec.support
    listed = {row.command.name for row in sup.rows}
    unlisted = next((camel(c.name) for c in spec.commands_by_order if c.name not in listed), "")
    if not sup.rows:
        return SupportExample("", None, None, unlisted)
    row = sup.rows[0]
    yes = [v.value for v, ok in zip(sup.models, row.supported, strict=True) if ok]
    no = [v.value for v, ok in zip(sup.models, row.supported, strict=True) if not ok and v.value not in yes]
    return SupportExample(camel(row.command.name), yes[0] if yes else None, no[0] if no else None, unlisted)


FILTERS = {
    "most_params": most_params,
    "support_example": support_example,
    "version": version,
    "versions": versions,
    "caption": caption,
    "param_caption": param_caption,
    "bits_name": bits_name,
    "member": member,
    "unit": unit,
    "checks_params": checks_params,
    "endian": endian,
    "unit_example": unit_example,
    "rs_type": rs_type,
    "rs_float": rs_float,
    "bits_type": bits_type,
    "lit": lit,
    "dec": dec,
    "rs_str": rs_str,
    "rdoc": rdoc,
    "shifted": shifted,
    "epoch_seconds": epoch_seconds,
    "float_lit": float_lit,
}
