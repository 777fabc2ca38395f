"""The generated JSON Schemas of the PACKET dictionary (generated/schema/packet-<version>.schema.json).

Every packet the codec decodes, golden or a CRC-valid mutant of one, must give a
dictionary the schema of its version accepts; dictionaries that from_dict refuses
for their shape (a missing or unknown key, a value outside its type or its
documented range, a command name that does not match the order, raw bytes where
none belong) must be refused by the schema too.
"""

from __future__ import annotations

import copy
import json
from typing import Any

import jsonschema
import pytest
import xfgcu
from hypothesis import given
from hypothesis import strategies as st

from conformance.harness import as_version, packets, seal
from generator.render import ROOT

VECTORS = [bytes.fromhex(v["hex"]) for v in packets()]
SCHEMAS = {
    version: jsonschema.Draft202012Validator(json.loads((ROOT / "generated" / "schema" / f"packet-v0_{version}.schema.json").read_text()))
    for version in (1, 2)
}


def test_the_schemas_are_valid_json_schemas() -> None:
    for validator in SCHEMAS.values():
        jsonschema.Draft202012Validator.check_schema(validator.schema)


def test_every_golden_packet_fits_the_schema_of_its_version() -> None:
    checked = 0
    for data in VECTORS:
        for version in (2, 1):
            try:
                packet = xfgcu.to_dict(xfgcu.decode(as_version(data, version)))
            except xfgcu.DecodeError:
                assert version == 1  # a V0.2 command that V0.1 does not have
                continue
            errors = [e.message for e in SCHEMAS[version].iter_errors(packet)]
            assert not errors, (data.hex(), errors)
            checked += 1
    assert checked > len(VECTORS)


@given(st.integers(0, len(VECTORS) - 1), st.lists(st.tuples(st.integers(5, 300), st.integers(0, 255)), max_size=4))
def test_whatever_decodes_fits_the_schema(index: int, changes: list[tuple[int, int]]) -> None:
    body = bytearray(VECTORS[index][:-2])
    for offset, value in changes:
        body[offset % len(body)] = value
    body[0:4] = VECTORS[index][0:4]  # keep the header and the length
    data = seal(body)
    try:
        packet = xfgcu.to_dict(xfgcu.decode(data))
    except xfgcu.DecodeError:
        return
    errors = [e.message for e in SCHEMAS[data[4]].iter_errors(packet)]
    assert not errors, (data.hex(), errors)


def _golden(command: str) -> dict[str, Any]:
    for data in VECTORS:
        packet = xfgcu.to_dict(xfgcu.decode(data))
        if packet["command"] == command:
            return packet
    raise AssertionError(command)


def _edits() -> list[tuple[str, str, Any]]:
    """(what, command of the golden packet to start from, edit) for dictionaries the schema must refuse."""

    def set_(path: tuple[Any, ...], value: Any) -> Any:
        def edit(p: dict[str, Any]) -> None:
            node = p
            for key in path[:-1]:
                node = node[key]
            node[path[-1]] = value

        return edit

    def drop(key: str) -> Any:
        return lambda p: p.pop(key)

    return [
        ("an unknown key", "null", set_(("colour",), 1)),
        ("a missing frame field", "null", lambda p: p["main"].pop("pitch_control")),
        ("an s16 out of range", "null", set_(("main", "pitch_control"), 40000)),
        ("a fraction for an int", "null", set_(("main", "pitch_control"), 1.5)),
        ("a bool for an int", "null", set_(("main", "pitch_control"), True)),
        ("a bit out of range", "null", set_(("main", "status", "ins_valid"), 2)),
        ("a missing bit", "null", lambda p: p["main"]["status"].pop("reserved_b1")),
        ("reserved bytes of the wrong length", "null", set_(("main", "reserved_31_36"), "00")),
        ("reserved bytes in upper case", "null", set_(("main", "reserved_31_36"), "AAAAAAAAAAAA")),
        ("a command that does not match the order", "zoom_to", set_(("command",), "track")),
        ("a parameter outside its documented range", "zoom_to", set_(("params", "zoom"), 0)),
        ("an enum parameter with an undocumented value", "track", set_(("params", "action"), 9)),
        ("an unknown parameter", "zoom_to", set_(("params", "speed"), 1)),
        ("raw bytes for a defined order", "zoom_to", set_(("raw",), "00")),
        ("no params", "zoom_to", drop("params")),
        ("a state on a host packet", "zoom_to", set_(("state",), 0)),
        ("another version", "zoom_to", set_(("version",), 3)),
        ("an undefined order without raw", "zoom_to", lambda p: p.update(order=0x77, command=None, params=None)),
        ("an execution state out of range", "shutter", set_(("state",), 256)),
    ]


@pytest.mark.parametrize(("what", "start", "edit"), _edits(), ids=[e[0] for e in _edits()])
def test_the_schema_refuses_what_is_not_a_packet(what: str, start: str, edit: Any) -> None:
    packet = copy.deepcopy(_golden(start))
    assert SCHEMAS[2].is_valid(packet), what
    edit(packet)
    assert not SCHEMAS[2].is_valid(packet), what


def test_an_undefined_order_with_its_raw_bytes_fits() -> None:
    packet = copy.deepcopy(_golden("zoom_to"))
    packet.update(order=0x77, command=None, params=None, raw="0102")
    assert SCHEMAS[2].is_valid(packet)
    assert xfgcu.to_dict(xfgcu.from_dict(packet)) == packet  # and the codec takes it back
