"""templates/rust/filters.py: Rust literals, types, doc text, captions and the view model of a protocol version."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from generator import model as m
from generator.__main__ import load_or_exit
from generator.render import Language, camel, environment

F = environment(Language("rust"), None).filters


def test_lit_is_hex_for_unsigned_values_with_clippy_separators() -> None:
    assert [F["lit"](v) for v in (0, 0x1C, 0xABC, 0xA8E5, 0x12345, 0xFFFFFFFF)] == [
        "0x00",
        "0x1C",
        "0x0ABC",
        "0xA8E5",
        "0x01_2345",
        "0xFFFF_FFFF",
    ]
    assert F["lit"](-1) == "-1" and F["lit"](-32768) == "-32768"  # negative: decimal, never 0x-1


def test_dec_groups_by_three_past_four_digits() -> None:
    assert [F["dec"](v) for v in (0, 1234, 12345, 1800000000, -900000000, -1000)] == [
        "0",
        "1234",
        "12_345",
        "1_800_000_000",
        "-900_000_000",
        "-1000",
    ]


def test_types() -> None:
    assert [F["rs_type"](t) for t in ("u8", "s8", "u16", "s16", "u32", "s32")] == ["u8", "i8", "u16", "i16", "u32", "i32"]
    assert F["rs_type"](m.Field("reserved", 31, "bytes", 6)) == "[u8; 6]"
    assert F["rs_float"](m.Field("lat", 0, "s32", 4, scale=1e-7)) == "f64"
    assert [F["bits_type"](w) for w in (1, 2, 8, 9, 16, 17)] == ["bool", "u8", "u8", "u16", "u16", "u32"]
    assert F["shifted"](0x7, 3) == 0x38


def test_strings_and_doc_text_are_escaped() -> None:
    assert F["rs_str"]('a "b" \\ °') == '"a \\"b\\" \\\\ °"'
    assert F["rdoc"]("see [x] <b> *y* a_b `c`") == r"see \[x\] \<b\> \*y\* a\_b \`c\`"
    assert F["rdoc"]("two\n  lines") == "two lines"


def test_float_literals_and_unit_examples_are_exact() -> None:
    assert [F["float_lit"](v) for v in (100, 10.0, 1e7, 0.01, 1e-07)] == ["100.0", "10.0", "10000000.0", "0.01", "1e-07"]
    lat = m.Field("lat", 0, "s32", 4, scale=1e-7, unit="deg")
    assert F["unit_example"](lat) == {"raw": "123456789", "value": "12.3456789"}
    assert F["unit_example"](m.Field("v", 0, "u8", 1, scale=0.1)) == {"raw": "123", "value": "12.3"}
    assert F["unit_example"](m.Field("t", 0, "u16", 2, scale=1)) == {"raw": "1234", "value": "1234.0"}
    assert F["epoch_seconds"]([1980, 1, 6, 0, 0, 0]) == 315964800  # the GPS epoch


# ---- the view model of a protocol version (Version) --------------------------------------------

ROOT = Path(__file__).resolve().parent.parent.parent
FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def test_captions_are_the_model_s_with_the_doc_and_erratum() -> None:
    f = m.Field("carrier_roll", 12, "s16", 2, doc="Roll.", ranges=((-18000, 18000),), scale=0.01, unit="deg", erratum="E-X")
    assert F["caption"](f) == "Bytes 12-13, s16, resolution 0.01 deg, range [-18000, 18000]. Roll. See erratum E-X."
    assert F["caption"](m.Field("reserved", 31, "bytes", 6, doc="Reserved.")) == "Bytes 31-36, bytes[6]. Reserved."
    zoom = m.Field("zoom", 1, "u16", 2, doc="Zoom.", ranges=((1, 300), (1000, 30000)))
    assert F["param_caption"](zoom) == "u16, range [1, 300] or [1000, 30000]. Zoom."
    mask = m.Field("cameras", 0, "u8", 1, doc="Cameras.", ranges=((0, 255),), camera_mask=True)
    assert F["param_caption"](mask) == "u8, camera mask. Cameras."  # the type's own range is not written
    assert F["checks_params"](m.Command("zoom_to", 0x25, "g", "t", (mask, zoom), ()))
    assert not F["checks_params"](m.Command("shutter", 0x20, "g", "t", (mask,), ()))


def test_an_older_version_uses_the_newest_s_types_where_the_model_says_they_are_the_same() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    old, new = (F["version"](s, (older, newer)) for s in (older, newer))
    assert (old.module, old.path, old.newest_module, old.older) == ("v0_1", "xfgcu::v0_1", "v0_2", True)
    # pod_mode has a value only V0.1 names (Spec.enum_like); the GCU frames name it, and gcu_sub has an s32 of its own
    assert [e.name for e in old.enums] == ["pod_mode"]
    assert old.shared_enum_names == ["SubRequest", "ZoomStep", "PodCode", "CameraMask", "model_name"]
    assert [fr.name for fr in old.frames] == ["gcu_main", "gcu_sub"] and old.shared_frame_names == ["HostMain", "HostSub"]
    assert old.structs == () and old.shared_struct_names == ["ZoomTo"]
    assert old.uses(old.shared_struct_names) == "pub use crate::v0_2::ZoomTo;"
    assert old.uses(["B", "A"]) == "pub use crate::v0_2::{A, B};" and old.uses([]) == ""
    # the newest version defines everything, and its own view is built once
    assert not new.older and not new.shares and len(new.frames) == 4 and [c.name for c in new.structs] == ["zoom_to"]
    assert F["version"](newer, (older, newer)) is new
    assert (new.endian, new.crc_endian, new.states, new.failed_cameras, new.uncovered) == ("le", "be", ("success",), True, ())


def test_the_real_v0_1_defines_only_what_differs() -> None:
    revisions = tuple(load_or_exit(ROOT / "spec" / f) for f in ("gcu-v2.0.2.yaml", "gcu-v2.0.6.yaml"))
    old = F["version"](revisions[0], revisions)
    assert [e.name for e in old.enums] == ["pod_mode"]
    assert [fr.name for fr in old.frames] == ["gcu_main", "gcu_sub"]
    assert old.shared_frame_names == ["HostMain", "HostSub", "HostMainStatus"]
    # palette and pip differ from V0.2's (Spec.command_same; fpv has no parameter struct); the other 13 are V0.2's
    assert [c.name for c in old.structs] == ["palette", "pip"] and len(old.shared_structs) == 13


def test_a_parameter_gap_is_reported() -> None:
    a, b = m.Field("a", 0, "u8", 1), m.Field("b", 2, "u8", 1)
    spec = load_or_exit(FIXTURES / "minimal.yaml")
    gappy = replace(spec, commands=(*spec.commands, m.Command("gappy", 0x77, "g", "t", (a, b), ())))
    assert F["version"](gappy, (gappy,)).uncovered == ("gappy",)


def test_bitfield_members_read_and_write_their_bits() -> None:
    fr = m.Frame("gcu_main", "gcu", "main", 5, 32, ())
    status = m.Field(
        "camera_status",
        30,
        "u16",
        2,
        bits=(m.Bit("tracking_success", 0, 1, False, "Tracking."), m.Bit("reserved_b1_6", 1, 6, True, "Reserved")),
    )
    flag, run = (F["member"](b, fr, status) for b in status.bits)
    assert (flag.type, flag.get, flag.mask) == ("bool", "self.0 & 0x01 != 0", "0x01")
    assert flag.doc == "B0: Tracking." and flag.path == "gcu_main.camera_status.tracking_success"
    assert (run.type, run.get, run.width_mask, run.doc) == ("u8", "((self.0 >> 1) & 0x3F) as u8", "0x3F", "B1~B6 (reserved): Reserved")
    assert run.set == "(self.0 & !0x7E) | u16::from(value).wrapping_shl(1)"
    byte = m.Field("status", 11, "u8", 1, bits=(m.Bit("mode", 4, 3, False),))
    assert F["member"](byte.bits[0], fr, byte).set == "(self.0 & !0x70) | value.wrapping_shl(4)"  # no widening
    assert F["member"](m.Bit("type", 0, 1, False), fr, byte).ident == "type_"  # a Rust keyword


def test_unit_accessors_divide_exactly_where_the_scale_is_a_reciprocal() -> None:
    roll = F["unit"](m.Field("carrier_roll", 12, "s16", 2, scale=0.01, unit="deg"))
    assert (roll.name, roll.float, roll.get, roll.scaled) == (
        "carrier_roll_deg",
        "f32",
        "f32::from(self.carrier_roll) / 100.0",
        "f64::from(value) * 100.0",
    )
    lat = F["unit"](m.Field("lat", 20, "s32", 4, scale=1e-7, unit="deg"))
    assert (lat.float, lat.get, lat.scaled, lat.example_value) == (
        "f64",
        "f64::from(self.lat) / 10000000.0",
        "value * 10000000.0",
        "12.3456789",
    )
    odd = F["unit"](m.Field("v", 0, "u8", 1, scale=0.3, unit="m/s"))
    assert (odd.name, odd.op, odd.get) == ("v_mps", "*", "f32::from(self.v) * 0.3")


def test_every_version_s_view_and_the_tables_of_the_doctests() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    views = F["versions"]((older, newer))
    assert [(v.module, v.variant, v.spec.version) for v in views] == [("v0_1", "V0_1", 1), ("v0_2", "V0_2", 2)]
    assert F["most_params"]((older, newer)) == 3  # zoom_to: cameras, step, zoom
    real = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    example = F["support_example"](real)
    row = real.support.rows[0]
    assert example.order == camel(row.command.name)
    ok = dict(zip((v.value for v in real.support.models), row.supported, strict=True))
    assert ok[example.supported] and (example.unsupported is None or not ok[example.unsupported])
    assert example.unlisted and example.unlisted not in {camel(r.command.name) for r in real.support.rows}
    empty = replace(newer, support=replace(newer.support, rows=()))
    assert F["support_example"](empty) == type(example)("", None, None, "Null")
