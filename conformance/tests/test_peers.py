"""Every codec against the packets real peers send (conformance/vectors/peers.yaml).

The bytes come from the peers' own code (ArduPilot, skyresq, the FantasyWilly camera
packages, cmeng3952/gimbal_control, cybflight, GoGoGuard) and from a real pod's answers;
the expectations say what each peer means by its packet, or which typed error the
document's rules call for. docs/peers.md explains each deviation.
"""

from __future__ import annotations

import binascii
import hashlib
import re
from collections import Counter
from typing import Any

import pytest

from conformance.harness import VECTORS, Driver, decode_mismatches, subset_mismatches, vectors

PEERS = vectors("peers")
VECS: list[dict[str, Any]] = list(PEERS["vectors"])
IDS = [v["id"] for v in VECS]
ACCEPTED = [v for v in VECS if "expect" in v]
HEADERS = {"host": "a8e5", "gcu": "8a5e"}
ERROR_KINDS = {"bad_header", "truncated", "bad_length", "bad_crc", "unsupported_version", "bad_params"}


def test_peer_vector_set_is_complete() -> None:
    assert len(set(IDS)) == len(IDS)
    names = set(PEERS["peers"])
    # The peers issue 14 names, at the least.
    assert {"ardupilot", "skyresq", "aesil-camera", "aesil_camera", "cmeng3952", "cybflight", "gogoguard"} <= names
    for v in VECS:
        assert v["peer"] in names, v["id"]
        prov = v["provenance"]
        assert prov["repo"] == PEERS["peers"][v["peer"]]["repo"] and prov["path"] and prov["where"], v["id"]
        assert re.fullmatch("[0-9a-f]{40}", prov["commit"]), v["id"]
        assert ("expect" in v) != ("error" in v), f"{v['id']}: exactly one of expect and error"
        if "error" in v:
            assert v["error"]["kind"] in ERROR_KINDS and v["error"]["reason"], v["id"]
        for d in v.get("deviations", []):
            assert d["rule"] and d["peer_does"] and d["codecs"], v["id"]
    assert {v["peer"] for v in VECS} == names, "every peer has vectors"
    # ArduPilot: angle control with carrier data, shutter, record start and stop, zoom in/out/stop, focus, pic-in-pic 4/2/1.
    ap = {(v["expect"]["order"], tuple(sorted(v["expect"]["params"].items()))) for v in ACCEPTED if v["peer"] == "ardupilot"}
    for want in [
        (0x20, (("cameras", 1),)),
        (0x21, (("cameras", 1),)),
        (0x21, (("cameras", 0),)),
        (0x22, (("cameras", 1),)),
        (0x23, (("cameras", 1),)),
        (0x24, (("cameras", 1),)),
        (0x26, ()),
        (0x74, (("mode", 4),)),
        (0x74, (("mode", 2),)),
        (0x74, (("mode", 1),)),
        (0x10, ()),
    ]:
        assert want in ap, want
    assert any(v["peer"] == "ardupilot" and v["expect"]["sub"] and v["expect"]["main"]["status"]["ins_valid"] for v in ACCEPTED)


@pytest.mark.parametrize("vec", VECS, ids=IDS)
def test_peer_bytes_check_themselves(vec: dict[str, Any]) -> None:
    # Independent of every codec: the header, and for every packet that is not meant to fail
    # its framing, the length field and the peer's own CRC-16/XMODEM.
    data = bytes.fromhex(vec["hex"])
    assert data[:2].hex() == HEADERS[vec["direction"]]
    if vec.get("error", {}).get("kind") in ("bad_length", "truncated", "bad_header", "bad_crc"):
        return
    assert int.from_bytes(data[2:4], "little") == len(data)
    assert binascii.crc_hqx(data[:-2], 0) == int.from_bytes(data[-2:], "big")


def test_peer_packets_decode_as_the_peers_mean_them(driver: Driver) -> None:
    answers = driver.ask([{"op": "decode", "data": v["hex"]} for v in VECS])
    failures: list[str] = []
    for vec, ans in zip(VECS, answers, strict=True):
        if "error" in vec:
            if ans["ok"] or ans["error"] != vec["error"]["kind"]:
                got = ans["error"] if not ans["ok"] else f"ok ({ans['packet'].get('command')})"
                failures.append(f"{vec['id']}: expected {vec['error']['kind']}, got {got}")
            continue
        failures += decode_mismatches(vec, ans)
    assert not failures, "\n".join(failures)


def test_accepted_peer_packets_reencode_byte_identically(driver: Driver) -> None:
    decoded = driver.ask([{"op": "decode", "data": v["hex"]} for v in ACCEPTED])
    bad = [f"{v['id']}: {d.get('error')}" for v, d in zip(ACCEPTED, decoded, strict=True) if not d["ok"]]
    assert not bad, "\n".join(bad)
    encoded = driver.ask([{"op": "encode", "packet": d["packet"]} for d in decoded])
    bad = [f"{v['id']}: {e}" for v, e in zip(ACCEPTED, encoded, strict=True) if e.get("data") != v["hex"]]
    assert not bad, "\n".join(bad)


@pytest.mark.parametrize("stream", PEERS["streams"], ids=[s["id"] for s in PEERS["streams"]])
def test_peer_streams_yield_every_packet(driver: Driver, stream: dict[str, Any]) -> None:
    data = (VECTORS / stream["file"]).read_bytes()
    assert hashlib.sha256(data).hexdigest() == stream["sha256"]
    # Fed whole and in UART-sized chunks: the stream parser finds every packet, and nothing else.
    for chunks in (None, [64] * (len(data) // 64)):
        request: dict[str, Any] = {"op": "stream", "data": data.hex()}
        if chunks:
            request["chunks"] = chunks
        ans = driver.one(request)
        assert ans["ok"] and ans["skipped_bytes"] == 0 and ans["crc_errors"] == 0, ans
        assert len(ans["frames"]) == stream["packets"]
        assert "".join(ans["frames"]) == data.hex()
    decoded = driver.ask([{"op": "decode", "data": f} for f in ans["frames"]])
    bad = [f"frame {i}: {d['error']}: {d['message']}" for i, d in enumerate(decoded) if not d["ok"]]
    assert not bad, "\n".join(bad)
    assert Counter(d["packet"]["order"] for d in decoded) == Counter({int(k): n for k, n in stream["orders"].items()})
    # Each distinct packet of the stream that is also a vector decodes the same way here.
    by_hex = {v["hex"]: v for v in ACCEPTED if v["peer"] == stream["peer"]}
    seen = [(by_hex[f], d["packet"]) for f, d in zip(ans["frames"], decoded, strict=True) if f in by_hex]
    assert len({v["id"] for v, _ in seen}) >= 8
    for vec, pkt in seen:
        assert not subset_mismatches(vec["expect"], pkt), vec["id"]
