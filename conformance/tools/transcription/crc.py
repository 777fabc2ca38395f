"""CRC-16/XMODEM: poly 0x1021, init 0, no reflection, no xorout."""

import binascii


def crc16_xmodem(data: bytes) -> int:
    """Plain bitwise implementation (independent of binascii)."""
    crc = 0
    for byte in data:
        crc ^= byte << 8
        for _ in range(8):
            crc = ((crc << 1) ^ 0x1021) if crc & 0x8000 else (crc << 1)
            crc &= 0xFFFF
    return crc


def crc16(data: bytes) -> int:
    """Bitwise CRC, cross-checked against binascii.crc_hqx on every call."""
    value = crc16_xmodem(data)
    assert value == binascii.crc_hqx(bytes(data), 0)
    return value


def crc_ok(packet: bytes) -> bool:
    return crc16(packet[:-2]) == (packet[-2] << 8 | packet[-1])
