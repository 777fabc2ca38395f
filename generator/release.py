"""spec/released.yaml: the revisions whose wire format is frozen, with the release digest of each.

The gate (`python -m generator gate`) fails when a listed revision's digest
(compat.release_digest: everything but its documentation) no longer matches,
however many commits ago the edit was made. `python -m generator release FILE`
records a revision: the explicit, reviewable act of releasing it, or of
re-recording it after a deliberate correction.
"""

from __future__ import annotations

import re
from pathlib import Path

import yaml

from .yamlsrc import SpecError

HEADER = """\
# The released spec revisions and their release digests (generator/compat.py release_digest:
# everything but documentation). `make gate` fails when a listed revision no longer has its
# digest: add a new spec/gcu-v<doc>.yaml instead. Written by `python -m generator release FILE`;
# re-record a revision only to correct a transcription error, and say why in the commit.
"""
_FILE = re.compile(r"gcu-v\d+(\.\d+)*\.yaml")
_DIGEST = re.compile(r"0x[0-9a-f]{8}")


def read(path: Path, display: str | None = None) -> dict[str, int]:
    """File name -> digest; {} when the lock does not exist. Raises SpecError with file:line."""
    if not path.exists():
        return {}
    text = path.read_text(encoding="utf-8")
    node = yaml.compose(text)
    if node is None:
        return {}
    shown = str(display or path)
    if not isinstance(node, yaml.MappingNode):
        raise SpecError(shown, node.start_mark.line + 1, "expected a mapping of spec file names to digests")
    out: dict[str, int] = {}
    for key, value in node.value:
        line = key.start_mark.line + 1
        if not isinstance(key, yaml.ScalarNode) or not _FILE.fullmatch(key.value):
            raise SpecError(shown, line, f"{key.value!r} is not a spec file name (gcu-v<doc>.yaml)")
        if not isinstance(value, yaml.ScalarNode) or not _DIGEST.fullmatch(value.value):
            raise SpecError(shown, line, f"the digest of {key.value} must be 0x and 8 lowercase hex digits")
        if key.value in out:
            raise SpecError(shown, line, f"{key.value} is listed twice")
        out[key.value] = int(value.value, 16)
    return out


def write(path: Path, digests: dict[str, int]) -> None:
    def version(name: str) -> list[int]:
        return [int(x) for x in name[len("gcu-v") : -len(".yaml")].split(".")]

    lines = [f'"{name}": "0x{digests[name]:08x}"' for name in sorted(digests, key=version)]
    path.write_text(HEADER + "\n".join(lines) + "\n", encoding="utf-8")
