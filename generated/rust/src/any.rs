//! Every protocol version at once: [`decode_any`] reads the version byte and decodes with that
//! version's layout, and [`AnyPacket`] gives version-independent access to a packet of any
//! version through [`crate::reflect`].
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

use crate::error::{Error, Invalid, Reason};
use crate::framing::{Direction, MAX_LENGTH, check_frame};
use crate::reflect::{DynFields, ParamInfo, ParamValues};
use crate::v0_1;
use crate::v0_2;

/// A packet of any protocol version this crate implements.
///
/// ```
/// let mut buf = [0u8; xfgcu::MAX_LENGTH];
/// let n = xfgcu::HostPacket::default().encode(&mut buf).unwrap();
/// let any = xfgcu::decode_any(&buf[..n]).unwrap();
/// assert_eq!(any.version(), xfgcu::VERSION);
/// assert_eq!(any.command_name(), Some("null"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
#[allow(non_camel_case_types)]
pub enum AnyPacket {
    /// Protocol V0.1 (version byte 1, document V2.0.2).
    V0_1(v0_1::Packet),
    /// Protocol V0.2 (version byte 2, document V2.0.6).
    V0_2(v0_2::Packet),
}

/// Decodes exactly one packet of any implemented protocol version, with the layout of its
/// version byte. The checks are those of [`check_frame`] and then of the version's `decode`.
pub fn decode_any(data: &[u8]) -> Result<AnyPacket, Error> {
    let (direction, version) = check_frame(data)?;
    match version {
        1 => v0_1::decode_body(data, direction, false).map(AnyPacket::V0_1),
        2 => v0_2::decode_body(data, direction, false).map(AnyPacket::V0_2),
        version => Err(Error::UnsupportedVersion { version }),
    }
}

/// The spec name of `order` in protocol `version`, or `None` when that version does not define it.
pub fn order_name(version: u8, order: u8) -> Option<&'static str> {
    match version {
        1 => v0_1::Order::from_raw(order).map(v0_1::Order::name),
        2 => v0_2::Order::from_raw(order).map(v0_2::Order::name),
        _ => None,
    }
}

/// The longest packet protocol `version` allows for `order` from the host (`false`) or the GCU
/// (`true`): any length up to [`MAX_LENGTH`] for an order or a version this crate does not
/// define. The stream parser rejects a longer length field at once.
pub(crate) fn max_length(version: u8, order: u8, from_gcu: bool) -> usize {
    match version {
        1 => v0_1::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        2 => v0_2::Order::from_raw(order).map_or(MAX_LENGTH, |o| o.max_length(from_gcu)),
        _ => MAX_LENGTH,
    }
}

/// The named parameters of `order` in protocol `version`, or `None` when that version does
/// not define the order.
pub fn order_params(version: u8, order: u8) -> Option<&'static [ParamInfo]> {
    match version {
        1 => v0_1::Order::from_raw(order).map(v0_1::params),
        2 => v0_2::Order::from_raw(order).map(v0_2::params),
        _ => None,
    }
}

fn wrong_direction(field: &'static str) -> Error {
    Error::InvalidValue(Invalid {
        field,
        value: 0,
        reason: Reason::OutOfRange,
    })
}

impl AnyPacket {
    /// A default packet (null order, no sub frame) of protocol `version` from `direction`, or
    /// `None` for a version this crate does not implement.
    pub fn new(version: u8, direction: Direction) -> Option<Self> {
        match (version, direction) {
            (1, Direction::Host) => {
                Some(Self::V0_1(v0_1::Packet::Host(v0_1::HostPacket::default())))
            }
            (1, Direction::Gcu) => Some(Self::V0_1(v0_1::Packet::Gcu(v0_1::GcuPacket::default()))),
            (2, Direction::Host) => {
                Some(Self::V0_2(v0_2::Packet::Host(v0_2::HostPacket::default())))
            }
            (2, Direction::Gcu) => Some(Self::V0_2(v0_2::Packet::Gcu(v0_2::GcuPacket::default()))),
            _ => None,
        }
    }

    /// The protocol version byte.
    pub fn version(&self) -> u8 {
        match self {
            Self::V0_1(p) => p.version(),
            Self::V0_2(p) => p.version(),
        }
    }

    /// Who sent the packet.
    pub fn direction(&self) -> Direction {
        match self {
            Self::V0_1(p) => p.direction(),
            Self::V0_2(p) => p.direction(),
        }
    }

    /// The order byte.
    pub fn order(&self) -> u8 {
        match self {
            Self::V0_1(p) => p.order(),
            Self::V0_2(p) => p.order(),
        }
    }

    /// Encodes into `out`; returns the packet's length (see each version's `encode`).
    pub fn encode(&self, out: &mut [u8]) -> Result<usize, Error> {
        match self {
            Self::V0_1(p) => p.encode(out),
            Self::V0_2(p) => p.encode(out),
        }
    }

    /// The spec name of the order, or `None` for an order the packet's version does not define.
    pub fn command_name(&self) -> Option<&'static str> {
        order_name(self.version(), self.order())
    }

    /// The main frame.
    pub fn main(&self) -> &dyn DynFields {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => &p.main,
            Self::V0_1(v0_1::Packet::Gcu(p)) => &p.main,
            Self::V0_2(v0_2::Packet::Host(p)) => &p.main,
            Self::V0_2(v0_2::Packet::Gcu(p)) => &p.main,
        }
    }

    /// The main frame, to change it.
    pub fn main_mut(&mut self) -> &mut dyn DynFields {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => &mut p.main,
            Self::V0_1(v0_1::Packet::Gcu(p)) => &mut p.main,
            Self::V0_2(v0_2::Packet::Host(p)) => &mut p.main,
            Self::V0_2(v0_2::Packet::Gcu(p)) => &mut p.main,
        }
    }

    /// The sub frame, if any.
    pub fn sub(&self) -> Option<&dyn DynFields> {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => p.sub.as_ref().map(|s| s as &dyn DynFields),
            Self::V0_1(v0_1::Packet::Gcu(p)) => p.sub.as_ref().map(|s| s as &dyn DynFields),
            Self::V0_2(v0_2::Packet::Host(p)) => p.sub.as_ref().map(|s| s as &dyn DynFields),
            Self::V0_2(v0_2::Packet::Gcu(p)) => p.sub.as_ref().map(|s| s as &dyn DynFields),
        }
    }

    /// Gives the packet a sub frame (all fields zero, if it had none) and returns it.
    pub fn sub_mut(&mut self) -> &mut dyn DynFields {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => p.sub.get_or_insert_with(Default::default),
            Self::V0_1(v0_1::Packet::Gcu(p)) => p.sub.get_or_insert_with(Default::default),
            Self::V0_2(v0_2::Packet::Host(p)) => p.sub.get_or_insert_with(Default::default),
            Self::V0_2(v0_2::Packet::Gcu(p)) => p.sub.get_or_insert_with(Default::default),
        }
    }

    /// A host packet's named parameters and their raw values, or `None` (a GCU packet, or an
    /// order the version does not define).
    pub fn params(&self) -> Option<(&'static [ParamInfo], ParamValues)> {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => p
                .command
                .known_order()
                .map(|o| (v0_1::params(o), p.command.param_values())),
            Self::V0_2(v0_2::Packet::Host(p)) => p
                .command
                .known_order()
                .map(|o| (v0_2::params(o), p.command.param_values())),
            _ => None,
        }
    }

    /// The raw bytes after an order the version does not define, or `None`.
    pub fn raw(&self) -> Option<&[u8]> {
        match self {
            Self::V0_1(v0_1::Packet::Host(v0_1::HostPacket {
                command: v0_1::Command::Unknown { payload, .. },
                ..
            })) => Some(payload.as_slice()),
            Self::V0_1(v0_1::Packet::Gcu(v0_1::GcuPacket {
                feedback: v0_1::Feedback::Unknown { raw, .. },
                ..
            })) => Some(raw.as_slice()),
            Self::V0_2(v0_2::Packet::Host(v0_2::HostPacket {
                command: v0_2::Command::Unknown { payload, .. },
                ..
            })) => Some(payload.as_slice()),
            Self::V0_2(v0_2::Packet::Gcu(v0_2::GcuPacket {
                feedback: v0_2::Feedback::Unknown { raw, .. },
                ..
            })) => Some(raw.as_slice()),
            _ => None,
        }
    }

    /// A GCU packet's execution state byte, or `None` (none sent, an undefined order, or a host packet).
    pub fn state(&self) -> Option<u8> {
        match self {
            Self::V0_1(v0_1::Packet::Gcu(p)) => p.feedback.state(),
            Self::V0_2(v0_2::Packet::Gcu(p)) => p.feedback.state(),
            _ => None,
        }
    }

    /// Sets a host packet's command: for an order the version defines, from the raw values of
    /// its named parameters (checked as `Command::from_param_values` does); otherwise with
    /// `raw` as its parameter bytes. A GCU packet is [`Error::InvalidValue`].
    pub fn set_command(&mut self, order: u8, values: &[i64], raw: &[u8]) -> Result<(), Error> {
        match self {
            Self::V0_1(v0_1::Packet::Host(p)) => {
                p.command = match v0_1::Order::from_raw(order) {
                    Some(known) => v0_1::Command::from_param_values(known, values)?,
                    None => v0_1::Command::Unknown {
                        order,
                        payload: v0_1::Payload::from_slice(raw)?,
                    },
                };
                Ok(())
            }
            Self::V0_2(v0_2::Packet::Host(p)) => {
                p.command = match v0_2::Order::from_raw(order) {
                    Some(known) => v0_2::Command::from_param_values(known, values)?,
                    None => v0_2::Command::Unknown {
                        order,
                        payload: v0_2::Payload::from_slice(raw)?,
                    },
                };
                Ok(())
            }
            _ => Err(wrong_direction("command")),
        }
    }

    /// Sets a GCU packet's feedback: for an order the version defines, with `state` (checked
    /// as `Feedback::validate` does); otherwise with `raw` as the bytes after the order (then
    /// `state` must be `None`). A host packet is [`Error::InvalidValue`].
    pub fn set_feedback(&mut self, order: u8, state: Option<u8>, raw: &[u8]) -> Result<(), Error> {
        match self {
            Self::V0_1(v0_1::Packet::Gcu(p)) => {
                let feedback = match (v0_1::Order::from_raw(order), state) {
                    (Some(known), state) => v0_1::Feedback::Known {
                        order: known,
                        state,
                    },
                    (None, None) => v0_1::Feedback::Unknown {
                        order,
                        raw: v0_1::Payload::from_slice(raw)?,
                    },
                    (None, Some(s)) => {
                        return Err(Error::InvalidValue(Invalid {
                            field: "state",
                            value: i64::from(s),
                            reason: Reason::NoExecutionState,
                        }));
                    }
                };
                feedback.validate()?;
                p.feedback = feedback;
                Ok(())
            }
            Self::V0_2(v0_2::Packet::Gcu(p)) => {
                let feedback = match (v0_2::Order::from_raw(order), state) {
                    (Some(known), state) => v0_2::Feedback::Known {
                        order: known,
                        state,
                    },
                    (None, None) => v0_2::Feedback::Unknown {
                        order,
                        raw: v0_2::Payload::from_slice(raw)?,
                    },
                    (None, Some(s)) => {
                        return Err(Error::InvalidValue(Invalid {
                            field: "state",
                            value: i64::from(s),
                            reason: Reason::NoExecutionState,
                        }));
                    }
                };
                feedback.validate()?;
                p.feedback = feedback;
                Ok(())
            }
            _ => Err(wrong_direction("feedback")),
        }
    }
}
