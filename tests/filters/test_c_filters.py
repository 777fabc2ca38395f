"""templates/c/filters.py: C spellings of model values (literals, checks, comments, strings) and version sharing."""

from __future__ import annotations

import calendar
from pathlib import Path

import pytest

from generator import model as m
from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("c"), None).filters
FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def param(type_: str, ranges: tuple[tuple[int, int], ...] = (), enum: m.Enum | None = None) -> m.Field:
    size = m.INT_TYPES[type_][0]
    return m.Field("p", 0, type_, size, ranges=ranges or (m.type_limits(type_),), enum=enum)


def test_cint_is_hex_when_non_negative_and_decimal_when_negative() -> None:
    assert [F["cint"](v) for v in (0, 0x1C, 0x1234, -1, -32768)] == ["0x00", "0x1C", "0x1234", "-1", "-32768"]


def test_literals_carry_the_suffix_of_their_type() -> None:
    assert F["clit"](5000, "s16") == "5000"
    assert F["clit"](604799999, "u32").endswith("u")
    assert F["hex_mask"](0x80, "u8") == "0x80u"
    assert F["hex_mask"](0x80, "u16") == "0x0080u"
    assert F["hex_mask"](1, "u32") == "0x00000001u"


def test_valid_expr_leaves_out_bounds_the_type_holds_anyway() -> None:
    valid = F["valid_expr"]
    assert valid(param("u8"), "x") == ""  # every value: no always-true comparison (-Wtype-limits)
    assert valid(param("u8", ((0, 100),)), "x") == "x <= 100"
    assert valid(param("s16", ((-1000, 1000),)), "v") == "v >= -1000 && v <= 1000"
    # zoom_to's ZZ: two intervals, the first starting at the type's minimum
    two = valid(param("s16", ((-32768, -10), (1, 10000))), "z")
    assert two == "(z <= -10) || (z >= 1 && z <= 10000)"
    assert valid(param("s16", ((-32768, 32767),)), "z") == ""


def test_valid_expr_checks_an_enum_by_its_function() -> None:
    spec = load_or_exit(FIXTURES / "minimal.yaml")
    step = spec.command("zoom_to").params[1]
    assert F["valid_expr"](step, "p->step") == "is_zoom_step(p->step)"
    # an older version's parameter with the newest one's enum values uses the newest check
    assert F["valid_expr"](step, "p->step", spec, "v0_1_") == "is_zoom_step(p->step)"
    other = m.Enum("zoom_step", "u8", (m.EnumValue("fine", 0),))
    assert F["valid_expr"](param("u8", enum=other), "s", spec, "v0_1_") == "is_v0_1_zoom_step(s)"


def test_comment_cannot_close_or_open_a_comment() -> None:
    assert F["comment"]("a */ b /* c") == "a * / b / * c"
    assert "*/" not in F["comment"]("**/**/")


def test_cstr_escapes_quotes_backslashes_and_non_ascii() -> None:
    assert F["cstr"]('say "hi"') == r'"say \"hi\""'
    assert F["cstr"]("a\\b") == r'"a\\b"'
    assert F["cstr"]("25 °C") == r'"25 \302\260C"'  # UTF-8 bytes as octal escapes
    assert F["cstr"]("tab\there") == r'"tab\011here"'


def test_epoch_seconds_of_the_gps_epoch() -> None:
    # 1980-01-06 00:00:00 UTC is 315964800 s after 1970-01-01 (the GPS epoch, as every GPS library has it)
    assert F["epoch_seconds"]([1980, 1, 6, 0, 0, 0]) == 315964800
    assert F["epoch_seconds"]([1970, 1, 1, 0, 0, 0]) == 0
    assert F["epoch_seconds"]([2024, 2, 29, 23, 59, 59]) == calendar.timegm((2024, 2, 29, 23, 59, 59))


def test_require_stops_rendering_with_the_message() -> None:
    assert F["require"](True, "never shown") == ""
    with pytest.raises(ValueError, match="templates/c: the CRC must be big-endian"):
        F["require"](False, "the CRC must be big-endian")


def test_bitset_bytes_are_little_endian_and_never_empty() -> None:
    assert F["bitset_bytes"]([]) == ["0x00"]
    assert F["bitset_bytes"]([True, False, True]) == ["0x05"]
    assert F["bitset_bytes"]([False] * 8 + [True]) == ["0x00", "0x01"]
    assert F["bitset_bytes"]([True] * 16) == ["0xFF", "0xFF"]


def test_bit_types_are_the_smallest_that_hold_the_width() -> None:
    bits = [m.Bit("b", 0, w, False) for w in (1, 8, 9, 16, 17)]
    assert [F["bit_type"](b) for b in bits] == ["u8", "u8", "u16", "u16", "u32"]
    assert [F["bit_needs_check"](b) for b in bits] == [True, False, True, False, True]
    assert F["bit_ctype"](bits[2]) == "uint16_t"


def test_crc_slices_extend_the_byte_table_by_zero_bytes() -> None:
    spec = load_or_exit(FIXTURES / "crc-profibus.yaml")
    table = spec.crc.table
    slices = F["crc_slices"](table, 8)
    assert len(slices) == 8 and slices[0] == table

    def crc_plain(data: bytes) -> int:  # bit by bit from a zero register, poly 0x1DCF
        reg = 0
        for byte in data:
            reg ^= byte << 8
            for _ in range(8):
                reg = ((reg << 1) ^ 0x1DCF) & 0xFFFF if reg & 0x8000 else (reg << 1) & 0xFFFF
        return reg

    for k in (0, 1, 7):
        for i in (0x01, 0x80, 0xFF):
            assert slices[k][i] == crc_plain(bytes([i]) + bytes(k)), (k, i)


def crc_bitwise(data: bytes, crc: m.Crc) -> int:
    """The spec's CRC bit by bit (unreflected), as its parameters define it."""
    reg = crc.init
    for byte in data:
        reg ^= byte << 8
        for _ in range(8):
            reg = ((reg << 1) ^ crc.poly) & 0xFFFF if reg & 0x8000 else (reg << 1) & 0xFFFF
    return reg ^ crc.xor_out


@pytest.mark.parametrize("fixture", ["minimal.yaml", "crc-profibus.yaml"])
def test_crc_residue_is_the_crc_of_every_packet_with_its_crc_and_of_no_other(fixture: str) -> None:
    import random

    crc = load_or_exit(FIXTURES / fixture).crc
    residue = F["crc_residue"](crc)
    assert residue == (0 if crc.xor_out == 0 else 0x1C6B)  # CRC-16/PROFIBUS: 0x1C6B
    rng = random.Random(18)
    for _ in range(300):
        data = bytes(rng.randrange(256) for _ in range(rng.randrange(0, 90)))
        value = crc_bitwise(data, crc)
        assert crc_bitwise(data + value.to_bytes(2, "big"), crc) == residue
        wrong = value ^ rng.randrange(1, 0x10000)
        assert crc_bitwise(data + wrong.to_bytes(2, "big"), crc) != residue


def test_twins_of_the_two_versions_fixture() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    frames = {fr.name: fr for fr in older.frames}
    assert F["twin_frame"](frames["host_main"], newer).name == "host_main"
    assert F["twin_frame"](frames["gcu_main"], newer).name == "gcu_main"  # the enum's values are not part of the layout
    assert F["twin_frame"](frames["gcu_sub"], newer) is None  # V0.1 has an s32 where V0.2 has reserved bytes
    assert F["twin_command"](older.command("zoom_to"), newer).name == "zoom_to"
    assert F["twin_command"](older.command("null"), newer) is None  # no parameters: nothing to share
    assert F["same_states"](older, newer) and F["same_models"](older, newer)
    assert F["wire_types"](older) == ["bytes", "s16", "s32", "u16", "u8"]
    assert F["wire_types"](newer) == ["bytes", "s16", "u16", "u8"]


def test_names_are_plain_for_the_newest_version_and_tagged_for_an_older_one() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    new, old = F["names"](newer, newer), F["names"](older, newer)
    assert (new.newest, new.prefix, new.macro, new.table, new.guard, new.version) == (True, "", "", "", "", "GCU_VERSION")
    tag = F["protocol_name"](older)
    assert tag != F["protocol_name"](newer)
    assert (old.newest, old.prefix, old.macro, old.table) == (False, f"{tag}_", f"{tag.upper()}_", f"_{tag.upper()}")
    assert (old.guard, old.version, old.title) == (
        f"GCU_NO_{tag.upper()}",
        f"GCU_{tag.upper()}_VERSION",
        older.meta.protocol_version_name,
    )


def test_param_checks_are_the_valid_exprs_of_the_named_parameters() -> None:
    spec = load_or_exit(FIXTURES / "minimal.yaml")
    for c in spec.commands:
        expected = [F["valid_expr"](q, f"p->{F['ident'](q.name)}", spec) for q in c.named_params]
        expected = [f"({e})" if "||" in e else e for e in expected if e]
        assert F["param_checks"](c, spec) == expected, c.name
    assert any(F["param_checks"](c, spec) for c in spec.commands)


def test_checked_bits_are_the_members_wider_in_storage_than_on_the_wire() -> None:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    fields = [f for fr in spec.frames for f in fr.fields if f.is_bitfield]
    checked = [b for f in fields for b in F["checked_bits"](f)]
    assert checked and all(b.width not in (8, 16, 32) for b in checked)
    for f in fields:
        assert [b for b in f.bits if b not in F["checked_bits"](f)] == [b for b in f.bits if b.width in (8, 16, 32)]


def test_caption_is_the_model_description_with_the_c_parts() -> None:
    newest = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    older = load_or_exit(FIXTURES / "older-version.yaml")
    new, old = F["names"](newest, newest), F["names"](older, load_or_exit(FIXTURES / "minimal.yaml"))
    zone = next(f for fr in newest.frames for f in fr.fields if f.name == "time_zone")
    assert F["caption"](zone, new) == zone.describe(unit=True) == "Byte 66, s8, in h. " + zone.doc
    mode = next(f for fr in newest.frames for f in fr.fields if f.enum)
    assert mode.enum is not None
    assert F["caption"](mode, new).startswith(f"{mode.caption}, gcu_{mode.enum.name}. ")
    assert F["caption"](mode, old).startswith(f"{mode.caption}, gcu_{old.prefix}{mode.enum.name}. ")
    cams = newest.command("zoom_to").params[0]
    assert cams.camera_mask and F["caption"](cams, new, relative=True) == f"u8, camera mask (GCU_CAMERA_*). {cams.doc}"
    # the whole text is safe inside a comment, the doc included
    odd = m.Field("x", 0, "u8", 1, doc="a */ b", erratum="E-Y")
    assert F["caption"](odd, new) == "Byte 0, u8. a * / b See erratum E-Y."


def test_names_spell_types_macros_and_the_code_an_older_version_shares() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    new, old = F["names"](newer, newer), F["names"](older, newer)
    host = older.direction("host")
    main = next(fr for fr in older.frames if fr.name == "host_main")
    sub = next(fr for fr in older.frames if fr.name == "gcu_sub")  # V0.1's own: an s32 where V0.2 has reserved bytes
    zoom = older.command("zoom_to")
    p = old.prefix
    assert (old.frame_type(main), old.params_type(zoom), old.packet_type(host)) == (
        f"gcu_{p}host_main",
        f"gcu_{p}zoom_to_params",
        f"gcu_{p}host_packet",
    )
    assert old.order_macro(zoom) == f"GCU_{old.macro}ORDER_ZOOM_TO" and new.order_macro(zoom) == "GCU_ORDER_ZOOM_TO"
    assert (old.packet_member(host), new.packet_member(host)) == (f"{p}host", "host")
    # what an older version shares, it names by the newest one's code; what it does not, by its own
    assert old.twin_frame(main) is not None and old.frame_code(main) == "host_main"
    assert old.twin_frame(sub) is None and old.frame_code(sub) == f"{p}gcu_sub"
    assert old.twin_command(zoom) is not None and old.command_code(zoom) == "zoom_to"
    assert [fr.name for fr in old.own_frames] == [fr.name for fr in older.frames if not F["twin_frame"](fr, newer)]
    assert sub in old.own_frames and main not in old.own_frames and zoom not in old.own_param_commands
    assert old.shared_states and old.shared_models and not new.shared_states and not new.shared_models
    # the newest version shares nothing: its own names everywhere
    assert new.twin_frame(main) is None and new.frame_code(main) == "host_main" and new.own_frames == list(newer.frames)


def test_an_older_bitfield_with_the_newest_bits_uses_the_newest_code() -> None:
    from generator.loader import load_revisions

    v01, v02 = m.protocols(load_revisions([ROOT / "spec" / f"gcu-v{v}.yaml" for v in ("2.0.2", "2.0.5", "2.0.6")]))
    new, old = F["names"](v02, v02), F["names"](v01, v02)
    gcu_main = next(fr for fr in v01.frames if fr.name == "gcu_main")
    camera = next(f for f in gcu_main.fields if f.name == "camera_status")
    assert old.twin_frame(gcu_main) is None and gcu_main in old.own_frames  # V0.1's gcu_main is its own
    tb = old.twin_bits(gcu_main, camera)  # but its camera_status has the bits of V0.2's gcu_main.pod_status
    assert tb is not None and (tb[0].name, tb[1].name) == ("gcu_main", "pod_status")
    assert old.bits_code(gcu_main, camera) == "gcu_main_pod_status" and camera not in old.own_bitfields(gcu_main)
    assert old.bits_type(gcu_main, camera) == f"gcu_{old.prefix}gcu_main_camera_status"
    b = camera.bits[0]
    assert old.bits_macro(gcu_main, camera, b) == f"GCU_{old.macro}GCU_MAIN_CAMERA_STATUS_{b.name.upper()}"
    pod = next(f for fr in v02.frames for f in fr.fields if f.name == "pod_status")
    assert new.twin_bits(tb[0], pod) is None and new.bits_code(tb[0], pod) == "gcu_main_pod_status"


def test_reflection_spellings() -> None:
    assert F["type_enum"]("s16") == "GCU_TYPE_S16"
    assert F["kind_enum"](m.Field("r", 0, "bytes", 2)) == "GCU_KIND_BYTES"
    assert F["kind_enum"](m.Field("b", 0, "u8", 1, bits=(m.Bit("x", 0, 8, False),))) == "GCU_KIND_BITS"
    assert F["kind_enum"](param("u8", enum=m.Enum("e", "u8", ()))) == "GCU_KIND_ENUM"
    assert F["kind_enum"](param("s8")) == "GCU_KIND_INT"
    # an int64_t initialiser: LL only beyond int32_t, and 0, 0 for a byte run
    assert [F["limits_init"](param(t)) for t in ("s8", "u32", "s32")] == ["-128, 127", "0, 4294967295LL", "-2147483648LL, 2147483647"]
    assert F["limits_init"](m.Field("r", 0, "bytes", 2)) == "0, 0"
    assert F["bits_wide"](param("u32")) == "uint32_t" and F["bits_wide"](param("u16")) == "unsigned"
    assert [F["payload_member"](d) for d in load_or_exit(FIXTURES / "minimal.yaml").directions] == ["command", "feedback"]


def test_c_unsupported_names_each_assumption_a_spec_set_breaks() -> None:
    import dataclasses as dc

    newer = load_or_exit(FIXTURES / "minimal.yaml")
    older = load_or_exit(FIXTURES / "older-version.yaml")
    assert F["c_unsupported"](newer, (older, newer)) == [] and F["c_assumptions"](newer, (older, newer)) == ""

    def broken(spec: m.Spec, protocols: tuple[m.Spec, ...] | None = None) -> list[str]:
        return list(F["c_unsupported"](spec, protocols or (spec,)))

    gps = newer.gps_time
    assert broken(dc.replace(newer, gps_time=dc.replace(gps, min_year=1969))) == [
        "the GPS-time arithmetic assumes years from 1970 (non-negative divisions)"
    ]
    assert "int16_t" in broken(dc.replace(newer, gps_time=dc.replace(gps, max_week=40000)))[0]
    host, gcu = newer.directions
    swapped = dc.replace(newer, directions=(gcu, host))
    assert broken(swapped) and "host and gcu, in that order" in broken(swapped)[0]
    same_first = dc.replace(newer, directions=(host, dc.replace(gcu, header=(host.header[0], 0x00))))
    assert broken(same_first) == ["the stream parser tells the directions apart by their first header byte"]
    little = dc.replace(older, crc=dc.replace(older.crc, byte_order="little"))
    assert "every protocol version has the CRC of the newest, written high byte first" in broken(newer, (little, newer))
    even = dc.replace(newer, crc=dc.replace(newer.crc, poly=0x1020))
    assert broken(even) == ["the one-pass CRC check (GCU_CRC16_RESIDUE) needs a polynomial with its x^0 term"]
    wide = dc.replace(older, packet=dc.replace(older.packet, max_length=older.packet.min_length + 256))
    assert "GCU_MAX_PAYLOAD must fit gcu_raw_payload.len (uint8_t)" in broken(newer, (wide, newer))
    with pytest.raises(ValueError, match="templates/c: the GPS-time arithmetic"):
        F["c_assumptions"](dc.replace(newer, gps_time=dc.replace(gps, min_year=1969)), (newer,))


def test_rendering_c_stops_at_a_broken_assumption(tmp_path: Path) -> None:
    import dataclasses as dc

    from generator.render import render

    newer = load_or_exit(FIXTURES / "minimal.yaml")
    bad = dc.replace(newer, gps_time=dc.replace(newer.gps_time, max_week=40000))
    with pytest.raises(ValueError, match="templates/c: gcu_time2gps returns the week as int16_t"):
        render(bad, "c", tmp_path, (bad,), None, None)


def test_versions_are_newest_first() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    all_ = F["versions"]((older, newer), newer)
    assert [n.newest for n in all_] == [True, False] and [n.spec for n in all_] == [newer, older]
    assert [n.guard for n in F["older_versions"]((older, newer), newer)] == [all_[1].guard]
    assert F["older_versions"]((newer,), newer) == []
