"""templates/schema/filters.py: the PACKET JSON Schema of a fixture spec, checked with jsonschema."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import jsonschema

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("schema"), None).filters
SPEC = load_or_exit(ROOT / "tests" / "fixtures" / "specs" / "minimal.yaml")


def host_zoom(**params: Any) -> dict[str, Any]:
    """A PACKET dictionary of the minimal fixture's zoom_to (conformance/README.md)."""
    return {
        "direction": "host",
        "version": 2,
        "main": {"roll_control": -1, "sub_request": 1, "reserved_8_36": "00" * 29},
        "sub": None,
        "order": 0x25,
        "command": "zoom_to",
        "params": {"cameras": 1, "step": 2, "zoom": 5000, **params},
    }


def test_the_schema_accepts_a_packet_and_rejects_what_decode_rejects() -> None:
    schema = json.loads(F["pretty"](F["packet_schema"](SPEC, "banner")))
    jsonschema.Draft202012Validator.check_schema(schema)
    v = jsonschema.Draft202012Validator(schema)
    assert v.is_valid(host_zoom())
    assert v.is_valid(host_zoom(zoom=-10)) and v.is_valid(host_zoom(zoom=-32768))
    assert not v.is_valid(host_zoom(zoom=0))  # between the two intervals of ZZ
    assert not v.is_valid(host_zoom(step=1))  # not a value of the zoom_step enum
    bad = host_zoom()
    bad["main"]["reserved_8_36"] = "00" * 28  # one byte short
    assert not v.is_valid(bad)
    assert schema["$comment"] == "banner"


def test_pretty_is_deterministic_json() -> None:
    assert F["pretty"]({"b": 1, "a": "°"}) == '{\n  "b": 1,\n  "a": "°"\n}'
