"""Every driver answers every request exactly as every other does (messages aside)."""

from __future__ import annotations

import binascii
import itertools
from collections.abc import Iterator
from typing import Any

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from conformance.harness import Driver, languages, packets, vectors
from conformance.tests.test_properties import packet_dicts

LANGS = languages()
GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]


def requests() -> list[dict[str, Any]]:
    reqs: list[dict[str, Any]] = []
    for g in GOLDEN:
        reqs.append({"op": "decode", "data": g.hex()})
        for i in range(len(g)):
            data = bytearray(g)
            data[i] ^= 0x5A
            reqs.append({"op": "decode", "data": data.hex()})
            if i < len(g) - 2:
                data[-2:] = binascii.crc_hqx(bytes(data[:-2]), 0).to_bytes(2, "big")
                reqs.append({"op": "decode", "data": data.hex()})
        for k in (0, 3, 40, len(g) - 1):
            reqs.append({"op": "decode", "data": g[:k].hex()})
    reqs += [{"op": "crc16", "data": v["data"]} for v in vectors("crc")["vectors"]]
    gps = vectors("gps_time")
    reqs += [{"op": "epoch2time", "ep": v["ep"]} for v in gps["epoch2time"]]
    reqs += [{"op": "gpst2time", "week": v["week"], "sec": v["sec"]} for v in gps["gpst2time"]]
    reqs += [{"op": "time2gps", "time": v["time"]} for v in gps["time2gps"]]
    reqs += [{"op": "supports", "pod": pod, "order": order} for pod in (0, 2, 41, 45, 53, 62, 99) for order in range(0, 256, 3)]
    return reqs


def strip(answer: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in answer.items() if k != "message"}


@pytest.mark.skipif(len(LANGS) < 2, reason="only one codec has a driver so far")
@pytest.mark.parametrize(("a", "b"), list(itertools.combinations(LANGS, 2)))
def test_drivers_agree(a: str, b: str) -> None:
    reqs = requests()
    da, db = Driver(a), Driver(b)
    try:
        answers_a, answers_b = da.ask(reqs), db.ask(reqs)
        # the decoded packets must also re-encode identically in both
        encodes = [{"op": "encode", "packet": x["packet"]} for x in answers_a if x.get("ok") and "packet" in x]
        answers_a += da.ask(encodes)
        answers_b += db.ask(encodes)
    finally:
        da.close()
        db.close()
    diffs = [
        f"{req}: {a}={strip(x)} {b}={strip(y)}"
        for req, x, y in zip(reqs + encodes, answers_a, answers_b, strict=True)
        if strip(x) != strip(y)
    ]
    assert not diffs, "\n".join(diffs[:20])


@pytest.fixture(scope="module")
def all_drivers() -> Iterator[list[Driver]]:
    drivers = [Driver(lang) for lang in LANGS]
    yield drivers
    for d in drivers:
        d.close()


def _corrupt(data: bytes, how: int, where: int, value: int) -> bytes:
    """One of: bit flip, truncation, insertion, length-field lie, body mutation with the CRC recomputed."""
    b = bytearray(data)
    i = where % len(b)
    if how == 0:
        b[i] ^= 1 << (value % 8)
    elif how == 1:
        del b[i:]
    elif how == 2:
        b.insert(i, value)
    elif how == 3:
        b[2:4] = (value * 7 % 300).to_bytes(2, "little")
    else:
        b[5 + i % max(1, len(b) - 7)] = value
        b[-2:] = binascii.crc_hqx(bytes(b[:-2]), 0).to_bytes(2, "big")
    return bytes(b)


@pytest.mark.skipif(len(LANGS) < 2, reason="only one codec has a driver so far")
@settings(max_examples=150, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    pkt=st.one_of(packet_dicts("host"), packet_dicts("gcu")),
    how=st.integers(0, 4),
    where=st.integers(0, 300),
    value=st.integers(0, 255),
)
def test_random_packets_and_corruptions_agree(all_drivers: list[Driver], pkt: dict[str, Any], how: int, where: int, value: int) -> None:
    encoded = [d.one({"op": "encode", "packet": pkt}) for d in all_drivers]
    assert all(strip(e) == strip(encoded[0]) for e in encoded), encoded
    assert encoded[0]["ok"], encoded[0]
    data = bytes.fromhex(encoded[0]["data"])
    for blob in (data, _corrupt(data, how, where, value)):
        answers = [strip(d.one({"op": "decode", "data": blob.hex()})) for d in all_drivers]
        assert all(a == answers[0] for a in answers), (blob.hex(), answers)
        if answers[0]["ok"]:
            again = [d.one({"op": "encode", "packet": answers[0]["packet"]}) for d in all_drivers]
            assert all(a.get("data") == blob.hex() for a in again), again
