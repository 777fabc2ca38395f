"""The typed model: the spec's plain sections as types, and the one rule of "the same layout".

The layout rule (generator/model.py same_layout) is what C's shared V0.1 types, sigrok's shared
frame tables, the wire fingerprints and the release digest all rest on; these tests pin what it
compares and what it leaves out.
"""

from __future__ import annotations

import dataclasses
import json
import re
from pathlib import Path

import pytest

from generator import compat
from generator import model as m
from generator.loader import load_revisions, load_spec
from generator.render import Language, _language_filters, render

ROOT = Path(__file__).resolve().parent.parent
REVISIONS = load_revisions([ROOT / "spec" / f"gcu-v{v}.yaml" for v in ("2.0.2", "2.0.5", "2.0.6")])
V01, NEWEST = m.protocols(REVISIONS)


def frame(spec: m.Spec, name: str) -> m.Frame:
    return next(fr for fr in spec.frames if fr.name == name)


def field(fr: m.Frame, name: str) -> m.Field:
    return next(f for f in fr.fields if f.name == name)


def test_the_plain_sections_are_typed() -> None:
    spec = NEWEST
    assert isinstance(spec.meta, m.Meta) and spec.meta.unknowns is None
    assert V01.meta.unknowns and all(isinstance(u, m.Unknown) and u.about and u.why for u in V01.meta.unknowns)
    assert isinstance(spec.packet, m.Packet) and isinstance(spec.packet.sub_frame, m.SubFrame)
    assert spec.packet.crc_size == 2  # the document: CRC in the last two bytes, S-2 and S-1
    assert isinstance(spec.transport.udp, m.Udp) and isinstance(spec.transport.uart.baud_rates, tuple)
    assert [c.bit for c in spec.camera_mask.cameras] == list(range(8))
    assert spec.control_values["invalid"] == m.ControlValue(spec.control_values["invalid"].doc)  # no range, scale or unit
    assert spec.control_values["euler_angle"].range == (-18000, 18000)
    # frozen: a template or filter cannot change the model it renders
    with pytest.raises(dataclasses.FrozenInstanceError):
        spec.packet.min_length = 0  # type: ignore[misc]


def test_the_gps_epoch_in_unix_seconds() -> None:
    # 1980-01-06 00:00:00 UTC is 315964800 s after 1970-01-01 (the GPS epoch, as every GNSS library has it)
    assert NEWEST.gps_time.epoch_seconds == 315_964_800 == m.epoch_seconds((1980, 1, 6, 0, 0, 0))


def test_field_limits_span_and_struct_format() -> None:
    main = frame(NEWEST, "host_main")
    roll = field(main, "roll_control")
    assert (roll.type, roll.min, roll.max, roll.span, roll.struct_format) == ("s16", -32768, 32767, "5-6", "h")
    one = next(f for f in main.fields if f.size == 1 and not f.is_bytes)
    assert one.span == str(one.offset) and one.struct_format in ("B", "b")
    run = next(f for fr in NEWEST.frames for f in fr.fields if f.is_bytes)
    assert (run.min, run.max, run.struct_format) == (0, 255, f"{run.size}s")
    assert [m.storage_type(w) for w in (1, 8, 9, 16, 17, 32)] == ["u8", "u8", "u16", "u16", "u32", "u32"]
    assert {t: m.type_limits(t) for t in ("u8", "s8", "u32")} == {"u8": (0, 255), "s8": (-128, 127), "u32": (0, 4294967295)}


def test_the_same_layout_in_two_protocol_versions() -> None:
    # what the document's history says: the host frames did not change from V0.1 to V0.2, the GCU frames did
    assert [fr.name for fr in V01.frames if NEWEST.frame_like(fr)] == ["host_main", "host_sub"]
    assert NEWEST.frame_like(frame(V01, "gcu_main")) is None
    # V0.1's camera_status has the bits of V0.2's pod_status (renamed in V2.0.5): one bitfield type
    like = NEWEST.bitfield_like(field(frame(V01, "gcu_main"), "camera_status"))
    assert like is not None and (like[0].name, like[1].name) == ("gcu_main", "pod_status")
    zoom = NEWEST.command_like(V01.command("zoom_to"))
    assert zoom is not None and zoom.name == "zoom_to"
    assert NEWEST.command_like(V01.command("null")) is None  # no parameters: nothing to share


def test_documentation_is_not_layout_but_everything_else_is() -> None:
    f = field(frame(NEWEST, "host_main"), "roll_control")
    assert m.same_layout(f, dataclasses.replace(f, doc="another description", erratum="E-X", range_source="a guess"))
    for change in ({"scale": 0.1}, {"unit": "rad"}, {"name": "roll"}, {"offset": 7}, {"camera_mask": True}):
        assert not m.same_layout(f, dataclasses.replace(f, **change)), change  # type: ignore[arg-type]
    fr = frame(NEWEST, "host_main")
    renamed = dataclasses.replace(fr, name="other", doc="")
    assert m.same_layout(fr, renamed)  # a frame's name and description are not its layout
    rescaled = dataclasses.replace(fr, fields=(dataclasses.replace(fr.fields[0], scale=0.5), *fr.fields[1:]))
    assert not m.same_layout(fr, rescaled)


def test_what_decode_accepts_is_a_command_s_layout_not_a_frame_s() -> None:
    """Decoders enforce parameter ranges and enum values; a frame field's are documentation."""
    fr = frame(NEWEST, "host_main")
    narrowed = dataclasses.replace(fr, fields=(dataclasses.replace(fr.fields[0], ranges=((0, 1),)), *fr.fields[1:]))
    assert m.same_layout(fr, narrowed)
    cmd = next(c for c in NEWEST.commands_by_order if any(p.enum for p in c.params) and any(p.checked_ranges for p in c.params))
    i = next(i for i, p in enumerate(cmd.params) if p.checked_ranges)
    p = cmd.params[i]
    narrower = dataclasses.replace(cmd, params=(*cmd.params[:i], dataclasses.replace(p, ranges=((p.min, p.min),)), *cmd.params[i + 1 :]))
    assert not m.same_layout(cmd, narrower)
    j = next(j for j, q in enumerate(cmd.params) if q.enum)
    q = cmd.params[j]
    assert q.enum is not None
    fewer = dataclasses.replace(q.enum, values=q.enum.values[:-1])
    assert not m.same_layout(
        cmd, dataclasses.replace(cmd, params=(*cmd.params[:j], dataclasses.replace(q, enum=fewer), *cmd.params[j + 1 :]))
    )
    # the names of an enum's values are the enum's layout; the field only names the enum
    renamed = dataclasses.replace(q.enum, values=tuple(dataclasses.replace(v, name=v.name + "_x") for v in q.enum.values))
    assert m.same_layout(q, dataclasses.replace(q, enum=renamed)) and renamed.layout != q.enum.layout
    assert renamed.accepted == q.enum.accepted  # a check of either accepts the same values


def test_the_same_type_in_two_protocol_versions() -> None:
    """What a typed API shares (Spec.enum_like, frame_same, bitfield_same, command_same): the same
    layout, and also the names a class carries, an enum's member names and a frame's documented ranges."""
    assert [e.name for e in V01.enums if not NEWEST.enum_like(e)] == ["pod_mode"]  # V0.1 has fpv (0x10)
    assert NEWEST.enum_like(V01.enum("sub_request")) is NEWEST.enum("sub_request")
    assert [fr.name for fr in V01.frames if NEWEST.frame_same(fr)] == ["host_main", "host_sub"]
    host_main = frame(V01, "host_main")
    assert NEWEST.frame_same(host_main) is frame(NEWEST, "host_main")
    # the same layout, but strict encoding checks documented ranges: not the same class
    narrowed = dataclasses.replace(host_main, fields=(dataclasses.replace(host_main.fields[0], ranges=((0, 1),)), *host_main.fields[1:]))
    assert NEWEST.frame_like(narrowed) is not None and NEWEST.frame_same(narrowed) is None
    assert NEWEST.frame_same(dataclasses.replace(host_main, name="host_other")) is None  # the class is named after it
    # an enum field whose enum names its values otherwise: a decoded value would change its name
    i, f = next((i, f) for i, f in enumerate(host_main.fields) if f.enum)
    assert f.enum is not None
    renamed = dataclasses.replace(f.enum, values=tuple(dataclasses.replace(v, name=v.name + "_x") for v in f.enum.values))
    other = dataclasses.replace(host_main, fields=(*host_main.fields[:i], dataclasses.replace(f, enum=renamed), *host_main.fields[i + 1 :]))
    assert NEWEST.frame_like(other) is not None and NEWEST.enum_like(renamed) is None and NEWEST.frame_same(other) is None
    # a bitfield renamed in V2.0.5 has the same bits (bitfield_like) but another class name
    status = field(frame(V01, "gcu_main"), "camera_status")
    assert NEWEST.bitfield_like(status) is not None and NEWEST.bitfield_same(frame(V01, "gcu_main"), status) is None
    assert NEWEST.bitfield_same(host_main, field(host_main, "status")) is field(frame(NEWEST, "host_main"), "status")
    # commands: the same name, order and parameters; one without parameters too
    assert NEWEST.command_same(V01.command("null")) is NEWEST.command("null")
    assert NEWEST.command_same(V01.command("zoom_to")) is NEWEST.command("zoom_to")
    assert NEWEST.command("fpv").order != V01.command("fpv").order and NEWEST.command_same(V01.command("fpv")) is None
    assert compat.command_fingerprint(V01.command("zoom_to")) == compat.command_fingerprint(NEWEST.command("zoom_to"))
    track = V01.command("track")
    j, q = next((j, q) for j, q in enumerate(track.params) if q.enum)
    assert q.enum is not None
    renamed_q = dataclasses.replace(q.enum, values=tuple(dataclasses.replace(v, name=v.name + "_x") for v in q.enum.values))
    other_track = dataclasses.replace(track, params=(*track.params[:j], dataclasses.replace(q, enum=renamed_q), *track.params[j + 1 :]))
    assert m.same_layout(other_track, NEWEST.command("track")) and NEWEST.command_same(other_track) is None


def test_what_an_older_version_shares_is_the_rules_partition() -> None:
    """Spec.sharing, which the Python, Rust and TypeScript view models read: the rules above applied
    to each enum, frame, bitfield of a frame not shared whole, and command; nothing for a version itself."""
    share = NEWEST.sharing(V01)
    assert [e.name for e in share.enums] == [e.name for e in V01.enums if e.name != "pod_mode"]
    assert [fr.name for fr in share.frames] == ["host_main", "host_sub"]
    assert share.bits == tuple((fr, f) for fr in V01.frames if fr.name.startswith("gcu") for f in fr.fields if NEWEST.bitfield_same(fr, f))
    assert [c.name for c in share.commands] == [c.name for c in V01.commands if NEWEST.command_same(c)]
    assert "null" in [c.name for c in share.commands] and "fpv" not in [c.name for c in share.commands]
    assert share.models is ([v.model for v in V01.enum("pod_code").values] == [v.model for v in NEWEST.enum("pod_code").values])
    assert NEWEST.sharing(NEWEST) == m.Sharing((), (), (), (), False)


def test_the_python_package_shares_what_the_rule_shares() -> None:
    """xfgcu.v0_1 holds V0.2's class exactly where the model says it is the same, and its own elsewhere."""
    import xfgcu.v0_1 as old
    import xfgcu.v0_2 as new

    def camel(name: str) -> str:
        return "".join(part.capitalize() for part in name.split("_"))

    for e in V01.enums:
        assert (getattr(old.enums, camel(e.name)) is getattr(new.enums, camel(e.name), None)) == bool(NEWEST.enum_like(e)), e.name
    for fr in V01.frames:
        assert (getattr(old.frames, camel(fr.name)) is getattr(new.frames, camel(fr.name), None)) == bool(NEWEST.frame_same(fr)), fr.name
        for f in fr.fields:
            if f.bits:
                cls = camel(fr.name) + camel(f.name)
                assert (getattr(old.frames, cls) is getattr(new.frames, cls, None)) == bool(NEWEST.bitfield_same(fr, f)), cls
    for c in V01.commands:
        assert (old.COMMANDS[c.order] is new.COMMANDS.get(c.order)) == bool(NEWEST.command_same(c)), c.name
    # the tables stay each version's own: V0.1's fpv is 0x10, V0.2's is 0x1C
    assert old.Order is not new.Order and old.COMMANDS is not new.COMMANDS and old.Feedback is not new.Feedback
    assert old.COMMANDS[0x10].NAME == "fpv" and new.COMMANDS[0x1C].NAME == "fpv" and new.COMMANDS.get(0x10) is not old.COMMANDS[0x10]
    assert old.enums.PodMode(0x10).name == "FPV" and new.enums.PodMode(0x10).name != "FPV"


def test_the_targets_and_compat_use_the_rule() -> None:
    c = _language_filters(Language("c"))
    for fr in V01.frames:
        assert c["twin_frame"](fr, NEWEST) is NEWEST.frame_like(fr)
    for cmd in V01.commands:
        assert c["twin_command"](cmd, NEWEST) is NEWEST.command_like(cmd)
    tables = _language_filters(Language("sigrok"))["frame_tables"](m.protocols(REVISIONS))
    assert tables.const(1, "host_main") == tables.const(2, "host_main") == "HOST_MAIN"
    assert tables.const(1, "gcu_main") != tables.const(2, "gcu_main")
    # a fingerprint is a hash of the layout: a documentation edit keeps it, a layout edit does not
    track = NEWEST.command("track")
    docs_only = dataclasses.replace(track, doc="x", params=tuple(dataclasses.replace(p, doc="y") for p in track.params))
    assert compat.command_fingerprint(docs_only) == compat.command_fingerprint(track)
    i = track.params.index(track.named_params[0])
    narrower = dataclasses.replace(track.params[i], ranges=((1, 2),))
    assert narrower.ranges != track.params[i].ranges
    other = dataclasses.replace(track, params=(*track.params[:i], narrower, *track.params[i + 1 :]))
    assert compat.command_fingerprint(other) != compat.command_fingerprint(track)


def test_a_spec_loaded_alone_equals_the_one_of_the_set() -> None:
    assert load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml").meta == NEWEST.meta


def test_the_field_caption_is_what_the_python_and_typescript_codecs_write() -> None:
    """Field.caption is the head of the field descriptions of the targets (their macros write it
    today; this pins that the model's text is theirs, so that they can print it instead)."""

    def python_of(p: m.Spec) -> str:
        name = p.meta.protocol_version_name.lower().replace(".", "_")
        return " ".join((ROOT / "generated" / "python" / "xfgcu" / name / "frames.py").read_text(encoding="utf-8").split())

    def typescript_of(p: m.Spec) -> str:
        name = p.meta.protocol_version_name.lower().replace(".", "_")
        return " ".join((ROOT / "generated" / "typescript" / "src" / name / "frames.ts").read_text(encoding="utf-8").split())

    for p in m.protocols(REVISIONS):
        name = p.meta.protocol_version_name.lower().replace(".", "_")
        for fr in p.frames:
            # an older frame that the newest version has the same (Spec.frame_same) is the newest's
            # class (Python) or interface (TypeScript, re-exported), written there
            owner = NEWEST if p is not NEWEST and NEWEST.frame_same(fr) else p
            python, typescript = python_of(owner), typescript_of(owner)
            for f in fr.fields:
                assert f'"""{f.caption}. ' in python, (name, fr.name, f.name, f.caption)
                assert f"/** {f.caption}" in typescript, (name, fr.name, f.name, f.caption)
    lat = field(frame(NEWEST, "host_sub"), "carrier_lat")
    assert lat.caption == "Bytes 42-45, s32, resolution 1e-07 deg, range [-900000000, 900000000]"


def test_an_optional_doc_the_spec_leaves_out_is_empty(tmp_path: Path) -> None:
    """spec/schema.json leaves transport.rate_hz.doc, uart.doc and tcp.doc optional: the model gives "",
    and the reference page renders."""
    minimal = ROOT / "tests" / "fixtures" / "specs" / "minimal.yaml"
    edits = ("transport/rate_hz/doc", "transport/uart/doc", "transport/tcp/doc")
    path = tmp_path / "no-transport-docs.yaml"
    path.write_text(f"extends: {json.dumps(str(minimal))}\npatch:\n" + "".join(f"  - {{op: remove, at: {e}}}\n" for e in edits))
    spec = load_spec(path)
    assert (spec.transport.rate_hz.doc, spec.transport.uart.doc, spec.transport.tcp.doc) == ("", "", "")
    render(spec, "docs", tmp_path / "out", (spec,), None, None)
    page = (tmp_path / "out" / "docs" / f"gcu-v{spec.meta.document_version}.md").read_text(encoding="utf-8")
    assert f"port {spec.transport.tcp.port}" in page or str(spec.transport.tcp.port) in page


def test_the_caption_parts_and_the_description() -> None:
    """Field.caption_parts are the pieces every target's description starts with; describe adds a
    target's own parts, the doc and the erratum. Field.caption is their head, unchanged."""
    roll = field(frame(NEWEST, "host_main"), "roll_control")
    assert roll.caption_parts() == ("Bytes 5-6", "s16")
    lat = field(frame(NEWEST, "host_sub"), "carrier_lat")
    assert lat.caption_parts() == ("Bytes 42-45", "s32", "resolution 1e-07 deg", "range [-900000000, 900000000]")
    assert lat.caption == ", ".join(lat.caption_parts())
    assert lat.caption_parts(place=False)[0] == "s32"
    zone = field(frame(NEWEST, "gcu_sub"), "time_zone")  # a unit without a scale: only unit=True names it
    assert (zone.unit, zone.scale, zone.unit_label) == ("h", None, "in h")
    assert zone.caption_parts() == ("Byte 66", "s8") and zone.caption_parts(unit=True) == ("Byte 66", "s8", "in h")
    run = next(f for fr in NEWEST.frames for f in fr.fields if f.is_bytes and f.size > 1)
    assert run.type_label == f"bytes[{run.size}]" and run.ranges_label == ""
    two = m.Field("z", 0, "s16", 2, ranges=((-32768, -10), (1, 10000)))
    assert two.ranges_label == "[-32768, -10] or [1, 10000]"
    assert m.Field("f", 0, "u8", 1, ranges=((0, 255),)).ranges_label == ""  # the type's own limits: no range
    f = m.Field("speed", 3, "u16", 2, doc="Speed.", scale=0.1, unit="m/s", erratum="E-X")
    assert f.describe() == "Bytes 3-4, u16, resolution 0.1 m/s. Speed. See erratum E-X."
    assert f.describe("", "enum e", place=False, doc="Esc.") == "u16, resolution 0.1 m/s, enum e. Esc. See erratum E-X."
    assert (f.place, m.place(7, 1), frame(NEWEST, "host_main").place) == ("bytes 3-4", "byte 7", "bytes 5-36")


def test_field_describe_is_the_field_line_of_every_target() -> None:
    """Field.describe is the whole description every target writes of a frame field (each in its
    own escaping and wrapping): Python as it is, Rust through its rdoc filter, TypeScript with its
    enum's name, C with the parts of templates/c/filters.py caption. A target that prints it
    instead of building the line itself writes the same bytes."""
    rdoc = _language_filters(Language("rust"))["rdoc"]
    c = _language_filters(Language("c"))

    def text(*parts: str, comment: str = "") -> str:
        body = (ROOT / "generated").joinpath(*parts).read_text(encoding="utf-8")
        return " ".join(re.sub(rf"\n\s*{comment}", " ", body).split()) if comment else " ".join(body.split())

    header = text("c", "gcu.h", comment=r"\* ?")
    for p in m.protocols(REVISIONS):
        name = p.meta.protocol_version_name.lower().replace(".", "_")
        n = c["names"](p, NEWEST)
        for fr in p.frames:
            # an older frame the newest version has the same (Spec.frame_same) is the newest's class, written there
            owner = NEWEST if p is not NEWEST and NEWEST.frame_same(fr) else p
            shared = NEWEST.frame_same(fr) if owner is NEWEST else fr
            assert shared is not None
            where = owner.meta.protocol_version_name.lower().replace(".", "_")
            python = text("python", "xfgcu", where, "frames.py")
            rust = text("rust", "src", where, "frames.rs", comment="/// ?")
            typescript = text("typescript", "src", where, "frames.ts", comment=r"\* ?")
            for f, g in zip(fr.fields, shared.fields, strict=True):
                assert f'"""{" ".join(g.describe().split())}"""' in python, (name, fr.name, f.name)
                assert rdoc(g.describe()) in rust, (name, fr.name, f.name)
                camel = "".join(w.capitalize() for w in g.enum.name.split("_")) if g.enum else ""
                assert " ".join(g.describe(f"enum {camel}" if g.enum else "").split()) in typescript, (name, fr.name, f.name)
                if n.twin_frame(fr) is None:
                    assert " ".join(c["caption"](f, n).split()) in header, (name, fr.name, f.name)


def test_parameter_describe_is_the_parameter_line_of_rust_and_c() -> None:
    """A command parameter's line: describe(place=False) (its offset is relative), with 'camera mask'
    in Rust and the C parts in C (TypeScript writes its parameters' ranges before the resolution)."""
    rdoc = _language_filters(Language("rust"))["rdoc"]
    c = _language_filters(Language("c"))
    rust = " ".join(
        " ".join(re.sub(r"\n\s*/// ?", " ", f.read_text(encoding="utf-8")).split())
        for f in sorted((ROOT / "generated" / "rust" / "src").rglob("*.rs"))
    )
    header = " ".join(re.sub(r"\n\s*\* ?", " ", (ROOT / "generated" / "c" / "gcu.h").read_text(encoding="utf-8")).split())
    count = 0
    for p in m.protocols(REVISIONS):
        n = c["names"](p, NEWEST)
        for cmd in p.commands:
            for q in cmd.named_params:
                assert rdoc(q.describe("camera mask" if q.camera_mask else "", place=False)) in rust, (cmd.name, q.name)
                if n.twin_command(cmd) is None:
                    assert " ".join(c["caption"](q, n, relative=True).split()) in header, (cmd.name, q.name)
                count += 1
    assert count > 60
