"""Protocol V0.1 (version byte 1, document V2.0.2) next to V0.2.

The document has no V0.1 example packets, so these tests take the V0.2 golden
packets with their version byte set to 1 (CRC fixed): each must decode with the
V0.1 layout, or be rejected because V0.1 lacks the order, and re-encode byte for byte.
"""

from __future__ import annotations

import binascii

import pytest

from conformance.harness import Driver, packets

GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]


def as_v01(packet: bytes) -> bytes:
    data = bytearray(packet)
    data[4] = 0x01
    data[-2:] = binascii.crc_hqx(bytes(data[:-2]), 0).to_bytes(2, "big")
    return bytes(data)


def needs_v01(driver: Driver) -> None:
    ans = driver.one({"op": "decode", "data": as_v01(GOLDEN[0]).hex()})
    if not ans["ok"] and ans["error"] == "unsupported_version":
        pytest.skip(f"the {driver.lang} driver implements protocol V0.2 only so far")


def test_v01_packets_decode_with_the_v01_layout_and_reencode(driver: Driver) -> None:
    needs_v01(driver)
    data = [as_v01(g) for g in GOLDEN]
    answers = driver.ask([{"op": "decode", "data": d.hex()} for d in data])
    ok = [(d, a["packet"]) for d, a in zip(data, answers, strict=True) if a["ok"]]
    assert all(a["ok"] or a["error"] == "bad_params" for a in answers)
    assert all(p["version"] == 1 for _, p in ok)
    reencoded = driver.ask([{"op": "encode", "packet": p} for _, p in ok])
    assert [e["data"] for e in reencoded] == [d.hex() for d, _ in ok]
    assert len(ok) >= 40


def test_v01_layout_differences(driver: Driver) -> None:
    needs_v01(driver)
    gcu = next(g for g in GOLDEN if g[0] == 0x8A)
    v2 = driver.one({"op": "decode", "data": gcu.hex()})["packet"]
    v1 = driver.one({"op": "decode", "data": as_v01(gcu).hex()})["packet"]
    # V2.0.5 renamed camera status (bytes 6-7) pod status and added error code, thermal and camera status, time zone
    assert "pod_status" in v2["main"] and "camera_status" in v1["main"]
    assert v1["sub"]["reserved_41_42"] == "0000" and "error_code" not in v1["sub"]
    assert v1["sub"]["reserved_63_68"] == gcu[63:69].hex() and "time_zone" not in v1["sub"]
    # orders V0.1 does not have are kept raw
    area = next(g for g in GOLDEN if g[0] == 0xA8 and g[69] == 0x30)
    a1 = driver.one({"op": "decode", "data": as_v01(area).hex()})["packet"]
    assert a1["command"] is None and a1["raw"] == area[70:-2].hex()
    # palette accepted [0, 100] before V2.0.5
    palette = bytearray(next(g for g in GOLDEN if g[0] == 0xA8 and g[69] == 0x2A))
    palette[71] = 50
    assert driver.one({"op": "decode", "data": as_v01(bytes(palette)).hex()})["packet"]["params"] == {"palette": 50}
    palette[4] = 0x02
    palette[-2:] = binascii.crc_hqx(bytes(palette[:-2]), 0).to_bytes(2, "big")
    assert driver.one({"op": "decode", "data": bytes(palette).hex()})["error"] == "bad_params"


def test_encode_follows_the_packet_version(driver: Driver) -> None:
    needs_v01(driver)
    pkt = driver.one({"op": "decode", "data": GOLDEN[0].hex()})["packet"]
    v1 = dict(pkt, version=1)
    ans = driver.one({"op": "encode", "packet": v1})
    assert ans["ok"] and bytes.fromhex(ans["data"])[4] == 1
    assert driver.one({"op": "encode", "packet": dict(pkt, version=3)})["error"] == "invalid_value"
