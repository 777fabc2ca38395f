"""The generated Python package as a user sees it: typed objects, units, errors, CLI."""

from __future__ import annotations

import binascii
import copy
import json
import pickle
import subprocess
import sys
from pathlib import Path

import pytest
import xfgcu
from hypothesis import given
from hypothesis import strategies as st
from xfgcu import (
    GazeGuide,
    GcuPacket,
    HostMain,
    HostMainStatus,
    HostPacket,
    HostSub,
    InvalidValue,
    Isotherm,
    IsothermMode,
    OnOff,
    PodCode,
    PodMode,
    TempAlert,
    Track,
    TrackAction,
    ZoomTo,
    decode,
    encode,
)

from conformance.harness import as_version, packets

ROOT = Path(__file__).resolve().parent.parent
VEC = {v["id"]: bytes.fromhex(v["hex"]) for v in packets()}
A1 = VEC["a1-host-example"]
A2 = next(bytes.fromhex(v["hex"]) for v in packets() if v["source"] == "Appendix 2")


@given(st.binary(max_size=600))
def test_crc_hqx_is_the_table_crc(data: bytes) -> None:
    assert xfgcu.crc16(data) == xfgcu.crc16_table(data) == binascii.crc_hqx(data, 0)


def test_crc_check_value() -> None:
    assert xfgcu.crc16(b"123456789") == xfgcu.crc16_table(b"123456789") == 0x31C3


def test_engineering_units_of_appendix_1() -> None:
    p = decode(A1)
    assert isinstance(p, HostPacket) and p.sub is not None
    assert p.main.carrier_roll_deg == pytest.approx(-11.32)
    assert p.main.carrier_yaw_deg == pytest.approx(240.0)
    assert p.main.carrier_accel_north_mps2 == pytest.approx(1.12)
    assert p.main.carrier_vel_north_mps == pytest.approx(211.2)  # 0.1 m/s per the table (E-CARRIER-VELOCITY-RESOLUTION)
    assert p.sub.carrier_lon_deg == pytest.approx(170.9175332)
    assert p.sub.carrier_alt_m == pytest.approx(41.123)
    assert p.main.status.ins_valid and p.main.status.control_valid


def test_engineering_units_of_appendix_2() -> None:
    p = decode(A2)
    assert isinstance(p, GcuPacket) and p.sub is not None
    assert p.main.mode is PodMode.HEAD_FOLLOW
    assert p.sub.pod_code is PodCode.D_90AI and xfgcu.model_name(p.sub.pod_code) == "D-90AI"
    assert p.sub.target_distance_m == pytest.approx(589.4) and p.sub.target_distance_valid
    assert p.sub.zoom_cam1_x == pytest.approx(29.9)
    assert p.sub.hw_version_value == pytest.approx(3.1)
    assert p.feedback.command == "shutter" and p.feedback.state_name == "success"


def test_unit_setters_round_to_the_resolution() -> None:
    m = HostMain()
    m.carrier_roll_deg = -11.3213
    assert m.carrier_roll == -1132
    m.carrier_vel_up_mps = 2.26
    assert m.carrier_vel_up == 23


def test_command_units_of_appendix_5() -> None:
    """Parameter unit accessors, against the captions: "Temperature alert on (high alert
    temperature 30.2 °C, low alert temperature 20.0 °C)", "Isotherm on (interval mode,
    15.0 °C~25.2 °C)"; built from the captions' values, the packets are the document's bytes."""
    for vector, cls, first, high, low in (
        ("a5-temp-alert-on", TempAlert, OnOff.ON, 30.2, 20.0),
        ("a5-isotherm-on", Isotherm, IsothermMode.INTERVAL, 25.2, 15.0),
    ):
        p = decode(VEC[vector])
        assert isinstance(p, HostPacket) and isinstance(p.command, cls)
        assert (p.command.high_degc, p.command.low_degc) == pytest.approx((high, low))
        built = cls(first, 0, 0)
        built.high_degc, built.low_degc = high, low
        assert (built.high, built.low) == (p.command.high, p.command.low)
        p.command = built
        assert encode(p) == VEC[vector]


def test_gaze_guide_units_take_the_sub_frame_s_resolution() -> None:
    """gaze_guide's point has the resolution of the carrier's GNSS fix (1e-7 deg, 1 mm):
    Appendix 1's longitude 170.9175332 deg and altitude 41.123 m give the same raw values."""
    sub = decode(A1).sub
    assert isinstance(sub, HostSub)
    g = GazeGuide(0, 0, 0)
    g.lon_deg, g.lat_deg, g.alt_m = sub.carrier_lon_deg, sub.carrier_lat_deg, sub.carrier_alt_m
    assert (g.lon, g.lat, g.alt) == (sub.carrier_lon, sub.carrier_lat, sub.carrier_alt)
    assert g.lon_deg == pytest.approx(170.9175332) and g.alt_m == pytest.approx(41.123)
    g.lat_deg = -33.8688197  # rounded to the resolution, as the frames' setters do
    assert g.lat == -338688197 and g.lat_deg == pytest.approx(-33.8688197)
    g.lat_deg = 90.00000004
    assert g.lat == 900000000


def test_building_a_packet_from_typed_objects() -> None:
    pkt = HostPacket(HostMain(pitch_control=100, sub_request=xfgcu.SubRequest.SUB_FRAME_1))
    pkt.main.status = pkt.main.status.replace(control_valid=True)
    assert encode(pkt) == VEC["a5-pitch-control-100"]
    track = HostPacket(HostMain(sub_request=xfgcu.SubRequest.SUB_FRAME_1), command=Track(TrackAction.START, 100, 100, 105, 105))
    assert encode(track) == VEC["a5-track-start"]


def test_encode_errors_name_the_field() -> None:
    with pytest.raises(InvalidValue, match=r"host_main\.roll_control: 40000 is outside \[-32768, 32767\]"):
        encode(HostPacket(HostMain(roll_control=40000)))
    with pytest.raises(InvalidValue, match=r"zoom_to\.zoom: 0 is outside \[-32768, -10\] or \[1, 10000\]"):
        encode(HostPacket(command=ZoomTo(1, 0)))
    with pytest.raises(InvalidValue, match=r"host_sub\.reserved_61_68: expected 8 bytes"):
        encode(HostPacket(sub=HostSub(header=1, reserved_61_68=b"\x00")))
    with pytest.raises(InvalidValue, match=r"host_main\.status\.ins_valid"):
        HostMainStatus(ins_valid=2)  # type: ignore[arg-type]
    with pytest.raises(InvalidValue, match=r"osd\.display"):
        encode(HostPacket(command=xfgcu.Osd(OnOff(2))))


def test_bitfields_are_immutable_ints() -> None:
    s = HostMainStatus(ins_valid=True, control_valid=True)
    assert isinstance(s, int) and s == 5 and s.raw == 5 and s.to_int() == 5
    assert s.replace(ins_valid=False) == 4 and s == 5  # replace gives a copy
    assert repr(s) == "HostMainStatus(ins_valid=True, reserved_b1=0, control_valid=True, reserved_b3_7=0)"
    assert HostMainStatus(0xFF, reserved_b3_7=0) == 0x07
    with pytest.raises(AttributeError):
        s.ins_valid = False  # type: ignore[misc]
    with pytest.raises(InvalidValue, match=r"host_main\.status: 256 is outside \[0, 255\]"):
        HostMainStatus(256)
    with pytest.raises(InvalidValue, match=r"host_main\.status: expected an integer, got bool"):
        HostMainStatus(True)
    with pytest.raises(InvalidValue, match=r"host_main\.status\.reserved_b3_7: 32 is outside \[0, 31\]"):
        HostMainStatus(reserved_b3_7=32)
    assert pickle.loads(pickle.dumps(s)) == s and type(copy.copy(s)) is HostMainStatus
    # decoding shares one value per byte, as it shares enum members: no packet can change another's
    first, second = decode(VEC["a5-pitch-control-100"]), decode(VEC["a5-pitch-control-100"])
    assert first.main.status is second.main.status and first.main.status.control_valid
    m = HostMain()
    m.status = 300  # type: ignore[assignment]
    with pytest.raises(InvalidValue, match=r"host_main\.status: 300 is outside \[0, 255\]"):
        encode(HostPacket(m))
    m.status = 5  # type: ignore[assignment]  # a plain int in range encodes like the bitfield
    assert encode(HostPacket(m)) == encode(HostPacket(HostMain(status=s)))


def test_unknown_enum_values_are_kept() -> None:
    data = bytearray(A2)
    data[5] = 0x15  # not a documented mode
    data[40] = 99  # not a documented pod code
    data[-2:] = binascii.crc_hqx(bytes(data[:-2]), 0).to_bytes(2, "big")
    p = decode(bytes(data))
    assert isinstance(p, GcuPacket) and p.sub is not None
    assert p.main.mode == 0x15 and not p.main.mode.known and p.main.mode.name == "UNKNOWN_21"
    assert p.sub.pod_code == 99 and xfgcu.model_name(p.sub.pod_code) is None
    assert encode(p) == bytes(data)


def test_decode_errors_are_typed() -> None:
    with pytest.raises(xfgcu.Truncated):
        decode(A1[:50])
    with pytest.raises(xfgcu.BadCrc):
        decode(A1[:-1] + b"\x00")
    with pytest.raises(xfgcu.DecodeError):
        decode(b"\x00" * 80)
    with pytest.raises(xfgcu.BadHeader):
        xfgcu.decode_gcu(A1)


def test_gps_time_routines() -> None:
    t = xfgcu.gpst2time(2278, 352718)
    assert xfgcu.time2gps(t) == (2278, 352718000)
    with pytest.raises(InvalidValue):
        xfgcu.epoch2time([2023, 2, 29, 0, 0, 0])


def test_support_lookup() -> None:
    assert xfgcu.supports(int(PodCode.D_90PRO_T), xfgcu.Order.SPOT_TEMP)
    assert not xfgcu.supports(int(PodCode.D_90PRO_V), xfgcu.Order.SPOT_TEMP)


def test_cli_decode_prints_units_and_names() -> None:
    env = {"PYTHONPATH": str(ROOT / "generated" / "python")}
    done = subprocess.run([sys.executable, "-m", "xfgcu", "decode", A2.hex(" ")], capture_output=True, text=True, env=env, check=True)
    for text in ("head_follow", "D-90AI", "589.4 m", "29.9 x", "order 0x20 shutter, execution state 0x00 success"):
        assert text in done.stdout
    bad = subprocess.run([sys.executable, "-m", "xfgcu", "decode", A2.hex()[:-2] + "00"], capture_output=True, text=True, env=env)
    assert bad.returncode == 1 and "bad_crc" in bad.stderr
    as_json = subprocess.run(
        [sys.executable, "-m", "xfgcu", "decode", "--json", A1.hex()], capture_output=True, text=True, env=env, check=True
    )
    assert '"pitch_control": 100' in as_json.stdout


def test_cli_dump_finds_every_packet_in_a_raw_stream(tmp_path: Path) -> None:
    vectors = packets()
    stream = bytearray(b"\x00\xa8")
    for v in vectors:
        stream += bytes.fromhex(v["hex"]) + b"\x55"
    bad_crc = bytearray(A1)
    bad_crc[-1] ^= 1
    v3 = as_version(A1, 3)  # a version this package does not implement: framed well, but it does not decode
    stream += bad_crc + v3 + A2[:40]  # and a packet cut off at the end
    log = tmp_path / "uart.bin"
    log.write_bytes(bytes(stream))
    env = {"PYTHONPATH": str(ROOT / "generated" / "python")}
    done = subprocess.run([sys.executable, "-m", "xfgcu", "dump", "--json", str(log)], capture_output=True, text=True, env=env)
    assert done.returncode == 1  # the version-3 packet
    lines = [json.loads(line) for line in done.stdout.splitlines()]
    assert [d["order"] for d in lines] == [v["expect"]["order"] for v in vectors]
    assert "error: packet 63: unsupported_version" in done.stderr
    # skipped: 2 leading + 62 separators + the 72 of the bad packet + the 40 cut off; the last separator and the bad packet are one run
    assert "packets 63, skipped_bytes 176, garbage_runs 64, crc_errors 1, bad_lengths 0, incomplete 1" in done.stderr
    piped = subprocess.run(
        [sys.executable, "-m", "xfgcu", "dump", "-"], input=bytes.fromhex(vectors[0]["hex"]), capture_output=True, env=env, check=True
    )
    assert piped.stdout.decode().startswith("packet 1: host packet, protocol version 2")


def test_docstring_examples() -> None:
    import doctest

    assert doctest.testmod(xfgcu).failed == 0


def test_readme_example() -> None:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    code = text.split("```python\n", 1)[1].split("```", 1)[0]
    exec(compile(code, "README.md", "exec"), {})


@given(st.binary(max_size=300))
def test_random_bytes_never_crash(data: bytes) -> None:
    try:
        packet = decode(data)
    except xfgcu.DecodeError:
        return
    assert encode(packet) == data


@given(st.sampled_from([b"\xa8\xe5", b"\x8a\x5e"]), st.binary(min_size=67, max_size=200), st.integers(0, 2))
def test_framed_random_bodies_decode_losslessly_or_fail_typed(header: bytes, body: bytes, version_choice: int) -> None:
    # Right header, length and CRC, so the parser reaches the frames and parameters.
    body = bytes([2 if version_choice else body[0]]) + body[1:]
    length = 2 + 2 + len(body) + 2
    data = header + length.to_bytes(2, "little") + body
    data += binascii.crc_hqx(data, 0).to_bytes(2, "big")
    try:
        packet = decode(data)
    except (xfgcu.BadParams, xfgcu.UnsupportedVersion, xfgcu.BadLength):
        return
    assert encode(packet) == data


def test_wrong_input_type_is_a_type_error() -> None:
    with pytest.raises(TypeError, match="expected bytes"):
        decode("a8e5")  # type: ignore[arg-type]


def test_failed_camera_mask() -> None:
    fb = xfgcu.Feedback(xfgcu.Order.ZOOM_TO, 0x03)
    assert fb.state_name == "failed_cameras"
    assert fb.failed_cameras == xfgcu.CameraMask.CAMERA_1 | xfgcu.CameraMask.CAMERA_2


def test_strict_encode_checks_documented_frame_ranges() -> None:
    pkt = HostPacket(HostMain(carrier_pitch=9500))
    encode(pkt)  # the type holds it: by default it is encoded as given
    with pytest.raises(InvalidValue, match=r"host_main\.carrier_pitch: 9500 is outside the documented range \[-9000, 9000\]"):
        encode(pkt, strict=True)
    assert pkt.main.range_violations() and not HostMain().range_violations()
    flag = HostPacket(HostMain(pitch_control=True))
    assert encode(flag) == encode(HostPacket(HostMain(pitch_control=1)))  # a bool is an int, as struct packs it
    with pytest.raises(InvalidValue, match=r"host_main\.pitch_control: expected an integer, got bool"):
        encode(flag, strict=True)


def test_decoded_objects_have_every_field() -> None:
    """decode builds packets without their __init__: every dataclass field must still be set."""
    import dataclasses

    import yaml

    root = Path(__file__).resolve().parent.parent
    vectors = yaml.safe_load((root / "conformance" / "vectors" / "packets.yaml").read_text())["vectors"]
    seen = set()
    for v in vectors:
        v2 = bytes.fromhex(v["hex"])
        for data in (v2, as_version(v2, 1)):  # and the same packet as protocol V0.1
            try:
                pkt = xfgcu.decode(data)
            except xfgcu.GcuError:
                assert data[4] == 1  # a V0.2 command V0.1 does not have
                continue
            for obj in (pkt, pkt.main, pkt.sub, getattr(pkt, "command", None), getattr(pkt, "feedback", None)):
                if obj is None:
                    continue
                seen.add((data[4], type(obj).__name__))
                for f in dataclasses.fields(obj):
                    getattr(obj, f.name)  # AttributeError if decode left a slot empty
                for name, kind, cls, *_ in getattr(obj, "FIELDS", ()):
                    if kind in ("bits", "enum"):
                        assert type(getattr(obj, name)) is cls, (type(obj).__name__, name)
    for version in (1, 2):
        for name in ("HostPacket", "GcuPacket", "HostMain", "GcuMain", "HostSub", "GcuSub", "Feedback"):
            assert (version, name) in seen


def test_memoryviews_that_are_not_plain_bytes_get_a_type_error() -> None:
    """A memoryview of 16-bit items, of signed bytes or with a step is refused by type, not misread."""
    import yaml

    root = Path(__file__).resolve().parent.parent
    data = bytes.fromhex(yaml.safe_load((root / "conformance" / "vectors" / "packets.yaml").read_text())["vectors"][0]["hex"])
    assert xfgcu.decode(memoryview(data)) == xfgcu.decode(data)
    for view, words in (
        (memoryview(data).cast("H"), "format 'H'"),
        (memoryview(data).cast("b"), "format 'b'"),
        (memoryview(data + data)[::2], "not contiguous"),
    ):
        with pytest.raises(TypeError, match=words):
            xfgcu.decode(view)


def test_encode_rejects_a_payload_the_length_field_cannot_hold() -> None:
    """A command class of the caller's may return any bytes: more than a packet holds is an InvalidValue.

    Before, encode wrote such a packet (its length field past MAX_LENGTH) and decode then refused it.
    """

    class Raw:
        order = 0x99

        def __init__(self, size: int) -> None:
            self.size = size

        def pack_params(self) -> bytes:
            return bytes(self.size)

    most = xfgcu.framing.MAX_LENGTH - xfgcu.framing.MIN_LENGTH
    data = encode(HostPacket(command=Raw(most)))  # type: ignore[arg-type]
    assert len(data) == xfgcu.framing.MAX_LENGTH and decode(data).command == xfgcu.v0_2.UnknownCommand(0x99, bytes(most))
    with pytest.raises(InvalidValue, match=f"at most {most}"):
        encode(HostPacket(command=Raw(most + 1)))  # type: ignore[arg-type]
