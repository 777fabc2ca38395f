"""A small classic-pcap writer for the dissector tests: Ethernet/IPv4/UDP and TCP, and raw records.

Only what tests/test_wireshark.py needs: correct IPv4, UDP and TCP checksums, a TCP
stream with a handshake and sequence numbers that follow the bytes sent, and
records of any link type (DLT_USER0 for serial captures).
"""

from __future__ import annotations

import struct
from dataclasses import dataclass, field
from pathlib import Path

LINKTYPE_ETHERNET = 1
LINKTYPE_USER0 = 147

_TCP_FIN, _TCP_SYN, _TCP_PSH, _TCP_ACK = 0x01, 0x02, 0x08, 0x10


def _checksum(data: bytes) -> int:
    if len(data) % 2:
        data += b"\0"
    total: int = sum(struct.unpack(f"!{len(data) // 2}H", data))
    while total >> 16:
        total = (total & 0xFFFF) + (total >> 16)
    return ~total & 0xFFFF


def _ip(addr: str) -> bytes:
    return bytes(int(x) for x in addr.split("."))


def _mac(addr: str) -> bytes:
    return bytes.fromhex(addr.replace(":", ""))


@dataclass
class Pcap:
    """Records in memory; `write(path)` stores them as a classic little-endian pcap file."""

    linktype: int = LINKTYPE_ETHERNET
    records: list[tuple[int, bytes]] = field(default_factory=list)  # (microseconds, frame)
    clock_us: int = 1_700_000_000_000_000

    def add(self, frame: bytes) -> int:
        """Append one record; returns its 1-based frame number (as Wireshark counts)."""
        self.clock_us += 20_000  # 50 Hz
        self.records.append((self.clock_us, frame))
        return len(self.records)

    def write(self, path: Path) -> None:
        out = bytearray(struct.pack("<IHHiIII", 0xA1B2C3D4, 2, 4, 0, 0, 262144, self.linktype))
        for us, frame in self.records:
            out += struct.pack("<IIII", us // 1_000_000, us % 1_000_000, len(frame), len(frame)) + frame
        path.write_bytes(bytes(out))


@dataclass(frozen=True)
class Host:
    mac: str
    ip: str


def ethernet_ipv4(src: Host, dst: Host, proto: int, payload: bytes, ident: int = 0) -> bytes:
    header = struct.pack("!BBHHHBBH4s4s", 0x45, 0, 20 + len(payload), ident & 0xFFFF, 0x4000, 64, proto, 0, _ip(src.ip), _ip(dst.ip))
    header = header[:10] + struct.pack("!H", _checksum(header)) + header[12:]
    return _mac(dst.mac) + _mac(src.mac) + b"\x08\x00" + header + payload


def udp(src: Host, sport: int, dst: Host, dport: int, payload: bytes, ident: int = 0) -> bytes:
    """One Ethernet frame carrying one UDP datagram."""
    header = struct.pack("!HHHH", sport, dport, 8 + len(payload), 0)
    pseudo = _ip(src.ip) + _ip(dst.ip) + struct.pack("!BBH", 0, 17, 8 + len(payload))
    csum = _checksum(pseudo + header + payload) or 0xFFFF
    return ethernet_ipv4(src, dst, 17, header[:6] + struct.pack("!H", csum) + payload, ident)


@dataclass
class TcpStream:
    """One TCP connection between a client and a server, written into `pcap` as it goes."""

    pcap: Pcap
    client: Host
    cport: int
    server: Host
    sport: int
    seq: dict[str, int] = field(default_factory=lambda: {"client": 1000, "server": 5000})
    ident: int = 1

    def _segment(self, side: str, flags: int, payload: bytes = b"") -> int:
        src, sp, dst, dp = (
            (self.client, self.cport, self.server, self.sport) if side == "client" else (self.server, self.sport, self.client, self.cport)
        )
        other = "server" if side == "client" else "client"
        ack = self.seq[other] if flags & _TCP_ACK else 0
        header = struct.pack("!HHIIBBHHH", sp, dp, self.seq[side], ack, 5 << 4, flags, 65535, 0, 0)
        pseudo = _ip(src.ip) + _ip(dst.ip) + struct.pack("!BBH", 0, 6, len(header) + len(payload))
        csum = _checksum(pseudo + header + payload)
        header = header[:16] + struct.pack("!H", csum) + header[18:]
        self.seq[side] = (self.seq[side] + len(payload) + (1 if flags & (_TCP_SYN | _TCP_FIN) else 0)) & 0xFFFFFFFF
        self.ident += 1
        return self.pcap.add(ethernet_ipv4(src, dst, 6, header + payload, self.ident))

    def handshake(self) -> None:
        self._segment("client", _TCP_SYN)
        self._segment("server", _TCP_SYN | _TCP_ACK)
        self._segment("client", _TCP_ACK)

    def send(self, side: str, payload: bytes) -> int:
        """One segment with `payload` from `side` ("client" or "server"); returns its frame number."""
        return self._segment(side, _TCP_PSH | _TCP_ACK, payload)

    def close(self) -> None:
        self._segment("client", _TCP_FIN | _TCP_ACK)
        self._segment("server", _TCP_FIN | _TCP_ACK)
        self._segment("client", _TCP_ACK)
