"""Every driver's PACKET fits the generated JSON Schema of its protocol version (generated/schema/)."""

from __future__ import annotations

import json

import jsonschema

from conformance.harness import ROOT, Driver, as_version, packets

SCHEMAS = {
    version: jsonschema.Draft202012Validator(json.loads((ROOT / "generated" / "schema" / f"packet-v0_{version}.schema.json").read_text()))
    for version in (1, 2)
}


def test_every_decoded_golden_packet_fits_the_schema(driver: Driver) -> None:
    requests = []
    for v in packets():
        data = bytes.fromhex(v["hex"])
        twin = as_version(data, 1)
        requests += [{"op": "decode", "data": data.hex()}, {"op": "decode", "data": twin.hex()}]
    answers = driver.ask(requests)
    fitted = 0
    for request, answer in zip(requests, answers, strict=True):
        if not answer["ok"]:
            assert request["data"][8:10] == "01", answer  # a V0.2 command V0.1 does not have
            continue
        packet = answer["packet"]
        errors = [e.message for e in SCHEMAS[packet["version"]].iter_errors(packet)]
        assert not errors, (driver.lang, request["data"], errors)
        fitted += 1
    assert fitted > len(requests) // 2
