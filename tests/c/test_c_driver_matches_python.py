"""The C driver answers exactly as the Python driver (messages aside), on far more than the suite sends.

conformance/tests/test_cross_language.py compares every pair of drivers on golden
and corrupted packets. This adds what only a careful JSON mapping gets right:
raw request lines (malformed JSON, NaN, 1.0 against 1, huge integers, duplicate
keys, escapes, whitespace in hex), thousands of randomly mutated PACKET objects
for encode (wrong types, values just outside a range, missing and unknown keys,
in every position, so the first error found must be the same), unknown orders
with payloads of every length, every version byte, the whole support matrix and
GPS-time edge values, and the stream op with chunk lists of every shape. Protocol
V0.1 packets (version byte 1) are decoded, mutated and re-encoded like V0.2 ones.

Run directly (`PYTHONPATH=. python tests/c/test_c_driver_matches_python.py`) it prints the numbers.
"""

from __future__ import annotations

import binascii
import copy
import json
import random
import subprocess
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import pytest

from conformance.harness import DRIVER, languages, packets, vectors

GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]
SEED = 20241024


def recrc(data: bytes | bytearray) -> bytes:
    out = bytearray(data)
    out[-2:] = binascii.crc_hqx(bytes(out[:-2]), 0).to_bytes(2, "big")
    return bytes(out)


def as_v01(packet: bytes) -> bytes:
    data = bytearray(packet)
    data[4] = 1
    return recrc(data)


def with_payload(packet: bytes, order: int, payload: bytes) -> bytes:
    body = bytearray(packet[:70])
    body[69] = order
    body += payload + b"\x00\x00"
    body[2:4] = len(body).to_bytes(2, "little")
    return recrc(body)


def run(lang: str, lines: list[str]) -> list[dict[str, Any]]:
    done = subprocess.run([str(DRIVER), lang], input="".join(line + "\n" for line in lines), capture_output=True, text=True, check=True)
    return [json.loads(line) for line in done.stdout.splitlines()]


def run_both(lines: list[str]) -> tuple[list[dict[str, Any]], list[dict[str, Any]]]:
    """The C and the Python driver's answers to `lines`, both drivers running at the same time."""
    with ThreadPoolExecutor(max_workers=2) as pool:
        c, py = pool.submit(run, "c", lines), pool.submit(run, "python", lines)
        return c.result(), py.result()


def decode_requests(rng: random.Random) -> list[dict[str, Any]]:
    reqs: list[dict[str, Any]] = []
    for g in GOLDEN:
        reqs.append({"op": "decode", "data": g.hex()})
        for i in range(len(g)):
            for value in rng.sample(range(256), 3):
                data = bytearray(g)
                data[i] = value
                reqs.append({"op": "decode", "data": data.hex()})
                if i < len(g) - 2:
                    reqs.append({"op": "decode", "data": recrc(data).hex()})
        for k in range(0, len(g) + 2):
            reqs.append({"op": "decode", "data": (g + b"\x00")[:k].hex()})
        for version in range(256):
            data = bytearray(g)
            data[4] = version
            reqs.append({"op": "decode", "data": recrc(data).hex()})
        # protocol V0.1: every single-byte change of the golden packet as a V0.1 packet, CRC fixed
        v1 = bytearray(g)
        v1[4] = 1
        for i in range(5, len(g) - 2):
            for value in rng.sample(range(256), 2):
                data = bytearray(v1)
                data[i] = value
                reqs.append({"op": "decode", "data": recrc(data).hex()})
    host, gcu = GOLDEN[0], next(g for g in GOLDEN if g[0] == 0x8A)
    for base in (host, gcu, as_v01(host), as_v01(gcu)):
        for order in range(256):
            for n in sorted({0, 1, 2, 3, 5, 6, 9, 10, 11, 12, 13, rng.randrange(0, 186), 185}):
                reqs.append({"op": "decode", "data": with_payload(base, order, rng.randbytes(n)).hex()})
    return reqs


# Values to drop anywhere in a PACKET: the right type and the wrong ones, in range and just outside.
ODD_VALUES: list[Any] = [
    None,
    True,
    False,
    0,
    1,
    -1,
    2,
    7,
    31,
    32,
    127,
    128,
    255,
    256,
    -128,
    -129,
    10000,
    10001,
    -10,
    -9,
    32767,
    32768,
    -32768,
    -32769,
    65535,
    65536,
    2**31 - 1,
    2**31,
    -(2**31),
    -(2**31) - 1,
    2**32 - 1,
    2**32,
    2**63,
    -(2**64),
    10**30,
    1.0,
    0.5,
    -0.0,
    "",
    "00",
    "0",
    "zz",
    "host",
    "gcu",
    "track",
    "null",
    [],
    [1],
    {},
    {"x": 1},
]


def paths(obj: Any, prefix: tuple[Any, ...] = ()) -> list[tuple[Any, ...]]:
    out = [prefix] if prefix else []
    if isinstance(obj, dict):
        for k, v in obj.items():
            out += paths(v, (*prefix, k))
    return out


def mutate(pkt: dict[str, Any], rng: random.Random) -> dict[str, Any]:
    pkt = copy.deepcopy(pkt)
    for _ in range(rng.choice([1, 1, 1, 2, 3])):
        where = rng.choice(paths(pkt) or [("version",)])
        node: Any = pkt
        for key in where[:-1]:
            node = node[key]
        if not isinstance(node, dict):
            continue
        key = where[-1]
        action = rng.randrange(10)
        if action == 0:
            node.pop(key, None)
        elif action == 1:
            node[rng.choice(["extra", "reserved", key + "_", "state", "params", "raw"])] = rng.choice(ODD_VALUES)
        elif action == 2 and isinstance(node.get(key), str):
            node[key] = node[key] + rng.choice(["", "0", "00", " ", "g0"]) if rng.random() < 0.5 else node[key][:-2]
        elif action == 3 and key == "order":
            node[key] = rng.randrange(256)
        else:
            node[key] = rng.choice(ODD_VALUES)
        if isinstance(pkt.get("direction"), (list, dict)):
            # xfgcu.from_dict raises TypeError (unhashable) there, which kills the Python driver
            pkt["direction"] = "sideways"
    return pkt


def raw_lines() -> list[str]:
    """Requests as raw text: what json.dumps would never produce."""
    g = GOLDEN[0].hex()
    return [
        "",
        "   ",
        "not json",
        "{",
        "[]",
        "5",
        '"decode"',
        "null",
        "{}",
        '{"op": 5}',
        '{"op": null}',
        '{"op": "Decode"}',
        '{"op": "decode"}',
        '{"op": "decode", "data": null}',
        '{"op": "decode", "data": 12}',
        f'{{"op": "decode", "data": "{g.upper()}"}}',
        f'{{"op": "decode", "data": " {g[:10]} {g[10:]}\\t"}}',
        f'{{"op": "decode", "data": "{g[:9]} {g[9:]}"}}',
        f'{{"op": "decode", "data": "{g}0"}}',
        '{"op": "decode", "data": "\\u0061\\u0038e5"}',
        '{"op": "decode", "data": "a8\\u00e9"}',
        f'{{"op": "crc16", "data": "{g}", "op": "decode"}}',
        f'{{"op": "decode", "data": "{g}", "op": "crc16"}}',
        '{"op": "crc16", "data": ""}',
        '{"op": "crc16", "data": "313233343536373839"}',
        '{"op": "crc16", "data": "31 32\\n33"}',
        '{"op": "crc16", "data": "3 1"}',
        '{"op": "gpst2time", "week": 1.0, "sec": 0}',
        '{"op": "gpst2time", "week": 1e0, "sec": 0}',
        '{"op": "gpst2time", "week": 2278, "sec": 352718}',
        '{"op": "gpst2time", "week": -0, "sec": 0}',
        '{"op": "gpst2time", "week": 2278}',
        '{"op": "gpst2time", "sec": 0}',
        '{"op": "gpst2time", "week": NaN, "sec": 0}',
        '{"op": "gpst2time", "week": Infinity, "sec": 0}',
        '{"op": "gpst2time", "week": -Infinity, "sec": 0}',
        '{"op": "time2gps", "time": 99999999999999999999999999999999}',
        '{"op": "time2gps", "time": -99999999999999999999999999999999}',
        '{"op": "time2gps", "time": 9223372036854775807}',
        '{"op": "time2gps", "time": -9223372036854775808}',
        '{"op": "time2gps", "time": 1694051918.0}',
        '{"op": "time2gps", "time": "1694051918"}',
        '{"op": "time2gps"}',
        '{"op": "epoch2time", "ep": [2024, 2, 29, 12, 34, 56]}',
        '{"op": "epoch2time", "ep": [2024, 2, 29, 12, 34]}',
        '{"op": "epoch2time", "ep": [2024, 2, 29, 12, 34, 56, 0]}',
        '{"op": "epoch2time", "ep": [2024, 2, 29, 12, 34, 56.0]}',
        '{"op": "epoch2time", "ep": [2024, 2, 29, 12, 34, true]}',
        '{"op": "epoch2time", "ep": {"0": 2024}}',
        '{"op": "epoch2time", "ep": "2024-02-29"}',
        '{"op": "epoch2time", "ep": [4294967296, 1, 1, 0, 0, 0]}',
        '{"op": "epoch2time", "ep": [2024, -4294967296, 1, 0, 0, 0]}',
        '{"op": "supports", "pod": 41, "order": 23}',
        '{"op": "supports", "pod": 41.0, "order": 23}',
        '{"op": "supports", "pod": 256, "order": 23}',
        '{"op": "supports", "pod": -1, "order": 23}',
        '{"op": "supports", "pod": false, "order": 23}',
        '{"op": "supports", "order": 23}',
        '{"op": "supports", "pod": 41}',
        '{"op": "fingerprint"}',
        '{"op": "fingerprint", "extra": 1}',
        '{"op": "encode"}',
        '{"op": "encode", "packet": null}',
        '{"op": "encode", "packet": []}',
        '{"op": "encode", "packet": {}}',
        '{"op": "encode", "packet": {"version": 2}}',
        '{"op": "encode", "packet": {"version": 2.0}}',
        '{"op": "encode", "packet": {"version": true}}',
        '{"op": "encode", "packet": {"version": 3, "direction": "host"}}',
        '{"op": "encode", "packet": {"version": 2, "direction": "HOST"}}',
        '{"op": "encode", "packet": {"version": 2, "direction": "host\\u0000"}}',
        '{"op": "encode", "packet": {"version": 2, "direction": "host", "main": {}}}',
        '{"op": "encode", "packet": {"version": 2, "direction": "host", "bogus": 1}}',
        '{"op": "decode", "data": "a8e5"}\r{"op": "crc16", "data": "00"}',
        '{"op": "decode", "data": "a8e5"}\r\n{"op": "crc16", "data": "00"}',
        '\x1f{"op": "crc16", "data": "00"}\x0b',
        '\u00a0\u3000{"op": "crc16", "data": "00"}\u2029\u0085',
        '\u2000{"op": "crc16", "data": "00"}\u200a\u202f\u205f\u1680',
        '\u200b{"op": "crc16", "data": "00"}',
        '{"op": "crc16", "data": "00"} x',
        '{"op": "crc16", "data": "00",}',
        "{'op': 'crc16'}",
        '{"op": "crc16", "data": "\x01"}',
        '{"op": "crc16", "data": "\\x41"}',
        '{"op": "crc16", "data": "\\ud83d\\ude00"}',
        '{"op": "crc16", "data": "\\ud83d"}',
        '{"op": "crc16", "data": 00}',
        '{"op": "crc16", "data": -"00"}',
        '{"op": "crc16", "data": 1.}',
        '{"op": "crc16", "data": .5}',
        '{"op": "crc16", "data": 1e}',
        '{"op": "crc16", "data": [[[[[[[[[[[[[[[[[[[[]]]]]]]]]]]]]]]]]]]}',
        '{"op": "crc16", "data": tru}',
        '{"op": "crc16", "data": nul}',
    ]


def stream_requests(rng: random.Random) -> list[str]:
    """The stream op: noisy streams in random chunkings, and chunk lists of every odd shape."""
    lines = []
    for _ in range(300):
        parts = []
        for _ in range(rng.randrange(1, 8)):
            g = rng.choice(GOLDEN)
            parts.append(rng.choice([g, g[: rng.randrange(len(g))], rng.randbytes(rng.randrange(40)), b"\xa8\xe5" + rng.randbytes(6)]))
        data = b"".join(parts)
        chunks = [rng.choice([0, 1, 2, 7, 70, 257, 1000]) for _ in range(rng.randrange(0, 12))]
        lines.append(json.dumps({"op": "stream", "data": data.hex(), "chunks": chunks}))
    g = GOLDEN[0].hex()
    for chunks in ([], None, [1.0], [-1], [True], ["1"], [2**70], [-(2**70)], {}, "12", 3, [[1]], [0] * 50):
        lines.append(json.dumps({"op": "stream", "data": g + g, "chunks": chunks}))
    lines += ['{"op": "stream"}', '{"op": "stream", "data": 5}', '{"op": "stream", "data": "zz"}', '{"op": "stream", "data": ""}']
    return lines


def requests() -> tuple[list[str], int]:
    rng = random.Random(SEED)
    lines = raw_lines()
    decodes = decode_requests(rng)
    lines += [json.dumps(r) for r in decodes]
    lines += [json.dumps({"op": "crc16", "data": rng.randbytes(rng.randrange(0, 400)).hex()}) for _ in range(300)]
    lines += [json.dumps({"op": "supports", "pod": pod, "order": order}) for pod in range(256) for order in range(256)]
    gps = vectors("gps_time")
    for week in [-(2**40), -1, 0, 1, 2278, 32767, 32768, 2**31, 2**64]:
        for sec in [-(2**40), -1, 0, 604799, 604800, 2**31, 2**64]:
            lines.append(json.dumps({"op": "gpst2time", "week": week, "sec": sec}))
    for t in (
        [v["time"] for v in gps["time2gps"]]
        + [rng.randrange(-(2**70), 2**70) for _ in range(200)]
        + [rng.randrange(0, 2**36) for _ in range(300)]
    ):
        lines.append(json.dumps({"op": "time2gps", "time": t}))
    lines += stream_requests(rng)
    for v in gps["epoch2time"]:
        for i in range(6):
            for delta in (-1, 0, 1):
                ep = list(v["ep"])
                ep[i] += delta
                lines.append(json.dumps({"op": "epoch2time", "ep": ep}))
    return lines, len(lines)


def encode_requests(decoded: list[dict[str, Any]]) -> list[str]:
    rng = random.Random(SEED + 1)
    pkts = [a["packet"] for a in decoded if a.get("ok") and "packet" in a]
    v01 = [p for p in pkts if p["version"] == 1]
    golden = pkts[:: max(1, len(pkts) // 400)] + v01[:: max(1, len(v01) // 200)]
    lines = [json.dumps({"op": "encode", "packet": p}) for p in pkts[:: max(1, len(pkts) // 6000)]]
    lines += [json.dumps({"op": "encode", "packet": mutate(rng.choice(golden), rng)}) for _ in range(8000)]
    return lines


def strip(answer: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in answer.items() if k != "message"}


def compare() -> tuple[int, list[str]]:
    lines, _ = requests()
    c, py = run_both(lines)
    assert len(c) == len(py), (len(c), len(py))
    # answers line up with requests, blank lines aside (neither driver answers those); then re-encode what decoded
    c_enc, py_enc = run_both(encode_requests(py))
    c += c_enc
    py += py_enc
    diffs = [f"{i}: c={strip(x)} python={strip(y)}" for i, (x, y) in enumerate(zip(c, py, strict=True)) if strip(x) != strip(y)]
    return len(py), diffs


@pytest.mark.skipif(not {"c", "python"} <= set(languages()), reason="the C driver is not built (make c-driver)")
def test_c_driver_answers_as_python() -> None:
    count, diffs = compare()
    assert count > 80000
    assert not diffs, "\n".join(diffs[:20])


if __name__ == "__main__":
    n, d = compare()
    print(f"{n} answers compared, {len(d)} differ")
    for line in d[:40]:
        print(line)
