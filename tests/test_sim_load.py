"""What load the virtual GCU holds: answered datagrams per second, peers, memory.

`python tests/test_sim_load.py [--seconds S]` runs the virtual GCU in its own process
(`python -m xfgcu.sim`, so the load generator here does not share its interpreter) and
prints the figures that docs/reliability.md records, with the machine's load average.
pytest runs the same measurement for a fraction of a second, to keep the script working.
Loopback only; every phase is bounded in time.
"""

from __future__ import annotations

import argparse
import os
import selectors
import socket
import subprocess
import sys
import time
from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "generated" / "python"))

from xfgcu import HostMain, HostPacket, Null, SubRequest, encode  # noqa: E402

PACKET = encode(HostPacket(HostMain(sub_request=SubRequest.SUB_FRAME_1), command=Null()))


@contextmanager
def sim_process(*extra: str) -> Iterator[tuple[subprocess.Popen[bytes], int, int]]:
    """The virtual GCU in a process: (process, UDP port, TCP port)."""
    env = {**os.environ, "PYTHONPATH": str(ROOT / "generated" / "python")}
    args = ["-m", "xfgcu.sim", "--udp-port", "0", "--udp-reply", "source", "--tcp-port", "0", "--status", "0", *extra]
    proc = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, env=env)
    assert proc.stdout is not None
    out = b""
    deadline = time.monotonic() + 10
    with selectors.DefaultSelector() as sel:
        sel.register(proc.stdout, selectors.EVENT_READ)
        while b"ready" not in out:
            assert sel.select(deadline - time.monotonic()), f"the simulator did not start: {out!r}"
            chunk = os.read(proc.stdout.fileno(), 4096)
            assert chunk, f"the simulator exited: {out!r}"
            out += chunk
    text = out.decode()
    udp = int(text.split("udp 127.0.0.1:")[1].split(" ")[0])
    tcp = int(text.split("tcp 127.0.0.1:")[1].split(" ")[0])
    try:
        yield proc, udp, tcp
    finally:
        proc.terminate()
        proc.communicate(timeout=10)


def rss_kib(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1])
    return 0


def cpu_s(pid: int) -> float:
    """User plus system CPU time of a process, seconds."""
    fields = Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()
    return (int(fields[11]) + int(fields[12])) / os.sysconf("SC_CLK_TCK")


def udp_rate(port: int, hosts: int, seconds: float, window: int = 8) -> tuple[float, int]:
    """Answers per second to `hosts` UDP hosts that each keep `window` packets outstanding."""
    socks = []
    for i in range(hosts):
        s = socket.socket(socket.AF_INET, socket.SOCK_DGRAM)
        s.bind((f"127.0.{1 + i // 250}.{1 + i % 250}", 0))
        s.setblocking(False)
        socks.append(s)
    sel = selectors.DefaultSelector()
    outstanding = {}
    for s in socks:
        sel.register(s, selectors.EVENT_READ)
        for _ in range(window):
            s.sendto(PACKET, ("127.0.0.1", port))
        outstanding[s] = window
    answered = 0
    start = time.monotonic()
    end = start + seconds
    while time.monotonic() < end:
        events = sel.select(0.2)
        if not events:  # lost datagrams: refill every window
            for s in socks:
                for _ in range(window - outstanding[s]):
                    s.sendto(PACKET, ("127.0.0.1", port))
                outstanding[s] = window
            continue
        for key, _ in events:
            s = key.fileobj
            assert isinstance(s, socket.socket)
            while True:
                try:
                    s.recv(1024)
                except BlockingIOError:
                    break
                answered += 1
                s.sendto(PACKET, ("127.0.0.1", port))
    elapsed = time.monotonic() - start
    for s in socks:
        s.close()
    sel.close()
    return answered / elapsed, answered


def tcp_rate(port: int, seconds: float, window: int = 16) -> float:
    """Answers per second to one TCP client that keeps `window` packets in flight."""
    from xfgcu import StreamParser

    conn = socket.create_connection(("127.0.0.1", port), timeout=5)
    parser = StreamParser()
    conn.sendall(PACKET * window)
    answered = 0
    start = time.monotonic()
    while time.monotonic() - start < seconds:
        got = len(parser.feed(conn.recv(65536)))
        answered += got
        if got:
            conn.sendall(PACKET * got)
    elapsed = time.monotonic() - start
    conn.close()
    return answered / elapsed


def garbage_flood(port: int, addresses: int) -> None:
    for i in range(addresses):
        with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
            s.bind((f"127.{1 + i // 62500}.{i // 250 % 250}.{1 + i % 250}", 0))
            s.sendto(b"\x8a\x5e\x49\x00\x02garb", ("127.0.0.1", port))


def measure(seconds: float, flood: int) -> dict[str, float]:
    figures: dict[str, float] = {}
    with sim_process() as (proc, udp, tcp):
        figures["rss_start_kib"] = rss_kib(proc.pid)
        cpu = cpu_s(proc.pid)
        figures["udp_1_host_per_s"], answered = udp_rate(udp, 1, seconds)
        figures["sim_cpu_us_per_answer"] = (cpu_s(proc.pid) - cpu) / max(answered, 1) * 1e6
        figures["udp_64_hosts_per_s"], _ = udp_rate(udp, 64, seconds)
        figures["udp_1000_hosts_per_s"], _ = udp_rate(udp, 1000, seconds, window=1)
        figures["tcp_1_client_per_s"] = tcp_rate(tcp, seconds)
        figures["rss_after_traffic_kib"] = rss_kib(proc.pid)
        garbage_flood(udp, flood)
        time.sleep(0.5)
        figures["rss_after_flood_kib"] = rss_kib(proc.pid)
        figures["flood_addresses"] = flood
    return figures


def test_the_load_measurement_runs() -> None:
    figures = measure(0.3, 200)
    assert figures["udp_1_host_per_s"] > 0 and figures["udp_1000_hosts_per_s"] > 0
    assert figures["tcp_1_client_per_s"] > 0
    assert figures["rss_after_flood_kib"] - figures["rss_start_kib"] < 64 * 1024


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--seconds", type=float, default=5.0, help="length of each traffic phase")
    parser.add_argument("--flood", type=int, default=100_000, help="garbage source addresses")
    args = parser.parse_args()
    load = os.getloadavg()
    print(f"load average before: {load[0]:.2f} {load[1]:.2f} {load[2]:.2f} on {os.cpu_count()} cores")
    for name, value in measure(args.seconds, args.flood).items():
        print(f"{name:28} {value:12,.0f}")
    load = os.getloadavg()
    print(f"load average after:  {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}")


if __name__ == "__main__":
    main()
