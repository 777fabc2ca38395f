"""The pod model under arbitrary host packets: every answer it gives is encodable.

Hypothesis drives `xfgcu.pod.Pod` of every model with sequences of CRC-valid host packets
whose fields take any value their type holds (the document's ranges are not enforced on
decode, so a real host can send all of them), with any command the codec accepts. Every
answer must encode, also with strict=True (the document's ranges), so the virtual GCU
never fails to answer.

Random sequences rarely reach a state that takes several conditions at once (issue 15's
overflow needs INS valid, a sub frame, an extreme altitude, ranging on and a camera looking
down; 200 hypothesis examples did not find it in the old model), so a deterministic sweep
also drives every model with carrier data at the ends of its fields and every command at the
ends of its parameters, ranging on; that sweep and the regression test below failed on the
old model.
"""

from __future__ import annotations

import dataclasses
import functools
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from xfgcu import COMMANDS, GcuPacket, HostMain, HostPacket, HostSub, PodCode, SubRequest, UnknownCommand, decode, encode, from_dict
from xfgcu.pod import Pod, Session

from generator.loader import load_spec
from generator.model import Field, Frame
from generator.render import ROOT

SPEC = load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml")
MODELS = sorted(int(v.value) for v in SPEC.enum("pod_code").values)
KNOWN_ORDERS = {c.order for c in SPEC.commands}


def param_value(p: Field) -> st.SearchStrategy[int]:
    if p.enum is not None:
        return st.sampled_from([v.value for v in p.enum.values])
    return st.one_of(*[st.integers(lo, hi) | st.sampled_from([lo, hi]) for lo, hi in p.ranges])


def _command(cls: Any) -> st.SearchStrategy[Any]:
    """Instances of one command class, its parameters anywhere in their documented ranges."""
    spec = next(c for c in SPEC.commands if c.order == cls.ORDER)
    kinds = dict(cls.PARAMS)
    fields = {p.name: param_value(p).map(kinds[p.name] or int) for p in spec.named_params}
    return st.fixed_dictionaries(fields).map(lambda params: cls(**params))


_COMMANDS = st.one_of(
    *[_command(cls) for cls in COMMANDS.values()],
    st.builds(UnknownCommand, st.integers(0, 255).filter(lambda o: o not in KNOWN_ORDERS), st.binary(max_size=16)),
)


def _field(f: Field) -> st.SearchStrategy[Any]:
    """Any value of the field's type, with its type's and the document's ends drawn often."""
    if f.is_bytes:
        return st.binary(min_size=f.size, max_size=f.size)
    lo, hi = f.limits
    ends = {lo, hi, 0, -1 if lo < 0 else 1} | {end for span in f.ranges for end in span}
    return st.integers(lo, hi) | st.sampled_from(sorted(ends))


def _frame(frame: Frame, cls: Any) -> st.SearchStrategy[Any]:
    """A frame (decoded from bytes, as the codec would) whose fields take any value."""
    values = st.tuples(*[_field(f) for f in frame.fields])
    return values.map(lambda raw: cls.unpack_from(bytes(cls.OFFSET) + cls.STRUCT.pack(*raw)))


_HOST = SPEC.direction("host")
_MAIN = _frame(_HOST.main, HostMain)
_SUB = _frame(_HOST.sub, HostSub)


@st.composite
def host_packets(draw: st.DrawFn) -> bytes:
    """The bytes of a CRC-valid host packet: its fields any value, its command any the codec accepts."""
    main = draw(_MAIN)
    if draw(st.booleans()):
        main.sub_request = SubRequest.SUB_FRAME_1
    sub = draw(_SUB) if draw(st.booleans()) else None
    return encode(HostPacket(main, sub, draw(_COMMANDS)))


def answer_all(model: int, packets: list[bytes], steps: list[float]) -> None:
    pod = Pod(model)
    session = Session()
    now = 0.0
    for data, dt in zip(packets, steps, strict=True):
        packet = decode(data)
        assert isinstance(packet, HostPacket)
        now += dt
        answer = pod.handle(packet, now, session)
        assert isinstance(answer, GcuPacket)
        assert answer.main.range_violations() == []
        assert answer.sub is None or answer.sub.range_violations() == []
        reply = encode(answer, strict=True)  # raises InvalidValue naming the field otherwise
        assert decode(reply) == answer


@st.composite
def host_sequences(draw: st.DrawFn) -> list[bytes]:
    """What a host sends: carrier data that mostly repeats from packet to packet, any commands."""
    main, sub = draw(_MAIN), draw(_SUB)
    out = []
    for _ in range(draw(st.integers(1, 10))):
        if draw(st.integers(0, 3)) == 0:
            main, sub = draw(_MAIN), draw(_SUB)
        request = SubRequest.SUB_FRAME_1 if draw(st.booleans()) else main.sub_request
        packet = HostPacket(dataclasses.replace(main, sub_request=request), sub if draw(st.booleans()) else None, draw(_COMMANDS))
        out.append(encode(packet))
    return out


@settings(max_examples=200, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(model=st.sampled_from(MODELS), packets=host_sequences(), data=st.data())
def test_every_answer_of_every_model_is_encodable(model: int, packets: list[bytes], data: st.DataObject) -> None:
    steps = data.draw(st.lists(st.sampled_from([0.0, 1e-9, 0.001, 0.02, 0.3, 10.0]), min_size=len(packets), max_size=len(packets)))
    answer_all(model, packets, steps)


def _carriers() -> list[tuple[dict[str, Any], dict[str, Any]]]:
    """Carrier data at the ends of their types and of the document's ranges (INS and controls valid)."""

    def frame(fr: Frame, end: int, **values: int) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for f in fr.fields:
            if f.is_bytes:
                out[f.name] = "00" * f.size
            elif f.is_bitfield:
                out[f.name] = {b.name: b.mask for b in f.bits}
            else:
                out[f.name] = f.limits[end]
        return {**out, **values}

    host = SPEC.direction("host")
    zero = {f.name: 0 for f in host.main.fields if not f.is_bytes and not f.is_bitfield}
    return [
        (frame(host.main, 0, sub_request=1), frame(host.sub, 0)),
        (frame(host.main, 1, sub_request=1), frame(host.sub, 1)),
        (frame(host.main, 0, **{**zero, "carrier_pitch": -9000, "sub_request": 1}), frame(host.sub, 0, relative_height=0)),
        (frame(host.main, 1, **{**zero, "carrier_pitch": 9000, "sub_request": 1}), frame(host.sub, 1, relative_height=0)),
        (
            frame(host.main, 0, **{**zero, "carrier_yaw": 53537, "carrier_pitch": -4500, "sub_request": 1}),
            frame(host.sub, 1, relative_height=100_000),
        ),
    ]


@functools.cache
def _extreme_host_packets() -> list[bytes]:
    """For each extreme carrier: ranging on, then every command at the ends of its parameters."""
    out = []
    for main, sub in _carriers():
        base = {"direction": "host", "version": SPEC.version, "main": main, "sub": sub}
        null = encode(from_dict({**base, "order": 0, "command": "null", "params": {}}))
        out += [encode(from_dict({**base, "order": 0x81, "command": "ranging", "params": {"mode": 2}})), null]
        for end in (0, 1):
            for cmd in SPEC.commands:
                params = {}
                for p in cmd.named_params:
                    params[p.name] = p.enum.values[-end].value if p.enum is not None else p.ranges[-end][end]
                out += [encode(from_dict({**base, "order": cmd.order, "command": cmd.name, "params": params})), null]
    return out


@pytest.mark.parametrize("model", MODELS)
def test_every_model_answers_extreme_carrier_data_and_parameters(model: int) -> None:
    packets = _extreme_host_packets()
    answer_all(model, packets, [0.02] * len(packets))


def test_the_reported_target_altitude_stays_inside_s32() -> None:
    """The packet of issue 15: INS valid, carrier pitch -9000, carrier altitude -2147483648, ranging on.

    The pod looked down from the lowest altitude an s32 holds, and the target altitude below
    it (-2147776799 mm) did not fit the field: an InvalidValue traceback and no answer.
    """
    d = SPEC.direction("host")
    main = {f.name: ("00" * f.size if f.is_bytes else {b.name: 0 for b in f.bits} if f.is_bitfield else 0) for f in d.main.fields}
    main["status"] = {**main["status"], "ins_valid": 1}
    main.update(carrier_pitch=-9000, sub_request=1)
    sub = {f.name: ("00" * f.size if f.is_bytes else 0) for f in d.sub.fields}
    sub.update(header=1, carrier_alt=-2147483648, satellites=12)  # relative height 0: unknown
    base = {"direction": "host", "version": SPEC.version, "main": main, "sub": sub}
    ranging = encode(from_dict({**base, "order": 0x81, "command": "ranging", "params": {"mode": 2}}))
    null = encode(from_dict({**base, "order": 0, "command": "null", "params": {}}))
    pod, session = Pod(PodCode.D_90AI), Session()
    answers = [pod.handle(decode(ranging), 0.0, session)]  # type: ignore[arg-type]
    for step in range(1, 30):  # the camera slews from the carrier's -90 deg back to level
        answers.append(pod.handle(decode(null), step * 0.02, session))  # type: ignore[arg-type]
    for answer in answers:
        encode(answer, strict=True)
    looking_down = [a for a in answers if a.main.pod_status.range_valid and a.main.abs_pitch < -1000]
    assert looking_down, "the camera never looked down"
    assert all(a.sub is not None and a.sub.target_alt == -2147483648 for a in looking_down)  # clamped to the field
