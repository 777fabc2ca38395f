"""Every codec against the document's own bytes (conformance/vectors/)."""

from __future__ import annotations

import binascii
from typing import Any

import pytest

from conformance.harness import Driver, decode_mismatches, packets, vectors

PACKETS = packets()
IDS = [v["id"] for v in PACKETS]


def test_vector_set_is_complete() -> None:
    # Appendix 1 and 2 hold one packet each; Appendix 5 holds the captioned examples.
    sources = [v["source"] for v in PACKETS]
    assert sources.count("Appendix 1") == 1
    assert sources.count("Appendix 2") == 1
    assert sources.count("Appendix 5") >= 60
    assert len(set(IDS)) == len(IDS)
    assert all(v.get("hex") for v in PACKETS), "every vector must be transcribed and CRC-verified"


@pytest.mark.parametrize("vec", PACKETS, ids=IDS)
def test_vector_bytes_check_themselves(vec: dict[str, Any]) -> None:
    # Independent of every codec: the transcription's own CRC and length field.
    data = bytes.fromhex(vec["hex"])
    assert binascii.crc_hqx(data[:-2], 0) == int.from_bytes(data[-2:], "big")
    assert int.from_bytes(data[2:4], "little") == len(data)


def test_golden_packets_decode_to_the_documented_values(driver: Driver) -> None:
    answers = driver.ask([{"op": "decode", "data": v["hex"]} for v in PACKETS])
    failures: list[str] = []
    for vec, ans in zip(PACKETS, answers, strict=True):
        failures += decode_mismatches(vec, ans)
    assert not failures, "\n".join(failures)


def test_golden_packets_reencode_byte_identically(driver: Driver) -> None:
    decoded = driver.ask([{"op": "decode", "data": v["hex"]} for v in PACKETS])
    encoded = driver.ask([{"op": "encode", "packet": d["packet"]} for d in decoded])
    bad = [f"{v['id']}: {e}" for v, e in zip(PACKETS, encoded, strict=True) if e.get("data") != v["hex"]]
    assert not bad, "\n".join(bad)


def test_crc_vectors(driver: Driver) -> None:
    vecs = vectors("crc")["vectors"]
    answers = driver.ask([{"op": "crc16", "data": v["data"]} for v in vecs])
    bad = [f"{v['name']}: {a}" for v, a in zip(vecs, answers, strict=True) if a != {"ok": True, "crc": v["crc"]}]
    assert not bad, "\n".join(bad)
    lengths = {len(bytes.fromhex(v["data"])) for v in vecs}
    assert max(lengths) > 255


@pytest.mark.parametrize("op", ["epoch2time", "gpst2time", "time2gps"])
def test_gps_time_vectors(driver: Driver, op: str) -> None:
    vecs = vectors("gps_time")[op]
    inputs = {"epoch2time": ("ep",), "gpst2time": ("week", "sec"), "time2gps": ("time",)}[op]
    outputs = {"epoch2time": ("time",), "gpst2time": ("time",), "time2gps": ("week", "msec")}[op]
    answers = driver.ask([{"op": op, **{k: v[k] for k in inputs}} for v in vecs])
    bad = []
    for vec, ans in zip(vecs, answers, strict=True):
        if vec.get("invalid"):
            if ans["ok"] or ans["error"] != "invalid_value":
                bad.append(f"{vec['name']}: expected invalid_value, got {ans}")
        elif ans != {"ok": True, **{k: vec[k] for k in outputs}}:
            bad.append(f"{vec['name']}: {ans}")
    assert not bad, "\n".join(bad)
    if op != "epoch2time":
        return
    assert any(v.get("invalid") for v in vecs) and any(not v.get("invalid") for v in vecs)


def test_appendix1_gnss_time_pair(driver: Driver) -> None:
    # Appendix 1 sends GNSS week 2278 and 352718000 ms of week (erratum E-GNSS-TIME-UNIT).
    a1 = next(v for v in PACKETS if v["source"] == "Appendix 1")
    pkt = driver.one({"op": "decode", "data": a1["hex"]})["packet"]
    week, msec = pkt["sub"]["gnss_week"], pkt["sub"]["gnss_time_ms"]
    t = driver.one({"op": "gpst2time", "week": week, "sec": msec // 1000})
    assert t["ok"]
    assert driver.one({"op": "time2gps", "time": t["time"]}) == {"ok": True, "week": 2278, "msec": 352718000}


def test_support_matrix(driver: Driver) -> None:
    cases = vectors("support")["cases"]
    answers = driver.ask([{"op": "supports", "pod": c["pod"], "order": c["order"]} for c in cases])
    bad = [f"{c['why']}: {a}" for c, a in zip(cases, answers, strict=True) if a != {"ok": True, "supported": c["supported"]}]
    assert not bad, "\n".join(bad)


def test_wire_fingerprints_match_the_spec(driver: Driver) -> None:
    # The codec must carry the fingerprints of the spec it was generated from: a stale
    # or hand-edited codec shows up here.
    from generator import compat
    from generator.loader import load_spec
    from generator.render import ROOT

    spec = load_spec(ROOT / "spec" / "gcu-v2.0.6.yaml")
    ans = driver.one({"op": "fingerprint"})
    if not ans.get("ok") and ans.get("error") == "bad_request":
        pytest.skip(f"the {driver.lang} driver has no fingerprint op yet")
    assert ans["revision"] == compat.spec_fingerprint(spec)
    assert ans["commands"] == {c.name: compat.command_fingerprint(c) for c in spec.commands}
