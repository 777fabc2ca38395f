"""The carrier tracker of the MAVLink bridge: MAVLink messages in, the client's carrier setters out."""

from __future__ import annotations

import math

import pytest
from mavlink_peers import mav  # noqa: E402
from xfgcu_mavlink.attitude import euler_to_quaternion  # noqa: E402
from xfgcu_mavlink.carrier import CarrierTracker  # noqa: E402


class Sink:
    def __init__(self) -> None:
        self.carrier: dict[str, object] = {}
        self.gnss: dict[str, object] | None = None

    def set_carrier(self, **kw: object) -> None:
        self.carrier = kw

    def set_gnss(self, **kw: object) -> None:
        self.gnss = kw

    def clear_gnss(self) -> None:
        self.gnss = None


def test_autopilot_state_for_gimbal_device_and_the_acceleration() -> None:
    t = CarrierTracker()
    q = euler_to_quaternion(math.radians(-4), math.radians(7), math.radians(-120))
    t.feed(mav.MAVLink_autopilot_state_for_gimbal_device_message(1, 154, 1_000_000, q, 0, 1.0, 2.0, -0.5, 0, 0, 0, 0), now=10.0)
    t.feed(mav.MAVLink_autopilot_state_for_gimbal_device_message(1, 154, 1_500_000, q, 0, 2.0, 2.0, -1.5, 0, 0, 0, 0), now=10.5)
    sink = Sink()
    t.apply(sink, now=10.6)
    assert sink.carrier["ins_valid"] is True
    assert (sink.carrier["roll_deg"], sink.carrier["pitch_deg"], sink.carrier["yaw_deg"]) == pytest.approx((-4.0, 7.0, 240.0))
    assert sink.carrier["vel_mps"] == pytest.approx((2.0, 2.0, 1.5))  # north, east, up
    assert sink.carrier["accel_mps2"] == pytest.approx((2.0, 0.0, 2.0))  # (v2 - v1) / 0.5 s
    # GLOBAL_POSITION_INT (cm/s, ms) keeps its own difference: the two sources do not mix
    t.feed(mav.MAVLink_global_position_int_message(1500, 1, 2, 3000, 4000, 200, 200, -150, 0), now=10.6)
    t.apply(sink, now=10.7)
    assert sink.carrier["vel_mps"] == pytest.approx((2.0, 2.0, 1.5)) and sink.carrier["accel_mps2"] == pytest.approx((2.0, 0.0, 2.0))
    t.feed(mav.MAVLink_global_position_int_message(1600, 1, 2, 3000, 4000, 210, 200, -150, 0), now=10.7)
    t.apply(sink, now=10.8)
    assert sink.carrier["accel_mps2"] == pytest.approx((1.0, 0.0, 0.0))
    t.apply(sink, now=13.0)  # nothing for over 2 s
    assert sink.carrier["vel_mps"] == (0.0, 0.0, -0.0) and sink.carrier["ins_valid"] is False


def test_no_fix_means_no_satellites_and_stale_data_is_not_sent() -> None:
    t = CarrierTracker(attitude_timeout=0.5, position_timeout=2.0)
    t.feed(mav.MAVLink_attitude_message(0, 0.1, 0.2, 0.3, 0, 0, 0), now=0.0)
    t.feed(mav.MAVLink_global_position_int_message(0, 473977419, 85455938, 488123, 30500, 0, 0, 0, 0), now=0.0)
    t.feed(mav.MAVLink_gps_raw_int_message(0, 2, 0, 0, 0, 0, 0, 0, 0, 9), now=0.0)  # a 2D fix
    sink = Sink()
    t.apply(sink, now=0.1)
    assert sink.gnss is not None and sink.gnss["satellites"] == 0 and sink.gnss["gps_time_s"] is None
    assert sink.gnss["lat_deg"] == pytest.approx(47.3977419, abs=1e-9) and sink.gnss["alt_m"] == pytest.approx(488.123)
    t.apply(sink, now=1.0)
    assert sink.carrier["ins_valid"] is False and sink.carrier["roll_deg"] == 0.0
    assert sink.gnss is not None
    t.apply(sink, now=2.5)
    assert sink.gnss is None
    assert t.feed(mav.MAVLink_attitude_message(0, math.nan, 0, 0, 0, 0, 0), now=3.0) and t.stats.rejected == 1
    assert t.feed(mav.MAVLink_global_position_int_message(0, 910000000, 0, 0, 0, 0, 0, 0, 0), now=3.0) and t.stats.rejected == 2
    assert not t.feed(mav.MAVLink_heartbeat_message(0, 0, 0, 0, 0, 3), now=3.0)


def test_gps_time_follows_system_time_and_the_leap_seconds_option() -> None:
    t = CarrierTracker(leap_seconds=18)
    t.feed(mav.MAVLink_system_time_message(1_765_000_000_500_000, 0), now=100.0)
    assert t.gps_time_s(100.25) == pytest.approx(1_765_000_000.75 + 18)
