"""xfgcu._accel, the optional C decoder behind xfgcu.decode, against the pure-Python decoder.

The C decoder decodes a good packet of the newest version in bytes and calls the pure-Python
decoder (xfgcu.codec.decode_python) for anything else. These tests require the same outcome
from both on every conformance vector, on CRC-valid mutants of the golden packets, on random
packets and random bytes: equal packets whose every value has the same type (the same shared
enum member where the pure decoder shares one), or the same exception with the same message.
They also count references and memory over many decodes, and check that a layout the C
decoder cannot follow is refused when it is made.

`make python-accel-test` runs this file once more against a copy of the package whose module
was built under AddressSanitizer and UndefinedBehaviorSanitizer (XFGCU_PACKAGE_DIR).
"""

from __future__ import annotations

import dataclasses
import gc
import os
import random
import subprocess
import sys
import tracemalloc
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest
from hypothesis import given
from hypothesis import strategies as st

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "bench"))

import mutants  # noqa: E402
import xfgcu  # noqa: E402
from xfgcu import codec  # noqa: E402

needs_c = pytest.mark.skipif(not codec.ACCELERATED, reason="xfgcu._accel is not built (make python-accel)")

GOLDEN = mutants.golden()


def _framed(body: bytes, header: bytes) -> bytes:
    """`header`, a length field, `body`, and the CRC (bench/mutants.py's)."""
    return mutants._with_crc(bytearray(header + b"\0\0" + body))


def _random_frames(rng: random.Random) -> list[bytes]:
    """The golden packets with random frame bytes (bytes 5-68): values no golden packet has, big ones too.

    Each twice: as it is, and as a GCU packet of the same order without an execution state.
    """
    gcu = xfgcu.framing.GCU_HEADER
    return [
        _framed(data[4:5] + rng.randbytes(64) + tail, header)
        for data in GOLDEN
        for header, tail in ((data[:2], data[69:-2]), (gcu, data[69:70]))
    ]


BUSY = _random_frames(random.Random(5))


def test_the_c_decoder_is_there_wherever_it_was_built() -> None:
    """Where make built the module (or in CI, which always builds it), xfgcu.decode is the C decoder."""
    package = Path(xfgcu.__file__).parent
    if os.environ.get("XFGCU_PACKAGE_DIR"):  # make python-accel-test: the copy with the sanitized module
        assert package.parent == Path(os.environ["XFGCU_PACKAGE_DIR"]).resolve()
    if os.environ.get("CI") or list(package.glob("_accel*.so")):
        assert not os.environ.get("XFGCU_PURE_PYTHON")
        assert codec.ACCELERATED
        assert type(xfgcu.decode).__module__ == "xfgcu._accel"


def _same_value(a: Any, b: Any, where: str) -> None:
    assert type(a) is type(b), f"{where}: {type(a).__name__} against {type(b).__name__}"
    if dataclasses.is_dataclass(a):
        for f in dataclasses.fields(a):
            _same_value(getattr(a, f.name), getattr(b, f.name), f"{where}.{f.name}")
    elif isinstance(a, tuple):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b, strict=True)):
            _same_value(x, y, f"{where}[{i}]")
    else:
        assert a == b, f"{where}: {a!r} against {b!r}"


def _outcome(decode: Callable[[Any], Any], data: Any) -> tuple[str, Any]:
    try:
        return "ok", decode(data)
    except Exception as e:  # noqa: BLE001 - the outcome is the exception itself
        return type(e).__qualname__, str(e)


def _same_outcome(data: Any) -> str:
    """Decode `data` both ways; fail unless both give the same packet or the same error. Returns the outcome."""
    fast, pure = _outcome(codec.decode, data), _outcome(codec.decode_python, data)
    assert fast[0] == pure[0], f"{bytes(data).hex() if isinstance(data, bytes) else data!r}: {fast} against {pure}"
    if fast[0] == "ok":
        _same_value(fast[1], pure[1], "packet")
        assert fast[1] == pure[1]
        assert repr(fast[1]) == repr(pure[1])
        assert xfgcu.encode(fast[1]) == bytes(data)
    else:
        assert fast[1] == pure[1]
    return fast[0]


@needs_c
def test_every_golden_packet_decodes_to_the_same_objects() -> None:
    assert len(GOLDEN) > 50
    assert all(_same_outcome(data) == "ok" for data in GOLDEN)
    assert all(_same_outcome(data) == "ok" for data in BUSY)


@needs_c
def test_shared_values_are_the_very_objects_the_pure_decoder_shares() -> None:
    for data in GOLDEN:
        fast, pure = codec.decode(data), codec.decode_python(data)
        if isinstance(fast, xfgcu.HostPacket):
            assert fast.main.status is pure.main.status  # a bitfield table's item
            assert fast.main.sub_request is pure.main.sub_request  # an enum member
            if len(data) == xfgcu.framing.MIN_LENGTH:
                assert fast.command is pure.command  # a command without parameters: its shared instance
        else:
            assert fast.main.mode is pure.main.mode
        assert (fast.sub is None) == (pure.sub is None)


@needs_c
def test_mutants_give_the_same_packet_or_the_same_error() -> None:
    outcomes: dict[str, int] = {}
    for data in mutants.mutants(random.Random(11), per_packet=40):
        kind = _same_outcome(data)
        outcomes[kind] = outcomes.get(kind, 0) + 1
    # the mutants reach the C decoder's own path and every fallback the pure decoder diagnoses
    assert outcomes["ok"] > 500
    assert {"BadParams", "UnsupportedVersion", "BadHeader"} <= set(outcomes), outcomes


@needs_c
@given(
    st.sampled_from([xfgcu.framing.HOST_HEADER, xfgcu.framing.GCU_HEADER]),
    st.sampled_from([1, 2, 2, 2, 3]),
    st.binary(min_size=65, max_size=65),
    st.binary(max_size=20),
)
def test_random_framed_packets_give_the_same_outcome(header: bytes, version: int, fixed: bytes, payload: bytes) -> None:
    # bytes 4-68: the version byte and the frames; then the order and its parameters
    body = bytes([version]) + fixed[1:] + payload
    _same_outcome(_framed(body, header))


@needs_c
@given(st.binary(max_size=300))
def test_random_bytes_give_the_same_outcome(data: bytes) -> None:
    _same_outcome(data)


@needs_c
@given(st.integers(0, len(GOLDEN) - 1), st.integers(0, 255), st.integers(0, 300))
def test_every_byte_of_a_golden_packet_changed_gives_the_same_outcome(which: int, value: int, at: int) -> None:
    data = bytearray(GOLDEN[which])
    data[at % len(data)] = value
    _same_outcome(bytes(data))  # mostly a bad CRC
    _same_outcome(_framed(bytes(data[4:-2]), bytes(data[:2])))  # the CRC made right again


@needs_c
def test_what_the_c_decoder_leaves_to_the_pure_decoder_gives_the_same_outcome() -> None:
    data = GOLDEN[0]

    class Bytes(bytes):
        pass

    for other in (bytearray(data), memoryview(data), Bytes(data), data + b"\0", data[:-1], b"", "text", 7, None):
        _same_outcome(other)
    with pytest.raises(TypeError) as fast:
        codec.decode()  # type: ignore[call-arg]
    with pytest.raises(TypeError) as pure:
        codec.decode_python()  # type: ignore[call-arg]
    assert str(fast.value) == str(pure.value)
    assert codec.decode(data=data) == codec.decode_python(data)  # type: ignore[call-arg]


@needs_c
def test_it_reads_as_the_pure_decoder() -> None:
    assert codec.decode.__doc__ == codec.decode_python.__doc__
    assert codec.decode.__name__ == "decode_python"  # type: ignore[attr-defined]
    assert codec.decode.__wrapped__ is codec.decode_python  # type: ignore[attr-defined]


def _refcounts(objects: list[Any]) -> list[int]:
    gc.collect()
    return [sys.getrefcount(o) for o in objects]


@needs_c
def test_decoding_keeps_no_reference_and_no_memory() -> None:
    """A missing or extra reference shows as a count that moves; a leaked object as memory that grows."""
    packets = [codec.decode_python(data) for data in GOLDEN]
    # what decode shares among packets: classes, enum members, bitfield table items, shared commands
    # (not plain ints, bytes or None: the interpreter itself moves their counts)
    shared: list[Any] = [codec.decode_python]
    for p in packets:
        shared += [p.main.__class__, p.__class__, getattr(p, "command", None)]
        shared += [getattr(p.main, f.name) for f in dataclasses.fields(p.main)]
    shared = [o for o in shared if type(o) not in (int, bytes, type(None))]
    assert len(shared) > 100
    rounds = 200
    every = GOLDEN + BUSY
    for data in every:  # warm up: enum pseudo-members, caches
        codec.decode(data)
    before = _refcounts(shared)
    tracemalloc.start()
    try:
        start = tracemalloc.get_traced_memory()[0]
        for _ in range(rounds):
            for data in every:
                codec.decode(data)
        gc.collect()
        grown = tracemalloc.get_traced_memory()[0] - start
    finally:
        tracemalloc.stop()
    after = _refcounts(shared)
    moved = [(repr(o)[:60], b, a) for o, b, a in zip(shared, before, after, strict=True) if a != b]
    assert moved == [], moved
    assert grown < 4096, f"{grown} bytes kept after {rounds * len(every)} decodes"


@needs_c
def test_errors_raised_below_it_keep_nothing_either() -> None:
    bad = [m for m in mutants.mutants(random.Random(3), per_packet=20) if _outcome(codec.decode_python, m)[0] == "BadParams"]
    assert len(bad) > 20
    tracemalloc.start()
    try:
        start = tracemalloc.get_traced_memory()[0]
        for _ in range(100):
            for data in bad:
                _outcome(codec.decode, data)
        gc.collect()
        grown = tracemalloc.get_traced_memory()[0] - start
    finally:
        tracemalloc.stop()
    assert grown < 4096, grown


def _layout(**changes: Any) -> dict[str, Any]:
    """The layout xfgcu.codec builds its Decoder with, with `changes`."""
    return {**codec._accel_layout(), **changes}


def _frame(direction: str, which: int, change: Callable[[tuple[Any, ...]], tuple[Any, ...]]) -> dict[str, Any]:
    d = list(xfgcu.v0_2.packet.ACCEL_LAYOUT[direction])
    d[which] = change(d[which])
    return {direction: tuple(d)}


@needs_c
def test_a_layout_it_cannot_follow_is_refused_when_it_is_made() -> None:
    from xfgcu._accel import Decoder

    fine = Decoder(codec.decode_python, **_layout())
    assert fine(GOLDEN[0]) == codec.decode_python(GOLDEN[0])
    fields = 3
    bad = {
        "a field left out": _frame("host", 2, lambda f: (*f[:fields], f[fields][:-1])),
        "a field named twice": _frame("host", 2, lambda f: (*f[:fields], (*f[fields][:-1], f[fields][0]))),
        "a name that is not a slot": _frame("gcu", 3, lambda f: (*f[:fields], (("nope", None), *f[fields][1:]))),
        "a table of the wrong size": _frame("host", 2, lambda f: (*f[:fields], (*f[fields][:3], ("status", (0,)), *f[fields][4:]))),
        "a conversion of bytes": _frame("host", 2, lambda f: (*f[:fields], (*f[fields][:-1], (f[fields][-1][0], xfgcu.HostMainStatus)))),
        "a format it does not read": _frame("host", 2, lambda f: (f[0], f[1], f[2].replace("h", "q", 1), f[3])),
        "a big-endian format": _frame("host", 2, lambda f: (f[0], f[1], ">" + f[2][1:], f[3])),
        "a frame past the shortest packet": _frame("host", 3, lambda f: (f[0], 60, f[2], f[3])),
        "a frame before the packet": _frame("host", 2, lambda f: (f[0], -5, f[2], f[3])),
        "an empty bytes field": _frame("host", 2, lambda f: (f[0], f[1], f[2].replace("6s", "0s"), f[3])),
        "packet slots left out": {
            "host": (xfgcu.HostPacket, ("main", "sub", "command", "main"), *xfgcu.v0_2.packet.ACCEL_LAYOUT["host"][2:])
        },
        "a short CRC table": {"crc_table": (0,) * 255},
        "an offset past the shortest packet": {"order_offset": 70},
        "a three-byte header": {"host_header": b"\xa8\xe5\x00"},
        "a class without slots": _frame("host", 2, lambda f: (dict, *f[1:])),
    }
    for what, change in bad.items():
        with pytest.raises((ValueError, TypeError)):
            Decoder(codec.decode_python, **_layout(**change))
            pytest.fail(f"{what}: accepted")
    with pytest.raises(TypeError):
        fine.__init__(codec.decode_python, **_layout())  # type: ignore[misc]
    with pytest.raises(TypeError):
        Decoder.__new__(Decoder)(GOLDEN[0])


_OTHER_CRC = """
import sys
import xfgcu
from xfgcu import codec
assert codec.ACCELERATED and xfgcu.crc.XOR_OUT, "the C decoder, with a CRC that has an xor-out"
good = xfgcu.encode(xfgcu.HostPacket())
assert codec.decode(good) == codec.decode_python(good)
bad = good[:-1] + bytes([good[-1] ^ 1])
no_xor_out = xfgcu.crc.crc16_table(good[:-2]) ^ xfgcu.crc.XOR_OUT
for data in (bad, good[:-2] + no_xor_out.to_bytes(2, "big")):
    for decode in (codec.decode, codec.decode_python):
        try:
            decode(data)
        except xfgcu.BadCrc:
            continue
        sys.exit(f"{decode!r} accepted {data.hex()}")
print("ok")
"""


@needs_c
def test_it_checks_the_crc_the_spec_gives(tmp_path: Path) -> None:
    """Another spec's CRC (tests/fixtures/specs/crc-profibus.yaml: another polynomial and init, an xor-out): the same checks."""
    import sysconfig

    from generator.__main__ import load_or_exit
    from generator.render import render

    spec = load_or_exit(ROOT / "tests" / "fixtures" / "specs" / "crc-profibus.yaml")
    render(spec, "python", tmp_path, (spec,))
    package = tmp_path / "python"
    module = package / "xfgcu" / f"_accel{sysconfig.get_config_var('EXT_SUFFIX')}"
    include = sysconfig.get_paths()["include"]
    subprocess.run(["gcc", "-O1", "-fPIC", "-shared", f"-I{include}", str(package / "xfgcu" / "_accel.c"), "-o", str(module)], check=True)
    env = {k: v for k, v in os.environ.items() if k not in ("XFGCU_PURE_PYTHON", "PYTHONPATH")}
    done = subprocess.run([sys.executable, "-c", _OTHER_CRC], cwd=package, env=env, capture_output=True, text=True, check=False)
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stderr[-2000:]


@needs_c
def test_a_layout_it_cannot_follow_leaves_decode_in_python(monkeypatch: pytest.MonkeyPatch) -> None:
    """Not an import error: a warning, and the pure-Python decoder (a spec with a field type the C does not read)."""
    assert codec._decoder() is not codec.decode_python
    host = xfgcu.v0_2.packet.ACCEL_LAYOUT["host"]
    main = host[2]
    monkeypatch.setitem(
        xfgcu.v0_2.packet.ACCEL_LAYOUT, "host", (*host[:2], (main[0], main[1], main[2].replace("h", "e", 1), main[3]), host[3])
    )
    with pytest.warns(RuntimeWarning, match="cannot decode this layout"):
        assert codec._decoder() is codec.decode_python
    monkeypatch.setenv("XFGCU_PURE_PYTHON", "1")
    assert codec._decoder() is codec.decode_python


@needs_c
def test_a_refused_layout_keeps_no_reference_and_the_decoder_can_be_set_up_after() -> None:
    from xfgcu._accel import Decoder

    # the host direction is taken before the GCU's is refused: what it took must be released
    bad = _layout(**_frame("gcu", 3, lambda f: (*f[:3], (("nope", None), *f[3][1:]))))
    held = [xfgcu.HostPacket, xfgcu.HostMain, xfgcu.v0_2.frames._HOST_MAIN_STATUS_VALUES, codec.decode_python]
    before = _refcounts(held)
    decoder = Decoder.__new__(Decoder)
    for _ in range(50):
        with pytest.raises(ValueError):
            decoder.__init__(codec.decode_python, **bad)  # type: ignore[misc]
    assert _refcounts(held) == before
    with pytest.raises(TypeError):
        decoder(GOLDEN[0])
    decoder.__init__(codec.decode_python, **_layout())  # type: ignore[misc]
    assert decoder(GOLDEN[0]) == codec.decode_python(GOLDEN[0])
