"""Read YAML while remembering where every value came from.

PyYAML's safe loader throws positions away and silently keeps the last of
two duplicate keys. This module composes the node tree itself, builds plain
Python values, and remembers for every mapping key and list item the file
and line it came from, so that schema and semantic errors can be reported as
`file:line: message`. Origins follow the containers themselves (not their
paths), so they survive the edits a revision overlay makes (see overlay.py).

The node tree is composed by libyaml (PyYAML's C parser, about 8x faster than
the pure-Python one) when PyYAML was built with it; its nodes carry the same
line marks. The tree of a file is composed once per process (keyed on the
file's text: overlays load their base again) and never modified; every load
builds fresh values from it.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

Path_ = tuple[str | int, ...]
Origin = tuple[str, int]  # (file, 1-based line)


class SpecError(Exception):
    """A problem in a spec file, with the place it was found."""

    def __init__(self, file: str, line: int, message: str) -> None:
        super().__init__(f"{file}:{line}: {message}")
        self.file = file
        self.line = line
        self.message = message


@dataclass
class Located:
    """A YAML document as plain data, with the origin of each key and item."""

    file: str
    data: Any
    root: Origin
    # id(container) -> {key or index: origin}; the containers live in `data`
    origins: dict[int, dict[Any, Origin]] = field(default_factory=dict)

    def origin(self, path: Path_) -> Origin:
        """Where `path` came from, or its nearest ancestor that has an origin."""
        node, best = self.data, self.root
        for seg in path:
            if not _has(node, seg):
                break
            best = self.origins.get(id(node), {}).get(seg, best)
            node = node[seg]
        return best

    def line(self, path: Path_) -> int:
        return self.origin(path)[1]

    def error(self, path: Path_, message: str) -> SpecError:
        file, line = self.origin(path)
        return SpecError(file, line, message)

    def adopt(self, other: Located) -> None:
        """Take over the origins of another document's containers (values moved into this one)."""
        self.origins.update(other.origins)


def _has(node: Any, seg: str | int) -> bool:
    if isinstance(node, dict):
        return seg in node
    return isinstance(node, list) and isinstance(seg, int) and 0 <= seg < len(node)


def load(path: str | Path, display_name: str | None = None) -> Located:
    file = display_name or str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(file, 1, f"cannot read: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise SpecError(file, 1, f"not UTF-8: {exc.reason}") from None
    node = _compose(file, text)
    if node is None:
        raise SpecError(file, 1, "empty file")
    origins: dict[int, dict[Any, Origin]] = {}
    data = _build(file, node, origins)
    return Located(file, data, (file, node.start_mark.line + 1), origins)


_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)
_composed: dict[str, yaml.Node | None] = {}  # text -> node tree (never modified)


def _compose(file: str, text: str) -> yaml.Node | None:
    if text in _composed:
        return _composed[text]
    try:
        node = yaml.compose(text, Loader=_LOADER)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        raise SpecError(file, line, f"YAML syntax: {exc.problem or exc.context}") from None
    if len(_composed) >= 16:
        _composed.clear()  # bounded: a long-lived process (the tests) loads many edited copies
    _composed[text] = node
    return node


_scalar_loader = yaml.SafeLoader("")


def _build(file: str, node: yaml.Node, origins: dict[int, dict[Any, Origin]]) -> Any:
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        where: dict[Any, Origin] = {}
        for key_node, value_node in node.value:
            key = _build(file, key_node, origins)
            if not isinstance(key, (str, int)):
                raise SpecError(file, key_node.start_mark.line + 1, "mapping keys must be strings")
            if key in out:
                raise SpecError(file, key_node.start_mark.line + 1, f"duplicate key {key!r}")
            out[key] = _build(file, value_node, origins)
            where[key] = (file, value_node.start_mark.line + 1)
        origins[id(out)] = where
        return out
    if isinstance(node, yaml.SequenceNode):
        items = [_build(file, item, origins) for item in node.value]
        origins[id(items)] = {i: (file, item.start_mark.line + 1) for i, item in enumerate(node.value)}
        return items
    if isinstance(node, yaml.ScalarNode):
        try:
            return _scalar_loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise SpecError(file, node.start_mark.line + 1, f"YAML value: {exc.problem}") from None
    raise SpecError(file, node.start_mark.line + 1, "unsupported YAML node (aliases are not allowed)")
