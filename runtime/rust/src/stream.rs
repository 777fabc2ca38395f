// SPDX-License-Identifier: MIT OR Apache-2.0
//! A resynchronising stream parser: bytes in, complete CRC-valid packets out.
//!
//! Feed it chunks of any size; it holds at most one maximum-size packet ([`MAX_LENGTH`]
//! bytes) of state, in a fixed buffer. A candidate packet starts at a header byte pair and is
//! rejected when its length field is impossible (below [`MIN_LENGTH`], above [`MAX_LENGTH`],
//! or above the largest the spec allows for its order) or when its CRC does not match. On a
//! rejection the parser drops ONE byte and rescans from the next, so a valid packet that
//! starts inside rejected bytes is still found.
//!
//! A false header can claim up to [`MAX_LENGTH`] bytes and so hold back the packets behind it
//! until that many bytes have arrived. The document forbids a bus idle inside a packet, so
//! call [`StreamParser::finish`] at the end of the data or when the link goes idle: the
//! incomplete candidate is then rejected like any other and the bytes held behind it are
//! parsed.

use crate::any::max_length;
use crate::crc::crc16;
use crate::framing::{GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH, crc_from, length_from};
use crate::framing::{LENGTH_AT, ORDER_AT, VERSION_AT};
use crate::wire::{byte, take};

/// Incremental framing with one-byte resynchronisation; see the module documentation.
///
/// ```
/// use xfgcu::{HostPacket, StreamParser};
/// let mut buf = [0u8; xfgcu::MAX_LENGTH];
/// let n = HostPacket::default().encode(&mut buf).unwrap();
/// let mut noisy = vec![0x00, 0xA8, 0x13];
/// noisy.extend_from_slice(&buf[..n]);
/// let mut parser = StreamParser::new();
/// let mut found = Vec::new();
/// for chunk in noisy.chunks(5) {
///     parser.feed(chunk, |packet| found.push(packet.to_vec()));
/// }
/// parser.finish(|packet| found.push(packet.to_vec()));
/// assert_eq!(found, [buf[..n].to_vec()]);
/// assert_eq!(parser.skipped_bytes(), 3);
/// ```
#[derive(Debug, Clone)]
pub struct StreamParser {
    buf: [u8; MAX_LENGTH],
    len: usize,
    in_garbage: bool,
    packets: usize,
    skipped_bytes: usize,
    garbage_runs: usize,
    crc_errors: usize,
    bad_lengths: usize,
    incomplete: usize,
}

impl Default for StreamParser {
    fn default() -> Self {
        Self::new()
    }
}

impl StreamParser {
    /// A parser with nothing held.
    pub const fn new() -> Self {
        Self {
            buf: [0; MAX_LENGTH],
            len: 0,
            in_garbage: false,
            packets: 0,
            skipped_bytes: 0,
            garbage_runs: 0,
            crc_errors: 0,
            bad_lengths: 0,
            incomplete: 0,
        }
    }

    /// Bytes held while waiting for the rest of a candidate packet.
    pub const fn pending(&self) -> usize {
        self.len
    }

    /// Packets found.
    pub const fn packets(&self) -> usize {
        self.packets
    }

    /// Bytes dropped while resynchronising.
    pub const fn skipped_bytes(&self) -> usize {
        self.skipped_bytes
    }

    /// Maximal runs of dropped bytes (a run of garbage counts once, however long).
    pub const fn garbage_runs(&self) -> usize {
        self.garbage_runs
    }

    /// Candidates rejected for their CRC.
    pub const fn crc_errors(&self) -> usize {
        self.crc_errors
    }

    /// Candidates rejected for their length field.
    pub const fn bad_lengths(&self) -> usize {
        self.bad_lengths
    }

    /// Candidates cut off by [`StreamParser::finish`].
    pub const fn incomplete(&self) -> usize {
        self.incomplete
    }

    /// Adds bytes; calls `on_packet` with each complete packet they finish, in order.
    pub fn feed(&mut self, mut data: &[u8], mut on_packet: impl FnMut(&[u8])) {
        while !data.is_empty() {
            if self.len == 0 {
                // Nothing held: scan the caller's bytes where they are and keep only the
                // undecided candidate at their end (always shorter than MAX_LENGTH).
                let used = self.scan(data, &mut on_packet);
                let rest = data.get(used..).unwrap_or(&[]);
                if let Some(dst) = self.buf.get_mut(..rest.len()) {
                    dst.copy_from_slice(rest);
                    self.len = rest.len();
                    return;
                }
                data = rest; // cannot happen; the buffered steps below take it
            }
            // Never hold more than one maximum-size packet: take what fits, parse, repeat.
            let room = MAX_LENGTH.saturating_sub(self.len);
            if room == 0 {
                // Cannot happen (a full buffer always holds a decidable candidate); never loop.
                self.drop_front(1);
                continue;
            }
            let (now, rest) = data.split_at(room.min(data.len()));
            if let Some(dst) = self
                .buf
                .get_mut(self.len..self.len.saturating_add(now.len()))
            {
                dst.copy_from_slice(now);
                self.len = self.len.saturating_add(now.len());
            }
            data = rest;
            self.parse(&mut on_packet);
        }
    }

    /// End of data or bus idle: rejects the incomplete candidate and parses what is held
    /// behind it, calling `on_packet` for each packet found.
    pub fn finish(&mut self, mut on_packet: impl FnMut(&[u8])) {
        loop {
            self.parse(&mut on_packet);
            if self.len == 0 {
                return;
            }
            self.incomplete = self.incomplete.saturating_add(1);
            self.drop_front(1);
        }
    }

    fn drop_front(&mut self, n: usize) {
        let n = n.min(self.len);
        self.buf.copy_within(n..self.len, 0);
        self.len = self.len.saturating_sub(n);
        self.skip(n);
    }

    /// Counts `n` dropped bytes.
    fn skip(&mut self, n: usize) {
        self.skipped_bytes = self.skipped_bytes.saturating_add(n);
        if !self.in_garbage {
            self.garbage_runs = self.garbage_runs.saturating_add(1);
            self.in_garbage = true;
        }
    }

    /// Parses the held bytes and keeps what is left undecided.
    fn parse(&mut self, on_packet: &mut impl FnMut(&[u8])) {
        // A copy (`scan` counts while it reads); only when a candidate spans two `feed` calls.
        let held = self.buf;
        let used = self
            .scan(held.get(..self.len).unwrap_or(&[]), on_packet)
            .min(self.len);
        self.buf.copy_within(used..self.len, 0);
        self.len = self.len.saturating_sub(used);
    }

    /// Decides what it can from the front of `buf`: drops (and counts) garbage and rejected
    /// candidates, passes each packet to `on_packet`; returns how many bytes it decided. The
    /// rest is the start of a candidate that needs more bytes.
    fn scan(&mut self, buf: &[u8], on_packet: &mut impl FnMut(&[u8])) -> usize {
        let mut at = 0;
        while let Some(rest) = buf.get(at..).filter(|rest| !rest.is_empty()) {
            let start = find_header(rest);
            if start > 0 {
                self.skip(start);
                at = at.saturating_add(start);
                continue;
            }
            if rest.len() < 4 {
                break; // a header pair (or a lone first byte at the end): wait for the length
            }
            let length = usize::from(length_from(take(rest, LENGTH_AT)));
            if !(MIN_LENGTH..=MAX_LENGTH).contains(&length) {
                self.bad_lengths = self.bad_lengths.saturating_add(1);
                self.skip(1);
                at = at.saturating_add(1);
                continue;
            }
            if rest.len() <= ORDER_AT {
                break;
            }
            let from_gcu = byte(rest, 0) == GCU_HEADER[0];
            let limit = max_length(byte(rest, VERSION_AT), byte(rest, ORDER_AT), from_gcu);
            if length > limit {
                self.bad_lengths = self.bad_lengths.saturating_add(1);
                self.skip(1);
                at = at.saturating_add(1);
                continue;
            }
            if rest.len() < length {
                break;
            }
            let crc_at = length.saturating_sub(2);
            let sent = crc_from(take(rest, crc_at));
            if crc16(rest.get(..crc_at).unwrap_or(&[])) != sent {
                self.crc_errors = self.crc_errors.saturating_add(1);
                self.skip(1);
                at = at.saturating_add(1);
                continue;
            }
            on_packet(rest.get(..length).unwrap_or(&[]));
            self.in_garbage = false;
            self.packets = self.packets.saturating_add(1);
            at = at.saturating_add(length);
        }
        at
    }
}

/// The offset of the first possible packet start: a header pair, or a first header byte at
/// the very end; `buf.len()` when there is none.
fn find_header(buf: &[u8]) -> usize {
    let mut from = 0;
    while let Some(i) = find_first_byte(buf.get(from..).unwrap_or(&[])) {
        let i = i.saturating_add(from);
        match (byte(buf, i), buf.get(i.saturating_add(1))) {
            (_, None) => return i,
            (b, Some(&next)) if [b, next] == HOST_HEADER || [b, next] == GCU_HEADER => return i,
            _ => from = i.saturating_add(1),
        }
    }
    buf.len()
}

/// The offset of the first byte of `buf` that can start a header (of either direction).
/// Sixteen bytes are tested at a time without an early exit, which compiles to vector
/// compares; the block with a hit is then searched byte by byte.
fn find_first_byte(buf: &[u8]) -> Option<usize> {
    let is_first = |b: u8| (b == HOST_HEADER[0]) | (b == GCU_HEADER[0]);
    let clean = buf
        .chunks_exact(16)
        .take_while(|block| !block.iter().fold(false, |hit, &b| hit | is_first(b)))
        .count();
    let from = clean.saturating_mul(16);
    let i = buf.get(from..)?.iter().position(|&b| is_first(b))?;
    Some(i.saturating_add(from))
}
