"""templates/web/filters.py: the spec tables of the inspector page."""

from __future__ import annotations

import json
from pathlib import Path

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("web"), None).filters
FIXTURES = ROOT / "tests" / "fixtures" / "specs"


def test_the_model_is_json_that_cannot_close_a_script_tag() -> None:
    spec = load_or_exit(FIXTURES / "minimal.yaml")
    text = F["inspector_model"]((spec,), spec)
    assert "</" not in text
    model = json.loads(text)
    assert model["crc"]["poly"] == 0x1021 and model["packet"]["order_offset"] == 69
    (proto,) = model["protocols"]
    zoom = next(c for c in proto["commands"] if c["name"] == "zoom_to")
    assert [p["name"] for p in zoom["params"]] == ["cameras", "step", "zoom"]
    assert zoom["params"][2]["ranges"] == [[-32768, -10], [1, 10000]]


def test_the_model_carries_everything_the_crc_needs() -> None:
    spec = load_or_exit(FIXTURES / "crc-profibus.yaml")
    crc = json.loads(F["inspector_model"]((spec,), spec))["crc"]
    assert (crc["poly"], crc["init"], crc.get("xor_out", crc.get("xorOut"))) == (0x1DCF, 0xFFFF, 0xFFFF)
