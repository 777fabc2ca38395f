"""The check: re-verify the committed vector files without the seed.

Every packet of packets.yaml is loaded and checked for its header, length field,
version, CRC, parameter length and `expect`; every crc.yaml and gps_time.yaml value
is recomputed. Needs PyYAML, not the seed and not any codec.
"""

import binascii
import os

from .crc import crc16_xmodem
from .gps_time import ref_epoch2time, ref_gpst2time, ref_time2gps
from .layout import COMMAND_BY_ORDER, decode, structural_problems
from .packets import compare_expect


def check(vectors_dir: str) -> int:
    """Check packets.yaml, crc.yaml and gps_time.yaml in `vectors_dir`; 1 on any failure, else 0."""
    import yaml

    errors = 0
    with open(os.path.join(vectors_dir, "packets.yaml"), encoding="utf-8") as f:
        packets = yaml.safe_load(f)
    ids: set[str] = set()
    verified = 0
    for v in packets["vectors"]:
        assert v["id"] not in ids, v["id"]
        ids.add(v["id"])
        if v.get("hex") is None:
            print("UNVERIFIED", v["id"])
            continue
        pkt = bytes.fromhex(v["hex"])
        problems = structural_problems(pkt)
        exp = v["expect"]
        if pkt[69] != exp["order"] or COMMAND_BY_ORDER.get(pkt[69]) != exp["command"]:
            problems.append("order/command mismatch")
        problems += compare_expect(exp, decode(pkt))
        if problems:
            errors += 1
            print("FAIL", v["id"], problems)
        else:
            verified += 1
    print(f"packets.yaml: {len(packets['vectors'])} vectors, {verified} verified")
    with open(os.path.join(vectors_dir, "crc.yaml"), encoding="utf-8") as f:
        crc = yaml.safe_load(f)
    for v in crc["vectors"]:
        data = bytes.fromhex(v["data"])
        if crc16_xmodem(data) != v["crc"] or binascii.crc_hqx(data, 0) != v["crc"]:
            errors += 1
            print("FAIL crc", v["name"])
    print(f"crc.yaml: {len(crc['vectors'])} vectors")
    with open(os.path.join(vectors_dir, "gps_time.yaml"), encoding="utf-8") as f:
        gps = yaml.safe_load(f)
    for v in gps["epoch2time"]:
        if ref_epoch2time(v["ep"]) != v.get("time"):
            errors += 1
            print("FAIL epoch2time", v["name"])
    for v in gps["gpst2time"]:
        if ref_gpst2time(v["week"], v["sec"]) != v.get("time"):
            errors += 1
            print("FAIL gpst2time", v["name"])
    for v in gps["time2gps"]:
        want = (v["week"], v["msec"]) if "week" in v else None
        if ref_time2gps(v["time"]) != want:
            errors += 1
            print("FAIL time2gps", v["name"])
    print(f"gps_time.yaml: {sum(len(x) for x in gps.values())} vectors")
    return 1 if errors else 0
