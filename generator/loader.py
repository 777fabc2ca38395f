"""Load a spec file: JSON Schema first, then the checks a schema cannot express.

Every problem is reported as a SpecError carrying `file:line: message`.
The result is the typed model of generator/model.py.
"""

from __future__ import annotations

import json
from collections.abc import Iterable, Sequence
from pathlib import Path
from typing import Any

import jsonschema

from . import model as m
from .overlay import load_merged
from .yamlsrc import Located, Path_, SpecError

SCHEMA_FILE = Path(__file__).resolve().parent.parent / "spec" / "schema.json"


class SpecErrors(Exception):
    """All the problems found in one spec file."""

    def __init__(self, errors: list[SpecError]) -> None:
        super().__init__("\n".join(str(e) for e in errors))
        self.errors = errors


def load_spec(path: str | Path, display_name: str | None = None) -> m.Spec:
    return _load(Path(path), display_name)[1]


def load_revisions(paths: Sequence[str | Path], display_names: Sequence[str | None] | None = None) -> tuple[m.Spec, ...]:
    """Load the revisions of a spec set, oldest first, and check that they share the framing.

    Every revision has the framing of the newest (FRAMING: header bytes, the offsets of the
    length, version, order and payload, the length bounds, the sub-frame header and the CRC),
    because a stream parser finds a packet before it reads its version byte; an older revision
    that differs is reported at its own file and line.
    """
    names = list(display_names) if display_names is not None else [None] * len(paths)
    loaded = [_load(Path(p), n) for p, n in zip(paths, names, strict=True)]
    errors = _framing_across(loaded)
    if errors:
        raise SpecErrors(errors)
    return tuple(spec for _, spec in loaded)


def _load(path: Path, display_name: str | None) -> tuple[Located, m.Spec]:
    src = load_merged(path, display_name)
    schema_errors = _schema_errors(src)
    if schema_errors:
        raise SpecErrors(schema_errors)
    return src, _Builder(src).build()


# What every revision of a spec set shares with the newest: (place in the spec, its value in the model).
_PACKET_KEYS = ("byte_order", "length_offset", "version_offset", "order_offset", "payload_offset", "min_length", "max_length")
_CRC_KEYS = ("poly", "init", "reflect_in", "reflect_out", "xor_out", "byte_order", "covers")


def _framing(spec: m.Spec) -> list[tuple[Path_, object]]:
    pk, crc = spec.packet, spec.crc
    out: list[tuple[Path_, object]] = [(("packet", k), getattr(pk, k)) for k in _PACKET_KEYS]
    out += [
        (("packet", "sub_frame", "header_offset"), pk.sub_frame.header_offset),
        (("packet", "sub_frame", "header"), pk.sub_frame.header),
    ]
    for d in spec.directions:
        out += [(("packet", "directions", d.name, "header"), list(d.header)), (("packet", "directions", d.name, "payload"), d.payload)]
    out += [(("crc", k), getattr(crc, k)) for k in _CRC_KEYS]
    return out


def _framing_across(loaded: Sequence[tuple[Located, m.Spec]]) -> list[SpecError]:
    if not loaded:
        return []
    newest_src, newest = loaded[-1]
    reference = dict(_framing(newest))
    errors = []
    for src, spec in loaded[:-1]:
        for path, value in _framing(spec):
            if path in reference and value != reference[path]:
                where = ".".join(str(p) for p in path)
                errors.append(
                    src.error(
                        path,
                        f"{where} is {_shown(value)}, {newest_src.file} (the newest revision) has {_shown(reference[path])}:"
                        " every revision shares the framing (a stream parser finds a packet before it reads its version)",
                    )
                )
    return errors


def _shown(value: object) -> str:
    if isinstance(value, list):
        return "[" + ", ".join(f"0x{v:02X}" for v in value) + "]"
    if isinstance(value, int) and not isinstance(value, bool):
        return str(value)
    return repr(value)


# The CRC coverage every generated codec implements: the packet's bytes before the CRC field.
CRC_COVERS = "bytes 0 .. S-3"


def _unknown_notes(data: dict[str, Any]) -> tuple[tuple[str, str], ...]:
    """Every per-item `unknown` note (outside meta) as (dotted place, note): gcu_sub.pod_code, ..."""
    out: list[tuple[str, str]] = []

    def dotted(path: list[str]) -> str:
        if path[:1] == ["frames"]:
            path = path[1:]
        return ".".join(p for p in path if p not in ("fields", "params", "values"))

    def walk(node: Any, path: list[str]) -> None:
        if isinstance(node, dict):
            for key, value in node.items():
                if key == "unknown" and isinstance(value, str) and path[:1] != ["meta"]:
                    out.append((dotted(path), value))
                else:
                    walk(value, [*path, str(key)])
        elif isinstance(node, list):
            for i, item in enumerate(node):
                name = item.get("name", item.get("id", i)) if isinstance(item, dict) else i
                walk(item, [*path, str(name)])

    walk(data, [])
    return tuple(out)


_validators: dict[str, jsonschema.Draft202012Validator] = {}  # schema text -> its validator, made once per process


def _validator() -> jsonschema.Draft202012Validator:
    text = SCHEMA_FILE.read_text(encoding="utf-8")
    if text not in _validators:
        _validators.clear()
        _validators[text] = jsonschema.Draft202012Validator(json.loads(text))
    return _validators[text]


def _schema_errors(src: Located) -> list[SpecError]:
    validator = _validator()
    found = []
    for err in validator.iter_errors(src.data):
        path = tuple(err.absolute_path)
        if err.validator == "additionalProperties" and isinstance(err.instance, dict):
            allowed = set(err.schema.get("properties", {}))
            extra = [k for k in err.instance if k not in allowed]
            if extra:
                path = (*path, extra[0])  # point at the offending key, not at its object
        where = "/".join(str(p) for p in path) or "(top level)"
        message = err.message
        if err.validator == "oneOf" and err.context:
            message = "; ".join(sorted({c.message for c in err.context}))
        found.append(src.error(path, f"{where}: {message}"))
    found.sort(key=lambda e: e.line)
    return found


# ---- the plain sections, as the model's types (the schema has checked their shape) ----------


def _meta(d: dict[str, Any]) -> m.Meta:
    history = tuple(m.HistoryEntry(h["document_version"], h["protocol_version_name"], h["summary"], h.get("date")) for h in d["history"])
    unknowns = tuple(m.Unknown(u["about"], u["why"]) for u in d["unknowns"]) if "unknowns" in d else None
    return m.Meta(
        title=d["title"],
        vendor=d["vendor"],
        document_version=d["document_version"],
        document_date=d["document_date"],
        protocol_version=d["protocol_version"],
        protocol_version_name=d["protocol_version_name"],
        source=d["source"],
        history=history,
        unknowns=unknowns,
    )


def _packet(d: dict[str, Any]) -> m.Packet:
    sf = d["sub_frame"]
    return m.Packet(
        byte_order=d["byte_order"],
        length_offset=d["length_offset"],
        version_offset=d["version_offset"],
        order_offset=d["order_offset"],
        payload_offset=d["payload_offset"],
        min_length=d["min_length"],
        max_length=d["max_length"],
        sub_frame=m.SubFrame(sf["header_offset"], sf["header"], sf["absent"]),
    )


def _transport(d: dict[str, Any]) -> m.Transport:
    r, u, udp, tcp = d["rate_hz"], d["uart"], d["udp"], d["tcp"]
    return m.Transport(
        mode=d["mode"],
        doc=d["doc"],
        repeat_rule=d["repeat_rule"],
        rate_hz=m.RateHz(r["min"], r["max"], r.get("doc", "")),
        uart=m.Uart(u["level"], u["data_bits"], u["stop_bits"], u["parity"], u["duplex"], tuple(u["baud_rates"]), u.get("doc", "")),
        udp=m.Udp(udp["source_port"], udp["destination_port"], udp["destination"]),
        tcp=m.Tcp(tcp["role"], tcp["port"], tcp.get("doc", "")),
    )


def _control_value(d: dict[str, Any]) -> m.ControlValue:
    r = d.get("range")
    return m.ControlValue(d["doc"], None if r is None else (r[0], r[1]), d.get("scale"), d.get("unit", ""))


def _gps_time(d: dict[str, Any]) -> m.GpsTime:
    y, mo, day, h, mi, sec = d["gps_epoch"]
    return m.GpsTime(d["doc"], (y, mo, day, h, mi, sec), d["min_year"], d["max_year"], d["max_week"], d["seconds_per_week"])


class _Builder:
    def __init__(self, src: Located) -> None:
        self.src = src
        self.d: dict[str, Any] = src.data
        self.errors: list[SpecError] = []

    def fail(self, path: Path_, message: str) -> None:
        self.errors.append(self.src.error(path, message))

    def build(self) -> m.Spec:
        d = self.d
        crc = self.crc()
        enums = self.enums()
        errata = self.errata()
        erratum_ids = {e.id for e in errata}
        frames = tuple(self.frame(name, enums, erratum_ids) for name in d["frames"])
        frames_by_name = {f.name: f for f in frames}
        directions = self.directions(frames_by_name)
        commands = self.commands(enums, erratum_ids)
        support = self.support(enums, commands)
        self.type_names(enums, frames, commands)
        self.packet(commands)
        self.gps_time()
        attitude = self.attitude(frames_by_name) if "attitude" in d else None
        bits = [c["bit"] for c in d["camera_mask"]["cameras"]]
        if len(set(bits)) != len(bits):
            self.fail(("camera_mask", "cameras"), "camera_mask: a bit is listed twice")
        if self.errors:
            self.errors.sort(key=lambda e: e.line)
            raise SpecErrors(self.errors)
        return m.Spec(
            file=self.src.file,
            meta=_meta(d["meta"]),
            crc=crc,
            packet=_packet(d["packet"]),
            directions=directions,
            transport=_transport(d["transport"]),
            camera_mask=m.CameraMask(
                d["camera_mask"]["doc"], tuple(m.Camera(c["bit"], c["name"], c.get("doc", "")) for c in d["camera_mask"]["cameras"])
            ),
            control_values={k: _control_value(v) for k, v in d["control_values"].items()},
            enums=tuple(enums.values()),
            frames=frames,
            commands=commands,
            gps_time=_gps_time(d["gps_time"]),
            support=support,
            errata=errata,
            unknowns=_unknown_notes(d),
            attitude=attitude,
        )

    # ---- Appendix 4 ------------------------------------------------------
    def attitude(self, frames: dict[str, m.Frame]) -> m.Attitude:
        a = self.d["attitude"]
        path: Path_ = ("attitude",)
        axes = [i["axis"] for i in a["inputs"]]
        if sorted(axes) != ["x", "y", "z"]:
            self.fail(path + ("inputs",), "attitude: the inputs must be the x, y and z axes, once each")
        if sorted(a["rotation_order"]) != ["x", "y", "z"]:
            self.fail(path + ("rotation_order",), "attitude: the rotation order must name x, y and z once each")
        outputs = []
        scales = set()
        for i, o in enumerate(a["outputs"]):
            opath = path + ("outputs", i)
            frame_name, _, field_name = o["field"].partition(".")
            fr = frames.get(frame_name)
            fld = next((f for f in fr.fields if f.name == field_name), None) if fr else None
            if fld is None or fld.scale is None or fld.unit != "deg":
                self.fail(opath + ("field",), f"attitude: {o['field']} is not a frame field in degrees")
                continue
            scales.add(fld.scale)
            offset, wrap = o.get("offset", 0.0), o.get("wrap")
            offset_raw = round(offset / fld.scale)
            wrap_raw = None if wrap is None else round(wrap / fld.scale)
            inexact = abs(offset_raw * fld.scale - offset) > 1e-9
            if wrap is not None and wrap_raw is not None:
                inexact = inexact or abs(wrap_raw * fld.scale - wrap) > 1e-9
            if inexact:
                self.fail(opath, f"attitude: offset and wrap of {o['name']} must be whole raw units of {o['field']}")
            outputs.append(m.EulerOutput(o["name"], o["symbol"], o["field"], o["axis"], o["sign"], offset, wrap, offset_raw, wrap_raw))
        if len(scales) > 1:
            self.fail(path + ("outputs",), "attitude: the output fields must share one resolution")
        return m.Attitude(
            doc=a["doc"],
            mounting=tuple(a["mounting"]),
            rotation_order=tuple(a["rotation_order"]),
            inputs=tuple(m.AxisInput(i["axis"], i["symbol"], i.get("doc", "")) for i in a["inputs"]),
            outputs=tuple(outputs),
            formulas=tuple(a["formulas"]),
            assumptions=tuple(a["assumptions"]),
            scale=scales.pop() if len(scales) == 1 else 0.01,
            unknown=a.get("unknown", ""),
        )

    # ---- CRC -------------------------------------------------------------
    def crc(self) -> m.Crc:
        c = self.d["crc"]
        poly, init = c["poly"], c["init"]
        if c["reflect_in"] or c["reflect_out"]:
            self.fail(("crc", "reflect_in"), "reflected CRCs are not supported by the generated codecs")
        table = tuple(_crc_step(i << 8, poly, 8) for i in range(256))
        nibbles = tuple(_crc_step(i << 12, poly, 4) for i in range(16))
        if tuple(c["nibble_table"]) != nibbles:
            bad = next(i for i, (a, b) in enumerate(zip(c["nibble_table"], nibbles, strict=True)) if a != b)
            self.fail(
                ("crc", "nibble_table", bad),
                f"nibble_table[{bad}] is 0x{c['nibble_table'][bad]:04x}, poly 0x{poly:04x} gives 0x{nibbles[bad]:04x}",
            )
        check_data = b"123456789"
        bitwise = _crc_bitwise(check_data, poly, init) ^ c["xor_out"]
        nibble = _crc_nibble(check_data, c["nibble_table"], init) ^ c["xor_out"]
        if bitwise != c["check"]:
            self.fail(("crc", "check"), f"check is 0x{c['check']:04X}, the parameters give 0x{bitwise:04X}")
        elif nibble != c["check"]:
            self.fail(("crc", "nibble_table"), f"the document's nibble algorithm gives 0x{nibble:04X}, not check 0x{c['check']:04X}")
        if c["covers"] != CRC_COVERS:
            self.fail(("crc", "covers"), f"covers is {c['covers']!r}; the generated codecs implement {CRC_COVERS!r} only")
        return m.Crc(
            c["name"],
            poly,
            init,
            c["reflect_in"],
            c["reflect_out"],
            c["xor_out"],
            c["check"],
            c["byte_order"],
            tuple(c["nibble_table"]),
            table,
            c["covers"],
        )

    # ---- enums -----------------------------------------------------------
    def enums(self) -> dict[str, m.Enum]:
        out = {}
        for name, e in self.d["enums"].items():
            lo, hi = m.type_limits(e["type"])
            values = []
            seen_names: set[str] = set()
            seen_values: set[int] = set()
            for i, v in enumerate(e["values"]):
                path = ("enums", name, "values", i)
                if v["name"] in seen_names:
                    self.fail(path + ("name",), f"enum {name}: duplicate name {v['name']!r}")
                if v["value"] in seen_values:
                    self.fail(path + ("value",), f"enum {name}: duplicate value {v['value']}")
                if not lo <= v["value"] <= hi:
                    self.fail(path + ("value",), f"enum {name}: value {v['value']} does not fit {e['type']}")
                seen_names.add(v["name"])
                seen_values.add(v["value"])
                values.append(m.EnumValue(v["name"], v["value"], v.get("doc", ""), v.get("model", "")))
            out[name] = m.Enum(name, e["type"], tuple(values), e.get("doc", ""))
        return out

    # ---- frames and parameters -------------------------------------------
    def field(
        self, raw: dict[str, Any], path: Path_, enums: dict[str, m.Enum], erratum_ids: set[str], offset: int, what: str, param: bool = False
    ) -> m.Field:
        ftype = raw["type"]
        name = raw.get("name", "")
        if ftype == "bytes":
            if "size" not in raw:
                self.fail(path + ("type",), f"{what}: a bytes field needs a size")
            size = raw.get("size", 1)
            for key in ("range", "scale", "enum", "bits", "const"):
                if key in raw:
                    self.fail(path + (key,), f"{what}: a bytes field cannot have {key}")
            limits = (0, 0)
        else:
            size = m.INT_TYPES[ftype][0]
            if "size" in raw and raw["size"] != size:
                self.fail(path + ("size",), f"{what}: size {raw['size']} does not match type {ftype} ({size} bytes)")
            limits = m.type_limits(ftype)
        ranges = self.ranges(raw, path, limits, what) if ftype != "bytes" else ()
        enum = None
        if "enum" in raw:
            enum = enums.get(raw["enum"])
            if enum is None:
                self.fail(path + ("enum",), f"{what}: unknown enum {raw['enum']!r}")
            elif enum.type != ftype:
                self.fail(path + ("enum",), f"{what}: enum {enum.name} is {enum.type}, the field is {ftype}")
        bits = self.bits(raw, path, ftype, what) if "bits" in raw else ()
        const = raw.get("const")
        if const is not None and not limits[0] <= const <= limits[1]:
            self.fail(path + ("const",), f"{what}: constant {const} does not fit {ftype}")
        erratum = raw.get("erratum", "")
        if erratum and erratum not in erratum_ids:
            self.fail(path + ("erratum",), f"{what}: unknown erratum {erratum!r}")
        range_source = raw.get("range_source", "")
        documented: tuple[tuple[int, int], ...] = ()
        if range_source:
            if "range" not in raw:
                self.fail(path + ("range_source",), f"{what}: range_source without a range")
            elif param:
                # a parameter range is enforced by every codec: one the document does not state is documentation only
                documented, ranges = ranges, (limits,)
        return m.Field(
            name=name,
            offset=offset,
            type=ftype,
            size=size,
            doc=raw.get("doc", ""),
            ranges=ranges,
            scale=raw.get("scale"),
            unit=raw.get("unit", ""),
            enum=enum,
            bits=bits,
            reserved=raw.get("reserved", False),
            const=const,
            camera_mask=raw.get("camera_mask", False),
            erratum=erratum,
            range_source=range_source,
            documented_ranges=documented,
        )

    def ranges(self, raw: dict[str, Any], path: Path_, limits: tuple[int, int], what: str) -> tuple[tuple[int, int], ...]:
        r = raw.get("range")
        if r is None:
            return (limits,)
        intervals = [tuple(r)] if isinstance(r[0], int) else [tuple(i) for i in r]
        prev_hi = None
        for lo, hi in intervals:
            if lo > hi:
                self.fail(path + ("range",), f"{what}: range [{lo}, {hi}] is empty")
            if lo < limits[0] or hi > limits[1]:
                self.fail(path + ("range",), f"{what}: range [{lo}, {hi}] does not fit {raw['type']} [{limits[0]}, {limits[1]}]")
            if prev_hi is not None and lo <= prev_hi:
                self.fail(path + ("range",), f"{what}: range intervals must be sorted and disjoint")
            prev_hi = hi
        return tuple((int(lo), int(hi)) for lo, hi in intervals)

    def bits(self, raw: dict[str, Any], path: Path_, ftype: str, what: str) -> tuple[m.Bit, ...]:
        if ftype == "bytes" or m.INT_TYPES[ftype][1]:
            self.fail(path + ("type",), f"{what}: bitfields must be unsigned integers, not {ftype}")
            return ()
        nbits = m.INT_TYPES[ftype][0] * 8
        used = [""] * nbits
        bits: list[m.Bit] = []
        for i, b in enumerate(raw["bits"]):
            bpath = path + ("bits", i)
            width = b.get("width", 1)
            if b["lsb"] + width > nbits:
                self.fail(bpath, f"{what}: bit {b['name']} (bits {b['lsb']}..{b['lsb'] + width - 1}) does not fit {ftype}")
                continue
            for n in range(b["lsb"], b["lsb"] + width):
                if used[n]:
                    self.fail(bpath, f"{what}: bit {b['name']} overlaps {used[n]} at bit {n}")
                    break
                used[n] = b["name"]
            if b["name"] in {x.name for x in bits}:
                self.fail(bpath + ("name",), f"{what}: duplicate bit name {b['name']!r}")
            bits.append(m.Bit(b["name"], b["lsb"], width, b.get("reserved", False), b.get("doc", "")))
        missing = [n for n in range(nbits) if not used[n]]
        if missing:
            self.fail(path + ("bits",), f"{what}: bits {missing} are not described (name reserved bits explicitly)")
        return tuple(sorted(bits, key=lambda x: x.lsb))

    def frame(self, name: str, enums: dict[str, m.Enum], erratum_ids: set[str]) -> m.Frame:
        f = self.d["frames"][name]
        path: Path_ = ("frames", name)
        if f["size"] != 32:
            self.fail(path + ("size",), f"frame {name}: size is {f['size']}, every frame is 32 bytes")
        fields = []
        cursor = f["offset"]
        names: set[str] = set()
        for i, raw in enumerate(f["fields"]):
            fpath = path + ("fields", i)
            what = f"{name}.{raw['name']}"
            if raw["name"] in names:
                self.fail(fpath + ("name",), f"{what}: duplicate field name")
            names.add(raw["name"])
            if raw["offset"] > cursor:
                self.fail(
                    fpath + ("offset",),
                    f"{what}: gap before offset {raw['offset']} (bytes {cursor}..{raw['offset'] - 1} are not described)",
                )
            elif raw["offset"] < cursor:
                self.fail(fpath + ("offset",), f"{what}: offset {raw['offset']} overlaps the previous field, which ends at {cursor - 1}")
            fld = self.field(raw, fpath, enums, erratum_ids, raw["offset"], what)
            if "const" in raw:
                self.fail(fpath + ("const",), f"{what}: frame fields cannot be constants")
            fields.append(fld)
            cursor = raw["offset"] + fld.size
        end = f["offset"] + f["size"]
        if cursor != end:
            last_raw = f["fields"][-1]
            last: Path_ = (*path, "fields", len(f["fields"]) - 1, "size" if "size" in last_raw else "type")
            self.fail(last, f"frame {name}: fields end at byte {cursor - 1}, the frame ends at {end - 1}")
        return m.Frame(name, f["direction"], f["role"], f["offset"], f["size"], tuple(fields), f.get("doc", ""))

    def directions(self, frames: dict[str, m.Frame]) -> tuple[m.Direction, ...]:
        out = []
        pk = self.d["packet"]
        for dname, dd in pk["directions"].items():
            path: Path_ = ("packet", "directions", dname)
            chosen = {}
            for role, offset in (("main", pk["version_offset"] + 1), ("sub", pk["sub_frame"]["header_offset"])):
                fr = frames.get(dd[role])
                if fr is None:
                    self.fail(path + (role,), f"direction {dname}: unknown frame {dd[role]!r}")
                    continue
                if fr.direction != dname or fr.role != role:
                    self.fail(path + (role,), f"direction {dname}: frame {fr.name} is the {fr.direction} {fr.role} frame")
                if fr.offset != offset:
                    self.fail(("frames", fr.name, "offset"), f"frame {fr.name}: offset {fr.offset}, the {role} frame starts at {offset}")
                chosen[role] = fr
            if len(chosen) == 2:
                out.append(
                    m.Direction(dname, (dd["header"][0], dd["header"][1]), chosen["main"], chosen["sub"], dd["payload"], dd.get("doc", ""))
                )
        headers = [d["header"][0] for d in pk["directions"].values()]
        if len(set(headers)) != len(headers):
            self.fail(("packet", "directions"), "the directions' first header bytes must differ")
        return tuple(out)

    # ---- commands --------------------------------------------------------
    def commands(self, enums: dict[str, m.Enum], erratum_ids: set[str]) -> tuple[m.Command, ...]:
        out = []
        orders: dict[int, str] = {}
        names: set[str] = set()
        modes = {v.name for v in enums["pod_mode"].values} if "pod_mode" in enums else set()
        for i, c in enumerate(self.d["commands"]):
            path: Path_ = ("commands", i)
            if c["order"] in orders:
                self.fail(path + ("order",), f"command {c['name']}: order 0x{c['order']:02X} is already {orders[c['order']]}")
            orders[c["order"]] = c["name"]
            if c["name"] in names:
                self.fail(path + ("name",), f"duplicate command name {c['name']!r}")
            names.add(c["name"])
            params = []
            offset = 0
            pnames: set[str] = set()
            for j, p in enumerate(c["params"]):
                ppath = path + ("params", j)
                what = f"command {c['name']} parameter {p.get('name', f'#{j}')}"
                if "name" in p:
                    if p["name"] in pnames:
                        self.fail(ppath + ("name",), f"{what}: duplicate parameter name")
                    pnames.add(p["name"])
                fld = self.field(p, ppath, enums, erratum_ids, offset, what, param=True)
                params.append(fld)
                offset += fld.size
            states: list[m.State] = []
            svalues: set[int] = set()
            for j, s in enumerate(c["states"]):
                if s["value"] in svalues or s["name"] in {x.name for x in states}:
                    self.fail(path + ("states", j), f"command {c['name']}: duplicate execution state {s['name']}/{s['value']}")
                svalues.add(s["value"])
                states.append(m.State(s["name"], s["value"], s.get("doc", "")))
            if c.get("enters_mode") and c["enters_mode"] not in modes:
                self.fail(path + ("enters_mode",), f"command {c['name']}: unknown pod mode {c['enters_mode']!r}")
            if c.get("erratum") and c["erratum"] not in erratum_ids:
                self.fail(path + ("erratum",), f"command {c['name']}: unknown erratum {c['erratum']!r}")
            out.append(
                m.Command(
                    name=c["name"],
                    order=c["order"],
                    group=c["group"],
                    title=c["title"],
                    params=tuple(params),
                    states=tuple(states),
                    failed_cameras=c.get("failed_cameras", False),
                    doc=c.get("doc", ""),
                    enters_mode=c.get("enters_mode", ""),
                    control=dict(c.get("control", {})),
                    erratum=c.get("erratum", ""),
                )
            )
        return tuple(out)

    def type_names(self, enums: dict[str, m.Enum], frames: tuple[m.Frame, ...], commands: tuple[m.Command, ...]) -> None:
        """Enums, frames and commands all become types: their names must not collide."""
        owner: dict[str, str] = {}
        named: list[tuple[str, Path_]] = [(e, ("enums", e)) for e in enums]
        named += [(f.name, ("frames", f.name)) for f in frames]
        named += [(c.name, ("commands", i, "name")) for i, c in enumerate(commands)]
        for name, path in named:
            if name in owner:
                self.fail(path, f"name {name!r} is used by both {owner[name]} and {path[0]}: every language makes a type of each")
            owner.setdefault(name, str(path[0]))

    def packet(self, commands: Iterable[m.Command]) -> None:
        """The framing invariants every codec relies on: the parts of a packet follow each other without gap or overlap.

        header (2 bytes) | length S (u16) | version (1) | main frame | sub frame (header byte first) | order (1) |
        payload | CRC (2 bytes, the last), and the payload's length fits one byte.
        """
        pk = self.d["packet"]
        header_size = 2  # spec/schema.json: a direction's header is two bytes
        if pk["length_offset"] != header_size:
            self.fail(
                ("packet", "length_offset"),
                f"length_offset is {pk['length_offset']}: the length (u16) follows the {header_size} header bytes, at {header_size}",
            )
        elif pk["version_offset"] != pk["length_offset"] + 2:
            self.fail(
                ("packet", "version_offset"),
                f"version_offset is {pk['version_offset']}: the version byte follows the length, at {pk['length_offset'] + 2}",
            )
        main_size = next((self.d["frames"][d["main"]]["size"] for d in pk["directions"].values() if d["main"] in self.d["frames"]), 32)
        if pk["sub_frame"]["header_offset"] != pk["version_offset"] + 1 + main_size:
            self.fail(
                ("packet", "sub_frame", "header_offset"),
                f"sub_frame.header_offset is {pk['sub_frame']['header_offset']}: the sub frame follows the main frame"
                f" (bytes {pk['version_offset'] + 1}-{pk['version_offset'] + main_size}), at {pk['version_offset'] + 1 + main_size}",
            )
        if pk["sub_frame"]["header"] == 0:
            self.fail(("packet", "sub_frame", "header"), "sub_frame.header is 0x00: an all-zero sub frame means that there is none")
        if pk["max_length"] - pk["min_length"] > 255:
            self.fail(
                ("packet", "max_length"),
                f"max_length {pk['max_length']} allows {pk['max_length'] - pk['min_length']} payload bytes;"
                " the codecs keep the payload length in one byte (at most 255)",
            )
        if self.d["crc"]["byte_order"] != "big":
            self.fail(
                ("crc", "byte_order"),
                f"crc.byte_order is {self.d['crc']['byte_order']}: the generated codecs send the CRC high byte first (big)",
            )
        if pk["min_length"] != pk["payload_offset"] + 2:
            self.fail(("packet", "min_length"), f"min_length must be payload_offset + 2 CRC bytes = {pk['payload_offset'] + 2}")
        if pk["order_offset"] != pk["sub_frame"]["header_offset"] + 32 or pk["payload_offset"] != pk["order_offset"] + 1:
            self.fail(("packet", "order_offset"), "the order byte must follow the sub frame and precede the payload")
        longest = max((c.param_size for c in commands), default=0)
        if pk["max_length"] < pk["min_length"] + longest:
            self.fail(
                ("packet", "max_length"), f"max_length {pk['max_length']} is below the longest command ({pk['min_length'] + longest})"
            )

    def gps_time(self) -> None:
        g = self.d["gps_time"]
        if g["min_year"] > g["max_year"]:
            self.fail(("gps_time", "min_year"), "min_year is after max_year")

    # ---- support matrix --------------------------------------------------
    def support(self, enums: dict[str, m.Enum], commands: tuple[m.Command, ...]) -> m.Support:
        s = self.d["support"]
        by_model = {v.model: v for v in enums["pod_code"].values} if "pod_code" in enums else {}
        models = []
        for i, name in enumerate(s["models"]):
            v = by_model.get(name)
            if v is None:
                self.fail(("support", "models", i), f"support: unknown model {name!r} (not in enum pod_code)")
            else:
                models.append(v)
        if len({v.value for v in models}) != len(models):
            self.fail(("support", "models"), "support: a model is listed twice")
        by_name = {c.name: c for c in commands}
        rows = []
        for cname, row in s["matrix"].items():
            path: Path_ = ("support", "matrix", cname)
            cmd = by_name.get(cname)
            if cmd is None:
                self.fail(path, f"support: unknown command {cname!r}")
                continue
            cells = row["cells"].split()
            if len(cells) != len(s["models"]):
                self.fail(path + ("cells",), f"support: {cname} has {len(cells)} cells for {len(s['models'])} models")
                continue
            for model in row.get("inferred", {}):
                if model not in s["models"]:
                    self.fail(path + ("inferred", model), f"support: inferred cell names unknown model {model!r}")
            rows.append(m.SupportRow(cmd, tuple(c == "Y" for c in cells), dict(row.get("inferred", {}))))
        return m.Support(s["rule"], s["reading_rule"], tuple(models), tuple(rows))

    def errata(self) -> tuple[m.Erratum, ...]:
        out = []
        seen: set[str] = set()
        for i, e in enumerate(self.d["errata"]):
            if e["id"] in seen:
                self.fail(("errata", i, "id"), f"duplicate erratum id {e['id']}")
            seen.add(e["id"])
            out.append(
                m.Erratum(
                    e["id"],
                    e["kind"],
                    e["title"],
                    tuple((r["source"], r["says"]) for r in e["readings"]),
                    e["evidence"],
                    e["resolution"],
                    tuple(e["affects"]),
                    e.get("unknown", ""),
                )
            )
        return tuple(out)


def _crc_step(reg: int, poly: int, nbits: int) -> int:
    for _ in range(nbits):
        reg = ((reg << 1) ^ poly) if reg & 0x8000 else reg << 1
        reg &= 0xFFFF
    return reg


def _crc_bitwise(data: bytes, poly: int, init: int) -> int:
    reg = init
    for byte in data:
        reg = _crc_step(reg ^ (byte << 8), poly, 8)
    return reg


def _crc_nibble(data: bytes, table: list[int], init: int) -> int:
    """The document's CalculateCrc16, one nibble at a time."""
    crc = init
    for byte in data:
        da = crc >> 12
        crc = (crc << 4) & 0xFFFF
        crc ^= table[da ^ (byte >> 4)]
        da = crc >> 12
        crc = (crc << 4) & 0xFFFF
        crc ^= table[da ^ (byte & 0x0F)]
    return crc
