"""Every driver answers every request exactly as every other does (messages aside)."""

from __future__ import annotations

import binascii
import itertools
from typing import Any

import pytest

from conformance.harness import Driver, languages, packets, vectors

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
