"""
XF GCU Private Protocol (V0.2, document V2.0.6): the packets with which a
flight controller or ground station drives an XF camera gimbal pod, and the pod's
replies, over a UART.

Stack it on the UART decoder (8N1, the baud rate of the link), with RX and/or TX
on the lines to watch. Each packet shows on the Packets row; its header, length,
version, every frame field (raw value, then units, enum name or bits), the order
with its parameters or execution state, and the CRC on the Fields row; bytes
outside any packet, bad CRCs and bad parameters on the Errors row.

Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
"""

from .pd import Decoder

__all__ = ["Decoder"]
