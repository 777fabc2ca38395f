"""templates/typescript/filters.py: TypeScript literals, doc comments, captions and the view model."""

from __future__ import annotations

from pathlib import Path

import pytest

from generator import model as m
from generator.__main__ import load_or_exit, load_revisions
from generator.render import Language, environment

F = environment(Language("typescript"), None).filters
FIXTURES = Path(__file__).resolve().parent.parent / "fixtures" / "specs"


def test_ts_str_is_a_json_string() -> None:
    assert F["ts_str"]('a "b" \\ °\n') == '"a \\"b\\" \\\\ °\\n"'
    assert F["ts_str"](5) == '"5"'


def test_tsdoc_never_closes_the_comment() -> None:
    assert F["tsdoc"]("ends */ here\n and  there") == "ends *\\/ here and there"
    assert F["tsdoc"](None) == ""


def test_ts_num() -> None:
    assert [F["ts_num"](v) for v in (0, -32768, 0.01, 1e-07, 2.5)] == ["0", "-32768", "0.01", "1e-07", "2.5"]
    assert F["ts_num"](None) == "null"
    assert F["ts_num"](True) == "null"  # a bool is no number here
    with pytest.raises(TypeError):
        F["ts_num"]("5")


def test_ts_ranges_and_lower_camel() -> None:
    assert F["ts_ranges"](((-32768, -10), (1, 10000))) == "[[-32768, -10], [1, 10000]]"
    assert F["ts_ranges"](()) == "[]"
    assert [F["lower_camel"](n) for n in ("carrier_vel_north", "zoom", "z_9b_v4_t", "_x")] == ["carrierVelNorth", "zoom", "z9bV4T", "x"]


# ---- captions: the model's head with TypeScript's tail ----------------------------------------


def _real() -> tuple[m.Spec, ...]:
    return m.protocols(load_revisions())


def test_a_frame_field_caption_is_the_model_s_with_enum_doc_and_erratum() -> None:
    v0_2 = _real()[-1]
    host_main = next(fr for fr in v0_2.frames if fr.name == "host_main")
    pitch = next(f for f in host_main.fields if f.name == "carrier_pitch")
    # document: host bytes 14-15, s16, 0.01 deg, "[-9000,9000]"; the range's erratum
    assert F["caption"](pitch) == (
        "Bytes 14-15, s16, resolution 0.01 deg, range [-9000, 9000]. Absolute pitch angle of carrier, Euler angle, [-9000,9000]."
        " See erratum E-ROLL-PITCH-RANGES."
    )
    assert F["caption"](pitch).startswith(pitch.caption)
    mode = m.Field("mode", 5, "u8", 1, doc="Mode", enum=m.Enum("pod_mode", "u8", (m.EnumValue("fpv", 0x10),)))
    assert F["caption"](mode) == "Byte 5, u8, enum PodMode. Mode"
    assert F["caption"](m.Field("reserved_8_36", 8, "bytes", 29)) == "Bytes 8-36, bytes[29]. "


def test_a_parameter_caption_gives_type_ranges_resolution_enum_and_mask() -> None:
    zoom = m.Field("zoom", 1, "s16", 2, doc="Ratio x100", ranges=((-32768, -10), (1, 10000)))
    assert F["param_caption"](zoom) == "s16, [-32768, -10] or [1, 10000]. Ratio x100"
    lat = m.Field("lat", 0, "s32", 4, scale=1e-07, unit="deg", ranges=((-900000000, 900000000),))
    assert F["param_caption"](lat) == "s32, [-900000000, 900000000], resolution 1e-07 deg. "
    mask = m.Field("cameras", 0, "u8", 1, ranges=((0, 255),), camera_mask=True)
    assert F["param_caption"](mask) == "u8, camera mask (bit n = camera n+1). "


def test_a_bit_caption_numbers_its_bits() -> None:
    assert F["bit_caption"](m.Bit("reserved_b1_6", 1, 6, True, "Reserved")) == "Bits 1-6 (reserved). Reserved"
    assert F["bit_caption"](m.Bit("range_valid", 7, 1, False, "Valid")) == "Bit 7. Valid"


# ---- the view model -----------------------------------------------------------------------------


def test_the_newest_version_shares_nothing_and_has_its_names() -> None:
    protocols = _real()
    v = F["protocol"](protocols[-1], protocols)
    assert (v.module, v.newest, v.older) == ("v0_2", "v0_2", False)
    assert not v.shared_frames and not v.shared_enums and not v.shared_commands and not v.share_models
    gm = v.gcu_main
    assert (gm.type, gm.fields, gm.make, gm.read, gm.check, gm.write, gm.span, gm.end) == (
        "GcuMain",
        "GCU_MAIN_FIELDS",
        "gcuMain",
        "readGcuMain",
        "checkGcuMain",
        "writeGcuMain",
        "5-36",
        37,
    )
    status = next(b for b in gm.bitfields if b.field.name == "pod_status")
    assert (status.type, status.pack, status.unpack, status.path) == (
        "GcuMainPodStatus",
        "packGcuMainPodStatus",
        "unpackGcuMainPodStatus",
        "gcu_main.pod_status",
    )
    assert gm.ts_type(status.field) == "GcuMainPodStatus"
    zoom_to = next(c for c in v.commands if c.command.name == "zoom_to")
    assert (zoom_to.type, zoom_to.key, zoom_to.check, zoom_to.checked_on_decode) == ("ZoomTo", "ZOOM_TO", "checkZoomTo", True)
    assert next(c for c in v.commands if c.command.name == "null").check == ""


def test_v0_1_takes_v0_2_s_identical_frames_enums_and_commands() -> None:
    protocols = _real()
    v = F["protocol"](protocols[0], protocols)
    assert (v.module, v.newest, v.older, v.newest_title) == ("v0_1", "v0_2", True, "V0.2")
    # host frames are the same; V0.1's GCU main frame has camera_status and another pod_mode,
    # its GCU sub frame reserved bytes where V0.2 has error_code and thermal_status
    assert [f.frame.name for f in v.shared_frames] == ["host_main", "host_sub"]
    assert [f.frame.name for f in v.own_frames] == ["gcu_main", "gcu_sub"]
    assert not v.shared_bitfields  # camera_status is not V0.2's pod_status
    assert "pod_mode" not in {e.name for e in v.shared_enums} and "pod_code" in {e.name for e in v.shared_enums}
    assert [e.name for e in v.enums] == ["pod_mode"]
    own = [c.command.name for c in v.own_commands]
    assert own == ["fpv", "palette", "pip"]
    assert len(v.shared_commands) == 22 and not v.same_commands
    assert v.frame_imports == ("badInteger", "checkBytes", "outOfRanges")
    # fpv has no parameters; palette and pip check ranges, not enums: V0.1 needs no notMember
    assert "notMember" not in v.command_imports and "outOfRanges" in v.command_imports


def test_the_two_version_fixture_shares_its_host_frames_and_its_command() -> None:
    old, new = (load_or_exit(FIXTURES / s) for s in ("older-version.yaml", "minimal.yaml"))
    v = F["protocol"](old, (old, new))
    assert [f.frame.name for f in v.shared_frames] == ["host_main", "host_sub"]
    # gcu_main names pod_mode, whose V0.1 has fpv; gcu_sub has an s32 where V0.2 has reserved bytes
    assert [f.frame.name for f in v.own_frames] == ["gcu_main", "gcu_sub"]
    assert [e.name for e in v.enums] == ["pod_mode"]
    assert v.same_commands and not v.own_commands and not v.value_sets
    assert v.command_imports == ("checkBytes", "checkInteger", "hexByte")


def test_require_stops_rendering() -> None:
    assert F["require"](True, "fine") == ""
    with pytest.raises(ValueError, match="templates/typescript: no"):
        F["require"](False, "no")
