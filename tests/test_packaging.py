"""Packages that people can adopt (issue 15, section 5): licence, versions, metadata, examples.

The Python package is built into a wheel as pip builds it, and its METADATA is read back;
the crate's manifest is read through `cargo metadata`, as cargo sees it.
"""

from __future__ import annotations

import json
import os
import re
import shutil
import subprocess
import sys
import zipfile
from email.parser import Parser
from pathlib import Path

import pytest
import xfgcu
import yaml

from generator.__main__ import load_revisions
from generator.cache import is_cache
from tests.tools import installed

ROOT = Path(__file__).resolve().parent.parent
GENERATED = ROOT / "generated"
NEWEST = load_revisions()[-1]
SPDX = "MIT OR Apache-2.0"
SEMVER = re.compile(r"(0|[1-9]\d*)\.(0|[1-9]\d*)\.(0|[1-9]\d*)")
# Files the generator writes without its banner: licence texts, an empty marker, and the lock
# file whose format Cargo owns.
NO_BANNER = {"LICENSE-MIT", "LICENSE-APACHE", "py.typed", "Cargo.lock"}


def language(name: str) -> dict[str, object]:
    data: dict[str, object] = yaml.safe_load((ROOT / "templates" / name / "language.yaml").read_text(encoding="utf-8"))
    return data


def test_licence_texts_at_the_root() -> None:
    mit = (ROOT / "LICENSE-MIT").read_text(encoding="utf-8")
    assert mit.startswith("MIT License\n\nCopyright (c) 2026 the xfgcu authors\n")
    assert "Permission is hereby granted, free of charge" in mit and 'THE SOFTWARE IS PROVIDED "AS IS"' in mit
    apache = (ROOT / "LICENSE-APACHE").read_text(encoding="utf-8")
    assert apache.split()[:5] == ["Apache", "License", "Version", "2.0,", "January"]
    assert "END OF TERMS AND CONDITIONS" in apache and len(apache.splitlines()) == 202
    for package in ("python", "rust", "c"):
        for name in ("LICENSE-MIT", "LICENSE-APACHE"):
            assert (GENERATED / package / name).read_bytes() == (ROOT / name).read_bytes(), f"{package}/{name}"


def copied(path: Path) -> bool:
    """A file copied from runtime/ (hand-written code, not rendered from a .j2 template)."""
    lang, *rest = path.relative_to(GENERATED).parts
    return (ROOT / "runtime" / lang / Path(*rest)).exists()


def test_every_generated_file_carries_the_spdx_identifier() -> None:
    """Every file rendered from a template, and every hand-written source file copied into a package."""
    files = [p for p in GENERATED.rglob("*") if p.is_file() and not is_cache(p) and (not copied(p) or p.suffix == ".py")]
    assert len(files) > 50
    missing = [
        str(p.relative_to(ROOT))
        for p in files
        if p.name not in NO_BANNER and f"SPDX-License-Identifier: {SPDX}" not in p.read_text(encoding="utf-8")
    ]
    assert not missing, missing
    for name in ("python", "rust", "c", "docs", "schema", "sigrok", "wireshark", "typescript", "web"):
        assert f"SPDX-License-Identifier: {SPDX}" in str(language(name)["banner"]), name


def test_versions_have_one_source_each() -> None:
    python, rust, c = (str(language(n)["version"]) for n in ("python", "rust", "c"))
    for version in (python, rust, c):
        assert SEMVER.fullmatch(version), version
        assert version != NEWEST.meta.document_version, "the package version is not the document revision"
    assert xfgcu.__version__ == python
    assert xfgcu.DOCUMENT_REVISION == NEWEST.meta.document_version == "2.0.6"
    assert xfgcu.PROTOCOL_VERSION == "0.2" and NEWEST.meta.protocol_version_name == "V0.2"
    assert {"DOCUMENT_REVISION", "PROTOCOL_VERSION"} <= set(xfgcu.__all__)
    lib = (GENERATED / "rust" / "src" / "lib.rs").read_text(encoding="utf-8")
    assert 'pub const DOCUMENT_REVISION: &str = "2.0.6";' in lib and 'pub const PROTOCOL_VERSION: &str = "0.2";' in lib
    cmake = (GENERATED / "c" / "CMakeLists.txt").read_text(encoding="utf-8")
    assert f"project(gcu VERSION {c} " in cmake and f"SPDX-License-Identifier: {SPDX}" in cmake
    # every Cargo.lock that records the crate records its version (else every build rewrites it)
    for lock in [*ROOT.glob("*/rust/Cargo.lock"), *ROOT.glob("*/*/rust/Cargo.lock"), *ROOT.glob("bench/rust-size/Cargo.lock")]:
        text = lock.read_text(encoding="utf-8")
        if 'name = "xfgcu"' in text:
            assert f'name = "xfgcu"\nversion = "{rust}"' in text, lock


def test_gcu_mk_defines_no_macro_of_gcu_h() -> None:
    """A make variable named like a C macro is one `-D$(NAME)` or exported variable away from a clash."""
    mk = (GENERATED / "c" / "gcu.mk").read_text(encoding="utf-8")
    header = (GENERATED / "c" / "gcu.h").read_text(encoding="utf-8")
    variables = set(re.findall(r"^(\w+)\s*:?=", mk, re.MULTILINE))
    macros = set(re.findall(r"^#\s*define\s+(\w+)", header, re.MULTILINE))
    assert {"GCU_SRCS", "GCU_CFLAGS", "GCU_CODEC_VERSION", "GCU_DOCUMENT_REVISION"} <= variables
    assert "GCU_VERSION" in macros
    assert not variables & macros, variables & macros


def build_wheel(work: Path, env: dict[str, str] | None = None) -> Path:
    """The wheel pip builds from generated/python (a copy: the build leaves files behind; not the C decoder make built in place)."""
    ignore = shutil.ignore_patterns("__pycache__", ".ruff_cache", "*.so")
    shutil.copytree(GENERATED / "python", work / "src", ignore=ignore)
    done = subprocess.run(
        [
            sys.executable,
            "-m",
            "pip",
            "wheel",
            "--quiet",
            "--no-deps",
            "--no-build-isolation",
            "--wheel-dir",
            str(work / "dist"),
            str(work / "src"),
        ],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
        env=env,
    )
    assert done.returncode == 0, done.stderr
    (path,) = (work / "dist").glob("*.whl")
    return path


@pytest.fixture(scope="module")
def wheel(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return build_wheel(tmp_path_factory.mktemp("wheel"))


def test_python_metadata(wheel: Path) -> None:
    with zipfile.ZipFile(wheel) as whl:
        names = whl.namelist()
        dist_info = next(n.split("/")[0] for n in names if n.endswith(".dist-info/METADATA"))
        meta = Parser().parsestr(whl.read(f"{dist_info}/METADATA").decode())
        entry_points = whl.read(f"{dist_info}/entry_points.txt").decode()
    assert meta["Name"] == "xfgcu" and meta["Version"] == xfgcu.__version__
    assert meta["License-Expression"] == SPDX
    assert sorted(meta.get_all("License-File") or []) == ["LICENSE-APACHE", "LICENSE-MIT"]
    assert {f"{dist_info}/licenses/LICENSE-MIT", f"{dist_info}/licenses/LICENSE-APACHE"} <= set(names)
    assert meta["Description-Content-Type"] == "text/markdown"
    assert meta.get_payload() == (GENERATED / "python" / "README.md").read_text(encoding="utf-8")
    classifiers = meta.get_all("Classifier") or []
    assert "Typing :: Typed" in classifiers and "Programming Language :: Python :: 3.10" in classifiers
    assert not [c for c in classifiers if c.startswith("License ::")], "the licence expression replaces licence classifiers"
    assert meta.get_all("Project-URL") is None and meta["Home-page"] is None, "no URL is known: none is invented"
    assert meta["Provides-Extra"] == "serial"
    (serial,) = meta.get_all("Requires-Dist") or []
    assert re.fullmatch(r'pyserial<4,>=3\.4; extra == "serial"', serial), serial
    assert "[console_scripts]\nxfgcu = xfgcu.__main__:run" in entry_points
    assert "xfgcu/py.typed" in names
    assert "xfgcu/_accel.pyi" in names
    # the C decoder, built where a compiler is (here), for this interpreter
    assert [n for n in names if n.startswith("xfgcu/_accel") and n.endswith(".so")], names


def install(wheel: Path, target: Path) -> None:
    """pip install `wheel` into the directory `target`, as a user's site-packages."""
    done = subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target), str(wheel)],
        capture_output=True,
        text=True,
        timeout=300,
        check=False,
    )
    assert done.returncode == 0, done.stderr


def test_without_a_compiler_the_package_installs_and_decodes_in_python(tmp_path: Path) -> None:
    """The C decoder is optional: a failing compiler leaves it out of the wheel, and decode runs in Python."""
    env = {**os.environ, "CC": "false", "LDSHARED": "false"}
    plain = build_wheel(tmp_path / "build", env)
    with zipfile.ZipFile(plain) as whl:
        assert not [n for n in whl.namelist() if n.endswith(".so")]
    target = tmp_path / "site"
    install(plain, target)
    check = f"import xfgcu; assert not xfgcu.codec.ACCELERATED; print(xfgcu.decode(bytes.fromhex('{encode_zoom().hex()}')).command)"
    run = subprocess.run(
        [sys.executable, "-c", check], capture_output=True, text=True, timeout=60, env={"PYTHONPATH": str(target)}, check=False
    )
    assert run.returncode == 0, run.stderr
    assert "ZoomTo(cameras=" in run.stdout


def test_console_script_runs(tmp_path: Path, wheel: Path) -> None:
    """The wheel installed into a directory of its own: the `xfgcu` script decodes a packet."""
    target = tmp_path / "site"
    install(wheel, target)
    script = target / "bin" / "xfgcu"
    packet = "0x" + encode_zoom().hex()
    run = subprocess.run(
        [str(script), "decode", packet], capture_output=True, text=True, timeout=60, env={"PYTHONPATH": str(target)}, check=False
    )
    assert run.returncode == 0, run.stderr
    assert "order 0x25 zoom_to(cameras=1, zoom=5000)" in run.stdout


def encode_zoom() -> bytes:
    return xfgcu.encode(xfgcu.HostPacket(xfgcu.HostMain(sub_request=1), command=xfgcu.ZoomTo(cameras=0x01, zoom=5000)))


def test_python_readme_example_runs() -> None:
    readme = (GENERATED / "python" / "README.md").read_text(encoding="utf-8")
    (code,) = re.findall(r"```python\n(.*?)```", readme, re.DOTALL)
    done = subprocess.run(
        [sys.executable, "-c", code], capture_output=True, text=True, timeout=60, env={"PYTHONPATH": str(GENERATED / "python")}, check=False
    )
    assert done.returncode == 0, done.stderr
    assert done.stdout == "ZoomTo(cameras=1, zoom=5000)\n"


def test_crate_metadata() -> None:
    cargo = installed("cargo", "rustup; .ci/setup.d/rust.sh installs it")
    done = subprocess.run(
        [cargo, "metadata", "--no-deps", "--offline", "--format-version", "1", "--manifest-path", str(GENERATED / "rust" / "Cargo.toml")],
        capture_output=True,
        text=True,
        timeout=120,
        check=False,
    )
    assert done.returncode == 0, done.stderr
    (crate,) = json.loads(done.stdout)["packages"]
    assert crate["version"] == language("rust")["version"]
    assert crate["license"] == SPDX
    assert crate["description"] and "no_std" in crate["description"]
    assert crate["readme"] == "README.md" and (GENERATED / "rust" / "README.md").exists()
    assert 1 <= len(crate["keywords"]) <= 5 and all(re.fullmatch(r"[a-z][a-z0-9_-]{0,19}", k) for k in crate["keywords"])
    assert {"embedded", "no-std"} <= set(crate["categories"])
    assert crate["rust_version"] == "1.85"
    assert crate["repository"] is None and crate["homepage"] is None, "no URL is known: none is invented"
    assert [t["name"] for t in crate["targets"] if t["kind"] == ["example"]] == ["readme"]


def test_readme_rust_example_is_the_crate_example() -> None:
    """The README's Rust block is examples/readme.rs as generated (make test runs it without features)."""
    readme = (ROOT / "README.md").read_text(encoding="utf-8")
    section = readme[readme.index("\n## Rust\n") : readme.index("\n## ", readme.index("\n## Rust\n") + 1)]
    (block,) = re.findall(r"```rust\n(.*?)```", section, re.DOTALL)
    example = (GENERATED / "rust" / "examples" / "readme.rs").read_text(encoding="utf-8")
    assert block == example[example.index("use xfgcu::") :]
    assert "fn main() -> Result<(), Box<dyn std::error::Error>>" in block
    rust_mk = (ROOT / "mk" / "rust.mk").read_text(encoding="utf-8")
    run = re.findall(r"^\t\$\(RUST_CARGO\) run --locked (.*--example readme.*)$", rust_mk, re.MULTILINE)
    assert len(run) == 1 and "feature" not in run[0].split("#")[0], run


def test_sigrok_decoder_licence() -> None:
    pd = (GENERATED / "sigrok" / "xfgcu" / "pd.py").read_text(encoding="utf-8")
    assert re.search(rf'^    license = "{SPDX}"', pd, re.MULTILINE)
