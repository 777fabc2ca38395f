// Copied from runtime/typescript/src/errors.ts by generator/ (make generate). Edit that file, not this copy.
// SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * Typed errors of the GCU Private Protocol codec.
 *
 * Every error has a `kind`, the same word the conformance driver reports in every language:
 * decoding throws a {@link DecodeError}, encoding an {@link EncodeError}. Decode errors are
 * checked in this order: bad_header, truncated, bad_length, bad_crc, unsupported_version,
 * bad_params.
 *
 * @module
 */

/** The kinds of decode error, in the order they are checked. */
export type DecodeErrorKind = "bad_header" | "truncated" | "bad_length" | "bad_crc" | "unsupported_version" | "bad_params";
/** The kinds of encode error. */
export type EncodeErrorKind = "invalid_value" | "unknown_field" | "missing_field";
/** Every kind of error. */
export type ErrorKind = DecodeErrorKind | EncodeErrorKind;

/** Base class of every error this package throws. */
export abstract class GcuError extends Error {
  /** The kind of error, as the conformance driver names it. */
  abstract readonly kind: ErrorKind;

  constructor(message: string) {
    super(message);
    this.name = new.target.name;
  }
}

/** The bytes are not a packet this codec accepts. */
export abstract class DecodeError extends GcuError {
  abstract override readonly kind: DecodeErrorKind;
}

/** The first two bytes are neither the host nor the GCU header. */
export class BadHeader extends DecodeError {
  readonly kind = "bad_header";
}

/** Fewer bytes than the packet needs (its length field, or the fixed header). */
export class Truncated extends DecodeError {
  readonly kind = "truncated";
}

/** The length field is impossible, or disagrees with the number of bytes given. */
export class BadLength extends DecodeError {
  readonly kind = "bad_length";
}

/** The CRC does not match the packet. */
export class BadCrc extends DecodeError {
  readonly kind = "bad_crc";
}

/** The protocol version byte is not one this codec implements. */
export class UnsupportedVersion extends DecodeError {
  readonly kind = "unsupported_version";
}

/** The parameters or execution state do not fit the order's layout or ranges. */
export class BadParams extends DecodeError {
  readonly kind = "bad_params";
}

/** A value cannot be encoded. */
export abstract class EncodeError extends GcuError {
  abstract override readonly kind: EncodeErrorKind;
}

/** A value is of the wrong type or outside its field's range. */
export class InvalidValue extends EncodeError {
  readonly kind = "invalid_value";
}

/** A dictionary names a field the spec does not have. */
export class UnknownField extends EncodeError {
  readonly kind = "unknown_field";
}

/** A dictionary lacks a field the packet needs. */
export class MissingField extends EncodeError {
  readonly kind = "missing_field";
}

/** The constructor of an error class, so that one check can throw on encode and on decode. */
export type ErrorClass = new (message: string) => GcuError;
