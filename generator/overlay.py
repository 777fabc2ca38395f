"""Revision overlays: a spec file that says what changes from another.

    extends: gcu-v2.0.6.yaml          # the base, relative to this file
    meta: {...}                        # any top-level key given here replaces the base's
    patch:                             # then these edits, in order
      - {op: set, at: enums/pod_mode/values/angle_control/name, value: angle_control_1}
      - {op: add, at: frames/gcu_sub/fields, after: zoom_cam2, value: {...}}
      - {op: remove, at: commands/osd_coordinate}

`at` is a path of mapping keys and list items; a list item is named by its
`name` (or `id`) or by its index. `set` replaces a value or adds a mapping
key; `add` inserts into a list (after the named item, or at the end);
`remove` deletes a key or an item. A fix to a shared field is made once, in
the base. The merged document is then checked like any spec, and its errors
point into whichever file each part came from.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from .yamlsrc import Located, Path_, SpecError, load

OPS = ("set", "add", "remove")


def load_merged(path: Path, display_name: str | None = None, _seen: tuple[Path, ...] = ()) -> Located:
    src = load(path, display_name)
    if not isinstance(src.data, dict) or "extends" not in src.data:
        return src
    base_name = src.data["extends"]
    if not isinstance(base_name, str):
        raise src.error(("extends",), "extends: expected a spec file name")
    base_path = (path.parent / base_name).resolve()
    if base_path in _seen or base_path == path.resolve():
        raise src.error(("extends",), f"extends: {base_name} extends itself")
    shown = None if display_name is None else str(Path(display_name).parent / base_name)
    base = load_merged(base_path, shown, (*_seen, path.resolve()))
    merged = base.data
    if not isinstance(merged, dict):
        raise src.error(("extends",), f"extends: {base_name} is not a spec")
    base.adopt(src)
    base.file = src.file
    top = base.origins.setdefault(id(merged), {})
    for key, value in src.data.items():
        if key in ("extends", "patch"):
            continue
        merged[key] = value
        top[key] = src.origin((key,))
    patch = src.data.get("patch", [])
    if not isinstance(patch, list):
        raise src.error(("patch",), "patch: expected a list of edits")
    for i, op in enumerate(patch):
        _apply(base, src, (i,), op)
    return base


def _apply(doc: Located, src: Located, where: Path_, op: Any) -> None:
    here = ("patch", *where)
    if not isinstance(op, dict) or op.get("op") not in OPS or not isinstance(op.get("at"), str):
        raise src.error(here, f"patch: an edit is {{op: {'|'.join(OPS)}, at: PATH, ...}}")
    unknown = set(op) - {"op", "at", "value", "after"}
    if unknown:
        raise src.error(here, f"patch: unknown key {sorted(unknown)[0]!r}")
    segments = op["at"].split("/")
    parent = doc.data
    for seg in segments[:-1]:
        parent = _step(parent, seg, src, here, op["at"])
    last = segments[-1]
    origin = src.origin(here)
    if op["op"] == "remove":
        if isinstance(parent, dict) and last in parent:
            del parent[last]
            return
        if isinstance(parent, list):
            index = _index(parent, last, src, here, op["at"])
            del parent[index]
            doc.origins[id(parent)] = _shift(doc.origins.get(id(parent), {}), index, -1)
            return
        raise src.error(here, f"patch: {op['at']}: nothing to remove")
    if "value" not in op:
        raise src.error(here, f"patch: {op['op']} needs a value")
    value = op["value"]
    if op["op"] == "set":
        if isinstance(parent, dict):
            parent[last] = value
            doc.origins.setdefault(id(parent), {})[last] = origin
            return
        if isinstance(parent, list):
            index = _index(parent, last, src, here, op["at"])
            parent[index] = value
            doc.origins.setdefault(id(parent), {})[index] = origin
            return
        raise src.error(here, f"patch: {op['at']}: cannot set inside a {type(parent).__name__}")
    target = _step(parent, last, src, here, op["at"])  # add: `at` names the list
    if not isinstance(target, list):
        raise src.error(here, f"patch: {op['at']} is not a list")
    index = len(target) if "after" not in op else _index(target, str(op["after"]), src, here, op["at"]) + 1
    target.insert(index, value)
    doc.origins[id(target)] = _shift(doc.origins.get(id(target), {}), index, +1)
    doc.origins[id(target)][index] = origin


def _step(node: Any, seg: str, src: Located, here: Path_, at: str) -> Any:
    if isinstance(node, dict):
        if seg not in node:
            raise src.error(here, f"patch: {at}: no key {seg!r}")
        return node[seg]
    if isinstance(node, list):
        return node[_index(node, seg, src, here, at)]
    raise src.error(here, f"patch: {at}: {seg!r} is inside a {type(node).__name__}")


def _index(items: list[Any], seg: str, src: Located, here: Path_, at: str) -> int:
    for i, item in enumerate(items):
        if isinstance(item, dict) and seg in (item.get("name"), item.get("id")):
            return i
    if seg.isdigit() and int(seg) < len(items):
        return int(seg)
    raise src.error(here, f"patch: {at}: no item named {seg!r}")


def _shift(origins: dict[Any, Any], index: int, by: int) -> dict[Any, Any]:
    out = {}
    for k, v in origins.items():
        if isinstance(k, int) and k >= index:
            if by < 0 and k == index:
                continue
            out[k + by] = v
        else:
            out[k] = v
    return out


__all__ = ["SpecError", "load_merged"]
