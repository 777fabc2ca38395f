"""Compare two spec revisions: wire fingerprints, changelogs and the compatibility gate.

A change is one of
  wire-breaking       bytes that one side writes, the other reads differently or rejects
  wire-compatible     the same bytes still mean the same to both sides, but something new
                      appears (a command, an enum value, a named bit) or a meaning moves
                      (a scale, a rename)
  documentation-only  only descriptions, titles, errata text or history
Fields and parameters are matched by name; a field found under another name at
the same offset with the same type is a rename.
"""

from __future__ import annotations

import hashlib
from collections.abc import Iterable
from dataclasses import dataclass

from . import model as m

BREAKING = "wire-breaking"
COMPATIBLE = "wire-compatible"
DOCS = "documentation-only"
KINDS = (BREAKING, COMPATIBLE, DOCS)


@dataclass(frozen=True)
class Change:
    kind: str
    where: str
    what: str

    def __str__(self) -> str:
        return f"{self.where}: {self.what}"


# ---- wire fingerprints ------------------------------------------------------
# Hashes over the model's layouts (generator/model.py FieldLayout: a field without its
# documentation, the rule of same_layout). Each hash takes a fixed part of the layout, written
# as below: the text of these strings decides every fingerprint and the digests recorded in
# spec/released.yaml, so it does not change.


def _field_wire(f: m.FieldLayout, accepts: m.Accepts | None = None) -> str:
    """Name, place, type and size; for parameters also what a decoder accepts (ranges, enum values)."""
    bits = ",".join(f"{name}:{lsb}:{width}" for name, lsb, width, _ in f.bits)
    const = "" if f.const is None else f"={f.const}"
    valid = ""
    if accepts is not None:
        values = accepts.enum_values
        valid = _ranges(accepts.ranges) + ("{" + ",".join(str(v) for v in values) + "}" if values is not None else "")
    return f"{f.name}@{f.offset}:{f.type}:{f.size}{const}[{bits}]{valid}"


def _digest(text: str) -> int:
    return int.from_bytes(hashlib.sha256(text.encode()).digest()[:4], "big")


def command_fingerprint(c: m.Command) -> int:
    """32 bits over the command's name, order and parameter layout and validity (cf. MAVLink CRC_EXTRA)."""
    return _digest(f"{c.name}#{c.order}(" + ";".join(_field_wire(p, accepts) for p, accepts in c.params_layout) + ")")


def frame_fingerprint(fr: m.Frame) -> int:
    return _digest(f"{fr.name}@{fr.offset}+{fr.size}{{" + ";".join(_field_wire(f.layout) for f in fr.fields) + "}")


def _framing_parts(spec: m.Spec) -> list[str]:
    """The version byte, CRC, headers and length bounds, as the digests below take them."""
    parts = [f"v{spec.version}", f"crc{spec.crc.poly}:{spec.crc.init}:{spec.crc.xor_out}:{spec.crc.byte_order}"]
    parts += [f"{d.name}:{d.header[0]:02x}{d.header[1]:02x}" for d in spec.directions]
    parts += [f"len{spec.packet.min_length}..{spec.packet.max_length}"]
    return parts


def spec_fingerprint(spec: m.Spec) -> int:
    """32 bits over everything that decides the bytes of a revision."""
    parts = _framing_parts(spec)
    parts += [f"{frame_fingerprint(fr):08x}" for fr in spec.frames]
    parts += [f"{command_fingerprint(c):08x}" for c in spec.commands_by_order]
    return _digest("|".join(parts))


def release_digest(spec: m.Spec) -> int:
    """32 bits over everything the gate guards: all that diff() reports as more than documentation.

    spec/released.yaml records it for every released revision, so that an edit to one is
    caught however many commits ago it was made (the git comparison only sees HEAD~1).
    """

    def field(f: m.FieldLayout, accepts: m.Accepts) -> str:
        bits = ",".join(f"{name}:{lsb}:{width}:{int(reserved)}" for name, lsb, width, reserved in f.bits)
        return f"{f.name}@{f.offset}:{f.type}:{f.size}={f.const}{_ranges(accepts.ranges)}*{f.scale}{f.unit}<{f.enum or ''}>[{bits}]"

    parts = _framing_parts(spec)
    parts += [f"{fr.name}{{" + ";".join(field(f.layout, f.accepts) for f in fr.fields) + "}" for fr in spec.frames]
    parts += [f"enum {e.name}{{" + ",".join(f"{value}={name}" for value, name in e.layout.values) + "}" for e in spec.enums]
    for c in spec.commands_by_order:
        states, failed_cameras = c.states_layout
        listed = ",".join(f"{value}={name}" for value, name in states)
        parts.append(
            f"{c.name}#{c.order}(" + ";".join(field(p, accepts) for p, accepts in c.params_layout) + f")[{listed}]{int(failed_cameras)}"
        )
    return _digest("|".join(parts))


# ---- changelog ----------------------------------------------------------------


def diff(old: m.Spec, new: m.Spec) -> list[Change]:
    out: list[Change] = []
    if old.version != new.version:
        out.append(Change(BREAKING, "packet.version", f"protocol version byte {old.version} -> {new.version}"))
    for d_old in old.directions:
        d_new = new.direction(d_old.name)
        if d_old.header != d_new.header:
            out.append(Change(BREAKING, f"packet.{d_old.name}.header", f"{_hex(d_old.header)} -> {_hex(d_new.header)}"))
    if (old.crc.poly, old.crc.init, old.crc.xor_out, old.crc.byte_order) != (
        new.crc.poly,
        new.crc.init,
        new.crc.xor_out,
        new.crc.byte_order,
    ):
        out.append(Change(BREAKING, "crc", f"{old.crc.name} -> {new.crc.name}"))
    for key, was, now in (
        ("min_length", old.packet.min_length, new.packet.min_length),
        ("max_length", old.packet.max_length, new.packet.max_length),
    ):
        if was != now:
            out.append(Change(BREAKING, f"packet.{key}", f"{was} -> {now}"))
    new_frames = {f.name: f for f in new.frames}
    for fr in old.frames:
        if fr.name in new_frames:
            out += _diff_fields(fr.name, fr.fields, new_frames[fr.name].fields, frame=True)
            if fr.doc != new_frames[fr.name].doc:
                out.append(Change(DOCS, fr.name, "description changed"))
    out += _diff_enums(old, new)
    out += _diff_commands(old, new)
    out += _diff_support(old, new)
    old_errata = {e.id: e for e in old.errata}
    for e in new.errata:
        if e.id not in old_errata:
            out.append(Change(DOCS, f"errata.{e.id}", f"new erratum: {e.title}"))
        elif e != old_errata[e.id]:
            out.append(Change(DOCS, f"errata.{e.id}", "erratum text changed"))
    for e in old.errata:
        if e.id not in {x.id for x in new.errata}:
            out.append(Change(DOCS, f"errata.{e.id}", "erratum removed"))
    if old.meta.history != new.meta.history:
        out.append(Change(DOCS, "meta.history", "revision history changed"))
    return out


def _hex(header: tuple[int, int]) -> str:
    return " ".join(f"{b:02X}" for b in header)


def _diff_fields(where: str, old: Iterable[m.Field], new: Iterable[m.Field], frame: bool) -> list[Change]:
    out: list[Change] = []
    old_list, new_list = list(old), list(new)
    new_by_name = {f.name: f for f in new_list if f.name}
    matched: set[str] = set()
    for f in old_list:
        label = f.name or f"constant @{f.offset}"
        g = new_by_name.get(f.name) if f.name else next((x for x in new_list if x.const is not None and x.offset == f.offset), None)
        if g is None:
            same_place = next(
                (
                    x
                    for x in new_list
                    if x.offset == f.offset and x.type == f.type and x.size == f.size and x.name not in {y.name for y in old_list}
                ),
                None,
            )
            if same_place is not None and frame:
                matched.add(same_place.name)
                kind = COMPATIBLE if f.layout.wire == same_place.layout.wire else BREAKING
                out.append(Change(kind, f"{where}.{f.name}", f"renamed {same_place.name}"))
                out += _diff_field(f"{where}.{same_place.name}", f, same_place, frame)
            elif frame and f.reserved:
                out.append(Change(COMPATIBLE, f"{where}.{label}", f"reserved bytes {f.offset}-{f.offset + f.size - 1} given meaning"))
            else:
                out.append(Change(BREAKING, f"{where}.{label}", f"removed ({f.type} at byte {f.offset})"))
            continue
        matched.add(g.name)
        out += _diff_field(f"{where}.{label}", f, g, frame)
    for g in new_list:
        if g.name and g.name not in matched and g.name not in {f.name for f in old_list}:
            reserved_before = any(f.reserved and f.offset <= g.offset < f.offset + f.size for f in old_list)
            kind = COMPATIBLE if frame and reserved_before else BREAKING
            out.append(
                Change(kind, f"{where}.{g.name}", f"added ({g.type} at byte {g.offset}){' in reserved bytes' if reserved_before else ''}")
            )
    return out


def _diff_field(where: str, f: m.Field, g: m.Field, frame: bool) -> list[Change]:
    """Frame ranges are documentation (decoders accept any value the type holds); parameter ranges are enforced."""
    out: list[Change] = []
    if f.offset != g.offset:
        out.append(Change(BREAKING, where, f"moved from byte {f.offset} to {g.offset}"))
    if f.type != g.type or f.size != g.size:
        out.append(Change(BREAKING, where, f"type {f.type}[{f.size}] -> {g.type}[{g.size}]"))
    if f.const != g.const:
        out.append(Change(BREAKING, where, f"constant {f.const} -> {g.const}"))
    if f.ranges != g.ranges:
        narrowed = not all(any(lo <= a and b <= hi for lo, hi in g.ranges) for a, b in f.ranges)
        kind = BREAKING if narrowed and not frame else COMPATIBLE
        out.append(Change(kind, where, f"range {_ranges(f.ranges)} -> {_ranges(g.ranges)}"))
    if (f.scale, f.unit) != (g.scale, g.unit):
        out.append(Change(COMPATIBLE, where, f"resolution {f.scale} {f.unit} -> {g.scale} {g.unit} (same bytes, new meaning)"))
    if (f.enum.name if f.enum else None) != (g.enum.name if g.enum else None):
        out.append(Change(COMPATIBLE, where, f"enum {f.enum.name if f.enum else None} -> {g.enum.name if g.enum else None}"))
    out += _diff_bits(where, f.bits, g.bits)
    if f.doc != g.doc:
        out.append(Change(DOCS, where, "description changed"))
    return out


def _ranges(r: tuple[tuple[int, int], ...]) -> str:
    return " or ".join(f"[{lo}, {hi}]" for lo, hi in r)


def _diff_bits(where: str, old: tuple[m.Bit, ...], new: tuple[m.Bit, ...]) -> list[Change]:
    out: list[Change] = []
    new_by_name = {b.name: b for b in new}
    for b in old:
        c = new_by_name.get(b.name)
        if c is None:
            replaced = [x for x in new if x.lsb < b.lsb + b.width and b.lsb < x.lsb + x.width]
            if b.reserved and all(not x.reserved for x in replaced):
                out.append(Change(COMPATIBLE, f"{where}.{b.name}", f"reserved bits given meaning: {', '.join(x.name for x in replaced)}"))
            elif not b.reserved and replaced and all(x.reserved for x in replaced):
                out.append(Change(BREAKING, f"{where}.{b.name}", "bit withdrawn (now reserved)"))
            elif [(x.lsb, x.width) for x in replaced] == [(b.lsb, b.width)]:
                out.append(Change(COMPATIBLE, f"{where}.{b.name}", f"renamed {replaced[0].name}"))
            else:
                out.append(
                    Change(BREAKING, f"{where}.{b.name}", f"bit B{b.lsb} reassigned to {', '.join(x.name for x in replaced) or 'nothing'}")
                )
        elif (b.lsb, b.width) != (c.lsb, c.width):
            out.append(Change(BREAKING, f"{where}.{b.name}", f"bit moved from B{b.lsb}/{b.width} to B{c.lsb}/{c.width}"))
        elif b.doc != c.doc:
            out.append(Change(DOCS, f"{where}.{b.name}", "description changed"))
    return out


def _diff_enums(old: m.Spec, new: m.Spec) -> list[Change]:
    out: list[Change] = []
    new_enums = {e.name: e for e in new.enums}
    for e in old.enums:
        f = new_enums.get(e.name)
        if f is None:
            out.append(Change(COMPATIBLE, f"enums.{e.name}", "removed"))
            continue
        new_by_value = {v.value: v for v in f.values}
        for v in e.values:
            w = new_by_value.get(v.value)
            if w is None:
                out.append(Change(BREAKING, f"enums.{e.name}", f"value 0x{v.value:02X} {v.name} removed"))
            elif w.name != v.name:
                out.append(Change(COMPATIBLE, f"enums.{e.name}", f"value 0x{v.value:02X} renamed {v.name} -> {w.name}"))
            elif (w.doc, w.model) != (v.doc, v.model):
                out.append(Change(DOCS, f"enums.{e.name}", f"value 0x{v.value:02X} {v.name}: description changed"))
        old_values = {v.value for v in e.values}
        for w in f.values:
            if w.value not in old_values:
                out.append(Change(COMPATIBLE, f"enums.{e.name}", f"value 0x{w.value:02X} {w.name} added"))
    for f in new.enums:
        if f.name not in {e.name for e in old.enums}:
            out.append(Change(COMPATIBLE, f"enums.{f.name}", "added"))
    return out


def _diff_commands(old: m.Spec, new: m.Spec) -> list[Change]:
    out: list[Change] = []
    new_by_name = {c.name: c for c in new.commands}
    new_by_order = {c.order: c for c in new.commands}
    for c in old.commands:
        d = new_by_name.get(c.name)
        if d is None:
            moved = new_by_order.get(c.order)
            if moved is not None and moved.name not in {x.name for x in old.commands}:
                out.append(Change(COMPATIBLE, f"commands.{c.name}", f"renamed {moved.name}"))
                d = moved
            else:
                out.append(Change(BREAKING, f"commands.{c.name}", f"order 0x{c.order:02X} removed"))
                continue
        where = f"commands.{d.name}"
        if c.order != d.order:
            out.append(Change(BREAKING, where, f"order code 0x{c.order:02X} -> 0x{d.order:02X}"))
        out += _diff_fields(where, c.params, d.params, frame=False)
        old_states = {s.value: s.name for s in c.states}
        new_states = {s.value: s.name for s in d.states}
        if old_states != new_states or c.failed_cameras != d.failed_cameras:
            removed = set(old_states) - set(new_states)
            out.append(Change(BREAKING if removed else COMPATIBLE, where, f"execution states {old_states} -> {new_states}"))
        if (c.title, c.doc, c.control, c.enters_mode) != (d.title, d.doc, d.control, d.enters_mode):
            out.append(Change(DOCS, where, "description changed"))
    for d in new.commands:
        if d.name not in {c.name for c in old.commands} and d.order not in {c.order for c in old.commands}:
            out.append(Change(COMPATIBLE, f"commands.{d.name}", f"order 0x{d.order:02X} added"))
    return out


def _diff_support(old: m.Spec, new: m.Spec) -> list[Change]:
    def cells(s: m.Spec) -> dict[tuple[str, str], bool]:
        return {(r.command.name, mdl.model): ok for r in s.support.rows for mdl, ok in zip(s.support.models, r.supported, strict=True)}

    a, b = cells(old), cells(new)
    if a == b:
        return []
    if not a or not b:
        s = new if b else old
        verb = "added" if b else "removed"
        return [Change(DOCS, "support", f"supported-command list {verb}: {len(s.support.rows)} commands x {len(s.support.models)} models")]
    changed = sorted(k for k in a.keys() | b.keys() if a.get(k) != b.get(k))
    listed = ", ".join(f"{c}/{mdl}" for c, mdl in changed[:6]) + (" ..." if len(changed) > 6 else "")
    return [Change(DOCS, "support", f"{len(changed)} support-matrix cells changed: {listed}")]


def changelog(old: m.Spec, new: m.Spec) -> str:
    changes = diff(old, new)
    lines = [
        f"Changes from document V{old.meta.document_version} (protocol {old.meta.protocol_version_name}) "
        f"to V{new.meta.document_version} (protocol {new.meta.protocol_version_name})",
        f"fingerprint {spec_fingerprint(old):08x} -> {spec_fingerprint(new):08x}",
    ]
    for kind in KINDS:
        group = [c for c in changes if c.kind == kind]
        lines.append("")
        lines.append(f"{kind} ({len(group)})")
        lines += [f"  - {c}" for c in group] or ["  (none)"]
    return "\n".join(lines) + "\n"


def gate(old: m.Spec, new: m.Spec) -> list[Change]:
    """The changes that may not be made to a released revision in place."""
    return [c for c in diff(old, new) if c.kind != DOCS]
