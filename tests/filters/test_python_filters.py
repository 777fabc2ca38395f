"""templates/python/filters.py: the Python names the templates print (bitfield classes and tables, field kinds and hints)."""

from __future__ import annotations

from pathlib import Path

from generator.__main__ import load_or_exit
from generator.render import Language, environment

ROOT = Path(__file__).resolve().parent.parent.parent
F = environment(Language("python"), None).filters


def _fields(frame_name: str) -> dict[str, object]:
    spec = load_or_exit(ROOT / "spec" / "gcu-v2.0.6.yaml")
    for d in (spec.direction("host"), spec.direction("gcu")):
        for fr in (d.main, d.sub):
            if fr.name == frame_name:
                return {"frame": fr, **{f.name: f for f in fr.fields}}
    raise KeyError(frame_name)


def test_a_bitfield_is_named_after_its_frame_and_field() -> None:
    host_main = _fields("host_main")
    fr, status = host_main["frame"], host_main["status"]
    assert F["bits_class"](status, fr) == "HostMainStatus"
    assert F["bits_table"](status, fr) == "_HOST_MAIN_STATUS_VALUES"
    assert F["field_hint"](status, fr) == "HostMainStatus"


def test_each_field_has_the_kind_and_hint_of_what_it_holds() -> None:
    host_main = _fields("host_main")
    fr = host_main["frame"]
    kinds = {name: F["field_kind"](host_main[name]) for name in ("status", "sub_request", "carrier_roll", "reserved_31_36")}
    assert kinds == {"status": "bits", "sub_request": "enum", "carrier_roll": "int", "reserved_31_36": "bytes"}
    hints = {name: F["field_hint"](host_main[name], fr) for name in ("sub_request", "carrier_roll", "reserved_31_36")}
    assert hints == {"sub_request": "SubRequest", "carrier_roll": "int", "reserved_31_36": "bytes"}
