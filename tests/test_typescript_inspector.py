"""The packet inspector page (generated/web) in a real browser: Debian's headless Chromium driven
by playwright-core (conformance/drivers/typescript/web/inspector-browser.mjs). The page is given
the document's golden packets, their V0.1 twins and damaged copies as pasted hex, a raw UART dump
(dropped on the page) and a pcap (opened with the file input), and builds packets; what it shows is
compared with the Python codec. Screenshots are kept in build/typescript/screenshots/.
"""

from __future__ import annotations

import json
import os
import random
import shutil
import struct
import subprocess
import sys
from pathlib import Path
from typing import Any

import pytest

from conformance.harness import ROOT, as_version, packets, seal

sys.path.insert(0, str(ROOT / "generated" / "python"))
sys.path.insert(0, str(ROOT / "tests"))
import xfgcu  # noqa: E402
from pcap_writer import Host, Pcap, TcpStream, udp  # noqa: E402

CHROMIUM = os.environ.get("XFGCU_CHROMIUM", "/usr/bin/chromium")
TOOLS = ROOT / "build" / "typescript" / "node_modules" / "playwright-core"
SCRIPT = ROOT / "conformance" / "drivers" / "typescript" / "web" / "inspector-browser.mjs"
SHOTS = ROOT / "build" / "typescript" / "screenshots"
GOLDEN = [bytes.fromhex(v["hex"]) for v in packets()]

pytestmark = pytest.mark.skipif(
    not Path(CHROMIUM).exists() or not TOOLS.exists() or shutil.which("node") is None,
    reason="needs /usr/bin/chromium (apt-get install chromium) and `make typescript-tools`",
)


def flat(d: dict[str, Any]) -> dict[str, Any]:
    """The leaves of a PACKET dictionary by dotted path, as the page labels its tree."""
    out: dict[str, Any] = {"direction": d["direction"], "version": d["version"], "order": d["order"]}
    for role in ("main", "sub"):
        if d[role] is None:
            out[role] = None
            continue
        for name, v in d[role].items():
            if isinstance(v, dict):
                out.update({f"{role}.{name}.{b}": x for b, x in v.items()})
            else:
                out[f"{role}.{name}"] = v
    for name, v in (d.get("params") or {}).items():
        out[f"params.{name}"] = v
    if d["direction"] == "gcu":
        out["state"] = d["state"]
    if "raw" in d:
        out["raw"] = d["raw"]
    return out


def python_view(data: bytes) -> tuple[str | None, dict[str, Any] | None]:
    try:
        return None, flat(xfgcu.to_dict(xfgcu.decode(data)))
    except xfgcu.DecodeError as exc:
        return exc.kind, None


def run_page(jobs: list[dict[str, Any]], tmp_path: Path) -> dict[str, Any]:
    spec = {"page": (ROOT / "generated" / "web" / "index.html").as_uri(), "chromium": CHROMIUM, "jobs": jobs}
    path = tmp_path / "jobs.json"
    path.write_text(json.dumps(spec), encoding="utf-8")
    # Run from build/typescript, where the pinned playwright-core is installed (ES modules
    # resolve packages from the script's own folder).
    script = ROOT / "build" / "typescript" / SCRIPT.name
    shutil.copyfile(SCRIPT, script)
    done = subprocess.run(["node", str(script), str(path)], capture_output=True, text=True, timeout=300, check=False, cwd=script.parent)
    assert done.returncode == 0, done.stderr[-3000:]
    return {r["name"]: r for r in json.loads(done.stdout)}


def test_inspector_pages_agree_with_python(tmp_path: Path) -> None:
    SHOTS.mkdir(parents=True, exist_ok=True)
    singles: list[bytes] = []
    for g in GOLDEN:
        singles.append(g)
        singles.append(as_version(g, 1))
        bad = bytearray(g)
        bad[20] ^= 0x40
        singles.append(bytes(bad))  # bad CRC
    rng = random.Random(20)
    for g in GOLDEN[:20]:
        body = bytearray(g[:-2])
        body[rng.randrange(70, len(body)) if len(body) > 70 else 69] = rng.randrange(256)
        singles.append(seal(body))  # CRC-valid mutant: decodes or bad_params
    jobs: list[dict[str, Any]] = [
        {"kind": "hex", "name": f"hex{i}", "hex": " ".join(f"{b:02x}" for b in data)} for i, data in enumerate(singles)
    ]
    jobs[1]["shot"] = str(SHOTS / "hex-v01.png")
    # A raw UART dump: golden packets with garbage, a false header and a damaged packet between them.
    dump = bytearray()
    expected_frames: list[bytes] = []
    for i, g in enumerate(GOLDEN):
        dump += bytes(rng.randrange(256) for _ in range(i % 5)) + (b"\xa8\xe5\x05" if i % 7 == 0 else b"")
        if i % 9 == 4:
            dump += g[:30] + bytes([g[30] ^ 1]) + g[31:]
        dump += g
    parser = xfgcu.StreamParser()
    expected_frames = parser.feed(bytes(dump)) + parser.finish()
    (tmp_path / "uart.bin").write_bytes(dump)
    jobs.append(
        {
            "kind": "file",
            "via": "drop",
            "name": "uart.bin",
            "path": str(tmp_path / "uart.bin"),
            "shot": str(SHOTS / "uart-dump.png"),
            "hover": "main.carrier_roll",
            "hoverByte": 13,
        }
    )
    # A pcap of UDP datagrams, one packet each, host to GCU and back.
    pcap = Pcap()
    host, gcu = Host("02:00:00:00:00:01", "192.168.144.10"), Host("02:00:00:00:00:02", "192.168.144.108")
    for g in GOLDEN:
        pcap.add(udp(host, 2338, gcu, 2337, g) if g[0] == 0xA8 else udp(gcu, 2337, host, 2338, g))
    pcap.write(tmp_path / "udp.pcap")
    jobs.append({"kind": "file", "via": "input", "name": "udp.pcap", "path": str(tmp_path / "udp.pcap"), "shot": str(SHOTS / "pcap.png")})
    # A pcapng of one TCP connection: host packets split across segments one way, GCU packets the other.
    tcp = Pcap()
    conn = TcpStream(tcp, host, 40000, gcu, 2332)
    conn.handshake()
    ups, downs = b"".join(g for g in GOLDEN if g[0] == 0xA8), b"".join(g for g in GOLDEN if g[0] == 0x8A)
    for at in range(0, max(len(ups), len(downs)), 100):
        if ups[at : at + 100]:
            conn.send("client", ups[at : at + 100])
        if downs[at : at + 100]:
            conn.send("server", downs[at : at + 100])
    conn.close()
    write_pcapng(tcp, tmp_path / "tcp.pcapng")
    jobs.append({"kind": "file", "via": "input", "name": "tcp.pcapng", "path": str(tmp_path / "tcp.pcapng")})
    # TCP reassembly: a packet split across two segments that arrive out of order, its first
    # half retransmitted after both, then a whole packet: the page must order the segments by
    # their sequence numbers (in capture order the bytes are the second half, then the first).
    reorder = Pcap()
    conn = TcpStream(reorder, host, 40001, gcu, 2332)
    conn.handshake()
    split, whole = [g for g in GOLDEN if g[0] == 0xA8][:2]
    first_half = conn.send("client", split[:30]) - 1
    conn.send("client", split[30:])
    conn.send("client", whole)
    recs = reorder.records
    recs[first_half], recs[first_half + 1] = recs[first_half + 1], recs[first_half]
    recs.append(recs[first_half + 1])
    reorder.write(tmp_path / "tcp-reorder.pcap")
    jobs.append({"kind": "file", "via": "input", "name": "tcp-reorder.pcap", "path": str(tmp_path / "tcp-reorder.pcap")})
    # The builder: every command of the newest version with in-range values, and one out of range.
    newest = max(xfgcu.BY_VERSION)
    builds: list[tuple[str, dict[str, int], bytes | None]] = []
    for cls in xfgcu.COMMANDS.values():
        values = {name: _value_for(cls.NAME, name) for name, _ in cls.PARAMS}
        pkt = xfgcu.from_dict({**xfgcu.to_dict(xfgcu.HostPacket()), "order": cls.ORDER, "command": cls.NAME, "params": values})
        builds.append((cls.NAME, values, xfgcu.encode(pkt)))
    builds.append(("zoom_to", {"cameras": 1, "zoom": 0}, None))
    for i, (name, values, _) in enumerate(builds):
        jobs.append({"kind": "build", "name": f"build{i}", "version": newest, "command": name, "values": values})

    got = run_page(jobs, tmp_path)

    page = got["page"]
    assert page["errors"] == [] and page["requests"] == [], page  # no script error, nothing fetched from a network
    for i, data in enumerate(singles):
        ans = got[f"hex{i}"]
        kind, fields = python_view(data)
        kinds = [r["kind"] for r in ans["rows"]]
        # a damaged packet is shown as a rejected candidate, then the bytes the parser drops
        assert kinds == ["packet"] if kind != "bad_crc" else (kinds[0] == "bad_crc" and "packet" not in kinds), (data.hex(), ans["rows"])
        row = ans["rows"][0]
        assert row["error"] == kind, data.hex()
        if fields is not None:
            assert row["fields"] == fields, data.hex()
    # the dump: the same packets as StreamParser, each showing what Python decodes
    uart = got["uart.bin"]
    shown = [r for r in uart["rows"] if r["kind"] == "packet"]
    assert [r["offset"] for r in shown] == _offsets(bytes(dump), expected_frames)
    assert all(r["fields"] == python_view(f)[1] for r, f in zip(shown, expected_frames, strict=True))
    kinds = {r["kind"] for r in uart["rows"]}
    assert {"stray", "bad_crc", "bad_length"} <= kinds, kinds
    assert uart["hoverBytes"] == [12, 13]  # carrier_roll is bytes 12-13
    assert uart["hoverNode"] == ["main.carrier_roll"]
    # the pcap: one stream per datagram, every packet decoded as Python does
    pc = got["udp.pcap"]
    assert [r["fields"] for r in pc["rows"]] == [python_view(g)[1] for g in GOLDEN]
    # the pcapng: two TCP flows, each one stream, as StreamParser reads each direction
    tc = got["tcp.pcapng"]
    for stream, flow in enumerate((ups, downs)):
        shown = [r["fields"] for r in tc["rows"] if r["stream"] == stream and r["kind"] == "packet"]
        assert shown == [python_view(g)[1] for g in GOLDEN if g[0] == flow[0]], stream
    assert all(r["kind"] == "packet" for r in tc["rows"]), tc["rows"]
    ro = got["tcp-reorder.pcap"]
    assert [r["kind"] for r in ro["rows"]] == ["packet", "packet"], ro["rows"]
    assert [r["fields"] for r in ro["rows"]] == [python_view(split)[1], python_view(whole)[1]]
    for i, (_, _, expected) in enumerate(builds):
        ans = got[f"build{i}"]
        if expected is None:
            assert ans["out"] == "" and "zoom" in ans["error"]
        else:
            assert ans["out"] == expected.hex(), (builds[i], ans)


def write_pcapng(pcap: Pcap, path: Path) -> None:
    """`pcap`'s records as a pcapng file: a section header, one interface, enhanced packet blocks."""
    out = bytearray(struct.pack("<IIIHHqI", 0x0A0D0D0A, 28, 0x1A2B3C4D, 1, 0, -1, 28))
    out += struct.pack("<IIHHII", 1, 20, pcap.linktype, 0, 262144, 20)
    for us, frame in pcap.records:
        padded = frame + bytes(-len(frame) % 4)
        size = 32 + len(padded)
        out += struct.pack("<IIIIIII", 6, size, 0, us >> 32, us & 0xFFFFFFFF, len(frame), len(frame)) + padded + struct.pack("<I", size)
    path.write_bytes(bytes(out))


def _value_for(command: str, name: str) -> int:
    """A value inside the parameter's documented range or enum (the first allowed)."""
    cls = next(c for c in xfgcu.COMMANDS.values() if command == c.NAME)
    for candidate in (1, 0, 2, 5000, -20):
        try:
            cmd = cls(**{n: (candidate if n == name else _first(cls, n)) for n, _ in cls.PARAMS})
            cmd.validate()
            return candidate
        except (xfgcu.InvalidValue, ValueError):
            continue
    raise AssertionError(f"no value for {command}.{name}")


def _first(cls: Any, name: str) -> int:
    for candidate in (1, 0, 2, 5000, -20):
        try:
            cmd = cls(**{n: candidate for n, _ in cls.PARAMS})
            cmd.validate()
            return candidate
        except (xfgcu.InvalidValue, ValueError):
            continue
    return 1


def _offsets(stream: bytes, frames: list[bytes]) -> list[int]:
    out, at = [], 0
    for f in frames:
        at = stream.index(f, at)
        out.append(at)
        at += len(f)
    return out


def test_a_10_mb_dump_stays_responsive(tmp_path: Path) -> None:
    rng = random.Random(10)
    chunk = b"".join(g + bytes(rng.randrange(256) for _ in range(3)) for g in GOLDEN)
    data = (chunk * (10_000_000 // len(chunk) + 1))[:10_000_000]
    (tmp_path / "big.bin").write_bytes(data)
    got = run_page([{"kind": "file", "via": "input", "name": "big.bin", "path": str(tmp_path / "big.bin"), "limit": 50}], tmp_path)
    big = got["big.bin"]
    parser = xfgcu.StreamParser()
    count = len(parser.feed(data)) + len(parser.finish())
    assert f"{count} packets" in big["summary"], big["summary"]
    print(f"10 MB dump: {count} packets listed in {big['ms']} ms (load, scan and the first 50 rows selected)")
    assert big["ms"] < 20_000, big["ms"]
