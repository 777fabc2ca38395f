//! A resynchronising stream parser: bytes in, complete CRC-valid packets out.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Feed it chunks of any size; it holds at most one maximum-size packet (257 bytes) of
//! state, in a fixed buffer. A candidate packet starts at a header byte pair and is rejected
//! when its length field is impossible (below 72, above 257, or above the largest the spec
//! allows for its order) or when its CRC does not match. On a rejection the parser drops ONE
//! byte and rescans from the next, so a valid packet that starts inside rejected bytes is
//! still found.
//!
//! A false header can claim up to 257 bytes and so hold back the packets behind it until
//! that many bytes have arrived. The document forbids a bus idle inside a packet, so call
//! [`StreamParser::finish`] at the end of the data or when the link goes idle: the incomplete
//! candidate is then rejected like any other and the bytes held behind it are parsed.

use crate::crc::crc16;
use crate::framing::{GCU_HEADER, HOST_HEADER, MAX_LENGTH, MIN_LENGTH};
use crate::wire::{byte, take};

const ORDER_AT: usize = 69;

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

    fn held(&self) -> &[u8] {
        self.buf.get(..self.len).unwrap_or(&[])
    }

    fn drop_front(&mut self, n: usize) {
        let n = n.min(self.len);
        self.buf.copy_within(n..self.len, 0);
        self.len = self.len.saturating_sub(n);
        self.skipped_bytes = self.skipped_bytes.saturating_add(n);
        if !self.in_garbage {
            self.garbage_runs = self.garbage_runs.saturating_add(1);
            self.in_garbage = true;
        }
    }

    fn take_packet(&mut self, length: usize, on_packet: &mut impl FnMut(&[u8])) {
        on_packet(self.buf.get(..length).unwrap_or(&[]));
        let length = length.min(self.len);
        self.buf.copy_within(length..self.len, 0);
        self.len = self.len.saturating_sub(length);
        self.in_garbage = false;
        self.packets = self.packets.saturating_add(1);
    }

    fn parse(&mut self, on_packet: &mut impl FnMut(&[u8])) {
        while self.len > 0 {
            let start = find_header(self.held());
            if start > 0 {
                self.drop_front(start);
                continue;
            }
            let buf = self.held();
            if buf.len() < 4 {
                return; // a header pair (or a lone first byte at the end): wait for the length
            }
            let length = usize::from(u16::from_le_bytes(take(buf, 2)));
            if !(MIN_LENGTH..=MAX_LENGTH).contains(&length) {
                self.bad_lengths = self.bad_lengths.saturating_add(1);
                self.drop_front(1);
                continue;
            }
            if buf.len() <= ORDER_AT {
                return;
            }
            let from_gcu = byte(buf, 0) == GCU_HEADER[0];
            let limit = limit(byte(buf, 4), byte(buf, ORDER_AT), from_gcu);
            if length > limit {
                self.bad_lengths = self.bad_lengths.saturating_add(1);
                self.drop_front(1);
                continue;
            }
            if buf.len() < length {
                return;
            }
            let crc_at = length.saturating_sub(2);
            let sent = u16::from_be_bytes(take(buf, crc_at));
            if crc16(buf.get(..crc_at).unwrap_or(&[])) != sent {
                self.crc_errors = self.crc_errors.saturating_add(1);
                self.drop_front(1);
                continue;
            }
            self.take_packet(length, on_packet);
        }
    }
}

/// The longest packet protocol `version` allows for `order` (any length up to [`MAX_LENGTH`]
/// for an order or a version this crate does not define).
fn limit(version: u8, order: u8, from_gcu: bool) -> usize {
    match version {
        1 => crate::v0_1::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        2 => crate::v0_2::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        _ => MAX_LENGTH,
    }
}

/// The offset of the first possible packet start: a header pair, or a first header byte at
/// the very end; `buf.len()` when there is none.
fn find_header(buf: &[u8]) -> usize {
    let pair = buf
        .windows(2)
        .position(|w| w == HOST_HEADER || w == GCU_HEADER);
    match pair {
        Some(i) => i,
        None => match buf.last() {
            Some(&b) if b == HOST_HEADER[0] || b == GCU_HEADER[0] => buf.len().saturating_sub(1),
            _ => buf.len(),
        },
    }
}
