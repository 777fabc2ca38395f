"""The generator on small fixture specs (tests/fixtures/specs/), each rendered and compared with a snapshot.

A fixture is one or more small spec files (oldest first), each written to reach a branch of
the generator that the real spec does not: a spec with no s32 field, an older protocol version
whose enum and sub frame differ, another CRC. Every fixture is rendered for every target language
into a temporary folder; the files FIXTURES names for it are compared byte for byte with
tests/snapshots/<fixture>/<lang>/<path>.snap (the `.snap` suffix keeps ruff, cargo and the other
tools off them). Copies of runtime/ are not compared: they do not depend on the spec.

When a template changes on purpose, rewrite the snapshots and review their diff:

    UPDATE_SNAPSHOTS=1 .venv/bin/python -m pytest tests/test_generator_snapshots.py    (or: make snapshots)

The other tests here run what a fixture generated: its Python package encodes and decodes
packets that the test writes out byte by byte from the fixture's text, its C codec compiles with
-Werror and does the same, and the inspector page's CRC is run in Node. Those make the branches
tested, not only recorded.
"""

from __future__ import annotations

import difflib
import fnmatch
import json
import os
import shutil
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

from generator import cache
from generator.__main__ import LANGUAGES, load_or_exit
from generator.render import RUNTIME, Language, render

ROOT = Path(__file__).resolve().parent.parent
SPECS = ROOT / "tests" / "fixtures" / "specs"
SNAPSHOTS = ROOT / "tests" / "snapshots"
UPDATE = os.environ.get("UPDATE_SNAPSHOTS") == "1"
SUFFIX = ".snap"


@dataclass(frozen=True)
class CrcParams:
    """A CRC as the CRC RevEng catalogue gives it (reveng.sourceforge.io/crc-catalogue/16.htm)."""

    name: str
    poly: int
    init: int
    xor_out: int
    check: int  # the catalogue's CRC of b"123456789"

    def __call__(self, data: bytes) -> int:
        """The CRC of `data`, bit by bit (no table, no library: independent of every codec)."""
        reg = self.init
        for byte in data:
            reg ^= byte << 8
            for _ in range(8):
                reg = ((reg << 1) ^ self.poly) if reg & 0x8000 else reg << 1
                reg &= 0xFFFF
        return reg ^ self.xor_out


XMODEM = CrcParams("CRC-16/XMODEM", poly=0x1021, init=0x0000, xor_out=0x0000, check=0x31C3)
PROFIBUS = CrcParams("CRC-16/PROFIBUS", poly=0x1DCF, init=0xFFFF, xor_out=0xFFFF, check=0xA819)


@dataclass(frozen=True)
class Fixture:
    name: str
    specs: tuple[str, ...]  # files in tests/fixtures/specs/, oldest revision first
    crc: CrcParams
    # lang -> fnmatch patterns of the output paths (relative to <out>/<lang>) that are snapshotted;
    # a language that is not named is rendered but not compared
    snapshot: dict[str, tuple[str, ...]] = field(default_factory=dict)
    # known defects a test of this fixture exposes: test name -> reason (the test is a strict xfail)
    defects: dict[str, str] = field(default_factory=dict)


EVERY_FILE = ("*",)

FIXTURES = (
    Fixture("minimal", ("minimal.yaml",), XMODEM, snapshot={lang: EVERY_FILE for lang in LANGUAGES}),
    Fixture(
        "two-versions",
        ("older-version.yaml", "minimal.yaml"),
        XMODEM,
        snapshot={
            "c": ("gcu.c", "gcu.h"),
            "python": ("xfgcu/__init__.py", "xfgcu/v0_1/*"),
            "rust": ("src/any.rs", "src/v0_1/*"),
            "typescript": ("src/v0_1/*",),
            "schema": ("packet-v0_1.schema.json",),
            "docs": ("index.md", "gcu-v9.0.0.md"),
            "sigrok": ("xfgcu/pd.py",),
        },
    ),
    Fixture(
        "crc-profibus",
        ("crc-profibus.yaml",),
        PROFIBUS,
        snapshot={
            "c": ("gcu.c",),
            "python": ("xfgcu/crc.py", "xfgcu/codec.py", "xfgcu/framing.py", "xfgcu/stream.py", "xfgcu/v0_2/packet.py"),
            "rust": ("src/crc/table.rs", "src/framing/layout.rs", "src/v0_2/packet.rs"),
            "typescript": ("src/crc.ts", "src/framing.ts", "src/stream.ts", "src/codec.ts"),
            "wireshark": ("gcu.lua",),
            "docs": ("gcu-v9.0.1.md",),
        },
    ),
)
BY_NAME = {f.name: f for f in FIXTURES}


def _params(test: str) -> list[object]:
    """Every fixture as a pytest parameter; a strict xfail where the fixture records a defect for `test`."""
    out: list[object] = []
    for f in FIXTURES:
        reason = f.defects.get(test)
        marks = [pytest.mark.xfail(strict=True, reason=reason)] if reason else []
        out.append(pytest.param(f.name, marks=marks, id=f.name))
    return out


# ---- rendering ----------------------------------------------------------------------------------

_rendered: dict[str, Path] = {}


@pytest.fixture(scope="session")
def rendered_root(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return tmp_path_factory.mktemp("fixtures")


def rendered(name: str, root: Path) -> Path:
    """The output folder of fixture `name`, rendered once per test process, every language."""
    if name not in _rendered:
        fixture = BY_NAME[name]
        revisions = tuple(load_or_exit(SPECS / s) for s in fixture.specs)
        out = root / name
        # Formatted files are cached per fixture (build/cache/snapshots/<fixture>): the cache is exact
        # (generator/cache.py), and a cache of its own keeps generate's from being pruned.
        store = cache.Cache(cache.ROOT / "build" / "cache" / "snapshots" / name)
        for lang in LANGUAGES:
            render(revisions[-1], lang, out, revisions, store, cache.DIR / "jinja")
        _rendered[name] = out
    return _rendered[name]


def copied_paths(lang: str) -> set[str]:
    """The output paths (relative to <out>/<lang>) that are copies of runtime/<lang>/."""
    top = RUNTIME / lang
    if not top.is_dir():
        return set()
    package = str(Language(lang).data.get("package", ""))
    return {
        str(p.relative_to(top).as_posix()).replace("{package}", package)
        for p in top.rglob("*")
        if p.is_file() and not cache.is_cache(p.relative_to(top))
    }


def snapshotted(fixture: Fixture, out: Path) -> dict[str, str]:
    """The compared output of a fixture: '<lang>/<path>' -> text."""
    found = {}
    for lang, patterns in sorted(fixture.snapshot.items()):
        skip = copied_paths(lang)
        for path in sorted((out / lang).rglob("*")):
            rel = path.relative_to(out / lang).as_posix()
            if path.is_file() and rel not in skip and any(fnmatch.fnmatch(rel, p) for p in patterns):
                found[f"{lang}/{rel}"] = path.read_text(encoding="utf-8")
    return found


def committed(name: str) -> dict[str, str]:
    top = SNAPSHOTS / name
    if not top.is_dir():
        return {}
    return {
        p.relative_to(top).as_posix()[: -len(SUFFIX)]: p.read_text(encoding="utf-8") for p in sorted(top.rglob("*" + SUFFIX)) if p.is_file()
    }


def write_snapshots(name: str, files: dict[str, str]) -> list[str]:
    """Make tests/snapshots/<name>/ exactly `files`; return what changed."""
    top = SNAPSHOTS / name
    old = committed(name)
    changed = []
    for rel, text in files.items():
        if old.get(rel) != text:
            target = top / (rel + SUFFIX)
            target.parent.mkdir(parents=True, exist_ok=True)
            target.write_text(text, encoding="utf-8")
            changed.append(rel)
    for rel in sorted(set(old) - set(files)):
        (top / (rel + SUFFIX)).unlink()
        changed.append(rel)
    if top.is_dir():
        for d in sorted((p for p in top.rglob("*") if p.is_dir()), reverse=True):
            if not any(d.iterdir()):
                d.rmdir()
    return changed


def difference(name: str, want: dict[str, str], got: dict[str, str], shown: int = 3, lines: int = 60) -> str:
    """A report of how the rendering differs from the snapshot: the files, then unified diffs of the first few."""
    missing = sorted(set(want) - set(got))
    extra = sorted(set(got) - set(want))
    differ = sorted(rel for rel in set(want) & set(got) if want[rel] != got[rel])
    out = [f"fixture {name}: the rendering differs from tests/snapshots/{name}/"]
    out += [f"  no longer rendered: {rel}" for rel in missing]
    out += [f"  new: {rel}" for rel in extra]
    out += [f"  differs: {rel}" for rel in differ]
    for rel in differ[:shown]:
        diff = list(
            difflib.unified_diff(
                want[rel].splitlines(keepends=True),
                got[rel].splitlines(keepends=True),
                f"tests/snapshots/{name}/{rel}{SUFFIX}",
                f"rendered/{name}/{rel}",
            )
        )
        out.append("".join(diff[:lines]).rstrip("\n") + (f"\n  ... ({len(diff) - lines} more diff lines)" if len(diff) > lines else ""))
    out.append(
        "If the change is intended: UPDATE_SNAPSHOTS=1 .venv/bin/python -m pytest tests/test_generator_snapshots.py (make snapshots)"
    )
    return "\n".join(out)


# ---- the snapshots ------------------------------------------------------------------------------


@pytest.mark.parametrize("name", [f.name for f in FIXTURES])
def test_a_fixture_renders_as_its_snapshot(name: str, rendered_root: Path) -> None:
    fixture = BY_NAME[name]
    got = snapshotted(fixture, rendered(name, rendered_root))
    assert got, f"fixture {name} snapshots no file: check its patterns"
    if UPDATE:
        changed = write_snapshots(name, got)
        print(f"tests/snapshots/{name}: {len(changed)} file(s) rewritten" + "".join(f"\n  {c}" for c in changed))
        return
    want = committed(name)
    if want != got:
        pytest.fail(difference(name, want, got), pytrace=False)


def test_every_snapshot_folder_is_a_fixture() -> None:
    folders = {p.name for p in SNAPSHOTS.iterdir() if p.is_dir()} if SNAPSHOTS.is_dir() else set()
    stale = folders - set(BY_NAME)
    if UPDATE:
        for name in stale:
            shutil.rmtree(SNAPSHOTS / name)
        return
    assert not stale, f"tests/snapshots/ has folders of no fixture: {sorted(stale)} (make snapshots removes them)"


def test_the_snapshot_report_shows_a_diff() -> None:
    """The failure message names the file and shows the changed line (a test that the check can fail)."""
    want = {"c/gcu.h": "line one\nline two\n", "c/gone.h": "x\n"}
    got = {"c/gcu.h": "line one\nline 2\n", "c/new.h": "y\n"}
    report = difference("demo", want, got)
    assert "differs: c/gcu.h" in report and "no longer rendered: c/gone.h" in report and "new: c/new.h" in report
    assert "-line two\n+line 2" in report


def test_the_fixtures_reach_their_branches() -> None:
    """Each fixture is what its name says (so that a later edit of a fixture cannot quietly lose its branch)."""
    specs = {name: [load_or_exit(SPECS / s) for s in BY_NAME[name].specs] for name in BY_NAME}
    types = {
        name: [{f.type for fr in s.frames for f in fr.fields} | {p.type for c in s.commands for p in c.params} for s in revs]
        for name, revs in specs.items()
    }
    assert not any({"s32", "u32"} & t for t in types["minimal"]), "minimal must keep no 32-bit field"
    older, newer = specs["two-versions"]
    assert (older.version, newer.version) == (1, 2)
    assert "s32" in types["two-versions"][0] and not {"s32", "u32"} & types["two-versions"][1]
    assert older.enum("pod_mode") != newer.enum("pod_mode") and older.direction("host") == newer.direction("host")
    (crc,) = specs["crc-profibus"]
    assert not crc.crc.is_xmodem and not crc.crc.zero_residue and crc.crc.init != 0
    for name, revs in specs.items():
        c, want = revs[-1].crc, BY_NAME[name].crc
        assert (c.poly, c.init, c.xor_out, c.check) == (want.poly, want.init, want.xor_out, want.check), name


# ---- what a fixture generated runs --------------------------------------------------------------


def host_zoom_packet(crc: CrcParams) -> bytes:
    """The host zoom_to packet of the fixtures, byte by byte from tests/fixtures/specs/minimal.yaml."""
    body = bytearray(70)
    body[0:2] = b"\xa8\xe5"  # host header
    body[2:4] = (76).to_bytes(2, "little")  # S = 72 + 4 parameter bytes
    body[4] = 2  # protocol version V0.2
    body[7] = 0x01  # host_main.sub_request = sub_frame_1; everything else 0, no sub frame
    body[69] = 0x25  # order zoom_to
    body += bytes([0x01, 0x02]) + (5000).to_bytes(2, "little")  # cameras 1, step coarse, zoom 5000
    return bytes(body) + crc(bytes(body)).to_bytes(2, "big")


def gcu_v0_1_packet(crc: CrcParams, version: int = 1) -> bytes:
    """A V0.1 GCU answer of the two-versions fixture (tests/fixtures/specs/older-version.yaml), by hand.

    With `version` 2, the same bytes with the newest version's version byte (and their CRC).
    """
    body = bytearray(70)
    body[0:2] = b"\x8a\x5e"
    body[2:4] = (72).to_bytes(2, "little")
    body[4] = version
    body[5] = 0x10  # gcu_main.mode = fpv, a pod mode only V0.1 has
    body[6:8] = (9000).to_bytes(2, "little")  # abs_yaw 90.00 deg
    body[37] = 0x01  # sub frame header
    body[38] = 3  # pod_code z_3
    body[39:43] = (-25).to_bytes(4, "little", signed=True)  # target_distance, s32: -2.5 m
    body[69] = 0x00  # order null, no execution state
    return bytes(body) + crc(bytes(body)).to_bytes(2, "big")


PYTHON_CHECK = r"""
import json, sys
import xfgcu
want = json.loads(sys.argv[1])
assert xfgcu.crc16(b"123456789") == want["check"], hex(xfgcu.crc16(b"123456789"))
pkt = xfgcu.HostPacket(
    xfgcu.HostMain(sub_request=xfgcu.SubRequest.SUB_FRAME_1),
    command=xfgcu.ZoomTo(cameras=0x01, step=xfgcu.ZoomStep.COARSE, zoom=5000),
)
data = xfgcu.encode(pkt)
assert data.hex() == want["host"], (data.hex(), want["host"])
back = xfgcu.decode(data)
assert back == pkt and xfgcu.encode(back) == data, back
for bad in (data[:-1] + bytes([data[-1] ^ 1]),):
    try:
        xfgcu.decode(bad)
    except xfgcu.BadCrc:
        pass
    else:
        raise AssertionError("a flipped CRC bit decodes")
try:
    xfgcu.encode(xfgcu.HostPacket(xfgcu.HostMain(), command=xfgcu.ZoomTo(cameras=1, step=xfgcu.ZoomStep.FINE, zoom=0)))
except xfgcu.InvalidValue:
    pass
else:
    raise AssertionError("zoom 0 is outside both ranges and encodes")
if "gcu_v0_1" in want:
    raw = bytes.fromhex(want["gcu_v0_1"])
    old = xfgcu.decode(raw)
    assert old.version == 1 and old.main.mode.name == "FPV" and old.sub.target_distance == -25, old
    assert abs(old.sub.target_distance_m + 2.5) < 1e-9 and old.main.abs_yaw_deg == 90.0, old
    assert xfgcu.encode(old) == raw
    assert "FPV" not in xfgcu.PodMode.__members__ and "FPV" in xfgcu.BY_VERSION[1].enums.PodMode.__members__
    new = xfgcu.decode(bytes.fromhex(want["gcu_as_v0_2"]))  # the same bytes under V0.2: 0x10 is no mode, no s32
    assert new.version == 2 and new.main.mode == 0x10 and new.main.mode.name == "UNKNOWN_16", new
    assert not hasattr(new.sub, "target_distance") and new.sub.reserved_39_68[:4] == bytes.fromhex("e7ffffff"), new
print("ok")
"""


@pytest.mark.parametrize("name", _params("python"))
def test_the_python_package_of_a_fixture_encodes_and_decodes(name: str, rendered_root: Path) -> None:
    fixture = BY_NAME[name]
    want = {"check": fixture.crc.check, "host": host_zoom_packet(fixture.crc).hex()}
    if len(fixture.specs) > 1:
        want["gcu_v0_1"] = gcu_v0_1_packet(fixture.crc).hex()
        want["gcu_as_v0_2"] = gcu_v0_1_packet(fixture.crc, version=2).hex()
    env = {**os.environ, "PYTHONPATH": str(rendered(name, rendered_root) / "python"), "PYTHONDONTWRITEBYTECODE": "1"}
    done = subprocess.run(
        [sys.executable, "-c", PYTHON_CHECK, json.dumps(want)], env=env, capture_output=True, text=True, timeout=60, check=False
    )
    assert done.returncode == 0 and done.stdout.strip() == "ok", done.stdout + done.stderr


C_CHECK = r"""
#include <stdio.h>
#include <string.h>
#include "gcu.h"

int main(void)
{
    static const uint8_t check[] = "123456789";
    gcu_host_packet pkt;
    gcu_packet back;
    uint8_t buf[GCU_MAX_LENGTH];
    int n, i;

    gcu_host_packet_init(&pkt);
    pkt.main.sub_request = GCU_SUB_REQUEST_SUB_FRAME_1;
    pkt.command.order = GCU_ORDER_ZOOM_TO;
    pkt.command.params.zoom_to.cameras = GCU_CAMERA_1;
    pkt.command.params.zoom_to.step = GCU_ZOOM_STEP_COARSE;
    pkt.command.params.zoom_to.zoom = 5000;
    n = gcu_encode_host(&pkt, buf, sizeof buf);
    if (n < 0 || gcu_decode(buf, (size_t)n, &back) != GCU_OK) {
        return 1;
    }
    buf[n - 1] ^= 1u;
    if (gcu_decode(buf, (size_t)n, &back) != GCU_ERR_BAD_CRC) {
        return 2;
    }
    buf[n - 1] ^= 1u;
    printf("%04x ", (unsigned)gcu_crc16(check, sizeof check - 1));
    for (i = 0; i < n; i++) {
        printf("%02x", (unsigned)buf[i]);
    }
    printf("\n");
    return 0;
}
"""
C_FLAGS = ("-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Wconversion", "-Wshadow", "-Wcast-align", "-Werror")


@pytest.mark.skipif(shutil.which("gcc") is None, reason="needs gcc")
@pytest.mark.parametrize("name", _params("c"))
def test_the_c_codec_of_a_fixture_compiles_and_encodes(name: str, rendered_root: Path, tmp_path: Path) -> None:
    fixture = BY_NAME[name]
    c = rendered(name, rendered_root) / "c"
    (tmp_path / "check.c").write_text(C_CHECK, encoding="utf-8")
    builds = [()] + ([("-DGCU_NO_V0_1",)] if len(fixture.specs) > 1 else [])
    for extra in builds:
        exe = tmp_path / ("check" + "".join(extra))
        sources = [*(str(s) for s in sorted(c.glob("*.c"))), str(tmp_path / "check.c")]  # gcu.c, the runtime, gcu_reflect.c
        cc = subprocess.run(
            ["gcc", *C_FLAGS, *extra, "-I", str(c), *sources, "-o", str(exe)], capture_output=True, text=True, timeout=120, check=False
        )
        assert cc.returncode == 0, f"gcc {' '.join(extra)}:\n{cc.stderr[:3000]}"
        run = subprocess.run([str(exe)], capture_output=True, text=True, timeout=30, check=False)
        assert run.returncode == 0, f"check exited {run.returncode}"
        assert run.stdout.split() == [f"{fixture.crc.check:04x}", host_zoom_packet(fixture.crc).hex()]


@pytest.mark.skipif(shutil.which("cargo") is None, reason="needs cargo")
@pytest.mark.parametrize("name", _params("rust"))
def test_the_rust_crate_of_a_fixture_passes_clippy(name: str, rendered_root: Path, tmp_path: Path) -> None:
    """cargo clippy -D warnings over a fixture's crate (the library: its doctests and examples name the real spec's commands)."""
    crate = rendered(name, rendered_root) / "rust"
    env = {**os.environ, "CARGO_TARGET_DIR": str(tmp_path / "target")}
    done = subprocess.run(
        ["cargo", "clippy", "--quiet", "--offline", "--lib", "--manifest-path", str(crate / "Cargo.toml"), "--", "-D", "warnings"],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
        env=env,
    )
    assert done.returncode == 0, done.stderr[-3000:]


TSC = ROOT / "build" / "typescript" / "node_modules" / ".bin" / "tsc"  # make typescript-tools (make test builds it first)


@pytest.mark.skipif(not TSC.exists(), reason="needs make typescript-tools")
@pytest.mark.parametrize("name", _params("typescript"))
def test_the_typescript_codec_of_a_fixture_compiles_strict(name: str, rendered_root: Path, tmp_path: Path) -> None:
    """tsc --strict (the package's own tsconfig) over a fixture's TypeScript: its version-sharing branches compile."""
    ts = tmp_path / "typescript"
    shutil.copytree(rendered(name, rendered_root) / "typescript", ts)
    done = subprocess.run([str(TSC), "-p", str(ts), "--noEmit"], capture_output=True, text=True, timeout=180, check=False)
    assert done.returncode == 0, done.stdout[:3000] + done.stderr[:1000]


INSPECTOR_CHECK = r"""
const fs = require("fs");
const vm = require("vm");
const context = {};
vm.createContext(context);
vm.runInContext(fs.readFileSync(process.argv[1], "utf8") + "\nthis.Inspector = Inspector;", context);
const data = Uint8Array.from(Buffer.from("123456789"));
process.stdout.write(context.Inspector.crc16(data, 0, data.length).toString(16).padStart(4, "0") + "\n");
"""


@pytest.mark.skipif(shutil.which("node") is None, reason="needs node")
@pytest.mark.parametrize("name", _params("web"))
def test_the_inspector_page_of_a_fixture_computes_its_crc(name: str, rendered_root: Path) -> None:
    script = rendered(name, rendered_root) / "web" / "inspector.js"
    done = subprocess.run(["node", "-e", INSPECTOR_CHECK, str(script)], capture_output=True, text=True, timeout=60, check=False)
    assert done.returncode == 0, done.stderr
    assert done.stdout.strip() == f"{BY_NAME[name].crc.check:04x}"


# The real spec's CRC (CRC-16/XMODEM, binascii.crc_hqx, poly 0x1021) typed into a template: in the
# crc-profibus fixture's output each mention is a CRC the spec does not have.
XMODEM_MARKS = ("xmodem", "crc_hqx", "0x1021")
CRC_TYPED: dict[str, str] = {}  # lang -> the defect, while a template still types the real spec's CRC


@pytest.mark.parametrize(
    "lang",
    [pytest.param(lang, marks=[pytest.mark.xfail(strict=True, reason=CRC_TYPED[lang])] if lang in CRC_TYPED else []) for lang in LANGUAGES],
)
def test_no_template_types_the_real_spec_s_crc(lang: str, rendered_root: Path) -> None:
    out = rendered("crc-profibus", rendered_root) / lang
    skip = copied_paths(lang)
    found = []
    for path in sorted(p for p in out.rglob("*") if p.is_file()):
        rel = path.relative_to(out).as_posix()
        if rel in skip:
            continue
        for n, line in enumerate(path.read_text(encoding="utf-8").splitlines(), 1):
            found += [f"{lang}/{rel}:{n}: {mark}" for mark in XMODEM_MARKS if mark in line.lower()]
    assert not found, "\n".join(found[:10])


# ---- specs the loader accepts and a template cannot render --------------------------------------
# Each is minimal.yaml with a few edits (an overlay written at test time). The loader and the
# schema accept every one; the language named must render it. Where a template still cannot, the
# test is a strict xfail that names the defect: when the template is fixed, the test passes, and
# the reason must become None.

UNRENDERABLE: dict[str, tuple[str, list[str], str | None]] = {
    "no-command-enum": (
        "python",
        ["{op: remove, at: commands/zoom_to/params/step}", "{op: remove, at: enums/zoom_step}"],
        None,  # fixed: commands.py.j2 imports only the enums its own command classes use
    ),
    "no-attitude": (
        "python",
        ["{op: remove, at: attitude}"],
        None,  # fixed: without the section the module says so and defines nothing
    ),
    "six-pod-codes": (
        "rust",
        ["{op: remove, at: enums/pod_code/values/z_7}"],
        None,  # fixed: the doctest takes the last pod code when there are fewer than seven
    ),
    "no-transport-docs": (
        "docs",
        ["{op: remove, at: transport/rate_hz/doc}", "{op: remove, at: transport/uart/doc}", "{op: remove, at: transport/tcp/doc}"],
        None,  # fixed: the reference page leaves out the notes the spec does not have
    ),
}


def _variant(name: str, tmp_path: Path) -> Path:
    path = tmp_path / f"{name}.yaml"
    edits = "\n".join(f"  - {e}" for e in UNRENDERABLE[name][1])
    path.write_text(f"extends: {json.dumps(str(SPECS / 'minimal.yaml'))}\npatch:\n{edits}\n", encoding="utf-8")
    return path


@pytest.mark.parametrize("name", sorted(UNRENDERABLE))
def test_the_loader_accepts_the_variant(name: str, tmp_path: Path) -> None:
    spec = load_or_exit(_variant(name, tmp_path))
    assert spec.meta.document_version == "9.0.1"


@pytest.mark.parametrize(
    "name",
    [
        pytest.param(n, marks=[pytest.mark.xfail(strict=True, reason=reason)] if (reason := UNRENDERABLE[n][2]) else [], id=n)
        for n in sorted(UNRENDERABLE)
    ],
)
def test_a_spec_the_loader_accepts_renders(name: str, tmp_path: Path) -> None:
    spec = load_or_exit(_variant(name, tmp_path))
    render(spec, UNRENDERABLE[name][0], tmp_path / "out", (spec,), None, cache.DIR / "jinja")
