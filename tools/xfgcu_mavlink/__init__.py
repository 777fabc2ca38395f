# SPDX-License-Identifier: MIT OR Apache-2.0
"""An XF pod as a MAVLink gimbal (Gimbal Protocol v2) and camera: `python -m xfgcu_mavlink`.

A tool beside the codec, not part of it: the `xfgcu` package depends on nothing outside
the standard library and installs on its own (`pip install ./generated/python`); this
package needs pymavlink (requirements-mavlink.txt) and imports it only when a bridge or
a MAVLink link is made, so `xfgcu_mavlink.mapping` and `xfgcu_mavlink.attitude` work
without it. See the README section "PX4 / QGroundControl".
"""
