"""Jinja filters of the C target (generator/render.py loads FILTERS).

They turn model values into C spellings: storage types, literals that compile
warning-free under -Wconversion -Wtype-limits, validity expressions and comments.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from generator import model as m
from generator.render import protocol_name

_LANG = yaml.safe_load((Path(__file__).resolve().parent / "language.yaml").read_text(encoding="utf-8"))
_TYPES: dict[str, dict[str, Any]] = _LANG["types"]
_RESERVED = set(_LANG["reserved"])


def ctype(f: Any) -> str:
    """The C storage type of a field or parameter (the element type for byte runs)."""
    return str(_TYPES[f.type]["c"])


def bit_type(b: Any) -> str:
    """The spec type of a bitfield member: the smallest unsigned type that holds its width."""
    return str(b.storage_type)


def bit_ctype(b: Any) -> str:
    return str(_TYPES[bit_type(b)]["c"])


def bit_needs_check(b: Any) -> bool:
    """True when the member's storage type can hold values wider than the bit's width."""
    return bool(b.width < _TYPES[bit_type(b)]["bits"])


def clit(value: int, type_name: str) -> str:
    """A C literal of `value` for comparisons with a `type_name` operand."""
    return f"{value}{_TYPES[type_name]['suffix']}"


def cint(value: int) -> str:
    """An integer constant: hex when non-negative (0x1C), decimal when negative (-1; the shared `hex` filter gives 0x-1)."""
    return f"0x{value:02X}" if value >= 0 else str(value)


def hex_mask(value: int, type_name: str) -> str:
    """An unsigned hex literal, as wide as the type."""
    digits = _TYPES[type_name]["bits"] // 4
    return f"0x{value:0{digits}X}u"


def valid_expr(p: Any, expr: str, newest: Any = None, prefix: str = "") -> str:
    """A C expression that is true when `expr` is a value the parameter accepts; "" when every value is.

    Bounds equal to the type's own limits are left out, so that no comparison is
    always true (-Wtype-limits, -Wtautological-compare). An enum is checked by
    is_<prefix><enum>(), or by the newest spec's is_<enum>() when that enum has the same values.
    """
    if p.enum is not None:
        twin = twin_enum(p.enum, newest) if newest is not None and prefix else None
        return f"is_{twin.name}({expr})" if twin is not None else f"is_{prefix}{p.enum.name}({expr})"
    lo_lim, hi_lim = m.type_limits(p.type)
    alternatives = []
    for lo, hi in p.checked_ranges:
        parts = []
        if lo > lo_lim:
            parts.append(f"{expr} >= {clit(lo, p.type)}")
        if hi < hi_lim:
            parts.append(f"{expr} <= {clit(hi, p.type)}")
        if not parts:
            return ""
        alternatives.append(" && ".join(parts))
    if len(alternatives) <= 1:
        return "".join(alternatives)
    return " || ".join(f"({a})" for a in alternatives)


def checked_bits(f: Any) -> list[Any]:
    """The members of bitfield `f` that pack_<frame>_<field>() checks (bit_needs_check)."""
    return [b for b in f.bits if bit_needs_check(b)]


def _ident(name: str) -> str:
    """The ident filter of generator/render.py for C: a reserved word gets a trailing underscore."""
    return name + "_" if name in _RESERVED else name


def param_checks(c: Any, newest: Any, prefix: str = "") -> list[str]:
    """What valid_<prefix><command>() joins with &&: valid_expr of each named parameter of `c` that
    not every value passes (as p->name; an alternative of ranges in parentheses)."""
    out = []
    for q in c.named_params:
        e = valid_expr(q, f"p->{_ident(q.name)}", newest, prefix)
        if e:
            out.append(f"({e})" if "||" in e else e)
    return out


def comment(text: Any) -> str:
    """Text that is safe inside a /* */ comment."""
    return str(text).replace("*/", "* /").replace("/*", "/ *")


def caption(f: m.Field, n: Names, relative: bool = False) -> str:
    """The comment of a frame field (or, `relative`, of a command parameter, whose bytes are not
    absolute): the model's description (Field.describe, with 'in <unit>' for a unit without a
    scale), plus the C type of its enum and a camera-mask note, safe inside /* */."""
    enum = f"gcu_{n.prefix}{f.enum.name}" if f.enum else ""
    mask = "camera mask (GCU_CAMERA_*)" if f.camera_mask else ""
    return comment(f.describe(enum, mask, place=not relative, unit=True))


def cstr(text: Any) -> str:
    """A C string literal."""
    out = []
    for ch in str(text):
        if ch in '"\\':
            out.append("\\" + ch)
        elif " " <= ch <= "~":
            out.append(ch)
        else:
            out.extend(f"\\{b:03o}" for b in ch.encode("utf-8"))
    return '"' + "".join(out) + '"'


def epoch_seconds(ep: Any) -> int:
    """Seconds since 1970 of [Y, M, D, h, m, s] (no leap seconds)."""
    return m.epoch_seconds(ep)


def require(ok: Any, message: str) -> str:
    """Stop rendering when the spec leaves what the C templates assume.

    The framing invariants every target relies on are checked by the loader, with file:line
    (generator/loader.py: the parts of a packet in their places, one framing for every revision);
    a `require` that repeats one is a guard, the others state what only the C code assumes.
    """
    if not ok:
        raise ValueError(f"templates/c: {message}")
    return ""


def c_unsupported(spec: m.Spec, protocols: Any) -> list[str]:
    """What a spec set (`spec` the newest, `protocols` one spec per protocol version) breaks of
    what the C codec assumes: one message per assumption, none when it can be rendered.

    Some repeat, as guards, what the loader checks with file:line (one framing for every
    revision); the others are the C code's own: its integer types, its runtime (runtime/c/
    knows the directions host and gcu), the tables it shares between versions.
    """
    out = []
    if spec.gps_time.min_year < 1970:
        out.append("the GPS-time arithmetic assumes years from 1970 (non-negative divisions)")
    if spec.gps_time.max_week > 32767:
        out.append("gcu_time2gps returns the week as int16_t (the host sub frame gnss_week)")
    if len({d.header[0] for d in spec.directions}) != len(spec.directions):
        out.append("the stream parser tells the directions apart by their first header byte")
    if [d.name for d in spec.directions] != ["host", "gcu"]:
        out.append(
            "the framing checks and the stream parser (runtime/c/gcu_internal.h, gcu_stream.c) "
            "know the directions host and gcu, in that order"
        )
    if spec.crc.poly & 1 == 0:
        out.append("the one-pass CRC check (GCU_CRC16_RESIDUE) needs a polynomial with its x^0 term")
    for p in protocols:
        if p.crc != spec.crc or p.crc.byte_order != "big":
            out.append("every protocol version has the CRC of the newest, written high byte first")
        if p.packet.byte_order != "little":
            out.append("multi-byte fields are little-endian")
        if p.packet != spec.packet or [d.header for d in p.directions] != [d.header for d in spec.directions]:
            out.append("every protocol version shares the framing (header, length, offsets)")
        if p.camera_mask != spec.camera_mask or [(d.name, d.payload) for d in p.directions] != [
            (d.name, d.payload) for d in spec.directions
        ]:
            out.append("every protocol version has the same directions, payload kinds and camera mask")
        if p.packet.max_payload > 255:
            out.append("GCU_MAX_PAYLOAD must fit gcu_raw_payload.len (uint8_t)")
        if p.support.rows and not spec.support.rows:
            out.append("an older version with a supported-command list needs one in the newest (supported_in)")
    return list(dict.fromkeys(out))


def c_assumptions(spec: m.Spec, protocols: Any) -> str:
    """Stop rendering (require) at the first assumption of the C codec that the spec set breaks (c_unsupported)."""
    broken = c_unsupported(spec, protocols)
    return require(not broken, broken[0] if broken else "")


def wire_types(spec: Any) -> list[str]:
    """The wire types the frames and parameters use."""
    used = {f.type for fr in spec.frames for f in fr.fields} | {p.type for c in spec.commands for p in c.params}
    return sorted(used)


def bitset_bytes(flags: Any) -> list[str]:
    """Flags as little-endian bytes of a bitset (flag i is bit i % 8 of byte i // 8)."""
    flags = list(flags)
    out = []
    for i in range(0, max(len(flags), 1), 8):
        byte = sum(1 << j for j, ok in enumerate(flags[i : i + 8]) if ok)
        out.append(f"0x{byte:02X}")
    return out


# ---- Sharing between protocol versions ----------------------------------------------
# An older protocol version's frame, bitfield, parameter struct or enum check that is the
# same as one of the newest version is not generated again: its type is a typedef of the
# newest one's and its code is the newest one's code. "The same" is the model's rule
# (generator/model.py same_layout, Spec.frame_like and the rest), shared with every target.


def twin_frame(fr: m.Frame, newest: m.Spec) -> m.Frame | None:
    """The frame of the newest spec with the layout of `fr`, or None."""
    return newest.frame_like(fr)


def twin_bits(f: m.Field, newest: m.Spec) -> tuple[m.Frame, m.Field] | None:
    """(frame, field) of a bitfield of the newest spec with the same bits as field `f` (one at the same offset first), or None."""
    return newest.bitfield_like(f)


def twin_command(c: m.Command, newest: m.Spec) -> m.Command | None:
    """The command of the newest spec whose parameters have the layout of those of `c` (the same order first, else any), or None."""
    return newest.command_like(c)


def twin_enum(e: m.Enum, newest: m.Spec) -> m.Enum | None:
    """The command enum of the newest spec that accepts the same values as `e`, or None."""
    return newest.enum_accepting(e)


def same_states(a: Any, newest: Any) -> bool:
    """True when every command of `a` has the execution states of the newest spec's command with its order."""
    by_order = {c.order: c for c in newest.commands}
    return all(
        c.order in by_order
        and [(s.value, s.name) for s in c.states] == [(s.value, s.name) for s in by_order[c.order].states]
        and c.failed_cameras == by_order[c.order].failed_cameras
        for c in a.commands
    )


def same_models(a: Any, b: Any) -> bool:
    """True when two specs name the same pod codes with the same model names."""
    return [(v.value, v.model) for v in a.enum("pod_code").values] == [(v.value, v.model) for v in b.enum("pod_code").values]


def crc_residue(crc: m.Crc) -> int:
    """gcu_crc16 of a whole packet whose CRC field is right (high byte first after the bytes it
    covers): the register after the two bytes of xor_out, from 0, then xor_out (0 for XMODEM).
    Over a prefix with register R, bytes B give (R ^ B) * x^16 mod P: with B = R ^ xor_out that is
    this value for every packet, and for any other B another one when P has its x^0 term
    (c_unsupported requires it), so comparing with it is the same check as comparing the field."""
    reg = 0
    for byte in (crc.xor_out >> 8, crc.xor_out & 0xFF):
        reg = ((reg << 8) & 0xFFFF) ^ crc.table[(reg >> 8) ^ byte]
    return reg ^ crc.xor_out


def crc_slices(table: Any, count: int) -> list[tuple[int, ...]]:
    """The tables of a slice-by-`count` MSB-first CRC-16: entry i of table k is the register after
    byte i enters an all-zero register and k zero bytes follow it (table 0 is the byte table)."""
    tables = [tuple(table)]
    for _ in range(1, count):
        prev = tables[-1]
        tables.append(tuple(((v << 8) & 0xFFFF) ^ table[v >> 8] for v in prev))
    return tables


@dataclass(frozen=True)
class Names:
    """How the C codec spells one protocol version's names: computed here, printed by the templates.

    The newest version has the plain names (gcu_encode_host, GCU_VERSION); an older one has its
    protocol name in them (gcu_v0_1_encode_host, GCU_V0_1_VERSION) and is left out with its guard.
    An older version's frame, bitfield, parameter struct or enum check that is the newest one's
    (twin_*) is a typedef of it and uses its code: the *_code names are then the newest one's.
    """

    newest: bool
    prefix: str  # after gcu_ in functions and types: "" or "v0_1_"
    macro: str  # after GCU_ in macros: "" or "V0_1_"
    table: str  # after the names of gcu.c's static tables (COMMANDS, STATES, SUPPORT): "" or "_V0_1"
    guard: str  # the macro that leaves the version out: "" (the newest is always built) or "GCU_NO_V0_1"
    version: str  # the macro of its version byte: "GCU_VERSION" or "GCU_V0_1_VERSION"
    title: str  # "V0.2"
    spec: Any = field(default=None, compare=False, repr=False)  # the version's spec
    newest_spec: Any = field(default=None, compare=False, repr=False)

    # ---- what this version shares with the newest (None for the newest itself) ----
    def twin_frame(self, fr: m.Frame) -> m.Frame | None:
        return None if self.newest else twin_frame(fr, self.newest_spec)

    def twin_bits(self, fr: m.Frame, f: m.Field) -> tuple[m.Frame, m.Field] | None:
        """The newest version's bitfield that field `f` of frame `fr` is: the same field of the
        twin frame, else one with the same bits (twin_bits); None when it has its own type."""
        if self.newest:
            return None
        tw = self.twin_frame(fr)
        if tw is not None:
            return tw, next(g for g in tw.fields if g.name == f.name)
        return twin_bits(f, self.newest_spec)

    def twin_command(self, c: m.Command) -> m.Command | None:
        return None if self.newest else twin_command(c, self.newest_spec)

    def twin_enum(self, e: m.Enum) -> m.Enum | None:
        return None if self.newest else twin_enum(e, self.newest_spec)

    @property
    def own_frames(self) -> list[m.Frame]:
        """The frames this version has code of its own for (not a twin's)."""
        return [fr for fr in self.spec.frames if self.twin_frame(fr) is None]

    def own_bitfields(self, fr: m.Frame) -> list[m.Field]:
        """The bitfields of own frame `fr` with code of their own (not the same bits as the newest's)."""
        return [f for f in fr.fields if f.is_bitfield and (self.newest or twin_bits(f, self.newest_spec) is None)]

    @property
    def own_command_enums(self) -> list[m.Enum]:
        """The command enums this version checks with a function of its own."""
        return [e for e in self.spec.command_enums if self.twin_enum(e) is None]

    @property
    def own_param_commands(self) -> list[m.Command]:
        """The commands with parameters (by order) whose encode/decode functions are this version's own."""
        return [c for c in self.spec.commands_by_order if c.params and self.twin_command(c) is None]

    @property
    def state_commands(self) -> list[m.Command]:
        """The commands (by order) with named execution states."""
        return [c for c in self.spec.commands_by_order if c.states]

    @property
    def shared_states(self) -> bool:
        """An older version whose execution states are the newest's, order by order (it has no table)."""
        return not self.newest and same_states(self.spec, self.newest_spec)

    @property
    def shared_models(self) -> bool:
        """An older version with the newest's pod codes and model names."""
        return not self.newest and same_models(self.spec, self.newest_spec)

    def param_checks(self, c: m.Command) -> list[str]:
        return param_checks(c, self.newest_spec, self.prefix)

    # ---- C names ----
    def frame_type(self, fr: m.Frame) -> str:
        return f"gcu_{self.prefix}{fr.name}"

    def bits_type(self, fr: m.Frame, f: m.Field) -> str:
        return f"gcu_{self.prefix}{fr.name}_{f.name}"

    def bits_macro(self, fr: m.Frame, f: m.Field, b: m.Bit) -> str:
        """The prefix of a bit's _SHIFT and _MASK macros."""
        return f"GCU_{self.macro}{fr.name}_{f.name}_{b.name}".upper()

    def params_type(self, c: m.Command) -> str:
        return f"gcu_{self.prefix}{c.name}_params"

    def packet_type(self, d: m.Direction) -> str:
        return f"gcu_{self.prefix}{d.name}_packet"

    def packet_member(self, d: m.Direction) -> str:
        """The member of gcu_packet's union that holds this version's packets of direction `d`: u.v0_1_host."""
        return _ident(self.prefix + d.name)

    def order_macro(self, c: m.Command) -> str:
        return f"GCU_{self.macro}ORDER_{c.name.upper()}"

    def frame_code(self, fr: m.Frame) -> str:
        """What follows pack_ / unpack_ in the names of the functions that pack and unpack frame `fr`."""
        tw = self.twin_frame(fr)
        return tw.name if tw is not None else self.prefix + fr.name

    def bits_code(self, fr: m.Frame, f: m.Field) -> str:
        """What follows pack_ / unpack_ in the names of the functions of bitfield `f` of frame `fr`."""
        tb = self.twin_bits(fr, f)
        return f"{tb[0].name}_{tb[1].name}" if tb is not None else f"{self.prefix}{fr.name}_{f.name}"

    def command_code(self, c: m.Command) -> str:
        """What follows encode_ / decode_ in the names of the functions of command `c`'s parameters."""
        tc = self.twin_command(c)
        return tc.name if tc is not None else self.prefix + c.name


def names(p: Any, newest: Any) -> Names:
    """The C names of protocol version `p`, `newest` being the newest spec."""
    if p.version == newest.version:
        return Names(True, "", "", "", "", "GCU_VERSION", str(p.meta.protocol_version_name), p, newest)
    tag, title = protocol_name(p), str(p.meta.protocol_version_name)
    big = tag.upper()
    return Names(False, f"{tag}_", f"{big}_", f"_{big}", f"GCU_NO_{big}", f"GCU_{big}_VERSION", title, p, newest)


def versions(protocols: Any, newest: Any) -> list[Names]:
    """The names of every protocol version, newest first: the order of the C codec's code and switches."""
    return [names(p, newest) for p in reversed(tuple(protocols))]


def older_versions(protocols: Any, newest: Any) -> list[Names]:
    """The names of the older protocol versions (each left out with its guard), newest first."""
    return [n for n in versions(protocols, newest) if not n.newest]


def payload_member(d: m.Direction) -> str:
    """The member of a direction's packet struct that holds its order and payload."""
    return "command" if d.payload == "parameters" else "feedback"


def bits_wide(f: m.Field) -> str:
    """The type a bitfield's bits are shifted in: unsigned, or uint32_t for a u32 (unsigned may be 16 bits)."""
    return "uint32_t" if f.type == "u32" else "unsigned"


def type_enum(type_name: str) -> str:
    """gcu_reflect.h's gcu_type of a spec type: GCU_TYPE_S16."""
    return f"GCU_TYPE_{type_name.upper()}"


def kind_enum(f: m.Field) -> str:
    """gcu_reflect.h's gcu_kind of a field or parameter."""
    return "GCU_KIND_" + ("BYTES" if f.is_bytes else "BITS" if f.is_bitfield else "ENUM" if f.enum else "INT")


def limits_init(f: m.Field) -> str:
    """The min, max initialisers of a gcu_field_info: the type's limits (int64_t; LL beyond int32), 0, 0 for a byte run."""
    if f.is_bytes:
        return "0, 0"
    lo, hi = f.limits
    return f"{lo}{'LL' if lo < -2147483647 else ''}, {hi}{'LL' if hi > 2147483647 else ''}"


FILTERS = {
    "names": names,
    "versions": versions,
    "older_versions": older_versions,
    "payload_member": payload_member,
    "bits_wide": bits_wide,
    "type_enum": type_enum,
    "kind_enum": kind_enum,
    "limits_init": limits_init,
    "crc_residue": crc_residue,
    "crc_slices": crc_slices,
    "twin_frame": twin_frame,
    "twin_bits": twin_bits,
    "twin_command": twin_command,
    "twin_enum": twin_enum,
    "same_models": same_models,
    "same_states": same_states,
    "ctype": ctype,
    "bit_type": bit_type,
    "bit_ctype": bit_ctype,
    "bit_needs_check": bit_needs_check,
    "clit": clit,
    "hex_mask": hex_mask,
    "cint": cint,
    "valid_expr": valid_expr,
    "param_checks": param_checks,
    "checked_bits": checked_bits,
    "comment": comment,
    "caption": caption,
    "cstr": cstr,
    "epoch_seconds": epoch_seconds,
    "require": require,
    "c_unsupported": c_unsupported,
    "c_assumptions": c_assumptions,
    "wire_types": wire_types,
    "bitset_bytes": bitset_bytes,
}
