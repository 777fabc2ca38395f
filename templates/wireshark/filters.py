"""Jinja filters of the Wireshark Lua dissector (generator/render.py loads FILTERS).

`dissector(revisions)` turns the spec revisions into what the Lua template
writes out: one layout per protocol version byte (the newest revision that
carries it), the ProtoFields they use, and the value_string tables. A field
keeps one display-filter name across versions (xfgcu.gcu_sub.pod_code); a
field whose definition differs in an older version (other enum names, say)
is registered again for that version as xfgcu.v<N>.<frame>.<field>.
"""

from __future__ import annotations

import re
from dataclasses import dataclass, field
from decimal import Decimal
from pathlib import Path
from typing import Any

import yaml

from generator.model import scale_decimals

_LANG: dict[str, Any] = yaml.safe_load((Path(__file__).resolve().parent / "language.yaml").read_text(encoding="utf-8"))
PROTO: str = _LANG["proto"]
WORDS: dict[str, str] = _LANG["words"]


def lua_str(text: Any) -> str:
    """A double-quoted Lua string literal (UTF-8 kept as is)."""
    s = " ".join(str(text).split())
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def lua_hex(value: int, width: int = 2) -> str:
    return f"0x{value:0{width}X}"


def label(name: str) -> str:
    """A field label from a spec name: carrier_vel_north -> 'Carrier velocity north'."""
    m = re.fullmatch(r"reserved_(\d+)_(\d+)", name)
    if m:
        return f"Reserved (bytes {m[1]}-{m[2]})"
    m = re.fullmatch(r"reserved_b(\d+)(?:_(\d+))?", name)
    if m:
        return f"Reserved (B{m[1]}{'-B' + m[2] if m[2] else ''})"
    words = [WORDS.get(w, w) for w in name.split("_")]
    text = " ".join(words)
    return text[:1].upper() + text[1:]


def _scale(scale: float | None) -> dict[str, Any]:
    """How Lua turns the raw value into units: divide by an integer where exact, else multiply; and the printf format."""
    if scale is None:
        return {}
    inverse = 1 / Decimal(str(scale))
    out: dict[str, Any] = {"fmt": f"%.{scale_decimals(scale)}f"}
    if inverse == inverse.to_integral_value():
        out["div"] = int(inverse)
    else:
        out["mul"] = repr(scale)
    return out


def _true_false(doc: str) -> tuple[str, str] | None:
    """'0 - tracking fail; 1 - tracking success' -> ('tracking success', 'tracking fail')."""
    m = re.fullmatch(r"0 - (.+?); 1 - (.+?)(?: \(.*\))?", doc.strip())
    return (m[2], m[1]) if m else None


@dataclass(frozen=True)
class ProtoField:
    abbrev: str
    ctor: str  # uint8 ... int32, bytes, bool
    label: str
    base: str  # base.HEX, base.DEC, base.SPACE, or the bit width of a bool
    vs: str = ""  # the value_string table (VS.<name>)
    mask: int | None = None
    tf: tuple[str, str] | None = None  # bool: (true text, false text)
    blurb: str = ""


def _display(pf: ProtoField) -> tuple[Any, ...]:
    """What decides how Wireshark shows and filters a field (everything but its description)."""
    return (pf.ctor, pf.label, pf.base, pf.vs, pf.mask, pf.tf)


@dataclass
class Entry:
    """One frame field or command parameter, as the Lua layout tables list it."""

    pf: str  # abbrev of its ProtoField ("" for a constant byte)
    name: str
    off: int
    size: int
    kind: str
    scale: dict[str, Any]
    unit: str
    vs: str
    ranges: tuple[tuple[int, int], ...]
    bits: list[tuple[str, str, int, int, bool]]  # (abbrev, name, lsb, width, reserved)
    reserved: bool
    camera_mask: bool
    const: int | None


@dataclass
class FrameLayout:
    name: str
    title: str
    offset: int
    size: int
    entries: list[Entry]


@dataclass
class CommandLayout:
    order: int
    name: str
    title: str
    size: int
    params: list[Entry]
    states: list[tuple[int, str]]
    failed_cameras: bool
    control: dict[str, str]  # host main-frame field (roll_control ...) -> its control-value meaning


@dataclass
class Layout:
    version: int
    version_name: str
    document: str
    file: str
    frames: dict[str, dict[str, FrameLayout]]
    commands: list[CommandLayout]


@dataclass
class Dissector:
    fields: dict[str, ProtoField] = field(default_factory=dict)
    valuestrings: dict[str, list[tuple[int, str]]] = field(default_factory=dict)
    layouts: list[Layout] = field(default_factory=list)

    def add_field(self, pf: ProtoField, version: int) -> str:
        """Register `pf`; an abbrev that an other version defines differently gets a version prefix."""
        have = self.fields.get(pf.abbrev)
        if have is None:
            self.fields[pf.abbrev] = pf
            return pf.abbrev
        if _display(have) == _display(pf):  # descriptions may differ: the newest version's is kept
            return pf.abbrev
        alt = ProtoField(**{**pf.__dict__, "abbrev": pf.abbrev.replace(f"{PROTO}.", f"{PROTO}.v{version}.", 1)})
        return self.add_field(alt, version)

    def add_vs(self, name: str, values: list[tuple[int, str]], version: int) -> str:
        have = self.valuestrings.get(name)
        if have is None or have == values:
            self.valuestrings[name] = values
            return name
        return self.add_vs(f"{name}_v{version}", values, version)


def _enum_vs(d: Dissector, enum: Any, version: int) -> str:
    if enum is None:
        return ""
    return d.add_vs(enum.name, [(v.value, v.model or v.name) for v in enum.values], version)


def _entry(d: Dissector, f: Any, abbrev: str, version: int, base_off: int = 0) -> Entry:
    vs = _enum_vs(d, f.enum, version)
    kind = f.type
    bits: list[tuple[str, str, int, int, bool]] = []
    if f.const is not None:
        return Entry("", "", f.offset, f.size, kind, {}, "", "", (), [], False, False, f.const)
    if kind == "bytes":
        pf = ProtoField(abbrev, "bytes", label(f.name), "base.SPACE", blurb=f.doc)
    else:
        ctor = _LANG["protofield"][kind]
        if f.bits or f.camera_mask:
            base = "base.HEX"
        elif f.enum is not None:
            base = "base.DEC" if f.enum.name in _LANG["decimal_enums"] else "base.HEX"
        else:
            base = "base.DEC"
        pf = ProtoField(abbrev, ctor, label(f.name), base, vs, blurb=f.doc)
    pf_abbrev = d.add_field(pf, version)
    for b in f.bits:
        mask = b.mask << b.lsb
        tf = None if b.reserved or b.width != 1 else _true_false(b.doc)
        if b.width == 1 and not b.reserved:
            bpf = ProtoField(f"{pf_abbrev}.{b.name}", "bool", label(b.name), str(f.size * 8), mask=mask, tf=tf, blurb=b.doc)
        else:
            bpf = ProtoField(f"{pf_abbrev}.{b.name}", _LANG["protofield"][kind], label(b.name), "base.DEC", mask=mask, blurb=b.doc)
        bits.append((d.add_field(bpf, version), b.name, b.lsb, b.width, b.reserved))
    return Entry(
        pf_abbrev,
        f.name,
        f.offset - base_off,
        f.size,
        kind,
        _scale(f.scale),
        f.unit,
        vs,
        f.checked_ranges if kind != "bytes" else (),
        bits,
        f.reserved,
        f.camera_mask,
        None,
    )


def _build(revisions: tuple[Any, ...]) -> Dissector:
    d = Dissector()
    newest: dict[int, Any] = {}
    for rev in revisions:  # oldest first: the last one of each version byte wins
        newest[rev.version] = rev
    for version in sorted(newest, reverse=True):  # the newest version names the shared fields
        spec = newest[version]
        frames: dict[str, dict[str, FrameLayout]] = {}
        for dr in spec.directions:
            frames[dr.name] = {}
            for role, fr in (("main", dr.main), ("sub", dr.sub)):
                entries = [_entry(d, f, f"{PROTO}.{fr.name}.{f.name}", version) for f in fr.fields]
                title = f"{role.capitalize()} frame ({fr.name}, bytes {fr.offset}-{fr.offset + fr.size - 1})"
                frames[dr.name][role] = FrameLayout(fr.name, title, fr.offset, fr.size, entries)
        commands = []
        for c in spec.commands_by_order:
            params = [_entry(d, p, f"{PROTO}.cmd.{c.name}.{p.name}", version) for p in c.params]
            host_fields = {f.name for f in spec.direction("host").main.fields}
            control = {f"{axis}_control": kind for axis, kind in c.control.items() if f"{axis}_control" in host_fields}
            states = [(s.value, s.name) for s in c.states]
            commands.append(CommandLayout(c.order, c.name, c.title, c.param_size, params, states, c.failed_cameras, control))
        meta = spec.meta
        d.layouts.append(Layout(version, meta.protocol_version_name, meta.document_version, spec.file, frames, commands))
    return d


_BUILT: dict[tuple[int, ...], tuple[tuple[Any, ...], Dissector]] = {}


def dissector(revisions: Any) -> Dissector:
    """The dissector model of these revisions (built once per set of revision objects)."""
    revs = tuple(revisions)
    key = tuple(id(r) for r in revs)
    if key not in _BUILT:
        _BUILT[key] = (revs, _build(revs))  # keeps the revisions alive, so their ids stay theirs
    return _BUILT[key][1]


def protofield(pf: ProtoField) -> str:
    """The Lua constructor call of a ProtoField."""
    a, n = lua_str(pf.abbrev), lua_str(pf.label)
    blurb = lua_str(pf.blurb)
    if pf.ctor == "bytes":
        return f"ProtoField.bytes({a}, {n}, {pf.base}, {blurb})"
    if pf.ctor == "bool":
        tf = "{" + lua_str(pf.tf[0]) + ", " + lua_str(pf.tf[1]) + "}" if pf.tf else "nil"
        return f"ProtoField.bool({a}, {n}, {pf.base}, {tf}, {lua_hex(pf.mask or 0, 4)}, {blurb})"
    vs = f"VS.{pf.vs}" if pf.vs else "nil"
    mask = lua_hex(pf.mask, 4) if pf.mask is not None else "nil"
    return f"ProtoField.{pf.ctor}({a}, {n}, {pf.base}, {vs}, {mask}, {blurb})"


def lua_entry(e: Entry) -> str:
    """One layout entry as a Lua table constructor."""
    if e.const is not None:
        return f"{{ const = {lua_hex(e.const)}, off = {e.off}, size = {e.size}, kind = {lua_str(e.kind)} }}"
    parts = [f"pf = F[{lua_str(e.pf)}]", f"name = {lua_str(e.name)}", f"off = {e.off}", f"size = {e.size}", f"kind = {lua_str(e.kind)}"]
    if "div" in e.scale:
        parts.append(f"div = {e.scale['div']}")
    if "mul" in e.scale:
        parts.append(f"mul = {e.scale['mul']}")
    if e.scale:
        parts.append(f"fmt = {lua_str(e.scale['fmt'])}")
    if e.unit:
        parts.append(f"unit = {lua_str(e.unit)}")
    if e.vs:
        parts.append(f"vs = VS.{e.vs}")
    if e.ranges:
        parts.append("ranges = { " + ", ".join(f"{{ {lo}, {hi} }}" for lo, hi in e.ranges) + " }")
    if e.bits:
        bits = ", ".join(
            f"{{ pf = F[{lua_str(a)}], name = {lua_str(n)}, lsb = {lsb}, width = {w}{', reserved = true' if r else ''} }}"
            for a, n, lsb, w, r in e.bits
        )
        parts.append(f"bits = {{ {bits} }}")
    if e.reserved:
        parts.append("reserved = true")
    if e.camera_mask:
        parts.append("camera_mask = true")
    return "{ " + ", ".join(parts) + " }"


def control_kinds(spec: Any) -> list[str]:
    """The control-value meanings as Lua table constructors (name = { div/mul, fmt, unit, ranges })."""
    out = []
    for name, cv in spec.control_values.items():
        parts = []
        sc = _scale(cv.scale)
        if "div" in sc:
            parts.append(f"div = {sc['div']}")
        if "mul" in sc:
            parts.append(f"mul = {sc['mul']}")
        if sc:
            parts.append(f"fmt = {lua_str(sc['fmt'])}")
        if cv.unit:
            parts.append(f"unit = {lua_str(cv.unit)}")
        if cv.range is not None:
            parts.append(f"ranges = {{ {{ {cv.range[0]}, {cv.range[1]} }} }}")
        parts.append(f"doc = {lua_str(cv.doc)}")
        out.append(f"{name} = {{ {', '.join(parts)} }}")
    return out


def crc_table(spec: Any) -> list[str]:
    """The 256-entry CRC table as Lua hex literals, 8 to a line."""
    vals = [lua_hex(v, 4) for v in spec.crc.table]
    return [", ".join(vals[i : i + 8]) for i in range(0, len(vals), 8)]


FILTERS = {
    "lua_str": lua_str,
    "lua_hex": lua_hex,
    "label": label,
    "dissector": dissector,
    "protofield": protofield,
    "lua_entry": lua_entry,
    "crc_table": crc_table,
    "control_kinds": control_kinds,
}
