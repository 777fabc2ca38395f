"""templates/python/filters.py: the Python names the templates print (bitfield classes and tables, field kinds and hints)."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path
from typing import Any

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("python"), None).filters


def _fields(frame_name: str) -> dict[str, Any]:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    for d in (spec.direction("host"), spec.direction("gcu")):
        for fr in (d.main, d.sub):
            if fr.name == frame_name:
                return {"frame": fr, **{f.name: f for f in fr.fields}}
    raise KeyError(frame_name)


def test_a_bitfield_is_named_after_its_frame_and_field() -> None:
    host_main = _fields("host_main")
    fr, status = host_main["frame"], host_main["status"]
    assert F["bits_class"](status, fr) == "HostMainStatus"
    assert F["bits_table"](status, fr) == "_HOST_MAIN_STATUS_VALUES"
    assert F["field_hint"](status, fr) == "HostMainStatus"


def test_decode_converts_each_raw_field_through_its_table_class_or_lookup() -> None:
    host_main, gcu_main = _fields("host_main"), _fields("gcu_main")
    assert F["converter"](host_main["status"], host_main["frame"]) == "_HOST_MAIN_STATUS_VALUES"  # byte-wide bitfield
    assert F["converter"](gcu_main["pod_status"], gcu_main["frame"]) == "GcuMainPodStatus"  # two-byte bitfield
    assert F["converter"](host_main["sub_request"], host_main["frame"]) == "_SUB_REQUEST"  # enum
    assert F["converter"](host_main["carrier_roll"], host_main["frame"]) == ""


def test_each_field_has_the_kind_and_hint_of_what_it_holds() -> None:
    host_main = _fields("host_main")
    fr = host_main["frame"]
    kinds = {name: F["field_kind"](host_main[name]) for name in ("status", "sub_request", "carrier_roll", "reserved_31_36")}
    assert kinds == {"status": "bits", "sub_request": "enum", "carrier_roll": "int", "reserved_31_36": "bytes"}
    hints = {name: F["field_hint"](host_main[name], fr) for name in ("sub_request", "carrier_roll", "reserved_31_36")}
    assert hints == {"sub_request": "SubRequest", "carrier_roll": "int", "reserved_31_36": "bytes"}


FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def test_a_bitfield_member_is_placed_as_the_document_writes_it() -> None:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    status = _fields("host_main")["status"]
    # the document's Table 1: B0 INS valid, B1 reserved, B2 control valid, B3~B7 reserved
    assert [F["bit_place"](b) for b in status.bits] == ["B0", "B1", "B2", "B3~B7"]
    assert F["bit_place"](replace(status.bits[0], width=2)) == "B0~B1"  # the narrowest multi-bit member
    assert F["bits_classes"](spec) == ["HostMainStatus", "GcuMainPodStatus", "GcuSubErrorCode", "GcuSubThermalStatus", "GcuSubCameraStatus"]


def test_an_older_version_takes_the_newest_s_classes_where_the_model_says_they_are_the_same() -> None:
    older = load_or_exit(FIXTURES / "older-version.yaml")
    newer = load_or_exit(FIXTURES / "minimal.yaml")
    old, new = (F["version"](s, (older, newer)) for s in (older, newer))
    assert (old.older, old.newest_module, old.alias) == (True, "v0_2", "_v0_2")
    # pod_mode has a value only V0.1 names (Spec.enum_like); the GCU frames name it, and gcu_sub has an s32 of its own
    assert [e.name for e in old.enums] == ["pod_mode"] and old.enum_bases == ["OpenU8Enum"]
    assert [e.name for e in old.shared_enums] == ["sub_request", "zoom_step", "pod_code"] and old.models_shared
    assert [fr.name for fr in old.frames] == ["gcu_main", "gcu_sub"]
    assert [fr.name for fr in old.shared_frames] == ["host_main", "host_sub"] and old.shares_frames
    assert old.commands == () and [c.name for c in old.shared_commands] == ["null", "zoom_to"]
    assert old.command_enums == () and not old.has_params
    # the newest version defines everything, and its own view is built once
    assert not new.older and not new.shares_frames and not new.shared_enums and not new.shared_commands
    assert len(new.frames) == 4 and [c.name for c in new.commands] == ["null", "zoom_to"] and new.has_params
    assert F["version"](newer, (older, newer)) is new
    # a command class with no parameters needs no struct
    assert not replace(new, commands=new.commands[:1]).has_params


def test_the_real_v0_1_defines_only_what_differs() -> None:
    revisions = tuple(load_or_exit(ROOT / "spec" / f) for f in ("gcu-v2.0.2.yaml", "gcu-v2.0.6.yaml"))
    old, new = (F["version"](s, revisions) for s in revisions)
    assert [e.name for e in old.enums] == ["pod_mode"]
    assert [fr.name for fr in old.frames] == ["gcu_main", "gcu_sub"]
    assert [fr.name for fr in old.shared_frames] == ["host_main", "host_sub"]
    # gcu_main's camera_status bitfield differs from V0.2's; no bitfield of V0.1's own frames is V0.2's
    assert old.shared_bits == () and [f.name for f in old.own_bits(old.frames[0])] == ["camera_status"]
    # a bitfield the newest version shares is not defined again
    camera_status = old.own_bits(old.frames[0])[0]
    assert replace(old, shared_bits=((old.frames[0], camera_status),)).own_bits(old.frames[0]) == []
    # palette and pip differ from V0.2's (Spec.command_same); the other commands are V0.2's classes
    own = [c.name for c in old.commands]
    assert "palette" in own and "pip" in own and len(old.shared_commands) == len(old.spec.commands) - len(own)
    assert all(p.enum in old.command_enums for c in old.commands for p in c.params if p.enum)
    assert {e.name for e in new.command_enums} == {e.name for e in new.spec.command_enums}
    assert old.wide_bits == any(f.is_bitfield and f.size > 1 for fr in old.spec.frames for f in fr.fields)


def test_the_package_exports_the_runtime_names_and_the_newest_version_s_tables() -> None:
    revisions = tuple(load_or_exit(ROOT / "spec" / f) for f in ("gcu-v2.0.2.yaml", "gcu-v2.0.6.yaml"))
    names = F["exports"](revisions[-1], revisions)
    assert names == sorted(names) and len(names) == len(set(names))
    assert {"decode", "encode", "StreamParser", "v0_1", "v0_2", "HostMain", "HostMainStatus", "ZoomTo", "PodCode"} <= set(names)


def test_a_scaled_value_has_a_unit_property_that_rounds_back() -> None:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    lat = next(p for c in spec.commands for p in c.params if p.name == "lat" and p.scale)
    u = F["unit"](lat)
    # the document's 1e-7 deg resolution: raw / 10000000 in degrees, degrees * 10000000 back
    assert (u.name, u.op, u.k, u.inverse) == ("lat_deg", "/", "10000000", "*")
    # the suffix is language.yaml's for the unit: deg/s -> dps, and a unitless value gets _value
    fields = {f.name: f for fr in spec.frames for f in fr.fields}
    assert (F["unit"](fields["ang_vel_x"]).name, F["unit"](fields["ang_vel_x"]).k) == ("ang_vel_x_dps", "100")
    assert F["unit"](fields["fw_version"]).name == "fw_version_value"


def test_the_euler_angles_follow_the_spec_s_attitude_outputs() -> None:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    assert spec.attitude is not None
    raw = [F["euler_expr"](o, True) for o in spec.attitude.outputs]
    deg = [F["euler_expr"](o, False) for o in spec.attitude.outputs]
    # roll = Y, pitch = -X, yaw = Z + 90 deg reduced into [0, 360)
    assert raw == ["angle_y", "-angle_x", "(angle_z + YAW_OFFSET_RAW) % YAW_WRAP_RAW"]
    assert deg == ["angle_y", "-angle_x", "_reduce(angle_z + 90, 360)"]
    yaw = spec.attitude.outputs[2]
    assert F["euler_expr"](replace(yaw, wrap=None), False) == "angle_z + 90"
    assert F["euler_expr"](replace(yaw, wrap=None, offset=0), True) == "angle_z"


def test_an_enum_defaults_to_its_zero_member_or_to_an_unnamed_zero() -> None:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    assert F["enum_default"](spec.enum("sub_request")) == "SubRequest.NONE"
    # pod_mode names no value 0 (the document starts its modes at 0x10): an open enum keeps 0 unnamed
    assert F["enum_default"](spec.enum("pod_mode")) == "PodMode(0)"
