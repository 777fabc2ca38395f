"""Malformed variants of the golden packets get the right error kind.

The expected kind follows from the decode contract (conformance/README.md),
checked in this order: header, 4-byte minimum, length range, length vs
bytes given, CRC, version, parameters.
"""

from __future__ import annotations

import binascii

from conformance.harness import Driver, packets

GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]
HOST = [g for g in GOLDEN if g[0] == 0xA8]


def recrc(data: bytearray) -> bytes:
    crc = binascii.crc_hqx(bytes(data[:-2]), 0)
    data[-2:] = crc.to_bytes(2, "big")
    return bytes(data)


def with_length(data: bytes, length: int) -> bytearray:
    out = bytearray(data)
    out[2:4] = length.to_bytes(2, "little")
    return out


def cases() -> list[tuple[str, bytes, str]]:
    out: list[tuple[str, bytes, str]] = []
    for i, g in enumerate(GOLDEN):
        n = len(g)
        for k in sorted({0, 1, 2, 3, 4, 5, 37, 69, 70, n - 2, n - 1}):
            if k < n:
                out.append((f"{i}: first {k} bytes", g[:k], "truncated"))
        out.append((f"{i}: byte 0 flipped", bytes([g[0] ^ 0xFF]) + g[1:], "bad_header"))
        out.append((f"{i}: byte 1 flipped", g[:1] + bytes([g[1] ^ 0x01]) + g[2:], "bad_header"))
        out.append(
            (f"{i}: the other direction's second header byte", g[:1] + bytes([0x5E if g[0] == 0xA8 else 0xE5]) + g[2:], "bad_header")
        )
        for length in (0, 4, 71, 258, 0xFFFF):
            out.append((f"{i}: length field {length}", bytes(with_length(g, length)), "bad_length"))
        out.append((f"{i}: length field one short", bytes(with_length(g, n - 1)), "bad_length"))
        out.append((f"{i}: length field one long", bytes(with_length(g, n + 1)), "truncated"))
        out.append((f"{i}: a trailing byte", g + b"\x00", "bad_length"))
        out.append((f"{i}: CRC high flipped", g[:-2] + bytes([g[-2] ^ 0x80]) + g[-1:], "bad_crc"))
        out.append((f"{i}: CRC low flipped", g[:-1] + bytes([g[-1] ^ 0x01]), "bad_crc"))
        out.append((f"{i}: body bit flipped", g[:20] + bytes([g[20] ^ 0x10]) + g[21:], "bad_crc"))
        for version in (0x00, 0x03, 0x7F, 0xFF):  # 0x01 is protocol V0.1: see test_versions.py
            mutated = bytearray(g)
            mutated[4] = version
            out.append((f"{i}: version {version}", recrc(mutated), "unsupported_version"))
    for i, g in enumerate(HOST):
        n = len(g)
        # one parameter byte too many or too few for a defined order (CRC and length made right)
        longer = with_length(g[:-2] + b"\x00" + g[-2:], n + 1)
        out.append((f"host {i}: an extra parameter byte", recrc(longer), "bad_params"))
        if n > 72:
            shorter = with_length(g[:-3] + g[-2:], n - 1)
            out.append((f"host {i}: a parameter byte missing", recrc(shorter), "bad_params"))
    return out


def param_cases() -> list[tuple[str, bytes, str]]:
    """Parameter values the document's tables exclude, each in an otherwise valid packet."""
    by_order = {g[69]: g for g in HOST}
    out = []

    def mutate(order: int, offset: int, value: bytes, why: str) -> None:
        data = bytearray(by_order[order])
        data[70 + offset : 70 + offset + len(value)] = value
        out.append((why, recrc(data), "bad_params"))

    mutate(0x17, 0, b"\x02", "track: leading constant 0x01 changed")
    mutate(0x17, 1, b"\x02", "track: TT 2 is neither start nor exit")
    mutate(0x17, 2, (10001).to_bytes(2, "little"), "track: X0 above 10000")
    mutate(0x1A, 3, (10001).to_bytes(2, "little"), "click to aim: Y above 10000")
    mutate(0x25, 1, (0).to_bytes(2, "little", signed=True), "zoom to: 0 is in neither range")
    mutate(0x25, 1, (-9).to_bytes(2, "little", signed=True), "zoom to: -9 is between the ranges")
    mutate(0x25, 1, (10001).to_bytes(2, "little", signed=True), "zoom to: above 10000")
    mutate(0x2A, 1, b"\x0b", "palette: 11 above 10")
    mutate(0x2A, 0, b"\x01", "palette: leading constant 0x02 changed")
    mutate(0x2B, 1, b"\x03", "night vision: 3 is not off/on/auto")
    mutate(0x74, 0, b"\x05", "pic-in-pic: 5 above 4")
    mutate(0x81, 0, b"\x01", "ranging: 1 is neither off (0) nor on (2)")
    mutate(0x73, 0, b"\x02", "OSD: 2 is neither off nor on")
    mutate(0x26, 0, b"\x02", "focus: constant 0x01 changed")
    return out


def test_malformed_packets_get_the_right_error(driver: Driver) -> None:
    all_cases = cases() + param_cases()
    answers = driver.ask([{"op": "decode", "data": data.hex()} for _, data, _ in all_cases])
    bad = [
        f"{why}: expected {kind}, got {ans.get('error', 'ok')}"
        for (why, _, kind), ans in zip(all_cases, answers, strict=True)
        if ans.get("ok") or ans["error"] != kind
    ]
    assert len(all_cases) > 1500
    assert not bad, "\n".join(bad[:50])


def test_gcu_state_length(driver: Driver) -> None:
    gcu = next(g for g in GOLDEN if g[0] == 0x8A)
    # no execution state at all is valid (documented: bytes 70..S-3 absent)
    none = recrc(with_length(gcu[:70] + gcu[-2:], 72))
    two = recrc(with_length(gcu[:71] + b"\x00" + gcu[-2:], 74))
    null_with_state = bytearray(gcu)
    null_with_state[69] = 0x00
    answers = driver.ask([{"op": "decode", "data": d.hex()} for d in (none, two, recrc(null_with_state))])
    assert answers[0]["ok"] and answers[0]["packet"]["state"] is None
    assert answers[1]["error"] == "bad_params"
    assert answers[2]["error"] == "bad_params"


def test_unknown_orders_are_kept(driver: Driver) -> None:
    host = bytearray(HOST[0])
    host[69] = 0x99
    extended = recrc(with_length(bytes(host[:70]) + b"\x01\x02\x03" + bytes(host[-2:]), len(host) + 3))
    ans = driver.one({"op": "decode", "data": extended.hex()})
    assert ans["ok"], ans
    assert ans["packet"]["command"] is None and ans["packet"]["raw"].endswith("010203")
    assert driver.one({"op": "encode", "packet": ans["packet"]})["data"] == extended.hex()


def test_encode_rejects_bad_values(driver: Driver) -> None:
    base = driver.one({"op": "decode", "data": HOST[0].hex()})["packet"]

    def variant(path: list[str], value: object) -> dict[str, object]:
        import copy

        pkt = copy.deepcopy(base)
        node = pkt
        for key in path[:-1]:
            node = node[key]
        node[path[-1]] = value
        return pkt

    cases = [
        (variant(["main", "roll_control"], 40000), "invalid_value"),
        (variant(["main", "roll_control"], 1.5), "invalid_value"),
        (variant(["main", "carrier_yaw"], -1), "invalid_value"),
        (variant(["main", "status", "ins_valid"], 2), "invalid_value"),
        (variant(["main", "reserved_31_36"], "00"), "invalid_value"),
        (variant(["main", "no_such_field"], 1), "unknown_field"),
        (variant(["version"], 7), "invalid_value"),
        (variant(["order"], 0x17), "invalid_value"),
        ({k: v for k, v in base.items() if k != "main"}, "missing_field"),
    ]
    answers = driver.ask([{"op": "encode", "packet": p} for p, _ in cases])
    got = [a.get("error") for a in answers]
    assert got == [k for _, k in cases]
