"""Jinja filters of the TypeScript templates (see generator/render.py): literals, checks and the view model.

`protocol(spec, protocols)` is the view model of one protocol version: the names its modules
define, import and export, which of its frames, bitfields, enums and commands are the newest
version's own (re-exported from its module: generator/model.py Spec.frame_same, bitfield_same,
command_same, enum_like), and the checks the encoder relies on. The templates print what it
computed; they build no names and decide no sharing themselves.
"""

from __future__ import annotations

import json
from collections.abc import Iterable
from dataclasses import dataclass
from typing import Any

from generator import model as m
from generator.render import camel, hex_literal, protocol_name


def ts_str(value: object) -> str:
    """A TypeScript string literal (JSON's escapes are valid TypeScript)."""
    return json.dumps(str(value), ensure_ascii=False)


def tsdoc(text: object) -> str:
    """Text for a /** */ comment: never closes it early."""
    return " ".join(str(text or "").split()).replace("*/", "*\\/")


def ts_num(value: object) -> str:
    """A number literal: integers as written, floats by repr (1e-07, 0.01)."""
    if isinstance(value, bool) or value is None:
        return "null"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return repr(value)
    raise TypeError(f"not a number: {value!r}")


def ts_ranges(ranges: Any) -> str:
    """[[lo, hi], ...] as a TypeScript array literal."""
    return "[" + ", ".join(f"[{lo}, {hi}]" for lo, hi in ranges) + "]"


def ts_misfit(expr: str, lo: int, hi: int) -> str:
    """A test that `expr` is NOT an integer in [lo, hi], in the bit operations V8 runs fastest.

    Each form is exactly `!(typeof v === "number" && Number.isInteger(v) && lo <= v <= hi)`: a
    string, a boolean, NaN or a fraction never equals its own masked or shifted value.
    """
    for bits in range(1, 33):
        if lo == 0 and hi == 2**bits - 1:
            return f"{expr} >>> 0 !== {expr}" if bits == 32 else f"({expr} & {hex(hi)}) !== {expr}"
        if lo == -(2 ** (bits - 1)) and hi == 2 ** (bits - 1) - 1 and bits in (8, 16, 32):
            return f"({expr} | 0) !== {expr}" if bits == 32 else f"({expr} << {32 - bits}) >> {32 - bits} !== {expr}"
    return f'!(typeof {expr} === "number" && Number.isInteger({expr}) && {expr} >= {lo} && {expr} <= {hi})'


def ts_in(expr: str, ranges: Any) -> str:
    """A test that the integer `expr` lies in one of `ranges` ([[lo, hi], ...])."""
    spans = [f"{expr} >= {lo} && {expr} <= {hi}" for lo, hi in ranges]
    return spans[0] if len(spans) == 1 else " || ".join(f"({s})" for s in spans)


def lower_camel(name: str) -> str:
    parts = [p for p in name.split("_") if p]
    return parts[0] + "".join(p[:1].upper() + p[1:] for p in parts[1:]) if parts else name


# ---- captions: the model's (generator/model.py Field.describe), with TypeScript's parts ---------


def caption(f: m.Field) -> str:
    """The one-line description of a frame field: the model's, with the name of its enum type
    ('Bytes 12-13, s16, resolution 0.01 deg, range [-9000, 9000]. Pitch ... See erratum E-X.')."""
    return f.describe(f"enum {camel(f.enum.name)}" if f.enum else "")


def param_caption(p: m.Field) -> str:
    """The one-line description of a command parameter, from the model's labels: type, ranges (before
    the resolution, unlike a frame field's), resolution, enum type, camera mask, doc."""
    parts = (p.type, p.ranges_label, p.resolution_label, f"enum {camel(p.enum.name)}" if p.enum else "")
    text = ", ".join(x for x in parts if x) + (", camera mask (bit n = camera n+1)" if p.camera_mask else "")
    return f"{text}. {p.doc}"


def bit_caption(b: m.Bit) -> str:
    """'Bits 1-6 (reserved). Reserved': the bits of a bitfield member and its doc."""
    bits = f"Bits {b.lsb}-{b.lsb + b.width - 1}" if b.width > 1 else f"Bit {b.lsb}"
    return f"{bits}{' (reserved)' if b.reserved else ''}. {b.doc}"


# ---- the view model -----------------------------------------------------------------------------


def require(ok: object, message: str) -> str:
    """Stop rendering when the spec leaves what the TypeScript templates assume ("" otherwise, for `{{ ... }}`)."""
    if not ok:
        raise ValueError(f"templates/typescript: {message}")
    return ""


@dataclass(frozen=True)
class Bitfield:
    """A bitfield of a frame: an interface of its bits with a pack and an unpack function."""

    field: m.Field
    path: str  # "gcu_main.pod_status", as error messages name it
    type: str  # GcuMainPodStatus
    pack: str  # packGcuMainPodStatus
    unpack: str  # unpackGcuMainPodStatus
    shared: bool  # the newest version's (bitfield_same): imported from its module and re-exported


@dataclass(frozen=True)
class FrameView:
    """A frame of one protocol version and the names of frames.ts that stand for it."""

    frame: m.Frame
    type: str  # HostMain
    fields: str  # HOST_MAIN_FIELDS
    make: str  # hostMain (every field 0, then an init)
    read: str  # readHostMain
    check: str  # checkHostMain
    write: str  # writeHostMain
    span: str  # "5-36": its bytes in the packet
    end: int  # the first byte after it
    bitfields: tuple[Bitfield, ...]
    ranged: tuple[m.Field, ...]  # the integer fields `strict` checks against their documented ranges
    shared: bool  # the newest version's (frame_same): everything above is re-exported from its module

    def ts_type(self, f: m.Field) -> str:
        """The TypeScript type of field `f` of this frame."""
        if f.is_bytes:
            return "Uint8Array"
        return next(b.type for b in self.bitfields if b.field is f) if f.is_bitfield else "number"

    def bitfield(self, f: m.Field) -> Bitfield:
        return next(b for b in self.bitfields if b.field is f)

    @property
    def names(self) -> tuple[str, ...]:
        """What frames.ts exports for it: values and functions (types apart, see type_names)."""
        bits = [n for b in self.bitfields for n in (b.pack, b.unpack)]
        return (*bits, self.fields, self.make, self.read, self.check, self.write)

    @property
    def type_names(self) -> tuple[str, ...]:
        return (*(b.type for b in self.bitfields), self.type)


@dataclass(frozen=True)
class CommandView:
    """A command of one protocol version and the names of commands.ts that stand for it."""

    command: m.Command
    type: str  # ZoomTo: its interface
    key: str  # ZOOM_TO: its key in Order
    check: str  # checkZoomTo, or "" for a command without named parameters
    shared: bool  # the newest version's (command_same): its interface and check are re-exported
    checked_on_decode: bool  # decode checks ranges or enums after reading the parameters
    doc: tuple[str, ...]  # the paragraphs of its TSDoc comment

    @property
    def constants(self) -> tuple[m.Field, ...]:
        return tuple(p for p in self.command.params if p.const is not None)


@dataclass(frozen=True)
class ProtocolView:
    """One protocol version as its TypeScript modules (src/<module>/) spell it."""

    spec: m.Spec
    module: str  # v0_1: the folder and the namespace of the package
    title: str  # V0.1
    newest: str  # the newest version's module (v0_2); itself for the newest
    newest_title: str  # V0.2
    older: bool  # not the newest version: what the newest has the same is re-exported from it
    frames: tuple[FrameView, ...]  # spec order
    host_main: FrameView
    host_sub: FrameView
    gcu_main: FrameView
    gcu_sub: FrameView
    enums: tuple[m.Enum, ...]  # defined in this version's enums.ts
    shared_enums: tuple[m.Enum, ...]  # the newest version's (enum_like), re-exported
    share_models: bool  # MODEL_NAMES and modelName are the newest version's (the same pod codes and names)
    share_camera_mask: bool  # CameraMask is the newest version's
    commands: tuple[CommandView, ...]  # spec order
    by_order: tuple[CommandView, ...]
    value_sets: tuple[m.Enum, ...]  # the enums whose VALUES_<ENUM> sets this version's own checks use
    same_commands: bool  # older, and its commands are exactly the newest version's: Command is the same type

    @property
    def own_frames(self) -> tuple[FrameView, ...]:
        return tuple(f for f in self.frames if not f.shared)

    @property
    def shared_frames(self) -> tuple[FrameView, ...]:
        return tuple(f for f in self.frames if f.shared)

    @property
    def shared_bitfields(self) -> tuple[Bitfield, ...]:
        """The newest version's bitfields that this version's own frames use."""
        return tuple(b for f in self.own_frames for b in f.bitfields if b.shared)

    @property
    def own_commands(self) -> tuple[CommandView, ...]:
        return tuple(c for c in self.by_order if not c.shared)

    @property
    def shared_commands(self) -> tuple[CommandView, ...]:
        return tuple(c for c in self.by_order if c.shared)

    @property
    def shared_checks(self) -> tuple[str, ...]:
        """The check functions of the newest version's commands that this version imports and re-exports."""
        return tuple(c.check for c in self.shared_commands if c.check)

    @property
    def max_payload(self) -> int:
        """The most bytes a packet carries after its order byte."""
        return self.spec.packet.max_length - self.spec.packet.min_length

    @property
    def frame_imports(self) -> tuple[str, ...]:
        """What frames.ts needs from fields.ts for its own frames and bitfields (sorted)."""
        own = self.own_frames
        fields = [f for fr in own for f in fr.frame.fields]
        used = {
            "badInteger": any(not f.is_bytes for f in fields) or any(not b.shared for fr in own for b in fr.bitfields),
            "checkBytes": any(f.is_bytes for f in fields),
            "outOfRanges": any(fr.ranged for fr in own),
        }
        return tuple(sorted(n for n, ok in used.items() if ok))

    @property
    def command_imports(self) -> tuple[str, ...]:
        """What commands.ts needs from fields.ts (sorted; `type FieldInfo` apart)."""
        params = [p for c in self.own_commands for p in c.command.named_params]
        used = {
            "badInteger": bool(params),
            "checkBytes": True,
            "checkInteger": True,
            "hexByte": True,
            "notMember": any(p.enum for p in params),
            "outOfRanges": any(p.checked_ranges and not p.enum for p in params),
        }
        return tuple(sorted(n for n, ok in used.items() if ok))


def _bitfield(fr: m.Frame, f: m.Field, shared: bool) -> Bitfield:
    name = camel(fr.name) + camel(f.name)
    return Bitfield(f, f"{fr.name}.{f.name}", name, f"pack{name}", f"unpack{name}", shared)


def _frame(fr: m.Frame, newest: m.Spec, older: bool) -> FrameView:
    covered = sum(f.size for f in fr.fields) == fr.size
    require(covered, f"the encoder writes every byte of a frame, but the fields of {fr.name} do not cover it")
    shared = older and newest.frame_same(fr) is not None
    bits = tuple(_bitfield(fr, f, shared or (older and newest.bitfield_same(fr, f) is not None)) for f in fr.fields if f.is_bitfield)
    ranged = tuple(f for f in fr.fields if not f.is_bytes and not f.is_bitfield and f.checked_ranges)
    name = camel(fr.name)
    return FrameView(
        fr,
        type=name,
        fields=f"{fr.name.upper()}_FIELDS",
        make=lower_camel(fr.name),
        read=f"read{name}",
        check=f"check{name}",
        write=f"write{name}",
        span=fr.span,
        end=fr.offset + fr.size,
        bitfields=bits,
        ranged=ranged,
        shared=shared,
    )


def _command_doc(c: m.Command) -> tuple[str, ...]:
    head = f"{c.title} (order {hex_literal(c.order)})." + (f" {c.doc}" if c.doc else "")
    out = [tsdoc(head)]
    if c.erratum:
        out.append(f"See erratum {c.erratum}.")
    consts = [p for p in c.params if p.const is not None]
    if consts:
        listed = ", ".join(f"{p.offset} = {hex_literal(p.const or 0)}" for p in consts)
        out.append(f"Constant parameter byte{'s' if len(consts) > 1 else ''}: {listed}.")
    return tuple(out)


def _command(c: m.Command, newest: m.Spec, older: bool) -> CommandView:
    require(sum(p.size for p in c.params) == c.param_size, f"the encoder writes every parameter byte, but those of {c.name} do not add up")
    named = c.named_params
    return CommandView(
        c,
        type=camel(c.name),
        key=c.name.upper(),
        check=f"check{camel(c.name)}" if named else "",
        shared=older and newest.command_same(c) is not None,
        checked_on_decode=any(p.enum or p.checked_ranges for p in named),
        doc=_command_doc(c),
    )


def _in_order(names: Iterable[str], enums: Iterable[m.Enum]) -> tuple[m.Enum, ...]:
    wanted = set(names)
    return tuple(e for e in enums if e.name in wanted)


def protocol(spec: m.Spec, protocols: Any) -> ProtocolView:
    """The view model of protocol version `spec`; `protocols` are the newest revision of each, oldest first."""
    newest: m.Spec = protocols[-1]
    older = spec.version != newest.version
    frames = tuple(_frame(fr, newest, older) for fr in spec.frames)
    by_name = {f.frame.name: f for f in frames}
    host, gcu = spec.direction("host"), spec.direction("gcu")
    share = newest.sharing(spec)
    shared_enums, share_models = share.enums, share.models
    commands = tuple(_command(c, newest, older) for c in spec.commands)
    own = [c for c in commands if not c.shared]
    used = {p.enum.name for c in own for p in c.command.named_params if p.enum}
    return ProtocolView(
        spec,
        module=protocol_name(spec),
        title=spec.meta.protocol_version_name,
        newest=protocol_name(newest),
        newest_title=newest.meta.protocol_version_name,
        older=older,
        frames=frames,
        host_main=by_name[host.main.name],
        host_sub=by_name[host.sub.name],
        gcu_main=by_name[gcu.main.name],
        gcu_sub=by_name[gcu.sub.name],
        enums=tuple(e for e in spec.enums if e not in shared_enums),
        shared_enums=shared_enums,
        share_models=share_models,
        share_camera_mask=older and spec.camera_mask == newest.camera_mask,
        commands=commands,
        by_order=tuple(sorted(commands, key=lambda c: c.command.order)),
        value_sets=_in_order(used, spec.command_enums),
        same_commands=older and not own and len(commands) == len(newest.commands),
    )


FILTERS = {
    "ts_str": ts_str,
    "tsdoc": tsdoc,
    "ts_num": ts_num,
    "ts_ranges": ts_ranges,
    "lower_camel": lower_camel,
    "ts_misfit": ts_misfit,
    "ts_in": ts_in,
    "caption": caption,
    "param_caption": param_caption,
    "bit_caption": bit_caption,
    "protocol": protocol,
    "require": require,
}
