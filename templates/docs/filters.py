"""Jinja filters of the protocol reference (generator/render.py loads FILTERS).

They turn model values into Markdown: escaped table cells, byte spans, raw and
engineering ranges, anchors, and the annotated breakdown of an example packet.
Everything here is a pure function of the spec and the vectors, so the pages
are deterministic. Every offset and size of a packet comes from the model
(the revision's `packet` layout, its directions and frames, generator/model.py's
integer types), never typed here.
"""

from __future__ import annotations

import re
from decimal import Decimal
from pathlib import Path
from typing import Any

from generator.model import INT_TYPES
from generator.model import span as _span

ROOT = Path(__file__).resolve().parent.parent.parent

# The packet's length field: the whole packet length S, a u16 (spec/schema.json bounds
# packet.max_length by 65535) at packet.length_offset.
_LENGTH_TYPE = "u16"


def md(text: Any) -> str:
    """Text made safe for a Markdown paragraph or table cell (GitHub-flavoured)."""
    s = " ".join(str(text).split())
    s = s.replace("\\", "\\\\").replace("|", "\\|").replace("<", "&lt;").replace("*", "\\*").replace("~", "\\~")
    s = s.replace("`", "\\`")
    return re.sub(r"(?<![A-Za-z0-9])_|_(?![A-Za-z0-9])", r"\\_", s)


def code(text: Any) -> str:
    """An inline code span that is also safe in a table cell."""
    return "`" + str(text).replace("|", "\\|") + "`"


def anchor(name: str) -> str:
    """An HTML id: lowercase letters, digits, '-' and '_'."""
    return re.sub(r"[^a-z0-9_-]+", "-", str(name).lower()).strip("-")


def span(offset: int, size: int) -> str:
    """Byte offsets as the document numbers them: '12' or '12-13' (generator/model.py span)."""
    return _span(offset, size)


def type_name(f: Any) -> str:
    if f.type == "bytes":
        return f"{f.size} bytes"
    return f"{f.type} bitfield" if f.bits else f.type


def notes(f: Any, where: str) -> str:
    """The description cell of a field or parameter: its doc, then links to its values, bits and erratum."""
    parts = [md(f.doc)] if f.doc else []
    if f.const is not None:
        parts.append(f"Fixed byte: must be 0x{f.const:02X}.")
    if f.enum is not None:
        parts.append(f"Values: [{f.enum.name}](#enum-{anchor(f.enum.name)}).")
    if f.bits:
        parts.append(f"Bits: [below](#bits-{anchor(where)}-{anchor(f.name)}).")
    if f.camera_mask:
        parts.append("A [camera mask](#camera-mask).")
    if f.erratum:
        parts.append(f"Erratum [{f.erratum}](#{anchor(f.erratum)}).")
    if f.range_source:
        enforced = "documentation only, not enforced" if f.documented_ranges else "documentation and strict encoding only"
        parts.append(f"Range not stated by the document ({enforced}): {md(f.range_source)}.")
    if len(parts) > 1 and parts[0][-1:] not in ".!?)":
        parts[0] += "."
    return " ".join(parts) or "-"


def number(x: Any) -> str:
    """A scale or engineering value without float noise: 0.01, 1e-7, -179.99."""
    d = Decimal(str(x))
    if d == d.to_integral_value():
        return str(d.quantize(Decimal(1)))
    if 0 < abs(d) < Decimal("0.0001"):
        m, e = f"{d:e}".split("e")
        return f"{Decimal(m).normalize()}e{int(e)}"
    return format(d.normalize(), "f")


def eng(raw: int, scale: Any) -> str:
    """raw * scale, exactly, without trailing zeros."""
    return number(Decimal(raw) * Decimal(str(scale)))


def resolution(f: Any) -> str:
    if f.scale is None:
        return f"1 {f.unit}" if f.unit else "-"
    return f"{number(f.scale)} {f.unit}".strip()


def unit(f: Any) -> str:
    return f.unit or "-"


def nb(text: Any) -> str:
    """Text that a table cell must not wrap: non-breaking spaces and hyphens between digits."""
    return re.sub(r"(?<=\d)-(?=\d)", "\u2011", str(text)).replace(" ", "\u00a0")


def raw_range(f: Any) -> str:
    """The documented range (raw) and, with a scale, the same range in units; '-' when the type's own limits apply."""
    if f.type == "bytes" or f.const is not None:
        return "-"
    parts = []
    for lo, hi in f.checked_ranges or f.documented_ranges:
        text = nb(str(lo) if lo == hi else f"{lo} … {hi}")
        if f.scale is not None:
            text += "<br>" + nb(f"({eng(lo, f.scale)} … {eng(hi, f.scale)} {f.unit})".replace(" )", ")"))
        parts.append(text)
    text = " or<br>".join(parts) if parts else "-"
    return f"{text}<br>(not stated)" if f.range_source else text


def type_limits_text(f: Any) -> str:
    if f.type == "bytes":
        return "-"
    lo, hi = f.limits
    return f"{lo} … {hi}"


def hexbytes(data: bytes) -> str:
    return " ".join(f"{b:02X}" for b in data)


def _value_text(p: Any, raw: int) -> str:
    if p.enum is not None:
        v = p.enum.by_value(raw)
        return f"{raw} ({v.model or v.name})" if v else f"{raw} (undefined)"
    if p.camera_mask:
        cams = [str(n + 1) for n in range(8) if raw >> n & 1]
        return f"0x{raw:02X} (camera {', '.join(cams)})" if cams else "0x00 (no camera)"
    if p.scale is not None:
        return f"{raw} = {eng(raw, p.scale)} {p.unit}".rstrip()
    return f"{raw} {p.unit}".rstrip()


def _integer(f: Any, chunk: bytes, spec: Any) -> int:
    """The integer of field or parameter `f` in `chunk`, its bytes, in the spec's byte order."""
    return int.from_bytes(chunk, spec.packet.byte_order, signed=INT_TYPES[f.type][1])


def decode_params(cmd: Any, payload: bytes, spec: Any) -> list[str]:
    """'name = value' for each parameter of `cmd` in `payload` (constants as 'constant 0xNN')."""
    out = []
    for p in cmd.params:
        chunk = payload[p.offset : p.offset + p.size]
        if len(chunk) < p.size:
            out.append(f"{p.name or 'constant'}: missing")
            continue
        raw = _integer(p, chunk, spec)
        if p.const is not None:
            out.append(f"constant 0x{raw:02X}")
        else:
            out.append(f"{p.name} = {_value_text(p, raw)}")
    return out


def state_text(cmd: Any, state: int) -> str:
    named = next((s for s in cmd.states if s.value == state), None)
    if named is not None:
        return f"0x{state:02X} = {named.name}"
    if cmd.failed_cameras and state:
        cams = [str(n + 1) for n in range(8) if state >> n & 1]
        return f"0x{state:02X} = failed, camera {', '.join(cams)}"
    return f"0x{state:02X} (undefined state)"


def example_version(example: Any, spec: Any) -> int:
    """The protocol version byte of an example packet, where `spec`'s packet layout keeps it."""
    version: int = bytes.fromhex(example.hex)[spec.packet.version_offset]
    return version


def _examples_of(examples: Any, cmd: Any) -> list[Any]:
    return [e for d in ("host", "gcu") for e in examples[d].get(cmd.order, [])]


def shown_examples(examples: Any, cmd: Any, spec: Any) -> list[Any]:
    """The document's examples of `cmd` (host first) that carry this revision's version byte."""
    return [e for e in _examples_of(examples, cmd) if example_version(e, spec) == spec.version]


def other_versions(examples: Any, cmd: Any, spec: Any) -> str:
    """The protocol versions ('2', '1 and 2') of the document's examples of `cmd` that are not this revision's."""
    found = sorted({example_version(e, spec) for e in _examples_of(examples, cmd)} - {spec.version})
    return " and ".join(str(v) for v in found)


def _frame_values(frame: Any, data: bytes, spec: Any, control: dict[str, Any] | None = None) -> list[str]:
    """'name = value' for every non-zero field of `frame` in `data` (the whole packet).

    `control`: field name -> control-value meaning (spec control_values entry) under the packet's command.
    """
    out = []
    control = control or {}
    for f in frame.fields:
        chunk = data[f.offset : f.offset + f.size]
        if not any(chunk):
            continue
        if f.type == "bytes":
            out.append(f"{f.name} = {chunk.hex()}")
            continue
        raw = _integer(f, chunk, spec)
        if f.bits:
            parts = [b.name if b.width == 1 else f"{b.name}={raw >> b.lsb & b.mask}" for b in f.bits if raw >> b.lsb & b.mask]
            out.append(f"{f.name} = 0x{raw:0{f.size * 2}X} ({', '.join(parts)})")
        elif f.name in control:
            kind, cv = control[f.name]
            scaled = f" = {eng(raw, cv.scale)} {cv.unit}".rstrip() if cv.scale is not None else " (ignored)"
            out.append(f"{f.name} = {raw}{scaled} ({kind})")
        else:
            out.append(f"{f.name} = {_value_text(f, raw)}")
    return out


def _wrap_notes(items: list[str], width: int = 80) -> list[str]:
    lines: list[str] = []
    for item in items:
        if lines and len(lines[-1]) + 2 + len(item) <= width:
            lines[-1] += "; " + item
        else:
            lines.append(item)
    return lines


def example_block(example: Any, spec: Any) -> str:
    """The annotated byte breakdown of one example packet, for a ```text block."""
    data = bytes.fromhex(example.hex)
    d = spec.direction(example.direction)
    pk = spec.packet
    lo, vo, oo, po = pk.length_offset, pk.version_offset, pk.order_offset, pk.payload_offset
    crc_size = pk.crc_size
    length = data[lo : lo + INT_TYPES[_LENGTH_TYPE][0]]
    order = data[oo]
    if order != example.order:
        raise ValueError(f"vector {example.id}: byte {oo} is 0x{order:02X}, but the vector's order is 0x{example.order:02X}")
    payload = data[po:-crc_size]
    cmd = next((c for c in spec.commands if c.order == order), None)
    rows: list[tuple[str, str, str]] = [
        ("header", hexbytes(data[: len(d.header)]), f"{d.name} packet"),
        ("length", hexbytes(length), f"S = {int.from_bytes(length, pk.byte_order)} bytes"),
        ("version", hexbytes(data[vo : vo + 1]), f"protocol version {data[vo]}"),
    ]
    for label, fr in (("main", d.main), ("sub", d.sub)):
        body = data[fr.offset : fr.offset + fr.size]
        if label == "sub" and not any(body):
            rows.append(("sub", f"00 x {fr.size}", f"{fr.place} all zero: no sub frame"))
            continue
        control = {}
        if cmd is not None and label == "main" and d.name == "host":
            control = {f"{axis}_control": (kind, spec.control_values[kind]) for axis, kind in cmd.control.items()}
        notes = _wrap_notes(_frame_values(fr, data, spec, control)) or ["all zero"]
        hexrows = [hexbytes(body[i : i + 16]) for i in range(0, len(body), 16)]
        rows.append((label, hexrows[0], f"{fr.place}, {fr.name}:"))
        for i in range(max(len(hexrows) - 1, len(notes))):
            rows.append(("", hexrows[i + 1] if i + 1 < len(hexrows) else "", "  " + notes[i] if i < len(notes) else ""))
    rows.append(("order", f"{order:02X}", f"0x{order:02X} {cmd.name if cmd else '(undefined)'}"))
    if d.name == "host":
        if payload:
            notes = _wrap_notes(decode_params(cmd, payload, spec) if cmd else ["undefined order"])
            rows.append(("params", hexbytes(payload), notes[0]))
            rows += [("", "", n) for n in notes[1:]]
        else:
            rows.append(("params", "-", "no parameters"))
    elif payload:
        rows.append(("state", hexbytes(payload), state_text(cmd, payload[0]) if cmd else "undefined order"))
    else:
        rows.append(("state", "-", "no execution state"))
    first = "high" if spec.crc.byte_order == "big" else "low"
    rows.append(("crc", hexbytes(data[-crc_size:]), f"{spec.crc.name} of bytes 0-{len(data) - crc_size - 1}, {first} byte first"))
    width = max(len(r[1]) for r in rows)
    return "\n".join(f"{label:<8}{hx:<{width}}  {note}".rstrip() for label, hx, note in rows)


def chunks(text: str, n: int) -> list[str]:
    return [text[i : i + n] for i in range(0, len(text), n)]


def previous(spec: Any, revisions: Any) -> Any:
    """The revision before `spec` (oldest first), or None."""
    docs = [r.meta.document_version for r in revisions]
    i = docs.index(spec.meta.document_version)
    return revisions[i - 1] if i > 0 else None


def fp(value: int) -> str:
    return f"{value:08x}"


def affects_link(where: str, spec: Any) -> str:
    """A link to the section that an erratum's `affects` entry (or an unknown note) names, if the revision has it."""
    head, _, rest = where.partition(".")
    item = rest.split(".")[0]
    if head == "errata":
        return f"[{code(where)}](#{anchor(item)})"
    exists = {
        "commands": {c.name for c in spec.commands},
        "enums": {e.name for e in spec.enums},
    }
    frames = {f.name: {x.name for x in f.fields} for f in spec.frames}
    if (head in exists and item not in exists[head]) or (head in frames and item and item not in frames[head]):
        return f"{code(where)} (not in this revision)"
    targets = {
        "commands": "cmd-" + item,
        "enums": "enum-" + item,
        "packet": "packet-layout",
        "crc": "crc",
        "gps_time": "gps-time",
        "control_values": "control-values",
        "support": "support-matrix",
        "transport": "transport",
        "camera_mask": "camera-mask",
        "attitude": "attitude",
    }
    target = targets.get(head, "frame-" + head)
    return f"[{code(where)}](#{anchor(target)})"


def model_list(models: Any) -> str:
    return ", ".join(m.model for m in models)


def support_of(spec: Any, cmd: Any) -> tuple[list[Any], list[Any], bool]:
    """(supported models, unsupported models, listed in the matrix) of `cmd`."""
    row = next((r for r in spec.support.rows if r.command.name == cmd.name), None)
    if row is None:
        return list(spec.support.models), [], False
    yes = [m for m, ok in zip(spec.support.models, row.supported, strict=True) if ok]
    no = [m for m, ok in zip(spec.support.models, row.supported, strict=True) if not ok]
    return yes, no, True


def inferred_cells(spec: Any) -> list[tuple[int, str, str, bool, str]]:
    """Numbered inferred cells in matrix order: (n, command, model, supported, reason)."""
    out: list[tuple[int, str, str, bool, str]] = []
    for row in spec.support.rows:
        for mdl, ok in zip(spec.support.models, row.supported, strict=True):
            if mdl.model in row.inferred:
                out.append((len(out) + 1, row.command.name, mdl.model, ok, row.inferred[mdl.model]))
    return out


def cell_mark(spec: Any, row: Any, model: Any) -> str:
    """One support-matrix cell: yes/no, with the number of its note when the reading is inferred."""
    i = list(spec.support.models).index(model)
    mark = "✓" if row.supported[i] else "–"
    if model.model in row.inferred:
        n = next(c[0] for c in inferred_cells(spec) if c[1] == row.command.name and c[2] == model.model)
        mark += f"<sup>\\*{n}</sup>"
    return mark


def group_changes(changes: Any) -> list[tuple[str, list[Any]]]:
    from generator.compat import KINDS

    return [(k, [c for c in changes if c.kind == k]) for k in KINDS]


def bit_span(b: Any) -> str:
    return f"B{b.lsb}" if b.width == 1 else f"B{b.lsb}-B{b.lsb + b.width - 1}"


def bit_mask(b: Any, f: Any) -> str:
    return f"0x{(b.mask << b.lsb):0{f.size * 2}X}"


FILTERS = {
    "md": md,
    "code": code,
    "anchor": anchor,
    "span": span,
    "nb": nb,
    "type_name": type_name,
    "notes": notes,
    "number": number,
    "eng": eng,
    "resolution": resolution,
    "unit": unit,
    "raw_range": raw_range,
    "type_limits_text": type_limits_text,
    "example_block": example_block,
    "example_version": example_version,
    "other_versions": other_versions,
    "shown_examples": shown_examples,
    "chunks": chunks,
    "previous": previous,
    "fp": fp,
    "affects_link": affects_link,
    "model_list": model_list,
    "support_of": support_of,
    "inferred_cells": inferred_cells,
    "cell_mark": cell_mark,
    "group_changes": group_changes,
    "bit_span": bit_span,
    "bit_mask": bit_mask,
    "state_text": state_text,
}
