"""The modelled pod (xfgcu.pod) in virtual time: angle integration, limits, targets, modes."""

from __future__ import annotations

import dataclasses
import re
from pathlib import Path

import pytest
import yaml
from xfgcu import (
    COMMANDS,
    Calibration,
    EulerControl,
    Fpv,
    GazeGuide,
    GcuPacket,
    HeadFollow,
    HeadLock,
    HostMain,
    HostPacket,
    HostSub,
    Neutral,
    Null,
    Order,
    Orthoview,
    PodCode,
    PodMode,
    SubRequest,
    ZoomTo,
    decode_gcu,
    decode_host,
    encode,
    facts,
)
from xfgcu.pod import CONTROL, EULER, INVALID, MODE_OF, RELATIVE, VELOCITY, Pod, Profile, Session
from xfgcu.v0_2.frames import HostMainStatus
from xfgcu.v0_2.support import supports

PEERS = Path(__file__).resolve().parents[1] / "conformance" / "vectors" / "peers.yaml"

STEP = 0.02


class Host:
    """Drives a Pod with host packets at 50 Hz of virtual time."""

    def __init__(self, pod: Pod) -> None:
        self.pod = pod
        self.session = Session()
        self.now = 0.0
        self.control = (0, 0, 0)
        self.valid = False
        self.carrier = (0.0, 0.0, 0.0)
        self.ins = False
        self.send(Null())

    def packet(self, command: object) -> HostPacket:
        main = HostMain(sub_request=SubRequest.SUB_FRAME_1)
        main.roll_control, main.pitch_control, main.yaw_control = self.control
        main.status = HostMainStatus(ins_valid=self.ins, control_valid=self.valid)
        main.carrier_roll_deg, main.carrier_pitch_deg, main.carrier_yaw_deg = self.carrier
        return HostPacket(main, command=command)  # type: ignore[arg-type]

    def send(self, command: object) -> GcuPacket:
        answer = self.pod.handle(self.packet(command), self.now, self.session)
        self.now += STEP
        return answer

    def run(self, seconds: float) -> GcuPacket:
        answer = self.send(Null())
        for _ in range(round(seconds / STEP) - 1):
            answer = self.send(Null())
        return answer

    def command(self, command: object) -> GcuPacket:
        answer = self.send(command)
        self.send(Null())
        return answer


def test_the_control_table_is_the_spec_s() -> None:
    """CONTROL is the spec's `control` table, which the generated classes carry in their docstrings."""
    words = {"euler angle": EULER, "relative angle": RELATIVE, "angular velocity": VELOCITY, "invalid": INVALID}
    found = {}
    for order, cls in COMMANDS.items():
        doc = " ".join((cls.__doc__ or "").split())
        match = re.search(r"Control values: roll ([a-z ]+), pitch ([a-z ]+), yaw ([a-z ]+)\.", doc)
        if match:
            found[order] = tuple(words[g] for g in match.groups())
    assert found == CONTROL
    for order, mode in MODE_OF.items():
        assert order in CONTROL or order == Order.CLICK_TO_AIM
        assert PodMode(mode).known


def test_angular_velocity_integrates_into_the_angle() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(HeadLock())
    host.control, host.valid = (0, 100, -250), True  # pitch +10 deg/s, yaw -25 deg/s at 1x
    answer = host.run(2.0)
    assert answer.main.abs_pitch_deg == pytest.approx(20.0, abs=0.25)
    assert answer.main.abs_yaw_deg == pytest.approx(310.0, abs=0.6)  # -50 deg, wrapped into [0, 360)
    assert answer.main.ang_vel_x_dps == pytest.approx(-10.0, abs=0.01)  # camera X is minus pitch (Appendix 4)
    assert answer.main.ang_vel_z_dps == pytest.approx(-25.0, abs=0.01)
    host.valid = False  # control values invalid: the camera holds still
    held = host.run(1.0).main.abs_pitch_deg
    assert host.run(1.0).main.abs_pitch_deg == held


def test_the_rate_resolution_is_divided_by_the_zoom() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(HeadLock())
    host.command(ZoomTo(cameras=0x01, zoom=-100))
    host.run(2.0)
    assert host.pod.zoom[0].x == 10.0
    host.control, host.valid = (0, 100, 0), True  # 10 deg/s at 1x = 1 deg/s at 10x
    assert host.run(2.0).main.abs_pitch_deg == pytest.approx(2.0, abs=0.05)


def test_angles_stay_within_the_limits() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(HeadLock())
    host.control, host.valid = (0, 1500, 0), True  # 150 deg/s up
    assert host.run(2.0).main.abs_pitch_deg == 90.0
    host.control = (0, -1500, 0)
    assert host.run(0.5).main.abs_pitch_deg < 90.0  # no wind-up beyond the limit
    assert host.run(2.0).main.abs_pitch_deg == -120.0
    limited = Profile.for_model(PodCode.D_90AI)
    host = Host(Pod(profile=dataclasses.replace(limited, yaw_limits=(-30.0, 30.0))))
    host.command(HeadLock())
    host.control, host.valid = (0, 0, 1000), True
    assert host.run(2.0).main.rel_angle_z_deg == 30.0


def test_head_lock_holds_the_yaw_in_space_and_head_follow_follows_the_carrier() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.ins = True
    host.command(HeadLock())
    host.carrier = (0.0, 0.0, 40.0)
    answer = host.run(1.0)
    assert answer.main.abs_yaw_deg == 0.0 and answer.main.rel_angle_z_deg == -40.0
    host.command(HeadFollow())
    host.carrier = (0.0, 0.0, 100.0)
    answer = host.run(1.0)
    assert answer.main.rel_angle_z_deg == -40.0 and answer.main.abs_yaw_deg == 60.0
    host.carrier = (10.0, 0.0, 100.0)  # roll invalid in head follow: the horizon stays level
    answer = host.run(0.5)
    assert answer.main.abs_roll_deg == 0.0 and answer.main.rel_angle_y_deg == -10.0


def test_euler_targets_are_reached_at_the_slew_rate() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(EulerControl())
    host.control, host.valid = (1000, -4500, 9000), True  # roll 10, pitch -45, yaw 90 deg
    early = host.run(0.1).main
    assert -20.0 <= early.abs_pitch_deg < 0  # 180 deg/s: at most 18 deg after 0.1 s
    answer = host.run(1.0).main
    assert (answer.abs_roll_deg, answer.abs_pitch_deg, answer.abs_yaw_deg) == (10.0, -45.0, 90.0)
    host.valid = False  # invalid: the last target is held
    assert host.run(0.5).main.abs_pitch_deg == -45.0


def test_fpv_takes_relative_angles_and_orthoview_looks_down() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.ins, host.carrier = True, (0.0, 5.0, 30.0)
    host.command(Fpv())
    host.control, host.valid = (0, -1000, 2000), True  # relative pitch -10, yaw +20
    answer = host.run(1.0).main
    assert (answer.rel_angle_x_deg, answer.rel_angle_z_deg) == (10.0, 20.0)
    assert (answer.abs_pitch_deg, answer.abs_yaw_deg) == (-5.0, 50.0)
    host.valid = False
    host.command(Orthoview())
    assert host.run(1.0).main.abs_pitch_deg == -90.0


def test_neutral() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(HeadLock())
    host.control, host.valid = (0, -300, 300), True
    host.run(1.0)
    host.valid = False
    assert host.command(Neutral()).feedback.state_name == "success"
    answer = host.run(1.0).main
    assert (answer.rel_angle_x_deg, answer.rel_angle_z_deg) == (0.0, 0.0)
    host.command(EulerControl())
    assert host.command(Neutral()).feedback.state_name == "fail"  # no response in this mode


def test_calibration_reports_its_progress_to_repeats() -> None:
    profile = dataclasses.replace(Profile.for_model(PodCode.D_90AI), calibration_s=0.5)
    host = Host(Pod(profile=profile))
    assert host.send(Calibration()).feedback.state_name == "operating"
    assert host.send(Calibration()).feedback.state_name == "operating"  # a repeat: not restarted
    for _ in range(30):
        answer = host.send(Calibration())
    assert answer.feedback.state_name == "success"
    assert host.pod.calibrations == 1 and host.session.repeats == 31


def test_a_quiet_host_does_not_make_the_pod_jump() -> None:
    host = Host(Pod(PodCode.D_90AI))
    host.command(HeadLock())
    host.control, host.valid = (0, 100, 0), True
    host.send(Null())
    host.now += 10.0  # ten seconds without a packet
    assert host.send(Null()).main.abs_pitch_deg == pytest.approx(5.0, abs=0.3)  # at most 0.5 s counted


def test_models_follow_the_support_matrix() -> None:
    assert Profile.for_model(PodCode.D_90PRO_T).thermometry and Profile.for_model(PodCode.D_90PRO_T).thermal
    assert not Profile.for_model(PodCode.D_90PRO_V).thermometry
    assert Profile.for_model(PodCode.Z_1MINI).zoom_max == 1.0
    assert Profile.for_model(PodCode.Z_1PRO).zoom_max == 30.0  # zoom to: Y on a real pod's answer
    assert Profile.for_model(PodCode.D_90AI).cameras == 0x03


def test_carrier_values_outside_their_ranges_wrap_or_clamp() -> None:
    """ArduPilot puts its signed yaw into the U16 yaw field: -120.00 deg arrives as 53537 (535.37 deg).

    The modelled pod reads a carrier angle as an angle: yaw and roll wrap into their circle
    (535.37 -> 175.37 deg, not the -120 deg the host meant, so the host's error shows in the
    reported angles), pitch is clamped to [-90, 90]; each adjusted value is counted.
    """
    host = Host(Pod(PodCode.D_90AI))
    host.ins = True
    host.command(HeadFollow())  # yaw follows the carrier: the reported yaw is the carrier's
    host.carrier = (200.0, 0.0, 535.37)  # roll 200 deg is outside [-180, 180) too
    main = host.run(1.0).main
    assert main.abs_yaw_deg == 175.37 and main.rel_angle_z_deg == 0.0
    assert host.pod.carrier[0] == -160.0  # -160 deg: more than the roll joint's 45 deg can level
    host.carrier = (0.0, 100.0, 0.0)  # pitch 100 deg: beyond the document's [-90, 90]
    host.run(0.1)
    assert host.pod.carrier[1] == 90.0
    adjusted = host.pod.adjusted
    assert adjusted["host_main.carrier_yaw"] == 50 and adjusted["host_main.carrier_roll"] == 50
    assert adjusted["host_main.carrier_pitch"] == 5 and sum(adjusted.values()) == 105


def test_gnss_values_outside_their_ranges() -> None:
    pod = Pod(PodCode.D_90AI)
    sub = HostSub(header=1, satellites=12)
    sub.carrier_lat, sub.carrier_lon = 950_000_000, 1_900_000_000  # 95 deg, 190 deg
    pod.take_inputs(HostMain(status=HostMainStatus(ins_valid=True)), sub)
    assert pod.gnss is not None and (pod.gnss.lat, pod.gnss.lon) == (90.0, -170.0)
    assert pod.adjusted == {"host_sub.carrier_lat": 1, "host_sub.carrier_lon": 1}


@pytest.mark.parametrize(
    ("host_id", "pod_id"),
    [
        ("gogoguard-zoom-to-1x", "gogoguard-z1pro-zoom-to-success"),
        ("gogoguard-focus", "gogoguard-z1pro-focus-fail"),
    ],
)
def test_the_modelled_z1pro_answers_as_the_real_one(host_id: str, pod_id: str) -> None:
    """A real Z-1Pro (GoGoGuard's logs) answered zoom to with success and focus with fail.

    Appendix 8's zoom-to cell for the Z-1Pro is inferred; the spec takes Y on this answer
    (spec/notes/appendix8-support-matrix.md, section 3a), and focus is read N. The virtual
    Z-1Pro must give the real pod's execution state to the peer's own packet.
    """
    vectors = {v["id"]: v for v in yaml.safe_load(PEERS.read_text(encoding="utf-8"))["vectors"]}
    sent = decode_host(bytes.fromhex(vectors[host_id]["hex"]))
    real = decode_gcu(bytes.fromhex(vectors[pod_id]["hex"]))
    assert real.sub is not None and real.sub.pod_code == PodCode.Z_1PRO
    assert real.feedback.order == sent.command.order
    pod = Pod(PodCode.Z_1PRO)
    session = Session()
    pod.handle(decode_host(bytes.fromhex(vectors["gogoguard-probe"]["hex"])), 0.0, session)
    answer = pod.handle(sent, 0.02, session)
    assert answer.feedback.order == real.feedback.order
    assert answer.feedback.state == real.feedback.state
    assert supports(PodCode.Z_1PRO, sent.command.order) == (real.feedback.state == 0)


def test_facts_name_what_the_codecs_accept_and_the_sub_frame_header() -> None:
    """facts.PARAMS: `accepted` is what the codec takes, `unstated` the spec's range the document lacks."""
    lon = facts.PARAMS[("gaze_guide", "lon")]
    assert lon.accepted == ((-(2**31), 2**31 - 1),) and lon.type == "s32"
    assert lon.unstated == ((-1800000000, 1800000000),) and "seed line" in lon.unstated_source
    zoom = facts.PARAMS[("zoom_to", "zoom")]
    assert zoom.accepted == ((-32768, -10), (1, 10000)) and zoom.unstated == ()
    host = Host(Pod(PodCode.D_90AI))
    off = facts.SUB_FRAME_OFFSET
    far = host.packet(GazeGuide(lon=lon.accepted[0][1], lat=0, alt=0))  # outside +-180 deg: decodes
    assert decode_host(encode(far)).command == far.command
    with pytest.raises(ValueError, match="zoom_to.zoom"):
        encode(host.packet(ZoomTo(cameras=1, zoom=zoom.accepted[1][1] + 1)))
    answer = encode(host.send(Null()))
    assert answer[off] == facts.SUB_FRAME_HEADER
    assert encode(host.packet(Null()))[off] == 0x00  # a host packet with no sub frame
