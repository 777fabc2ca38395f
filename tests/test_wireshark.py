"""The generated Wireshark dissector (generated/wireshark/gcu.lua), run by tshark over the golden packets.

Every conformance vector goes into a pcap: as a UDP datagram, over a TCP stream (a
packet split across two segments, two packets in one segment, a header split after
its first byte), as V0.1 (version byte 1, CRC fixed) and in a DLT_USER0 serial
capture with garbage between packets. tshark's JSON must show, for every packet, the
values the Python codec decodes (conformance/driver python), field by field: every
frame field and bit, every parameter, the command, the execution state, and a good CRC.
Damaged packets must show the expert info the damage calls for. On noisy streams (the
generators of conformance/tests/test_stream.py: garbage, false headers, corrupted
packets), over serial and TCP, tshark must find exactly the packets StreamParser finds.

Without tshark the tests skip locally and fail in CI (CI=true): .ci/setup.d/wireshark.sh
installs it.
"""

from __future__ import annotations

import json
import random
import subprocess
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from conformance.harness import Driver, as_version, packets, seal
from conformance.tests.test_stream import corrupted, false_header
from generator.__main__ import load_revisions
from generator.render import ROOT, render
from tests.pcap_writer import LINKTYPE_USER0, Host, Pcap, TcpStream, udp
from tests.tools import installed

LUA = ROOT / "generated" / "wireshark" / "gcu.lua"
REVISIONS = load_revisions()
NEWEST = {r.version: r for r in REVISIONS}  # protocol version byte -> its newest revision
VECTORS = packets()
HOST = Host("02:00:00:00:00:0a", "192.168.144.10")
GCU = Host("02:00:00:00:00:6c", "192.168.144.108")
# E-UDP-PORT-ROLES: the document's UDP settings are the GCU's own (it uses 2337 and sends to 2338).
UDP_GCU_PORT = NEWEST[2].transport.udp.source_port
UDP_HOST_PORT = NEWEST[2].transport.udp.destination_port
TCP_PORT = NEWEST[2].transport.tcp.port

# Experts that no valid packet may carry.
FAULTS = ("xfgcu.crc.bad", "xfgcu.params.bad", "xfgcu.length.bad", "xfgcu.truncated", "xfgcu.version.unsupported", "xfgcu.garbage.found")


@dataclass
class Expect:
    """A packet the capture holds, and what the dissector must show for it."""

    label: str
    data: bytes
    packet: dict[str, Any] | None  # the Python codec's PACKET; None when it rejects the bytes
    error: str = ""  # the codec's error kind when it rejects them
    experts: tuple[str, ...] = ()  # expert infos the dissector must raise


Tree = dict[str, list[str]]  # one xfgcu tree of tshark's JSON, flattened: field name -> values


@dataclass
class Capture:
    frames: dict[int, list[Expect]]  # frame number -> the packets that complete in that frame
    shown: dict[int, list[Tree]]  # frame number -> the packets tshark shows there
    garbage: dict[int, list[str]]  # frame number -> the runs of bytes outside any packet


def tshark_path() -> str:
    return installed("tshark", "Debian package tshark; .ci/setup.d/wireshark.sh installs it")


def flatten(node: Any, out: Tree | None = None) -> Tree:
    """Every field of a tshark JSON tree (subtrees and duplicate keys merged): name -> values."""
    out = {} if out is None else out
    if isinstance(node, list):
        for item in node:
            flatten(item, out)
    elif isinstance(node, dict):
        for key, value in node.items():
            if isinstance(value, (dict, list)) and not (isinstance(value, list) and all(isinstance(v, str) for v in value)):
                flatten(value, out)
            else:
                out.setdefault(key, []).extend(value if isinstance(value, list) else [value])
    return out


def run_tshark(frames: dict[int, list[Expect]], pcap: Path) -> Capture:
    done = subprocess.run(
        [tshark_path(), "-X", f"lua_script:{LUA}", "-r", str(pcap), "-T", "json", "--no-duplicate-keys"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "Lua: Error" not in done.stderr and "lua_script" not in done.stderr, done.stderr
    shown: dict[int, list[Tree]] = {}
    garbage: dict[int, list[str]] = {}
    for frame in json.loads(done.stdout):
        layers = frame["_source"]["layers"]
        number = int(layers["frame"]["frame.number"])
        trees = layers.get("xfgcu", [])
        for tree in map(flatten, trees if isinstance(trees, list) else [trees]):
            if "xfgcu.garbage" in tree:
                garbage.setdefault(number, []).extend(tree["xfgcu.garbage"])
            else:
                shown.setdefault(number, []).append(tree)
    return Capture(frames, shown, garbage)


@pytest.fixture(scope="module")
def tshark() -> str:
    return tshark_path()


@pytest.fixture(scope="module")
def driver() -> Iterator[Driver]:
    d = Driver("python")
    yield d
    d.close()


def expectations(driver: Driver, items: list[tuple[str, bytes]], experts: tuple[str, ...] = ()) -> list[Expect]:
    answers = driver.ask([{"op": "decode", "data": data.hex()} for _, data in items])
    return [
        Expect(label, data, a["packet"] if a["ok"] else None, "" if a["ok"] else a["error"], experts)
        for (label, data), a in zip(items, answers, strict=True)
    ]


def one(driver: Driver, label: str, data: bytes, *experts: str) -> Expect:
    return expectations(driver, [(label, data)], experts)[0]


def send_udp(pcap: Pcap, e: Expect) -> int:
    if e.data[0] == 0xA8:
        return pcap.add(udp(HOST, UDP_HOST_PORT, GCU, UDP_GCU_PORT, e.data))
    return pcap.add(udp(GCU, UDP_GCU_PORT, HOST, UDP_HOST_PORT, e.data))


@pytest.fixture(scope="module")
def ethernet(tshark: str, driver: Driver, tmp_path_factory: pytest.TempPathFactory) -> Capture:
    pcap = Pcap()
    frames: dict[int, list[Expect]] = {}
    golden = expectations(driver, [(v["id"], bytes.fromhex(v["hex"])) for v in VECTORS])
    # 1. every golden packet in its own UDP datagram
    for e in golden:
        frames[send_udp(pcap, e)] = [e]
    # 2. every golden packet as protocol V0.1 (the codec decodes it with the V2.0.2 layout, or rejects it)
    for e in expectations(driver, [(f"{v['id']} as V0.1", as_version(bytes.fromhex(v["hex"]), 1)) for v in VECTORS]):
        if e.packet is None:
            e.experts = ("xfgcu.params.bad",)
        frames[send_udp(pcap, e)] = [e]
    # 3. damaged packets
    good = golden[0].data
    bad_crc = bytearray(good)
    bad_crc[-1] ^= 0xFF
    flipped = bytearray(golden[2].data)
    flipped[12] ^= 0x01  # a main-frame byte: the CRC no longer matches
    track = next(e.data for e in golden if e.packet and e.packet["command"] == "track")
    bad_const = bytearray(track)
    bad_const[70] = 0x07  # the constant byte 0x01 of track, CRC fixed: a parameter error only
    unknown = bytearray(good)
    unknown[69] = 0x5A  # an order no revision defines, CRC fixed
    damaged = [
        one(driver, "bad CRC byte", bytes(bad_crc), "xfgcu.crc.bad"),
        one(driver, "flipped main-frame bit", bytes(flipped), "xfgcu.crc.bad"),
        one(driver, "wrong constant byte", seal(bad_const[:-2]), "xfgcu.params.bad"),
        one(driver, "undefined order", seal(unknown[:-2]), "xfgcu.order.unknown"),
        one(driver, "protocol version 9", as_version(good, 9), "xfgcu.version.unsupported"),
        one(driver, "truncated by 5 bytes", good[:-5], "xfgcu.truncated"),
    ]
    for e in damaged:
        frames[send_udp(pcap, e)] = [e]
    # 4. other ports: found by the heuristic, which leaves other payloads alone
    other = golden[9]
    frames[pcap.add(udp(HOST, 40000, GCU, 40001, other.data))] = [other]
    frames[pcap.add(udp(HOST, 40000, GCU, 40001, b"not a GCU packet, just text"))] = []
    # 5. a TCP stream: a packet split across two segments, two packets in one segment, a
    #    segment ending inside the next packet, and a GCU packet whose header is split
    tcp = TcpStream(pcap, HOST, 50123, GCU, TCP_PORT)
    tcp.handshake()
    host = [e for e in golden if e.data[0] == 0xA8]
    a, b, c, d, f, g = host[5], host[12], host[20], host[30], host[40], host[50]
    answer = next(e for e in golden if e.data[0] == 0x8A)
    frames[tcp.send("client", a.data)] = [a]
    tcp.send("client", b.data[:30])
    frames[tcp.send("client", b.data[30:])] = [b]
    frames[tcp.send("client", c.data + d.data)] = [c, d]
    frames[tcp.send("client", f.data + g.data[:10])] = [f]
    frames[tcp.send("client", g.data[10:])] = [g]
    tcp.send("server", answer.data[:1])
    tcp.send("server", answer.data[1:3])
    frames[tcp.send("server", answer.data[3:])] = [answer]
    tcp.close()
    path = tmp_path_factory.mktemp("pcap") / "gcu.pcap"
    pcap.write(path)
    return run_tshark(frames, path)


@pytest.fixture(scope="module")
def serial(tshark: str, driver: Driver, tmp_path_factory: pytest.TempPathFactory) -> Capture:
    """A DLT_USER0 capture of the raw UART byte stream: records of several packets, with line noise."""
    golden = expectations(driver, [(v["id"], bytes.fromhex(v["hex"])) for v in VECTORS])
    pcap = Pcap(linktype=LINKTYPE_USER0)
    frames = {
        pcap.add(b"\x00\xa8\x13" + golden[0].data + golden[1].data): [golden[0], golden[1]],
        pcap.add(golden[7].data): [golden[7]],
        pcap.add(golden[30].data + b"\x8a" + golden[31].data): [golden[30], golden[31]],
    }
    path = tmp_path_factory.mktemp("serial") / "serial.pcap"
    pcap.write(path)
    return run_tshark(frames, path)


def value(tree: Tree, key: str) -> str:
    got = tree.get(key)
    assert got, f"{key} is not shown"
    assert len(got) == 1, f"{key} is shown {len(got)} times: {got}"
    return got[0]


def num(tree: Tree, key: str) -> int:
    return int(value(tree, key), 0)


def field_key(tree: Tree, version: int, path: str) -> str:
    """The display-filter name of a field; a field defined differently in an older version has a v<N> prefix there."""
    plain, versioned = f"xfgcu.{path}", f"xfgcu.v{version}.{path}"
    return versioned if versioned in tree and version != max(NEWEST) else plain


def compare(e: Expect, tree: Tree) -> list[str]:
    """What the dissector shows differently from the codec's PACKET; returns the names checked (for the count)."""
    pkt = e.packet
    assert pkt is not None
    spec = NEWEST[pkt["version"]]
    direction = spec.direction(pkt["direction"])
    checked = []

    def same(key: str, want: Any, got: Any) -> None:
        assert got == want, f"{e.label}: {key} is {got!r}, the codec says {want!r}"
        checked.append(key)

    same("xfgcu.direction", pkt["direction"], value(tree, "xfgcu.direction"))
    same("xfgcu.version", pkt["version"], num(tree, "xfgcu.version"))
    same("xfgcu.length", len(e.data), num(tree, "xfgcu.length"))
    for role, frame in (("main", direction.main), ("sub", direction.sub)):
        fields = pkt[role]
        if fields is None:
            same("xfgcu.sub_present", 0, num(tree, "xfgcu.sub_present"))
            assert not [k for k in tree if k.startswith(f"xfgcu.{frame.name}.")], f"{e.label}: an absent sub frame shows fields"
            continue
        for name, want in fields.items():
            key = field_key(tree, pkt["version"], f"{frame.name}.{name}")
            if isinstance(want, dict):
                for bit, bit_value in want.items():
                    same(f"{key}.{bit}", bit_value, num(tree, f"{key}.{bit}"))
            elif isinstance(want, str):
                same(key, want, value(tree, key).replace(":", "").replace(" ", ""))
            else:
                same(key, want, num(tree, key))
    same("xfgcu.order", pkt["order"], num(tree, "xfgcu.order"))
    if pkt["command"] is None:
        assert "xfgcu.command" not in tree, f"{e.label}: an undefined order shows a command"
        assert "xfgcu.order.unknown" in tree, f"{e.label}: an undefined order is not flagged"
    else:
        same("xfgcu.command", pkt["command"], value(tree, "xfgcu.command"))
    if pkt["direction"] == "host":
        for name, want in (pkt["params"] or {}).items():
            key = field_key(tree, pkt["version"], f"cmd.{pkt['command']}.{name}")
            same(key, want, num(tree, key))
    elif pkt["state"] is None:
        assert "xfgcu.state" not in tree, f"{e.label}: shows an execution state the packet does not have"
    else:
        same("xfgcu.state", pkt["state"], num(tree, "xfgcu.state"))
        assert value(tree, "xfgcu.state_name"), e.label
    same("xfgcu.crc", int.from_bytes(e.data[-2:], "big"), num(tree, "xfgcu.crc"))
    same("xfgcu.crc.status", 1, num(tree, "xfgcu.crc.status"))
    faults = [k for k in FAULTS if k in tree and k not in e.experts]
    assert not faults, f"{e.label}: a valid packet shows {faults}: {tree.get('_ws.expert.message')}"
    return checked


def check_capture(cap: Capture) -> tuple[int, int]:
    packets_seen, fields_checked = 0, 0
    for number, expected in cap.frames.items():
        trees = cap.shown.get(number, [])
        assert len(trees) == len(expected), (
            f"frame {number}: {len(trees)} packets shown, {len(expected)} expected ({[e.label for e in expected]})"
        )
        for e, tree in zip(expected, trees, strict=True):
            for name in e.experts:
                assert name in tree, f"{e.label}: expert info {name} is missing; shown: {tree.get('_ws.expert.message')}"
            if e.packet is not None:
                fields_checked += len(compare(e, tree))
            packets_seen += 1
    return packets_seen, fields_checked


def test_generated_dissector_is_up_to_date(tmp_path: Path) -> None:
    render(REVISIONS[-1], "wireshark", tmp_path, REVISIONS)
    assert (tmp_path / "wireshark" / "gcu.lua").read_text(encoding="utf-8") == LUA.read_text(encoding="utf-8")
    assert render(REVISIONS[-1], "wireshark", tmp_path, REVISIONS) == [], "a second run must write nothing"


def test_every_vector_dissects_like_the_codec(ethernet: Capture) -> None:
    seen, checked = check_capture(ethernet)
    # 62 golden packets over UDP, 62 as V0.1, 6 damaged ones, 1 on another port, 7 over TCP
    assert seen == 2 * len(VECTORS) + 6 + 1 + 7
    assert checked >= 25 * seen, "every frame field, bit and parameter is compared"


def test_udp_carries_every_golden_packet(ethernet: Capture) -> None:
    commands = {value(t, "xfgcu.command") for trees in ethernet.shown.values() for t in trees if "xfgcu.command" in t}
    assert commands >= {v["expect"]["command"] for v in VECTORS}


def test_v01_packets_use_the_v01_layout(ethernet: Capture) -> None:
    v1 = [t for trees in ethernet.shown.values() for t in trees if t.get("xfgcu.version") == ["1"]]
    gcu = next(t for t in v1 if t["xfgcu.direction"] == ["gcu"])
    assert "xfgcu.gcu_main.camera_status" in gcu and "xfgcu.gcu_main.pod_status" not in gcu
    assert "xfgcu.gcu_sub.reserved_41_42" in gcu and "xfgcu.gcu_sub.error_code" not in gcu
    assert any(t.get("xfgcu.command") == ["fpv"] and t["xfgcu.order"] == ["0x10"] for t in v1)


def test_damaged_packets_raise_expert_info(ethernet: Capture) -> None:
    damaged = [(e, t) for n, es in ethernet.frames.items() for e, t in zip(es, ethernet.shown.get(n, []), strict=True) if e.experts]
    bad_crc = [t for e, t in damaged if "xfgcu.crc.bad" in e.experts]
    assert len(bad_crc) == 2
    for t in bad_crc:
        assert t["xfgcu.crc.status"] == ["0"]
        assert any(m.startswith("Bad CRC") for m in t["_ws.expert.message"])
        assert t["xfgcu.crc.computed"] != t["xfgcu.crc"]
    const = next(t for e, t in damaged if e.label == "wrong constant byte")
    assert const["xfgcu.crc.status"] == ["1"] and "xfgcu.crc.bad" not in const


def test_tcp_reassembly(ethernet: Capture) -> None:
    # the frames that carry only the first part of a packet show no packet of their own
    tcp_frames = sorted(n for n, es in ethernet.frames.items() if n > 2 * len(VECTORS) + 6 + 2)
    assert any(len(ethernet.frames[n]) == 2 for n in tcp_frames), "one segment carries two packets"
    for n in range(tcp_frames[0], tcp_frames[-1] + 1):
        if n not in ethernet.frames:
            assert ethernet.shown.get(n, []) == [], f"frame {n} holds only part of a packet"


def test_serial_capture(serial: Capture) -> None:
    seen, checked = check_capture(serial)
    assert seen == 5 and checked >= 25 * seen
    assert serial.garbage == {1: ["00:a8:13"], 3: ["8a"]}


# ---- noisy streams: the dissector finds what StreamParser finds ------------------------------

GOLDEN = [bytes.fromhex(v["hex"]) for v in VECTORS]


def noisy_stream(rng: random.Random, size: int) -> bytes:
    """About `size` bytes: valid packets, each after random garbage, a false header or a corrupted packet."""
    out = bytearray()
    while len(out) < size:
        kind = rng.randrange(4)
        if kind == 0:
            out += rng.randbytes(rng.randrange(1, 60))
        elif kind == 1:
            out += false_header(rng)
        elif kind == 2:
            out += corrupted(rng.choice(GOLDEN), rng)
        out += rng.choice(GOLDEN)
    return bytes(out)


def stream_parser(data: bytes, finish: bool) -> list[bytes]:
    from xfgcu import StreamParser

    parser = StreamParser()
    return parser.feed(data) + (parser.finish() if finish else [])


def shown_bytes(pcap: Path) -> dict[int, list[tuple[Tree, bytes]]]:
    """Frame number -> each xfgcu tree tshark shows in it, with the bytes it covers (tshark -x)."""
    done = subprocess.run(
        [tshark_path(), "-X", f"lua_script:{LUA}", "-r", str(pcap), "-T", "json", "-x", "--no-duplicate-keys"],
        capture_output=True,
        text=True,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    assert "Lua: Error" not in done.stderr, done.stderr
    out: dict[int, list[tuple[Tree, bytes]]] = {}
    for frame in json.loads(done.stdout):
        layers = frame["_source"]["layers"]
        trees, raws = layers.get("xfgcu", []), layers.get("xfgcu_raw", [])
        if isinstance(trees, dict):
            trees, raws = [trees], [raws]
        assert len(trees) == len(raws)
        number = int(layers["frame"]["frame.number"])
        out[number] = [(flatten(tree), bytes.fromhex(raw[0])) for tree, raw in zip(trees, raws, strict=True)]
    return out


def accepted(shown: list[tuple[Tree, bytes]]) -> list[bytes]:
    """The packets among the trees: neither bytes outside any packet nor a rejected candidate."""
    return [data for tree, data in shown if "xfgcu.garbage" not in tree and "xfgcu.rejected" not in tree]


def test_a_false_header_does_not_hide_the_packets_inside_its_length(tshark: str, tmp_path: Path) -> None:
    # the case of issue 15: a GCU header claiming 73 bytes, 4 bytes before a real GCU packet
    gcu = next(p for p in GOLDEN if p[0] == 0x8A)
    record = bytes.fromhex("8a5e4900") + gcu + bytes.fromhex("0011") + gcu
    pcap = Pcap(linktype=LINKTYPE_USER0)
    pcap.add(record)
    pcap.write(tmp_path / "false.pcap")
    shown = shown_bytes(tmp_path / "false.pcap")[1]
    assert accepted(shown) == [gcu, gcu] == stream_parser(record, finish=True)
    assert [d.hex() for t, d in shown if "xfgcu.garbage" in t] == ["8a5e4900", "0011"]


def test_serial_noisy_streams_match_the_stream_parser(tshark: str, tmp_path: Path) -> None:
    """Each DLT_USER0 record is a stream of its own (feed, then finish): one of 20 KB, then smaller ones."""
    rng = random.Random(15)
    records = [noisy_stream(rng, 20_000)] + [noisy_stream(rng, rng.randrange(100, 3000)) for _ in range(40)]
    pcap = Pcap(linktype=LINKTYPE_USER0)
    for r in records:
        pcap.add(r)
    pcap.write(tmp_path / "noisy.pcap")
    shown = shown_bytes(tmp_path / "noisy.pcap")
    total, rejected = 0, []
    for number, record in enumerate(records, 1):
        want = stream_parser(record, finish=True)
        got = accepted(shown.get(number, []))
        assert got == want, f"record {number}: tshark found {len(got)} packets, StreamParser {len(want)}"
        total += len(want)
        rejected += [t["xfgcu.rejected"][0] for t, _ in shown[number] if "xfgcu.rejected" in t]
        assert b"".join(d for _, d in shown[number]) == record, "every byte is shown once, in order"
    assert len(stream_parser(records[0], finish=True)) >= 50
    assert total >= 300
    # the corrupted packets and the false headers that fit in the bytes around them
    assert {"bad CRC", "bad length"} <= set(rejected), set(rejected)


def test_tcp_noisy_stream_matches_the_stream_parser(tshark: str, tmp_path: Path) -> None:
    """A noisy TCP stream to port 2332 in segments of 1 to 1,400 bytes: the packets of StreamParser.feed()."""
    rng = random.Random(2332)
    data = noisy_stream(rng, 30_000)
    pcap = Pcap()
    tcp = TcpStream(pcap, HOST, 50124, GCU, TCP_PORT)
    tcp.handshake()
    off = 0
    while off < len(data):
        n = rng.choice([1, 2, 3, 5, 70, 100, 257, 600, 1400])
        tcp.send("client", data[off : off + n])
        off += n
    tcp.close()
    pcap.write(tmp_path / "tcp.pcap")
    shown = shown_bytes(tmp_path / "tcp.pcap")
    got = [p for number in sorted(shown) for p in accepted(shown[number])]
    # without finish(): the end of a capture is not the end of the stream (TCP holds an
    # incomplete candidate until more bytes come, as StreamParser does)
    want = stream_parser(data, finish=False)
    assert len(want) >= 80
    assert got == want, f"tshark found {len(got)} packets, StreamParser {len(want)}"
