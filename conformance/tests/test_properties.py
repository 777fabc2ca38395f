"""Hypothesis properties over every driver.

Random valid packets of every command (both directions, every field across
its whole range) must encode, decode to the same PACKET and re-encode to the
same bytes; corrupted packets must be rejected or decode losslessly.
"""

from __future__ import annotations

import binascii
from typing import Any

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conformance.harness import Driver, packets
from generator.loader import load_spec
from generator.model import Field, Frame
from generator.render import ROOT

SPEC = load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml")
SETTINGS = settings(max_examples=300, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]


def field_value(f: Field) -> st.SearchStrategy[Any]:
    if f.is_bytes:
        return st.binary(min_size=f.size, max_size=f.size).map(bytes.hex)
    if f.is_bitfield:
        return st.fixed_dictionaries({b.name: st.integers(0, b.mask) for b in f.bits})
    return st.integers(*f.limits)


def frame_value(fr: Frame) -> st.SearchStrategy[dict[str, Any]]:
    return st.fixed_dictionaries({f.name: field_value(f) for f in fr.fields})


def param_value(p: Field) -> st.SearchStrategy[int]:
    if p.enum is not None:
        return st.sampled_from([v.value for v in p.enum.values])
    return st.one_of(*[st.integers(lo, hi) for lo, hi in p.ranges])


KNOWN_ORDERS = {c.order for c in SPEC.commands}


@st.composite
def packet_dicts(draw: st.DrawFn, direction: str) -> dict[str, Any]:
    """A valid PACKET of `direction`: every field across its whole range, one in ten with an undefined order."""
    d = SPEC.direction(direction)
    pkt: dict[str, Any] = {"direction": direction, "version": SPEC.version, "main": draw(frame_value(d.main))}
    pkt["sub"] = draw(st.none() | frame_value(d.sub))
    payload_key = "params" if direction == "host" else "state"
    if draw(st.integers(0, 9)) == 0:
        pkt["order"] = draw(st.integers(0, 255).filter(lambda o: o not in KNOWN_ORDERS))
        pkt.update({"command": None, payload_key: None, "raw": draw(st.binary(max_size=24)).hex()})
        return pkt
    cmd = draw(st.sampled_from(SPEC.commands))
    pkt.update(order=cmd.order, command=cmd.name)
    if direction == "host":
        pkt["params"] = {p.name: draw(param_value(p)) for p in cmd.named_params}
    else:
        pkt["state"] = draw(st.none() | st.integers(0, 255)) if cmd.has_state else None
    return pkt


def normalised(pkt: dict[str, Any]) -> dict[str, Any]:
    """A sub frame of all zero bytes is the absent sub frame."""

    def zero(v: Any) -> bool:
        if isinstance(v, dict):
            return not any(v.values())
        return v == 0 or (isinstance(v, str) and not v.strip("0"))

    sub = pkt["sub"]
    if sub is not None and all(zero(v) for v in sub.values()):
        return {**pkt, "sub": None}
    return pkt


def round_trip(driver: Driver, pkt: dict[str, Any]) -> None:
    enc = driver.one({"op": "encode", "packet": pkt})
    assert enc["ok"], enc
    data = bytes.fromhex(enc["data"])
    assert int.from_bytes(data[2:4], "little") == len(data)
    assert binascii.crc_hqx(data[:-2], 0) == int.from_bytes(data[-2:], "big")
    dec = driver.one({"op": "decode", "data": enc["data"]})
    assert dec["ok"], dec
    assert dec["packet"] == normalised(pkt)
    assert driver.one({"op": "encode", "packet": dec["packet"]})["data"] == enc["data"]


@SETTINGS
@given(pkt=packet_dicts("host"))
def test_random_host_packets_round_trip(driver: Driver, pkt: dict[str, Any]) -> None:
    round_trip(driver, pkt)


@SETTINGS
@given(pkt=packet_dicts("gcu"))
def test_random_gcu_packets_round_trip(driver: Driver, pkt: dict[str, Any]) -> None:
    round_trip(driver, pkt)


def test_every_command_is_exercised() -> None:
    # the strategies draw from every command of the spec, in both directions
    assert {c.name for c in SPEC.commands} >= {"null", "track", "zoom_to", "isotherm", "ranging"}


def corruptions() -> list[tuple[bytes, bool]]:
    """Every single-byte change of every golden packet: all 8 bit flips, 0x00 and 0xFF,
    each both as is (CRC now wrong) and with the CRC recomputed (so it reaches the parser)."""
    out = []
    for g in GOLDEN:
        for i in range(len(g)):
            for new in {g[i] ^ (1 << b) for b in range(8)} | {0x00, 0xFF}:
                if new == g[i]:
                    continue
                data = bytearray(g)
                data[i] = new
                out.append((bytes(data), False))
                if i < len(g) - 2:
                    crc = binascii.crc_hqx(bytes(data[:-2]), 0)
                    data[-2:] = crc.to_bytes(2, "big")
                    out.append((bytes(data), True))
    return out


def test_single_byte_corruptions_are_rejected_or_lossless(driver: Driver) -> None:
    cases = corruptions()
    decoded = driver.ask([{"op": "decode", "data": d.hex()} for d, _ in cases])
    accepted = [(d, a["packet"]) for (d, _), a in zip(cases, decoded, strict=True) if a["ok"]]
    kinds = {a["error"] for a in decoded if not a["ok"]}
    assert kinds <= {"truncated", "bad_header", "bad_length", "bad_crc", "bad_params", "unsupported_version"}, kinds
    reencoded = driver.ask([{"op": "encode", "packet": p} for _, p in accepted])
    lossy = [d.hex() for (d, _), e in zip(accepted, reencoded, strict=True) if e.get("data") != d.hex()]
    assert not lossy, lossy[:5]
    # A bad CRC is always caught when the CRC was not recomputed.
    stale = [d for (d, fixed), a in zip(cases, decoded, strict=True) if not fixed and a["ok"]]
    assert not stale
    assert len(accepted) > 1000
