"""Read YAML while remembering where every value came from.

PyYAML's safe loader throws positions away and silently keeps the last of
two duplicate keys. This module composes the node tree itself, builds plain
Python values, and returns beside them a map from each value's path (a tuple
of keys and indices) to its 1-based line, so that schema and semantic errors
can be reported as `file:line: message`.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

import yaml

Path_ = tuple[str | int, ...]


class SpecError(Exception):
    """A problem in a spec file, with the place it was found."""

    def __init__(self, file: str, line: int, message: str) -> None:
        super().__init__(f"{file}:{line}: {message}")
        self.file = file
        self.line = line
        self.message = message


@dataclass
class Located:
    """A YAML document as plain data plus the line of every path in it."""

    file: str
    data: Any
    lines: dict[Path_, int]

    def line(self, path: Path_) -> int:
        """The line of `path`, or of its nearest ancestor that has one."""
        while path:
            if path in self.lines:
                return self.lines[path]
            path = path[:-1]
        return self.lines.get((), 1)

    def error(self, path: Path_, message: str) -> SpecError:
        return SpecError(self.file, self.line(path), message)


def load(path: str | Path) -> Located:
    file = str(path)
    try:
        text = Path(path).read_text(encoding="utf-8")
    except OSError as exc:
        raise SpecError(file, 1, f"cannot read: {exc.strerror}") from None
    except UnicodeDecodeError as exc:
        raise SpecError(file, 1, f"not UTF-8: {exc.reason}") from None
    try:
        node = yaml.compose(text, Loader=yaml.SafeLoader)
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark is not None else 1
        raise SpecError(file, line, f"YAML syntax: {exc.problem or exc.context}") from None
    if node is None:
        raise SpecError(file, 1, "empty file")
    lines: dict[Path_, int] = {}
    data = _build(file, node, (), lines)
    return Located(file, data, lines)


_scalar_loader = yaml.SafeLoader("")


def _build(file: str, node: yaml.Node, path: Path_, lines: dict[Path_, int]) -> Any:
    lines[path] = node.start_mark.line + 1
    if isinstance(node, yaml.MappingNode):
        out: dict[Any, Any] = {}
        for key_node, value_node in node.value:
            key = _build(file, key_node, path + ("<key>",), lines)
            if not isinstance(key, (str, int)):
                raise SpecError(file, key_node.start_mark.line + 1, "mapping keys must be strings")
            if key in out:
                raise SpecError(file, key_node.start_mark.line + 1, f"duplicate key {key!r}")
            out[key] = _build(file, value_node, path + (key,), lines)
        lines.pop(path + ("<key>",), None)
        return out
    if isinstance(node, yaml.SequenceNode):
        return [_build(file, item, path + (i,), lines) for i, item in enumerate(node.value)]
    if isinstance(node, yaml.ScalarNode):
        try:
            return _scalar_loader.construct_object(node, deep=True)
        except yaml.constructor.ConstructorError as exc:
            raise SpecError(file, node.start_mark.line + 1, f"YAML value: {exc.problem}") from None
    raise SpecError(file, node.start_mark.line + 1, "unsupported YAML node (aliases are not allowed)")
