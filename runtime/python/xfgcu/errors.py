# SPDX-License-Identifier: MIT OR Apache-2.0
"""Typed errors of the xfgcu codec.

Every error has a `kind`, the same word the conformance driver reports in every
language: decoding raises a DecodeError, encoding an EncodeError.
"""

from __future__ import annotations


class GcuError(Exception):
    """Base class of every error this package raises."""

    kind = "error"


class DecodeError(GcuError, ValueError):
    """The bytes are not a packet this codec accepts."""

    kind = "decode_error"


class Truncated(DecodeError):
    """Fewer bytes than the packet needs (its length field, or the fixed header)."""

    kind = "truncated"


class BadHeader(DecodeError):
    """The first two bytes are neither the host nor the GCU header."""

    kind = "bad_header"


class BadLength(DecodeError):
    """The length field is impossible, or disagrees with the number of bytes given."""

    kind = "bad_length"


class BadCrc(DecodeError):
    """The CRC does not match the packet."""

    kind = "bad_crc"


class UnsupportedVersion(DecodeError):
    """The protocol version byte is not one this codec implements."""

    kind = "unsupported_version"


class BadParams(DecodeError):
    """The parameters or execution state do not fit the order's layout or ranges."""

    kind = "bad_params"


class EncodeError(GcuError, ValueError):
    """A value cannot be encoded."""

    kind = "encode_error"


class InvalidValue(EncodeError):
    """A value is of the wrong type or outside its field's range."""

    kind = "invalid_value"


class UnknownField(EncodeError):
    """A dictionary names a field the spec does not have."""

    kind = "unknown_field"


class MissingField(EncodeError):
    """A dictionary lacks a field the packet needs."""

    kind = "missing_field"
