""".ci/setup (`make setup`): what it finds missing, what it installs, and what it says when it cannot.

Each test runs the real .ci/setup and .ci/setup.d scripts on a made-up machine: a PATH of
links to the system's basic commands, without the tools a case needs missing, plus stand-ins
for everything that would change the machine or tell who we are (id, sudo, apt-get,
dpkg-query, debconf-set-selections, rustup, cargo). The stand-ins log their calls and
"install" by adding a stub command, so nothing on the real machine changes.
"""

from __future__ import annotations

import os
import shutil
import subprocess
import time
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
# Faked below, or left out of PATH so that the case can miss them.
NOT_LINKED = {"id", "sudo", "apt-get", "dpkg-query", "debconf-set-selections", "rustup", "cargo", "clang", "clang-14", "tshark"}
# What the fake apt-get puts on PATH for a package.
PROVIDES = {"clang": "clang", "tshark": "tshark", "sigrok-cli": "sigrok-cli", "cmake": "cmake", "valgrind": "valgrind"}

FAKES = {
    "id": """[ "$1" = -u ] && cat "$FAKE/uid" || exec /usr/bin/id "$@" """,
    # sudo: fails unless this machine's sudo asks for no password ($FAKE/sudo-ok)
    "sudo": """[ "$1" = -n ] && shift; [ -e "$FAKE/sudo-ok" ] || { echo "sudo: a password is required" >&2; exit 1; }
echo "sudo $*" >> "$FAKE/log"; exec "$@" """,
    "dpkg-query": """shift 2  # -W -f=...
for p in "$@"; do grep -qx "$p" "$FAKE/not-installed" || echo "$p install ok installed"; done""",
    "debconf-set-selections": """cat > /dev/null; echo "debconf-set-selections uid=$(cat "$FAKE/uid")" >> "$FAKE/log" """,
    "apt-get": """echo "apt-get $*" >> "$FAKE/log"
[ "$(id -u)" = 0 ] || [ -n "${SUDO_FAKE:-}" ] || { echo "apt-get: not root" >&2; exit 100; }
[ "$1" = install ] || exit 0
for p in "$@"; do
  case "$p" in -*|install) continue;; esac
  grep -vx "$p" "$FAKE/not-installed" > "$FAKE/ni.tmp" || true; mv "$FAKE/ni.tmp" "$FAKE/not-installed"
  if [ -e "$FAKE/provides/$p" ]; then c=$(cat "$FAKE/provides/$p"); printf '#!/bin/sh\\necho "%s (fake)"\\n' "$c" > "$FAKE/bin/$c"; chmod +x "$FAKE/bin/$c"; fi
done""",
    "rustup": """case "$1 $2" in
  "target list") cat "$FAKE/targets" ;;
  "target add") echo "rustup $*" >> "$FAKE/log"; echo "$3" >> "$FAKE/targets" ;;
  "component list") printf 'rustfmt-x86_64-unknown-linux-gnu\\nclippy-x86_64-unknown-linux-gnu\\n' ;;
  "toolchain list") echo "nightly-x86_64-unknown-linux-gnu" ;;
  "run nightly") echo "rustc 1.99.0-nightly (fake)" ;;
  *) echo "rustup $* (fake)" >> "$FAKE/log" ;;
esac""",
    "cargo": """case "$1" in
  fuzz) echo "cargo-fuzz 0.13.2" ;;
  --version) echo "cargo 1.99.0 (fake)" ;;
  *) echo "cargo $*" >> "$FAKE/log" ;;
esac""",
}


class Machine:
    def __init__(self, tmp: Path, uid: int, missing_packages: list[str], targets: list[str]) -> None:
        self.dir = tmp
        self.bin = tmp / "bin"
        self.bin.mkdir()
        for folder in ("/usr/bin", "/bin"):
            for exe in sorted(Path(folder).iterdir()):
                link = self.bin / exe.name
                if exe.name not in NOT_LINKED and not link.exists() and os.access(exe, os.X_OK):
                    link.symlink_to(exe)
        for name, body in FAKES.items():
            (self.bin / name).write_text("#!/bin/bash\n" + body + "\n", encoding="utf-8")
            (self.bin / name).chmod(0o755)
        (tmp / "provides").mkdir()
        for pkg, cmd in PROVIDES.items():
            (tmp / "provides" / pkg).write_text(cmd, encoding="utf-8")
        (tmp / "uid").write_text(f"{uid}\n", encoding="utf-8")
        (tmp / "not-installed").write_text("".join(f"{p}\n" for p in missing_packages), encoding="utf-8")
        (tmp / "targets").write_text("".join(f"{t}\n" for t in targets), encoding="utf-8")
        (tmp / "log").write_text("", encoding="utf-8")
        (tmp / "home").mkdir()
        # the packages' commands that are not linked (or the system lacks) are stubs that print a version
        for pkg, cmd in PROVIDES.items():
            if pkg not in missing_packages and not (self.bin / cmd).exists():
                (self.bin / cmd).write_text(f'#!/bin/sh\necho "{cmd} (fake)"\n', encoding="utf-8")
                (self.bin / cmd).chmod(0o755)

    def setup(self, *args: str) -> tuple[subprocess.CompletedProcess[str], float]:
        env = {"PATH": str(self.bin), "FAKE": str(self.dir), "HOME": str(self.dir / "home"), "SETUP_STAMP": str(self.dir / "stamp")}
        start = time.monotonic()
        done = subprocess.run([str(ROOT / ".ci" / "setup"), *args], env=env, capture_output=True, text=True, timeout=60, check=False)
        return done, time.monotonic() - start

    @property
    def log(self) -> list[str]:
        return (self.dir / "log").read_text(encoding="utf-8").splitlines()


def needs_tools() -> None:
    for cmd in ("gcc", "make", "arm-none-eabi-gcc", "arm-none-eabi-size", "cmake", "valgrind"):
        if shutil.which(cmd) is None:
            pytest.skip(f"the made-up machine links the system's {cmd}")


def test_without_root_it_stops_at_once_with_every_missing_tool_and_one_command(tmp_path: Path) -> None:
    needs_tools()
    m = Machine(tmp_path, uid=1000, missing_packages=["clang", "libclang-rt-14-dev", "tshark"], targets=[])
    done, seconds = m.setup()
    assert done.returncode == 1, done.stdout + done.stderr
    assert seconds < 5
    err = done.stderr
    for name in ("clang", "libclang-rt-14-dev", "tshark", "rust target thumbv7em-none-eabihf"):
        assert f"\n  {name} " in err, name
    assert "gcc " not in err and "sigrok-cli" not in err, "only what is missing is listed"
    assert "you are not root, and sudo asks for a password" in err
    assert (
        "  sudo apt-get update && sudo apt-get install -y --no-install-recommends clang libclang-rt-14-dev tshark"
        " && rustup target add thumbv7em-none-eabihf\n" in err
    )
    assert err.count("make setup: ") == 1, "one message"
    assert m.log == [], "nothing is installed"
    assert not (tmp_path / "stamp").exists()


def test_as_root_it_says_what_it_installs_and_why_then_does_nothing_the_second_time(tmp_path: Path) -> None:
    needs_tools()
    m = Machine(tmp_path, uid=0, missing_packages=["clang", "libclang-rt-14-dev", "tshark"], targets=[])
    done, _ = m.setup()
    assert done.returncode == 0, done.stdout + done.stderr
    out = done.stdout
    assert "make setup: installing what the build and the tests need and this machine lacks:" in out
    assert "  clang                              C codec: the clang -Werror builds" in out
    assert "  rust target thumbv7em-none-eabihf  Rust: the bare-metal Cortex-M4F build" in out
    assert out.index("installing") < out.index("== .ci/setup.d/c.sh"), "it says so before it installs"
    installs = [line for line in m.log if line.startswith("apt-get install")]
    assert installs == [
        "apt-get install -y --no-install-recommends clang libclang-rt-14-dev",
        "apt-get install -y --no-install-recommends tshark",
    ]
    assert "rustup target add thumbv7em-none-eabihf" in m.log
    assert "debconf-set-selections uid=0" in m.log
    assert out.rstrip().endswith("make setup: done; every tool the build and the tests need is installed")

    # the second run: the stamp matches, nothing is checked or installed, and it is quick
    before = len(m.log)
    second, seconds = m.setup()
    assert second.returncode == 0 and second.stdout == "" and second.stderr == ""
    assert len(m.log) == before
    assert seconds < 1

    # a tool gone from PATH is noticed by the quick check
    (m.bin / "tshark").unlink()
    (tmp_path / "not-installed").write_text("tshark\n", encoding="utf-8")
    third, _ = m.setup()
    assert third.returncode == 0, third.stderr
    assert "  tshark " in third.stdout
    assert m.log[before:].count("apt-get install -y --no-install-recommends tshark") == 1


def test_with_a_sudo_that_asks_no_password_it_installs_through_sudo(tmp_path: Path) -> None:
    needs_tools()
    m = Machine(tmp_path, uid=1000, missing_packages=["clang"], targets=["thumbv7em-none-eabihf"])
    (tmp_path / "sudo-ok").write_text("", encoding="utf-8")
    # the fake apt-get accepts being run through the fake sudo
    (m.bin / "sudo").write_text((m.bin / "sudo").read_text(encoding="utf-8").replace("exec ", "SUDO_FAKE=1 exec "), encoding="utf-8")
    done, _ = m.setup()
    assert done.returncode == 0, done.stdout + done.stderr
    assert "with sudo -n apt-get" in done.stdout
    assert "sudo env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends clang" in m.log
    assert not any(line.startswith("rustup") for line in m.log), "the Rust pieces were there"


def test_check_only_lists_and_installs_nothing(tmp_path: Path) -> None:
    needs_tools()
    m = Machine(tmp_path, uid=0, missing_packages=["tshark"], targets=["thumbv7em-none-eabihf"])
    done, _ = m.setup("--check")
    assert done.returncode == 1
    assert "\n  tshark " in done.stderr and "sudo apt-get install -y --no-install-recommends tshark\n" in done.stderr
    assert m.log == []
