//! Commands (host order byte 69 and parameters) and feedback (GCU order and
//! execution state).
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Each command with named parameters has a struct; constant parameter bytes are written
//! and checked by the codec and have no field. Parameter values are checked on both encode
//! ([`Error::InvalidValue`]) and decode ([`Error::BadParams`]). An order the spec does not
//! define is kept as [`Command::Unknown`] / [`Feedback::Unknown`] with its bytes.
//!
//! A parameter struct the newest version (v0_2) has with the same name, order and
//! parameters is that version's type (generator/model.py `Spec.command_same`), so its `ORDER` is
//! an [`crate::v0_2::Order`]; [`Order`], [`Command`] and [`Feedback`] are this version's.

pub use crate::v0_2::{
    ClickToAim, GazeGuide, Lighting, NightVision, Osd, Ranging, Record, Shutter, Track, ZoomIn,
    ZoomOut, ZoomStop, ZoomTo,
};

#[allow(unused_imports)]
use super::enums::*;
use crate::error::{Error, Invalid, Reason};
pub use crate::payload::{MAX_PAYLOAD, Payload};
use crate::wire::{put, take};

/// The order codes (byte 69) the spec defines.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
pub enum Order {
    /// 0x00: Null
    Null = 0x00,
    /// 0x01: Calibration
    Calibration = 0x01,
    /// 0x03: Neutral
    Neutral = 0x03,
    /// 0x10: FPV
    Fpv = 0x10,
    /// 0x11: Head lock
    HeadLock = 0x11,
    /// 0x12: Head follow
    HeadFollow = 0x12,
    /// 0x13: Orthoview
    Orthoview = 0x13,
    /// 0x14: Euler angle control
    EulerControl = 0x14,
    /// 0x15: Gaze (geo-coordinates guide)
    GazeGuide = 0x15,
    /// 0x16: Gaze (geo-target lock)
    GazeLock = 0x16,
    /// 0x17: Track
    Track = 0x17,
    /// 0x1A: Click to aim
    ClickToAim = 0x1A,
    /// 0x20: Shutter
    Shutter = 0x20,
    /// 0x21: Start/stop recording
    Record = 0x21,
    /// 0x22: Zoom in continuously
    ZoomIn = 0x22,
    /// 0x23: Zoom out continuously
    ZoomOut = 0x23,
    /// 0x24: Zoom stop
    ZoomStop = 0x24,
    /// 0x25: Zoom to specified rate
    ZoomTo = 0x25,
    /// 0x26: Focus
    Focus = 0x26,
    /// 0x2A: Palette
    Palette = 0x2A,
    /// 0x2B: Night vision
    NightVision = 0x2B,
    /// 0x73: OSD
    Osd = 0x73,
    /// 0x74: Pic-in-pic
    Pip = 0x74,
    /// 0x80: Lighting
    Lighting = 0x80,
    /// 0x81: Continuous ranging
    Ranging = 0x81,
}

impl Order {
    /// Every defined order, by code.
    pub const ALL: [Self; 25] = [
        Self::Null,
        Self::Calibration,
        Self::Neutral,
        Self::Fpv,
        Self::HeadLock,
        Self::HeadFollow,
        Self::Orthoview,
        Self::EulerControl,
        Self::GazeGuide,
        Self::GazeLock,
        Self::Track,
        Self::ClickToAim,
        Self::Shutter,
        Self::Record,
        Self::ZoomIn,
        Self::ZoomOut,
        Self::ZoomStop,
        Self::ZoomTo,
        Self::Focus,
        Self::Palette,
        Self::NightVision,
        Self::Osd,
        Self::Pip,
        Self::Lighting,
        Self::Ranging,
    ];

    /// The order of a raw code, or `None` when the spec does not define it.
    pub const fn from_raw(raw: u8) -> Option<Self> {
        match raw {
            0x00 => Some(Self::Null),
            0x01 => Some(Self::Calibration),
            0x03 => Some(Self::Neutral),
            0x10 => Some(Self::Fpv),
            0x11 => Some(Self::HeadLock),
            0x12 => Some(Self::HeadFollow),
            0x13 => Some(Self::Orthoview),
            0x14 => Some(Self::EulerControl),
            0x15 => Some(Self::GazeGuide),
            0x16 => Some(Self::GazeLock),
            0x17 => Some(Self::Track),
            0x1A => Some(Self::ClickToAim),
            0x20 => Some(Self::Shutter),
            0x21 => Some(Self::Record),
            0x22 => Some(Self::ZoomIn),
            0x23 => Some(Self::ZoomOut),
            0x24 => Some(Self::ZoomStop),
            0x25 => Some(Self::ZoomTo),
            0x26 => Some(Self::Focus),
            0x2A => Some(Self::Palette),
            0x2B => Some(Self::NightVision),
            0x73 => Some(Self::Osd),
            0x74 => Some(Self::Pip),
            0x80 => Some(Self::Lighting),
            0x81 => Some(Self::Ranging),
            _ => None,
        }
    }

    /// The order code.
    pub const fn raw(self) -> u8 {
        self as u8
    }

    /// The spec's name of the command, e.g. `"zoom_to"`.
    pub const fn name(self) -> &'static str {
        match self {
            Self::Null => "null",
            Self::Calibration => "calibration",
            Self::Neutral => "neutral",
            Self::Fpv => "fpv",
            Self::HeadLock => "head_lock",
            Self::HeadFollow => "head_follow",
            Self::Orthoview => "orthoview",
            Self::EulerControl => "euler_control",
            Self::GazeGuide => "gaze_guide",
            Self::GazeLock => "gaze_lock",
            Self::Track => "track",
            Self::ClickToAim => "click_to_aim",
            Self::Shutter => "shutter",
            Self::Record => "record",
            Self::ZoomIn => "zoom_in",
            Self::ZoomOut => "zoom_out",
            Self::ZoomStop => "zoom_stop",
            Self::ZoomTo => "zoom_to",
            Self::Focus => "focus",
            Self::Palette => "palette",
            Self::NightVision => "night_vision",
            Self::Osd => "osd",
            Self::Pip => "pip",
            Self::Lighting => "lighting",
            Self::Ranging => "ranging",
        }
    }

    /// The document's title of the command, e.g. `"Zoom to specified rate"`.
    pub const fn title(self) -> &'static str {
        match self {
            Self::Null => "Null",
            Self::Calibration => "Calibration",
            Self::Neutral => "Neutral",
            Self::Fpv => "FPV",
            Self::HeadLock => "Head lock",
            Self::HeadFollow => "Head follow",
            Self::Orthoview => "Orthoview",
            Self::EulerControl => "Euler angle control",
            Self::GazeGuide => "Gaze (geo-coordinates guide)",
            Self::GazeLock => "Gaze (geo-target lock)",
            Self::Track => "Track",
            Self::ClickToAim => "Click to aim",
            Self::Shutter => "Shutter",
            Self::Record => "Start/stop recording",
            Self::ZoomIn => "Zoom in continuously",
            Self::ZoomOut => "Zoom out continuously",
            Self::ZoomStop => "Zoom stop",
            Self::ZoomTo => "Zoom to specified rate",
            Self::Focus => "Focus",
            Self::Palette => "Palette",
            Self::NightVision => "Night vision",
            Self::Osd => "OSD",
            Self::Pip => "Pic-in-pic",
            Self::Lighting => "Lighting",
            Self::Ranging => "Continuous ranging",
        }
    }

    /// The wire fingerprint of the command: 32 bits over its name, order, parameter layout and
    /// validity, the same in every language.
    pub const fn fingerprint(self) -> u32 {
        match self {
            Self::Null => 0x8C108F48,
            Self::Calibration => 0xE4BD5F7E,
            Self::Neutral => 0x042F51C3,
            Self::Fpv => 0xF87279F6,
            Self::HeadLock => 0x6E008E48,
            Self::HeadFollow => 0x497CCA24,
            Self::Orthoview => 0x627CE0CE,
            Self::EulerControl => 0xCA9FA60C,
            Self::GazeGuide => 0x0609D876,
            Self::GazeLock => 0x09F617E4,
            Self::Track => 0xE533B78C,
            Self::ClickToAim => 0x7A0A3E2C,
            Self::Shutter => 0xD5BB766A,
            Self::Record => 0xE4EB9319,
            Self::ZoomIn => 0xA3E4A43F,
            Self::ZoomOut => 0x62E6AEFF,
            Self::ZoomStop => 0xF16002E6,
            Self::ZoomTo => 0xA8C13C61,
            Self::Focus => 0x8A777CCC,
            Self::Palette => 0xCAF7D145,
            Self::NightVision => 0xD699584D,
            Self::Osd => 0xB9FA7FB5,
            Self::Pip => 0x8B82A0D0,
            Self::Lighting => 0x08945BC9,
            Self::Ranging => 0xFC9201C7,
        }
    }

    /// The number of parameter bytes of the host packet, constant bytes included.
    pub const fn param_size(self) -> usize {
        match self {
            Self::Null => 0,
            Self::Calibration => 0,
            Self::Neutral => 0,
            Self::Fpv => 0,
            Self::HeadLock => 0,
            Self::HeadFollow => 0,
            Self::Orthoview => 0,
            Self::EulerControl => 0,
            Self::GazeGuide => 12,
            Self::GazeLock => 0,
            Self::Track => 10,
            Self::ClickToAim => 5,
            Self::Shutter => 1,
            Self::Record => 1,
            Self::ZoomIn => 1,
            Self::ZoomOut => 1,
            Self::ZoomStop => 1,
            Self::ZoomTo => 3,
            Self::Focus => 1,
            Self::Palette => 2,
            Self::NightVision => 2,
            Self::Osd => 1,
            Self::Pip => 1,
            Self::Lighting => 1,
            Self::Ranging => 1,
        }
    }

    /// True when the GCU may answer this order with an execution state byte.
    pub const fn has_state(self) -> bool {
        match self {
            Self::Null => false,
            Self::Calibration => true,
            Self::Neutral => true,
            Self::Fpv => true,
            Self::HeadLock => true,
            Self::HeadFollow => true,
            Self::Orthoview => true,
            Self::EulerControl => true,
            Self::GazeGuide => true,
            Self::GazeLock => true,
            Self::Track => true,
            Self::ClickToAim => true,
            Self::Shutter => true,
            Self::Record => true,
            Self::ZoomIn => true,
            Self::ZoomOut => true,
            Self::ZoomStop => true,
            Self::ZoomTo => true,
            Self::Focus => true,
            Self::Palette => true,
            Self::NightVision => true,
            Self::Osd => true,
            Self::Pip => true,
            Self::Lighting => true,
            Self::Ranging => true,
        }
    }

    /// The longest packet the spec allows for this order from the host (`false`) or the GCU (`true`).
    pub const fn max_length(self, from_gcu: bool) -> usize {
        if from_gcu {
            if self.has_state() { 73 } else { 72 }
        } else {
            self.param_size().saturating_add(72)
        }
    }

    /// What an execution state byte means for this order.
    ///
    /// ```
    /// use xfgcu::v0_1::{CameraMask, ExecutionState, Order};
    /// assert_eq!(Order::Calibration.execution_state(2), ExecutionState::Operating);
    /// assert_eq!(Order::ZoomIn.execution_state(0x02), ExecutionState::FailedCameras(CameraMask::CAMERA_2));
    /// assert_eq!(Order::Track.execution_state(7), ExecutionState::Other(7));
    /// ```
    pub const fn execution_state(self, raw: u8) -> ExecutionState {
        match self {
            Self::Null => ExecutionState::Other(raw),
            Self::Calibration => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                0x02 => ExecutionState::Operating,
                other => ExecutionState::Other(other),
            },
            Self::Neutral => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Fpv => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::HeadLock => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::HeadFollow => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Orthoview => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::EulerControl => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::GazeGuide => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::GazeLock => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Track => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::ClickToAim => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Shutter => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::Record => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::ZoomIn => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::ZoomOut => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::ZoomStop => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::ZoomTo => match raw {
                0x00 => ExecutionState::Success,
                other => ExecutionState::FailedCameras(CameraMask(other)),
            },
            Self::Focus => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Palette => match raw {
                0x00 => ExecutionState::Success,
                0x02 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::NightVision => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Osd => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Pip => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Lighting => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Ranging => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
        }
    }
}

/// The meaning of a GCU execution state byte (byte 70), per order: see
/// [`Order::execution_state`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ExecutionState {
    /// The order's `success` state.
    Success,
    /// The order's `fail` state.
    Fail,
    /// The order's `operating` state.
    Operating,
    /// A non-zero state of an order whose failures name cameras: the NN mask of the cameras that failed.
    FailedCameras(CameraMask),
    /// A value the spec does not name for this order.
    Other(u8),
}

impl ExecutionState {
    /// `"success"`, `"fail"`, ..., `"failed_cameras"`, or `None` for [`ExecutionState::Other`].
    pub const fn name(self) -> Option<&'static str> {
        match self {
            Self::Success => Some("success"),
            Self::Fail => Some("fail"),
            Self::Operating => Some("operating"),
            Self::FailedCameras(_) => Some("failed_cameras"),
            Self::Other(_) => None,
        }
    }
}

fn bad_size(field: &'static str, len: usize, expected: usize) -> Error {
    Error::BadParams(Invalid {
        field,
        value: i64::try_from(len).unwrap_or(i64::MAX),
        reason: Reason::WrongSize(expected),
    })
}

/// Palette (order 0x2A): the parameters.
///
/// The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask.
///
/// Parameter bytes: 2, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Palette {
    /// u8, range \[0, 100\]. TT: desired palette mode; 0x00 - next palette option
    pub palette: u8,
}

impl Palette {
    /// The order of this command.
    pub const ORDER: Order = Order::Palette;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.palette, 0..=100) {
            return Err(wrap(Invalid::out_of_range(
                "palette.palette",
                i64::from(self.palette),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x02u8.to_le_bytes());
        put(out, 1, &self.palette.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 2]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x02 {
            return Err(Error::BadParams(Invalid {
                field: "palette[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x02),
            }));
        }

        let value = Self {
            palette: u8::from_le_bytes(take(p, 1)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Palette> for Command {
    fn from(params: Palette) -> Self {
        Self::Palette(params)
    }
}

/// Pic-in-pic (order 0x74): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Pip {
    /// u8, range \[0, 0\]. TT: 0x00 - next pic-in-pic option (the only value before
    /// V2.0.5)
    pub mode: u8,
}

impl Pip {
    /// The order of this command.
    pub const ORDER: Order = Order::Pip;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.mode, 0..=0) {
            return Err(wrap(Invalid::out_of_range(
                "pip.mode",
                i64::from(self.mode),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.mode.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            mode: u8::from_le_bytes(take(p, 0)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Pip> for Command {
    fn from(params: Pip) -> Self {
        Self::Pip(params)
    }
}

impl From<GazeGuide> for Command {
    fn from(params: GazeGuide) -> Self {
        Self::GazeGuide(params)
    }
}

impl From<Track> for Command {
    fn from(params: Track) -> Self {
        Self::Track(params)
    }
}

impl From<ClickToAim> for Command {
    fn from(params: ClickToAim) -> Self {
        Self::ClickToAim(params)
    }
}

impl From<Shutter> for Command {
    fn from(params: Shutter) -> Self {
        Self::Shutter(params)
    }
}

impl From<Record> for Command {
    fn from(params: Record) -> Self {
        Self::Record(params)
    }
}

impl From<ZoomIn> for Command {
    fn from(params: ZoomIn) -> Self {
        Self::ZoomIn(params)
    }
}

impl From<ZoomOut> for Command {
    fn from(params: ZoomOut) -> Self {
        Self::ZoomOut(params)
    }
}

impl From<ZoomStop> for Command {
    fn from(params: ZoomStop) -> Self {
        Self::ZoomStop(params)
    }
}

impl From<ZoomTo> for Command {
    fn from(params: ZoomTo) -> Self {
        Self::ZoomTo(params)
    }
}

impl From<NightVision> for Command {
    fn from(params: NightVision) -> Self {
        Self::NightVision(params)
    }
}

impl From<Osd> for Command {
    fn from(params: Osd) -> Self {
        Self::Osd(params)
    }
}

impl From<Lighting> for Command {
    fn from(params: Lighting) -> Self {
        Self::Lighting(params)
    }
}

impl From<Ranging> for Command {
    fn from(params: Ranging) -> Self {
        Self::Ranging(params)
    }
}

/// The command of a host packet: the order byte and its parameters.
///
/// ```
/// use xfgcu::v0_1::{Command, ZoomTo, CameraMask};
/// let cmd = Command::from(ZoomTo { cameras: CameraMask::CAMERA_1, zoom: 5000 });
/// assert_eq!(cmd.order(), 0x25);
/// assert_eq!(cmd.name(), Some("zoom_to"));
/// assert!(Command::ZoomTo(ZoomTo { cameras: CameraMask::CAMERA_1, zoom: 0 }).validate().is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Command {
    /// Null (order 0x00): no named parameters.
    #[default]
    Null,
    /// Calibration (order 0x01): no named parameters.
    Calibration,
    /// Neutral (order 0x03): no named parameters.
    Neutral,
    /// FPV (order 0x10): no named parameters.
    Fpv,
    /// Head lock (order 0x11): no named parameters.
    HeadLock,
    /// Head follow (order 0x12): no named parameters.
    HeadFollow,
    /// Orthoview (order 0x13): no named parameters.
    Orthoview,
    /// Euler angle control (order 0x14): no named parameters.
    EulerControl,
    /// Gaze (geo-coordinates guide) (order 0x15).
    GazeGuide(GazeGuide),
    /// Gaze (geo-target lock) (order 0x16): no named parameters.
    GazeLock,
    /// Track (order 0x17).
    Track(Track),
    /// Click to aim (order 0x1A).
    ClickToAim(ClickToAim),
    /// Shutter (order 0x20).
    Shutter(Shutter),
    /// Start/stop recording (order 0x21).
    Record(Record),
    /// Zoom in continuously (order 0x22).
    ZoomIn(ZoomIn),
    /// Zoom out continuously (order 0x23).
    ZoomOut(ZoomOut),
    /// Zoom stop (order 0x24).
    ZoomStop(ZoomStop),
    /// Zoom to specified rate (order 0x25).
    ZoomTo(ZoomTo),
    /// Focus (order 0x26): no named parameters (constant byte only).
    Focus,
    /// Palette (order 0x2A).
    Palette(Palette),
    /// Night vision (order 0x2B).
    NightVision(NightVision),
    /// OSD (order 0x73).
    Osd(Osd),
    /// Pic-in-pic (order 0x74).
    Pip(Pip),
    /// Lighting (order 0x80).
    Lighting(Lighting),
    /// Continuous ranging (order 0x81).
    Ranging(Ranging),
    /// An order the spec does not define, with its raw parameter bytes.
    Unknown {
        /// The order byte; not one of [`Order::ALL`].
        order: u8,
        /// Bytes 70..S-3.
        payload: Payload,
    },
}

impl Command {
    /// The order byte.
    pub const fn order(&self) -> u8 {
        match self {
            Self::Null => 0x00,
            Self::Calibration => 0x01,
            Self::Neutral => 0x03,
            Self::Fpv => 0x10,
            Self::HeadLock => 0x11,
            Self::HeadFollow => 0x12,
            Self::Orthoview => 0x13,
            Self::EulerControl => 0x14,
            Self::GazeGuide(_) => 0x15,
            Self::GazeLock => 0x16,
            Self::Track(_) => 0x17,
            Self::ClickToAim(_) => 0x1A,
            Self::Shutter(_) => 0x20,
            Self::Record(_) => 0x21,
            Self::ZoomIn(_) => 0x22,
            Self::ZoomOut(_) => 0x23,
            Self::ZoomStop(_) => 0x24,
            Self::ZoomTo(_) => 0x25,
            Self::Focus => 0x26,
            Self::Palette(_) => 0x2A,
            Self::NightVision(_) => 0x2B,
            Self::Osd(_) => 0x73,
            Self::Pip(_) => 0x74,
            Self::Lighting(_) => 0x80,
            Self::Ranging(_) => 0x81,
            Self::Unknown { order, .. } => *order,
        }
    }

    /// The defined order, or `None` for [`Command::Unknown`].
    pub const fn known_order(&self) -> Option<Order> {
        Order::from_raw(self.order())
    }

    /// The spec's name of the command, or `None` for an undefined order.
    pub const fn name(&self) -> Option<&'static str> {
        match self.known_order() {
            Some(order) => Some(order.name()),
            None => None,
        }
    }

    /// Checks what encode checks: parameter ranges and enums, and that an unknown order is
    /// really undefined. Errors are [`Error::InvalidValue`].
    pub fn validate(&self) -> Result<(), Error> {
        self.checked_params_len().map(|_| ())
    }

    /// [`Command::validate`], and then the number of parameter bytes: the order's size, or an
    /// unknown order's payload length. One match for both, which encode takes before it
    /// writes anything.
    #[inline]
    pub(crate) fn checked_params_len(&self) -> Result<usize, Error> {
        match self {
            Self::Null => Ok(0),
            Self::Calibration => Ok(0),
            Self::Neutral => Ok(0),
            Self::Fpv => Ok(0),
            Self::HeadLock => Ok(0),
            Self::HeadFollow => Ok(0),
            Self::Orthoview => Ok(0),
            Self::EulerControl => Ok(0),
            Self::GazeGuide(p) => p.check(Error::InvalidValue).map(|()| 12),
            Self::GazeLock => Ok(0),
            Self::Track(p) => p.check(Error::InvalidValue).map(|()| 10),
            Self::ClickToAim(p) => p.check(Error::InvalidValue).map(|()| 5),
            Self::Shutter(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Record(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomIn(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomOut(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomStop(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomTo(p) => p.check(Error::InvalidValue).map(|()| 3),
            Self::Focus => Ok(1),
            Self::Palette(p) => p.check(Error::InvalidValue).map(|()| 2),
            Self::NightVision(p) => p.check(Error::InvalidValue).map(|()| 2),
            Self::Osd(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Pip(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Lighting(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Ranging(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Unknown { order, payload } => match Order::from_raw(*order) {
                Some(_) => Err(Error::InvalidValue(Invalid {
                    field: "order",
                    value: i64::from(*order),
                    reason: Reason::DefinedOrder,
                })),
                None => Ok(payload.len()),
            },
        }
    }

    /// Writes the parameter bytes (constant bytes included) into `out`, which the caller has
    /// validated the command for and sized to at least [`Command::checked_params_len`]; nothing is
    /// written past the end of `out`.
    #[inline]
    pub(crate) fn write_params(&self, out: &mut [u8]) {
        match self {
            Self::GazeGuide(p) => p.write(out),
            Self::Track(p) => p.write(out),
            Self::ClickToAim(p) => p.write(out),
            Self::Shutter(p) => p.write(out),
            Self::Record(p) => p.write(out),
            Self::ZoomIn(p) => p.write(out),
            Self::ZoomOut(p) => p.write(out),
            Self::ZoomStop(p) => p.write(out),
            Self::ZoomTo(p) => p.write(out),
            Self::Focus => {
                put(out, 0, &0x01u8.to_le_bytes());
            }
            Self::Palette(p) => p.write(out),
            Self::NightVision(p) => p.write(out),
            Self::Osd(p) => p.write(out),
            Self::Pip(p) => p.write(out),
            Self::Lighting(p) => p.write(out),
            Self::Ranging(p) => p.write(out),
            Self::Unknown { payload, .. } => put(out, 0, payload.as_slice()),
            _ => {}
        }
    }

    /// The command of `order` from its parameter bytes, handed to `wrap` (which builds the
    /// packet around it); [`Error::BadParams`] if they do not fit: the order's size first,
    /// then its constant bytes, then its ranges and enums. One match on the raw order byte,
    /// every arm knowing its size.
    ///
    /// An unknown order returns from its own arm: gathered with the others into one
    /// `Command`, its [`Payload`] would make the value as large as that, built on the stack
    /// and copied whole into the packet (issue 18: that copy was a tenth of decode). The
    /// defined orders' commands are a few bytes, which stay in registers.
    #[inline(always)]
    pub(crate) fn read_params<R>(
        order: u8,
        p: &[u8],
        wrap: impl FnOnce(Self) -> R,
    ) -> Result<R, Error> {
        let command = match order {
            0x00 => {
                if !p.is_empty() {
                    return Err(bad_size("null", p.len(), 0));
                }
                Self::Null
            }
            0x01 => {
                if !p.is_empty() {
                    return Err(bad_size("calibration", p.len(), 0));
                }
                Self::Calibration
            }
            0x03 => {
                if !p.is_empty() {
                    return Err(bad_size("neutral", p.len(), 0));
                }
                Self::Neutral
            }
            0x10 => {
                if !p.is_empty() {
                    return Err(bad_size("fpv", p.len(), 0));
                }
                Self::Fpv
            }
            0x11 => {
                if !p.is_empty() {
                    return Err(bad_size("head_lock", p.len(), 0));
                }
                Self::HeadLock
            }
            0x12 => {
                if !p.is_empty() {
                    return Err(bad_size("head_follow", p.len(), 0));
                }
                Self::HeadFollow
            }
            0x13 => {
                if !p.is_empty() {
                    return Err(bad_size("orthoview", p.len(), 0));
                }
                Self::Orthoview
            }
            0x14 => {
                if !p.is_empty() {
                    return Err(bad_size("euler_control", p.len(), 0));
                }
                Self::EulerControl
            }
            0x15 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 12]>::try_from(p) else {
                    return Err(bad_size("gaze_guide", p.len(), 12));
                };
                Self::GazeGuide(GazeGuide::read(p)?)
            }
            0x16 => {
                if !p.is_empty() {
                    return Err(bad_size("gaze_lock", p.len(), 0));
                }
                Self::GazeLock
            }
            0x17 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 10]>::try_from(p) else {
                    return Err(bad_size("track", p.len(), 10));
                };
                Self::Track(Track::read(p)?)
            }
            0x1A => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 5]>::try_from(p) else {
                    return Err(bad_size("click_to_aim", p.len(), 5));
                };
                Self::ClickToAim(ClickToAim::read(p)?)
            }
            0x20 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("shutter", p.len(), 1));
                };
                Self::Shutter(Shutter::read(p)?)
            }
            0x21 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("record", p.len(), 1));
                };
                Self::Record(Record::read(p)?)
            }
            0x22 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("zoom_in", p.len(), 1));
                };
                Self::ZoomIn(ZoomIn::read(p)?)
            }
            0x23 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("zoom_out", p.len(), 1));
                };
                Self::ZoomOut(ZoomOut::read(p)?)
            }
            0x24 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("zoom_stop", p.len(), 1));
                };
                Self::ZoomStop(ZoomStop::read(p)?)
            }
            0x25 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 3]>::try_from(p) else {
                    return Err(bad_size("zoom_to", p.len(), 3));
                };
                Self::ZoomTo(ZoomTo::read(p)?)
            }
            0x26 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("focus", p.len(), 1));
                };
                let raw = u8::from_le_bytes(take(p, 0));
                if raw != 0x01 {
                    return Err(Error::BadParams(Invalid {
                        field: "focus[0]",
                        value: i64::from(raw),
                        reason: Reason::WrongConstant(0x01),
                    }));
                }

                Self::Focus
            }
            0x2A => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 2]>::try_from(p) else {
                    return Err(bad_size("palette", p.len(), 2));
                };
                Self::Palette(Palette::read(p)?)
            }
            0x2B => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 2]>::try_from(p) else {
                    return Err(bad_size("night_vision", p.len(), 2));
                };
                Self::NightVision(NightVision::read(p)?)
            }
            0x73 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("osd", p.len(), 1));
                };
                Self::Osd(Osd::read(p)?)
            }
            0x74 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("pip", p.len(), 1));
                };
                Self::Pip(Pip::read(p)?)
            }
            0x80 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("lighting", p.len(), 1));
                };
                Self::Lighting(Lighting::read(p)?)
            }
            0x81 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("ranging", p.len(), 1));
                };
                Self::Ranging(Ranging::read(p)?)
            }
            _ => {
                let payload = Payload::from_slice(p)
                    .map_err(|_| bad_size("payload", p.len(), MAX_PAYLOAD))?;
                return Ok(wrap(Self::Unknown { order, payload }));
            }
        };
        Ok(wrap(command))
    }
}

/// The GCU's answer to an order: the order byte and its execution state.
///
/// ```
/// use xfgcu::v0_1::{ExecutionState, Feedback, Order};
/// let fb = Feedback::new(Order::Shutter, Some(0));
/// assert_eq!(fb.order(), 0x20);
/// assert_eq!(fb.execution_state(), Some(ExecutionState::Success));
/// assert_eq!(Feedback::new(Order::Null, None).state(), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Feedback {
    /// An order the spec defines, and the execution state byte if the GCU sent one.
    Known {
        /// The order.
        order: Order,
        /// Byte 70, or `None` when the packet has no execution state.
        state: Option<u8>,
    },
    /// An order the spec does not define, and the bytes after it.
    Unknown {
        /// The order byte; not one of [`Order::ALL`].
        order: u8,
        /// Bytes 70..S-3.
        raw: Payload,
    },
}

impl Default for Feedback {
    /// The null order without execution state.
    fn default() -> Self {
        Self::Known {
            order: Order::Null,
            state: None,
        }
    }
}

impl Feedback {
    /// The feedback of a defined order.
    pub const fn new(order: Order, state: Option<u8>) -> Self {
        Self::Known { order, state }
    }

    /// The order byte.
    pub const fn order(&self) -> u8 {
        match self {
            Self::Known { order, .. } => order.raw(),
            Self::Unknown { order, .. } => *order,
        }
    }

    /// The execution state byte, or `None` (none sent, or an undefined order).
    pub const fn state(&self) -> Option<u8> {
        match self {
            Self::Known { state, .. } => *state,
            Self::Unknown { .. } => None,
        }
    }

    /// What the execution state means, or `None` when there is none.
    pub const fn execution_state(&self) -> Option<ExecutionState> {
        match self {
            Self::Known {
                order,
                state: Some(raw),
            } => Some(order.execution_state(*raw)),
            _ => None,
        }
    }

    /// The spec's name of the order, or `None` for an undefined order.
    pub const fn command_name(&self) -> Option<&'static str> {
        match self {
            Self::Known { order, .. } => Some(order.name()),
            Self::Unknown { .. } => None,
        }
    }

    /// The NN mask of the cameras that failed; empty unless the state is one.
    pub const fn failed_cameras(&self) -> CameraMask {
        match self.execution_state() {
            Some(ExecutionState::FailedCameras(mask)) => mask,
            _ => CameraMask::NONE,
        }
    }

    /// Checks what encode checks: no execution state for an order that has none, and that
    /// an unknown order is really undefined. Errors are [`Error::InvalidValue`].
    pub fn validate(&self) -> Result<(), Error> {
        match self {
            Self::Known {
                order,
                state: Some(raw),
            } if !order.has_state() => Err(Error::InvalidValue(Invalid {
                field: "state",
                value: i64::from(*raw),
                reason: Reason::NoExecutionState,
            })),
            Self::Unknown { order, .. } if Order::from_raw(*order).is_some() => {
                Err(Error::InvalidValue(Invalid {
                    field: "order",
                    value: i64::from(*order),
                    reason: Reason::DefinedOrder,
                }))
            }
            _ => Ok(()),
        }
    }

    /// The number of bytes after the order byte: 1 with an execution state, or an unknown
    /// order's payload length.
    pub(crate) fn payload_len(&self) -> usize {
        match self {
            Self::Known { state, .. } => usize::from(state.is_some()),
            Self::Unknown { raw, .. } => raw.len(),
        }
    }

    /// Writes the bytes after the order byte into `out` (validated, and sized to at least
    /// [`Feedback::payload_len`]); nothing is written past the end of `out`.
    pub(crate) fn write_payload(&self, out: &mut [u8]) {
        match self {
            Self::Known {
                state: Some(raw), ..
            } => put(out, 0, &[*raw]),
            Self::Known { state: None, .. } => {}
            Self::Unknown { raw, .. } => put(out, 0, raw.as_slice()),
        }
    }

    /// The feedback of `order` from the bytes after it, handed to `wrap` (which builds the
    /// packet around it); [`Error::BadParams`] if they do not fit. Each arm builds its own
    /// result, as in [`Command::read_params`].
    #[inline(always)]
    pub(crate) fn read_payload<R>(
        order: u8,
        p: &[u8],
        wrap: impl FnOnce(Self) -> R,
    ) -> Result<R, Error> {
        let Some(known) = Order::from_raw(order) else {
            let raw = Payload::from_slice(p).map_err(|_| bad_size("raw", p.len(), MAX_PAYLOAD))?;
            return Ok(wrap(Self::Unknown { order, raw }));
        };
        match p {
            [] => Ok(wrap(Self::Known {
                order: known,
                state: None,
            })),
            [raw] if known.has_state() => Ok(wrap(Self::Known {
                order: known,
                state: Some(*raw),
            })),
            _ => Err(bad_size(
                known.name(),
                p.len(),
                usize::from(known.has_state()),
            )),
        }
    }
}
