//! Commands (host order byte 69 and parameters) and feedback (GCU order and
//! execution state).
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Each command with named parameters has a struct; constant parameter bytes are written
//! and checked by the codec and have no field. Parameter values are checked on both encode
//! ([`Error::InvalidValue`]) and decode ([`Error::BadParams`]). An order the spec does not
//! define is kept as [`Command::Unknown`] / [`Feedback::Unknown`] with its bytes.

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
    /// 0x06: OSD coordinate
    OsdCoordinate = 0x06,
    /// 0x07: Image auto reverse
    ImageReverse = 0x07,
    /// 0x08: Time zone
    TimeZone = 0x08,
    /// 0x10: Angle control
    AngleControl = 0x10,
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
    /// 0x1C: FPV
    Fpv = 0x1C,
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
    /// 0x30: Area temperature measurement
    AreaTemp = 0x30,
    /// 0x31: Temperature alert
    TempAlert = 0x31,
    /// 0x32: Isotherm
    Isotherm = 0x32,
    /// 0x33: Spot temperature measurement
    SpotTemp = 0x33,
    /// 0x73: OSD
    Osd = 0x73,
    /// 0x74: Pic-in-pic
    Pip = 0x74,
    /// 0x75: Target detection
    Detection = 0x75,
    /// 0x76: Zoom camera digital zoom
    DigitalZoom = 0x76,
    /// 0x80: Lighting
    Lighting = 0x80,
    /// 0x81: Continuous ranging
    Ranging = 0x81,
}

impl Order {
    /// Every defined order, by code.
    pub const ALL: [Self; 35] = [
        Self::Null,
        Self::Calibration,
        Self::Neutral,
        Self::OsdCoordinate,
        Self::ImageReverse,
        Self::TimeZone,
        Self::AngleControl,
        Self::HeadLock,
        Self::HeadFollow,
        Self::Orthoview,
        Self::EulerControl,
        Self::GazeGuide,
        Self::GazeLock,
        Self::Track,
        Self::ClickToAim,
        Self::Fpv,
        Self::Shutter,
        Self::Record,
        Self::ZoomIn,
        Self::ZoomOut,
        Self::ZoomStop,
        Self::ZoomTo,
        Self::Focus,
        Self::Palette,
        Self::NightVision,
        Self::AreaTemp,
        Self::TempAlert,
        Self::Isotherm,
        Self::SpotTemp,
        Self::Osd,
        Self::Pip,
        Self::Detection,
        Self::DigitalZoom,
        Self::Lighting,
        Self::Ranging,
    ];

    /// The order of a raw code, or `None` when the spec does not define it.
    pub const fn from_raw(raw: u8) -> Option<Self> {
        match raw {
            0x00 => Some(Self::Null),
            0x01 => Some(Self::Calibration),
            0x03 => Some(Self::Neutral),
            0x06 => Some(Self::OsdCoordinate),
            0x07 => Some(Self::ImageReverse),
            0x08 => Some(Self::TimeZone),
            0x10 => Some(Self::AngleControl),
            0x11 => Some(Self::HeadLock),
            0x12 => Some(Self::HeadFollow),
            0x13 => Some(Self::Orthoview),
            0x14 => Some(Self::EulerControl),
            0x15 => Some(Self::GazeGuide),
            0x16 => Some(Self::GazeLock),
            0x17 => Some(Self::Track),
            0x1A => Some(Self::ClickToAim),
            0x1C => Some(Self::Fpv),
            0x20 => Some(Self::Shutter),
            0x21 => Some(Self::Record),
            0x22 => Some(Self::ZoomIn),
            0x23 => Some(Self::ZoomOut),
            0x24 => Some(Self::ZoomStop),
            0x25 => Some(Self::ZoomTo),
            0x26 => Some(Self::Focus),
            0x2A => Some(Self::Palette),
            0x2B => Some(Self::NightVision),
            0x30 => Some(Self::AreaTemp),
            0x31 => Some(Self::TempAlert),
            0x32 => Some(Self::Isotherm),
            0x33 => Some(Self::SpotTemp),
            0x73 => Some(Self::Osd),
            0x74 => Some(Self::Pip),
            0x75 => Some(Self::Detection),
            0x76 => Some(Self::DigitalZoom),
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
            Self::OsdCoordinate => "osd_coordinate",
            Self::ImageReverse => "image_reverse",
            Self::TimeZone => "time_zone",
            Self::AngleControl => "angle_control",
            Self::HeadLock => "head_lock",
            Self::HeadFollow => "head_follow",
            Self::Orthoview => "orthoview",
            Self::EulerControl => "euler_control",
            Self::GazeGuide => "gaze_guide",
            Self::GazeLock => "gaze_lock",
            Self::Track => "track",
            Self::ClickToAim => "click_to_aim",
            Self::Fpv => "fpv",
            Self::Shutter => "shutter",
            Self::Record => "record",
            Self::ZoomIn => "zoom_in",
            Self::ZoomOut => "zoom_out",
            Self::ZoomStop => "zoom_stop",
            Self::ZoomTo => "zoom_to",
            Self::Focus => "focus",
            Self::Palette => "palette",
            Self::NightVision => "night_vision",
            Self::AreaTemp => "area_temp",
            Self::TempAlert => "temp_alert",
            Self::Isotherm => "isotherm",
            Self::SpotTemp => "spot_temp",
            Self::Osd => "osd",
            Self::Pip => "pip",
            Self::Detection => "detection",
            Self::DigitalZoom => "digital_zoom",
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
            Self::OsdCoordinate => "OSD coordinate",
            Self::ImageReverse => "Image auto reverse",
            Self::TimeZone => "Time zone",
            Self::AngleControl => "Angle control",
            Self::HeadLock => "Head lock",
            Self::HeadFollow => "Head follow",
            Self::Orthoview => "Orthoview",
            Self::EulerControl => "Euler angle control",
            Self::GazeGuide => "Gaze (geo-coordinates guide)",
            Self::GazeLock => "Gaze (geo-target lock)",
            Self::Track => "Track",
            Self::ClickToAim => "Click to aim",
            Self::Fpv => "FPV",
            Self::Shutter => "Shutter",
            Self::Record => "Start/stop recording",
            Self::ZoomIn => "Zoom in continuously",
            Self::ZoomOut => "Zoom out continuously",
            Self::ZoomStop => "Zoom stop",
            Self::ZoomTo => "Zoom to specified rate",
            Self::Focus => "Focus",
            Self::Palette => "Palette",
            Self::NightVision => "Night vision",
            Self::AreaTemp => "Area temperature measurement",
            Self::TempAlert => "Temperature alert",
            Self::Isotherm => "Isotherm",
            Self::SpotTemp => "Spot temperature measurement",
            Self::Osd => "OSD",
            Self::Pip => "Pic-in-pic",
            Self::Detection => "Target detection",
            Self::DigitalZoom => "Zoom camera digital zoom",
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
            Self::OsdCoordinate => 0x9D84AFD0,
            Self::ImageReverse => 0x0A2000C9,
            Self::TimeZone => 0xBDED6B0A,
            Self::AngleControl => 0x5AB70B82,
            Self::HeadLock => 0x6E008E48,
            Self::HeadFollow => 0x497CCA24,
            Self::Orthoview => 0x627CE0CE,
            Self::EulerControl => 0xCA9FA60C,
            Self::GazeGuide => 0x0609D876,
            Self::GazeLock => 0x09F617E4,
            Self::Track => 0xE533B78C,
            Self::ClickToAim => 0x7A0A3E2C,
            Self::Fpv => 0x5CD077B4,
            Self::Shutter => 0xD5BB766A,
            Self::Record => 0xE4EB9319,
            Self::ZoomIn => 0xA3E4A43F,
            Self::ZoomOut => 0x62E6AEFF,
            Self::ZoomStop => 0xF16002E6,
            Self::ZoomTo => 0xA8C13C61,
            Self::Focus => 0x8A777CCC,
            Self::Palette => 0x765A2D33,
            Self::NightVision => 0xD699584D,
            Self::AreaTemp => 0xB9515C22,
            Self::TempAlert => 0x4A47C3E1,
            Self::Isotherm => 0x6036B880,
            Self::SpotTemp => 0x81298818,
            Self::Osd => 0xB9FA7FB5,
            Self::Pip => 0xEE9220F6,
            Self::Detection => 0x17C901CB,
            Self::DigitalZoom => 0xD1BE3FBA,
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
            Self::OsdCoordinate => 1,
            Self::ImageReverse => 1,
            Self::TimeZone => 1,
            Self::AngleControl => 0,
            Self::HeadLock => 0,
            Self::HeadFollow => 0,
            Self::Orthoview => 0,
            Self::EulerControl => 0,
            Self::GazeGuide => 12,
            Self::GazeLock => 0,
            Self::Track => 10,
            Self::ClickToAim => 5,
            Self::Fpv => 0,
            Self::Shutter => 1,
            Self::Record => 1,
            Self::ZoomIn => 1,
            Self::ZoomOut => 1,
            Self::ZoomStop => 1,
            Self::ZoomTo => 3,
            Self::Focus => 1,
            Self::Palette => 2,
            Self::NightVision => 2,
            Self::AreaTemp => 10,
            Self::TempAlert => 6,
            Self::Isotherm => 6,
            Self::SpotTemp => 6,
            Self::Osd => 1,
            Self::Pip => 1,
            Self::Detection => 1,
            Self::DigitalZoom => 1,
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
            Self::OsdCoordinate => true,
            Self::ImageReverse => true,
            Self::TimeZone => true,
            Self::AngleControl => true,
            Self::HeadLock => true,
            Self::HeadFollow => true,
            Self::Orthoview => true,
            Self::EulerControl => true,
            Self::GazeGuide => true,
            Self::GazeLock => true,
            Self::Track => true,
            Self::ClickToAim => true,
            Self::Fpv => true,
            Self::Shutter => true,
            Self::Record => true,
            Self::ZoomIn => true,
            Self::ZoomOut => true,
            Self::ZoomStop => true,
            Self::ZoomTo => true,
            Self::Focus => true,
            Self::Palette => true,
            Self::NightVision => true,
            Self::AreaTemp => true,
            Self::TempAlert => true,
            Self::Isotherm => true,
            Self::SpotTemp => true,
            Self::Osd => true,
            Self::Pip => true,
            Self::Detection => true,
            Self::DigitalZoom => true,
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
    /// use xfgcu::v0_2::{CameraMask, ExecutionState, Order};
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
            Self::OsdCoordinate => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::ImageReverse => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::TimeZone => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::AngleControl => match raw {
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
            Self::Fpv => match raw {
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
            Self::AreaTemp => match raw {
                0x00 => ExecutionState::Success,
                0x02 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::TempAlert => match raw {
                0x00 => ExecutionState::Success,
                0x02 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::Isotherm => match raw {
                0x00 => ExecutionState::Success,
                0x02 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::SpotTemp => match raw {
                0x00 => ExecutionState::Success,
                0x02 => ExecutionState::Fail,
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
            Self::Detection => match raw {
                0x00 => ExecutionState::Success,
                0x01 => ExecutionState::Fail,
                other => ExecutionState::Other(other),
            },
            Self::DigitalZoom => match raw {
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

/// Gaze (geo-coordinates guide) (order 0x15): the parameters.
///
/// The pod constantly aims at the given geo-coordinate point while the control values are 0
/// or invalid; when they are valid and not 0 it switches to gaze (geo-target lock). Needs
/// valid carrier INS data.
///
/// See erratum E-GAZE-GUIDE-CONTROL-VALUES.
///
/// Parameter bytes: 12.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GazeGuide {
    /// s32, resolution 1e-07 deg. Longitude of the point of interest (PP PP PP PP)
    pub lon: i32,
    /// s32, resolution 1e-07 deg. Latitude of the point of interest (QQ QQ QQ QQ)
    pub lat: i32,
    /// s32, resolution 0.001 m. Altitude of the point of interest, 1 mm (RR RR RR RR)
    pub alt: i32,
}

impl GazeGuide {
    /// The order of this command.
    pub const ORDER: Order = Order::GazeGuide;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.lon.to_le_bytes());
        put(out, 4, &self.lat.to_le_bytes());
        put(out, 8, &self.alt.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 12]) -> Result<Self, Error> {
        let value = Self {
            lon: i32::from_le_bytes(take(p, 0)),
            lat: i32::from_le_bytes(take(p, 4)),
            alt: i32::from_le_bytes(take(p, 8)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }

    /// `lon` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::GazeGuide::default();
    /// x.lon = 123456789;
    /// assert_eq!(x.lon_deg(), 12.3456789);
    /// x.set_lon_deg(12.3456789).unwrap();
    /// assert_eq!(x.lon, 123456789);
    /// ```
    pub fn lon_deg(&self) -> f64 {
        f64::from(self.lon) / 10000000.0
    }

    /// Sets `lon` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_lon_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.lon = crate::wire::round_to(scaled, "gaze_guide.lon")?;
        Ok(())
    }

    /// `lat` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::GazeGuide::default();
    /// x.lat = 123456789;
    /// assert_eq!(x.lat_deg(), 12.3456789);
    /// x.set_lat_deg(12.3456789).unwrap();
    /// assert_eq!(x.lat, 123456789);
    /// ```
    pub fn lat_deg(&self) -> f64 {
        f64::from(self.lat) / 10000000.0
    }

    /// Sets `lat` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_lat_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.lat = crate::wire::round_to(scaled, "gaze_guide.lat")?;
        Ok(())
    }

    /// `alt` in m (raw / 1000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::GazeGuide::default();
    /// x.alt = 123456789;
    /// assert_eq!(x.alt_m(), 123456.789);
    /// x.set_alt_m(123456.789).unwrap();
    /// assert_eq!(x.alt, 123456789);
    /// ```
    pub fn alt_m(&self) -> f64 {
        f64::from(self.alt) / 1000.0
    }

    /// Sets `alt` from m, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_alt_m(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 1000.0;
        self.alt = crate::wire::round_to(scaled, "gaze_guide.alt")?;
        Ok(())
    }
}

impl From<GazeGuide> for Command {
    fn from(params: GazeGuide) -> Self {
        Self::GazeGuide(params)
    }
}

/// Track (order 0x17): the parameters.
///
/// Realised by the pod's built-in image processing unit. Screen coordinates: origin
/// top-left, X rightwards, Y downwards; the screen spans \[0,0\]..\[10000,10000\].
///
/// Parameter bytes: 10, constant byte 0 = 0x01.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Track {
    /// u8. TT
    pub action: TrackAction,
    /// u16, range \[0, 10000\]. Target frame top-left corner, horizontal
    pub x0: u16,
    /// u16, range \[0, 10000\]. Target frame top-left corner, vertical
    pub y0: u16,
    /// u16, range \[0, 10000\]. Target frame lower-right corner, horizontal
    pub x1: u16,
    /// u16, range \[0, 10000\]. Target frame lower-right corner, vertical
    pub y1: u16,
}

impl Track {
    /// The order of this command.
    pub const ORDER: Order = Order::Track;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.action.is_known() {
            return Err(wrap(Invalid {
                field: "track.action",
                value: i64::from(self.action.raw()),
                reason: Reason::NotAMember,
            }));
        }
        if !matches!(self.x0, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range("track.x0", i64::from(self.x0))));
        }
        if !matches!(self.y0, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range("track.y0", i64::from(self.y0))));
        }
        if !matches!(self.x1, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range("track.x1", i64::from(self.x1))));
        }
        if !matches!(self.y1, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range("track.y1", i64::from(self.y1))));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x01u8.to_le_bytes());
        put(out, 1, &self.action.raw().to_le_bytes());
        put(out, 2, &self.x0.to_le_bytes());
        put(out, 4, &self.y0.to_le_bytes());
        put(out, 6, &self.x1.to_le_bytes());
        put(out, 8, &self.y1.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 10]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x01 {
            return Err(Error::BadParams(Invalid {
                field: "track[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x01),
            }));
        }

        let value = Self {
            action: TrackAction::from_raw(u8::from_le_bytes(take(p, 1))),
            x0: u16::from_le_bytes(take(p, 2)),
            y0: u16::from_le_bytes(take(p, 4)),
            x1: u16::from_le_bytes(take(p, 6)),
            y1: u16::from_le_bytes(take(p, 8)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Track> for Command {
    fn from(params: Track) -> Self {
        Self::Track(params)
    }
}

/// Click to aim (order 0x1A): the parameters.
///
/// Aims at the given screen point, then switches to head lock. The control values should be
/// invalid while this command is in progress.
///
/// Parameter bytes: 5, constant byte 0 = 0x01.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ClickToAim {
    /// u16, range \[0, 10000\]. Target, horizontal screen coordinate
    pub x: u16,
    /// u16, range \[0, 10000\]. Target, vertical screen coordinate
    pub y: u16,
}

impl ClickToAim {
    /// The order of this command.
    pub const ORDER: Order = Order::ClickToAim;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.x, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "click_to_aim.x",
                i64::from(self.x),
            )));
        }
        if !matches!(self.y, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "click_to_aim.y",
                i64::from(self.y),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x01u8.to_le_bytes());
        put(out, 1, &self.x.to_le_bytes());
        put(out, 3, &self.y.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 5]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x01 {
            return Err(Error::BadParams(Invalid {
                field: "click_to_aim[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x01),
            }));
        }

        let value = Self {
            x: u16::from_le_bytes(take(p, 1)),
            y: u16::from_le_bytes(take(p, 3)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ClickToAim> for Command {
    fn from(params: ClickToAim) -> Self {
        Self::ClickToAim(params)
    }
}

/// OSD coordinate (order 0x06): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct OsdCoordinate {
    /// u8.
    pub coord: OsdCoordSource,
}

impl OsdCoordinate {
    /// The order of this command.
    pub const ORDER: Order = Order::OsdCoordinate;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.coord.is_known() {
            return Err(wrap(Invalid {
                field: "osd_coordinate.coord",
                value: i64::from(self.coord.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.coord.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            coord: OsdCoordSource::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<OsdCoordinate> for Command {
    fn from(params: OsdCoordinate) -> Self {
        Self::OsdCoordinate(params)
    }
}

/// Image auto reverse (order 0x07): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ImageReverse {
    /// u8.
    pub reverse: ImageReverseMode,
}

impl ImageReverse {
    /// The order of this command.
    pub const ORDER: Order = Order::ImageReverse;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.reverse.is_known() {
            return Err(wrap(Invalid {
                field: "image_reverse.reverse",
                value: i64::from(self.reverse.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.reverse.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            reverse: ImageReverseMode::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ImageReverse> for Command {
    fn from(params: ImageReverse) -> Self {
        Self::ImageReverse(params)
    }
}

/// Time zone (order 0x08): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct TimeZone {
    /// s8. Hours from UTC (TT: S8)
    pub zone: i8,
}

impl TimeZone {
    /// The order of this command.
    pub const ORDER: Order = Order::TimeZone;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.zone.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            zone: i8::from_le_bytes(take(p, 0)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<TimeZone> for Command {
    fn from(params: TimeZone) -> Self {
        Self::TimeZone(params)
    }
}

/// Shutter (order 0x20): the parameters.
///
/// See erratum E-SHUTTER-RECORD-PARAM.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Shutter {
    /// u8, camera mask. KK: cameras to operate (the cell is illegible, see
    /// E-SHUTTER-RECORD-PARAM)
    pub cameras: CameraMask,
}

impl Shutter {
    /// The order of this command.
    pub const ORDER: Order = Order::Shutter;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Shutter> for Command {
    fn from(params: Shutter) -> Self {
        Self::Shutter(params)
    }
}

/// Start/stop recording (order 0x21): the parameters.
///
/// Starts or stops recording (the document's title is 'Start/stop recording'; whether the
/// pod toggles or reads the byte as start/stop is open, see E-SHUTTER-RECORD-PARAM).
///
/// See erratum E-SHUTTER-RECORD-PARAM.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Record {
    /// u8, camera mask. KK: cameras to operate (the cell is illegible, see
    /// E-SHUTTER-RECORD-PARAM)
    pub cameras: CameraMask,
}

impl Record {
    /// The order of this command.
    pub const ORDER: Order = Order::Record;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Record> for Command {
    fn from(params: Record) -> Self {
        Self::Record(params)
    }
}

/// Zoom in continuously (order 0x22): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ZoomIn {
    /// u8, camera mask. KK: cameras to operate
    pub cameras: CameraMask,
}

impl ZoomIn {
    /// The order of this command.
    pub const ORDER: Order = Order::ZoomIn;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ZoomIn> for Command {
    fn from(params: ZoomIn) -> Self {
        Self::ZoomIn(params)
    }
}

/// Zoom out continuously (order 0x23): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ZoomOut {
    /// u8, camera mask. KK: cameras to operate
    pub cameras: CameraMask,
}

impl ZoomOut {
    /// The order of this command.
    pub const ORDER: Order = Order::ZoomOut;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ZoomOut> for Command {
    fn from(params: ZoomOut) -> Self {
        Self::ZoomOut(params)
    }
}

/// Zoom stop (order 0x24): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ZoomStop {
    /// u8, camera mask. KK: cameras to operate
    pub cameras: CameraMask,
}

impl ZoomStop {
    /// The order of this command.
    pub const ORDER: Order = Order::ZoomStop;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ZoomStop> for Command {
    fn from(params: ZoomStop) -> Self {
        Self::ZoomStop(params)
    }
}

/// Zoom to specified rate (order 0x25): the parameters.
///
/// A negative ZZ is the desired zoom rate, resolution 0.1x (-10 is 1x, -150 is 15x). A
/// positive ZZ is the desired fraction of the zoom range: 1 is the minimum rate, 10000 the
/// maximum (on a 30x camera -10 and 1 give 1x, -150 and 5000 give 15x, -300 and 10000 give
/// 30x). The attainable maximum depends on the product.
///
/// Parameter bytes: 3.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct ZoomTo {
    /// u8, camera mask. KK: cameras to operate
    pub cameras: CameraMask,
    /// s16, range \[-32768, -10\] or \[1, 10000\]. ZZ: negative = rate in 0.1x;
    /// positive = ratio of the zoom range
    pub zoom: i16,
}

impl ZoomTo {
    /// The order of this command.
    pub const ORDER: Order = Order::ZoomTo;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.zoom, -32_768..=-10 | 1..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "zoom_to.zoom",
                i64::from(self.zoom),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.cameras.0.to_le_bytes());
        put(out, 1, &self.zoom.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 3]) -> Result<Self, Error> {
        let value = Self {
            cameras: CameraMask(u8::from_le_bytes(take(p, 0))),
            zoom: i16::from_le_bytes(take(p, 1)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<ZoomTo> for Command {
    fn from(params: ZoomTo) -> Self {
        Self::ZoomTo(params)
    }
}

/// Palette (order 0x2A): the parameters.
///
/// The leading 0x02 and the fail state 0x02 read as the camera-2 (thermal) mask.
///
/// Parameter bytes: 2, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Palette {
    /// u8, range \[0, 10\]. TT: desired palette mode; 0x00 - next palette option
    pub palette: u8,
}

impl Palette {
    /// The order of this command.
    pub const ORDER: Order = Order::Palette;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.palette, 0..=10) {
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

/// Night vision (order 0x2B): the parameters.
///
/// Parameter bytes: 2, constant byte 0 = 0x01.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct NightVision {
    /// u8.
    pub mode: NightVisionMode,
}

impl NightVision {
    /// The order of this command.
    pub const ORDER: Order = Order::NightVision;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.mode.is_known() {
            return Err(wrap(Invalid {
                field: "night_vision.mode",
                value: i64::from(self.mode.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x01u8.to_le_bytes());
        put(out, 1, &self.mode.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 2]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x01 {
            return Err(Error::BadParams(Invalid {
                field: "night_vision[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x01),
            }));
        }

        let value = Self {
            mode: NightVisionMode::from_raw(u8::from_le_bytes(take(p, 1))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<NightVision> for Command {
    fn from(params: NightVision) -> Self {
        Self::NightVision(params)
    }
}

/// Area temperature measurement (order 0x30): the parameters.
///
/// Measurement area corners in screen coordinates (origin top-left, X rightwards, Y
/// downwards, \[0,0\]..\[10000,10000\]).
///
/// Parameter bytes: 10, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct AreaTemp {
    /// u8. TT: area temperature measurement off/on
    pub action: OnOff,
    /// u16, range \[0, 10000\]. Top-left corner, horizontal
    pub x0: u16,
    /// u16, range \[0, 10000\]. Top-left corner, vertical
    pub y0: u16,
    /// u16, range \[0, 10000\]. Lower-right corner, horizontal
    pub x1: u16,
    /// u16, range \[0, 10000\]. Lower-right corner, vertical
    pub y1: u16,
}

impl AreaTemp {
    /// The order of this command.
    pub const ORDER: Order = Order::AreaTemp;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.action.is_known() {
            return Err(wrap(Invalid {
                field: "area_temp.action",
                value: i64::from(self.action.raw()),
                reason: Reason::NotAMember,
            }));
        }
        if !matches!(self.x0, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "area_temp.x0",
                i64::from(self.x0),
            )));
        }
        if !matches!(self.y0, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "area_temp.y0",
                i64::from(self.y0),
            )));
        }
        if !matches!(self.x1, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "area_temp.x1",
                i64::from(self.x1),
            )));
        }
        if !matches!(self.y1, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "area_temp.y1",
                i64::from(self.y1),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x02u8.to_le_bytes());
        put(out, 1, &self.action.raw().to_le_bytes());
        put(out, 2, &self.x0.to_le_bytes());
        put(out, 4, &self.y0.to_le_bytes());
        put(out, 6, &self.x1.to_le_bytes());
        put(out, 8, &self.y1.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 10]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x02 {
            return Err(Error::BadParams(Invalid {
                field: "area_temp[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x02),
            }));
        }

        let value = Self {
            action: OnOff::from_raw(u8::from_le_bytes(take(p, 1))),
            x0: u16::from_le_bytes(take(p, 2)),
            y0: u16::from_le_bytes(take(p, 4)),
            x1: u16::from_le_bytes(take(p, 6)),
            y1: u16::from_le_bytes(take(p, 8)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<AreaTemp> for Command {
    fn from(params: AreaTemp) -> Self {
        Self::AreaTemp(params)
    }
}

/// Temperature alert (order 0x31): the parameters.
///
/// See erratum E-TEMP-ALERT-TT-TEXT.
///
/// Parameter bytes: 6, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct TempAlert {
    /// u8. TT: temperature alert off/on
    pub action: OnOff,
    /// s16, resolution 0.1 degC. High alert temperature
    pub high: i16,
    /// s16, resolution 0.1 degC. Low alert temperature
    pub low: i16,
}

impl TempAlert {
    /// The order of this command.
    pub const ORDER: Order = Order::TempAlert;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.action.is_known() {
            return Err(wrap(Invalid {
                field: "temp_alert.action",
                value: i64::from(self.action.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x02u8.to_le_bytes());
        put(out, 1, &self.action.raw().to_le_bytes());
        put(out, 2, &self.high.to_le_bytes());
        put(out, 4, &self.low.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 6]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x02 {
            return Err(Error::BadParams(Invalid {
                field: "temp_alert[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x02),
            }));
        }

        let value = Self {
            action: OnOff::from_raw(u8::from_le_bytes(take(p, 1))),
            high: i16::from_le_bytes(take(p, 2)),
            low: i16::from_le_bytes(take(p, 4)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }

    /// `high` in degC (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::TempAlert::default();
    /// x.high = 1234;
    /// assert_eq!(x.high_degc(), 123.4);
    /// x.set_high_degc(123.4).unwrap();
    /// assert_eq!(x.high, 1234);
    /// ```
    pub fn high_degc(&self) -> f32 {
        f32::from(self.high) / 10.0
    }

    /// Sets `high` from degC, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_high_degc(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.high = crate::wire::round_to(scaled, "temp_alert.high")?;
        Ok(())
    }

    /// `low` in degC (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::TempAlert::default();
    /// x.low = 1234;
    /// assert_eq!(x.low_degc(), 123.4);
    /// x.set_low_degc(123.4).unwrap();
    /// assert_eq!(x.low, 1234);
    /// ```
    pub fn low_degc(&self) -> f32 {
        f32::from(self.low) / 10.0
    }

    /// Sets `low` from degC, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_low_degc(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.low = crate::wire::round_to(scaled, "temp_alert.low")?;
        Ok(())
    }
}

impl From<TempAlert> for Command {
    fn from(params: TempAlert) -> Self {
        Self::TempAlert(params)
    }
}

/// Isotherm (order 0x32): the parameters.
///
/// See erratum E-ISOTHERM-ORDER.
///
/// Parameter bytes: 6, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Isotherm {
    /// u8. TT
    pub mode: IsothermMode,
    /// s16, resolution 0.1 degC. High temperature threshold
    pub high: i16,
    /// s16, resolution 0.1 degC. Low temperature threshold
    pub low: i16,
}

impl Isotherm {
    /// The order of this command.
    pub const ORDER: Order = Order::Isotherm;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.mode.is_known() {
            return Err(wrap(Invalid {
                field: "isotherm.mode",
                value: i64::from(self.mode.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x02u8.to_le_bytes());
        put(out, 1, &self.mode.raw().to_le_bytes());
        put(out, 2, &self.high.to_le_bytes());
        put(out, 4, &self.low.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 6]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x02 {
            return Err(Error::BadParams(Invalid {
                field: "isotherm[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x02),
            }));
        }

        let value = Self {
            mode: IsothermMode::from_raw(u8::from_le_bytes(take(p, 1))),
            high: i16::from_le_bytes(take(p, 2)),
            low: i16::from_le_bytes(take(p, 4)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }

    /// `high` in degC (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::Isotherm::default();
    /// x.high = 1234;
    /// assert_eq!(x.high_degc(), 123.4);
    /// x.set_high_degc(123.4).unwrap();
    /// assert_eq!(x.high, 1234);
    /// ```
    pub fn high_degc(&self) -> f32 {
        f32::from(self.high) / 10.0
    }

    /// Sets `high` from degC, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_high_degc(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.high = crate::wire::round_to(scaled, "isotherm.high")?;
        Ok(())
    }

    /// `low` in degC (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::Isotherm::default();
    /// x.low = 1234;
    /// assert_eq!(x.low_degc(), 123.4);
    /// x.set_low_degc(123.4).unwrap();
    /// assert_eq!(x.low, 1234);
    /// ```
    pub fn low_degc(&self) -> f32 {
        f32::from(self.low) / 10.0
    }

    /// Sets `low` from degC, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_low_degc(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.low = crate::wire::round_to(scaled, "isotherm.low")?;
        Ok(())
    }
}

impl From<Isotherm> for Command {
    fn from(params: Isotherm) -> Self {
        Self::Isotherm(params)
    }
}

/// Spot temperature measurement (order 0x33): the parameters.
///
/// See erratum E-SPOT-TEMP-OFF-COORDINATES.
///
/// Parameter bytes: 6, constant byte 0 = 0x02.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct SpotTemp {
    /// u8. TT: spot temperature measurement off/on
    pub action: OnOff,
    /// u16, range \[0, 10000\]. Measurement point, horizontal screen coordinate
    pub x: u16,
    /// u16, range \[0, 10000\]. Measurement point, vertical screen coordinate
    pub y: u16,
}

impl SpotTemp {
    /// The order of this command.
    pub const ORDER: Order = Order::SpotTemp;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.action.is_known() {
            return Err(wrap(Invalid {
                field: "spot_temp.action",
                value: i64::from(self.action.raw()),
                reason: Reason::NotAMember,
            }));
        }
        if !matches!(self.x, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "spot_temp.x",
                i64::from(self.x),
            )));
        }
        if !matches!(self.y, 0..=10_000) {
            return Err(wrap(Invalid::out_of_range(
                "spot_temp.y",
                i64::from(self.y),
            )));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &0x02u8.to_le_bytes());
        put(out, 1, &self.action.raw().to_le_bytes());
        put(out, 2, &self.x.to_le_bytes());
        put(out, 4, &self.y.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 6]) -> Result<Self, Error> {
        let raw = u8::from_le_bytes(take(p, 0));
        if raw != 0x02 {
            return Err(Error::BadParams(Invalid {
                field: "spot_temp[0]",
                value: i64::from(raw),
                reason: Reason::WrongConstant(0x02),
            }));
        }

        let value = Self {
            action: OnOff::from_raw(u8::from_le_bytes(take(p, 1))),
            x: u16::from_le_bytes(take(p, 2)),
            y: u16::from_le_bytes(take(p, 4)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<SpotTemp> for Command {
    fn from(params: SpotTemp) -> Self {
        Self::SpotTemp(params)
    }
}

/// OSD (order 0x73): the parameters.
///
/// See erratum E-OSD-PARAM-MEANING.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Osd {
    /// u8. TT: 0x01 OSD on, 0x00 OSD off (examples; the table has them swapped)
    pub display: OnOff,
}

impl Osd {
    /// The order of this command.
    pub const ORDER: Order = Order::Osd;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.display.is_known() {
            return Err(wrap(Invalid {
                field: "osd.display",
                value: i64::from(self.display.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.display.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            display: OnOff::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Osd> for Command {
    fn from(params: Osd) -> Self {
        Self::Osd(params)
    }
}

/// Pic-in-pic (order 0x74): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Pip {
    /// u8, range \[0, 4\]. TT: desired pic-in-pic mode; 0x00 - next pic-in-pic option
    pub mode: u8,
}

impl Pip {
    /// The order of this command.
    pub const ORDER: Order = Order::Pip;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !matches!(self.mode, 0..=4) {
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

/// Target detection (order 0x75): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Detection {
    /// u8.
    pub enable: OnOff,
}

impl Detection {
    /// The order of this command.
    pub const ORDER: Order = Order::Detection;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.enable.is_known() {
            return Err(wrap(Invalid {
                field: "detection.enable",
                value: i64::from(self.enable.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.enable.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            enable: OnOff::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Detection> for Command {
    fn from(params: Detection) -> Self {
        Self::Detection(params)
    }
}

/// Zoom camera digital zoom (order 0x76): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct DigitalZoom {
    /// u8.
    pub enable: OnOff,
}

impl DigitalZoom {
    /// The order of this command.
    pub const ORDER: Order = Order::DigitalZoom;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.enable.is_known() {
            return Err(wrap(Invalid {
                field: "digital_zoom.enable",
                value: i64::from(self.enable.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.enable.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            enable: OnOff::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<DigitalZoom> for Command {
    fn from(params: DigitalZoom) -> Self {
        Self::DigitalZoom(params)
    }
}

/// Lighting (order 0x80): the parameters.
///
/// Turning the light on turns night vision on too; turning it off does not turn night
/// vision off.
///
/// See erratum E-LIGHTING-OFF.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Lighting {
    /// u8. TT: lighting intensity; 0 switches the light off (the example)
    pub intensity: u8,
}

impl Lighting {
    /// The order of this command.
    pub const ORDER: Order = Order::Lighting;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, _wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.intensity.to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            intensity: u8::from_le_bytes(take(p, 0)),
        };
        value.check(Error::BadParams)?;
        Ok(value)
    }
}

impl From<Lighting> for Command {
    fn from(params: Lighting) -> Self {
        Self::Lighting(params)
    }
}

/// Continuous ranging (order 0x81): the parameters.
///
/// Parameter bytes: 1.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct Ranging {
    /// u8.
    pub mode: RangingMode,
}

impl Ranging {
    /// The order of this command.
    pub const ORDER: Order = Order::Ranging;

    /// Checks every parameter against the spec's ranges and enums; `wrap` makes the error
    /// ([`Error::InvalidValue`] when encoding, [`Error::BadParams`] when decoding).
    pub fn check(&self, wrap: fn(Invalid) -> Error) -> Result<(), Error> {
        if !self.mode.is_known() {
            return Err(wrap(Invalid {
                field: "ranging.mode",
                value: i64::from(self.mode.raw()),
                reason: Reason::NotAMember,
            }));
        }
        Ok(())
    }

    #[inline]
    pub(crate) fn write(&self, out: &mut [u8]) {
        put(out, 0, &self.mode.raw().to_le_bytes());
    }

    #[inline]
    pub(crate) fn read(p: &[u8; 1]) -> Result<Self, Error> {
        let value = Self {
            mode: RangingMode::from_raw(u8::from_le_bytes(take(p, 0))),
        };
        value.check(Error::BadParams)?;
        Ok(value)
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
/// use xfgcu::v0_2::{Command, ZoomTo, CameraMask};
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
    /// OSD coordinate (order 0x06).
    OsdCoordinate(OsdCoordinate),
    /// Image auto reverse (order 0x07).
    ImageReverse(ImageReverse),
    /// Time zone (order 0x08).
    TimeZone(TimeZone),
    /// Angle control (order 0x10): no named parameters.
    AngleControl,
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
    /// FPV (order 0x1C): no named parameters.
    Fpv,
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
    /// Area temperature measurement (order 0x30).
    AreaTemp(AreaTemp),
    /// Temperature alert (order 0x31).
    TempAlert(TempAlert),
    /// Isotherm (order 0x32).
    Isotherm(Isotherm),
    /// Spot temperature measurement (order 0x33).
    SpotTemp(SpotTemp),
    /// OSD (order 0x73).
    Osd(Osd),
    /// Pic-in-pic (order 0x74).
    Pip(Pip),
    /// Target detection (order 0x75).
    Detection(Detection),
    /// Zoom camera digital zoom (order 0x76).
    DigitalZoom(DigitalZoom),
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
            Self::OsdCoordinate(_) => 0x06,
            Self::ImageReverse(_) => 0x07,
            Self::TimeZone(_) => 0x08,
            Self::AngleControl => 0x10,
            Self::HeadLock => 0x11,
            Self::HeadFollow => 0x12,
            Self::Orthoview => 0x13,
            Self::EulerControl => 0x14,
            Self::GazeGuide(_) => 0x15,
            Self::GazeLock => 0x16,
            Self::Track(_) => 0x17,
            Self::ClickToAim(_) => 0x1A,
            Self::Fpv => 0x1C,
            Self::Shutter(_) => 0x20,
            Self::Record(_) => 0x21,
            Self::ZoomIn(_) => 0x22,
            Self::ZoomOut(_) => 0x23,
            Self::ZoomStop(_) => 0x24,
            Self::ZoomTo(_) => 0x25,
            Self::Focus => 0x26,
            Self::Palette(_) => 0x2A,
            Self::NightVision(_) => 0x2B,
            Self::AreaTemp(_) => 0x30,
            Self::TempAlert(_) => 0x31,
            Self::Isotherm(_) => 0x32,
            Self::SpotTemp(_) => 0x33,
            Self::Osd(_) => 0x73,
            Self::Pip(_) => 0x74,
            Self::Detection(_) => 0x75,
            Self::DigitalZoom(_) => 0x76,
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
            Self::OsdCoordinate(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ImageReverse(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::TimeZone(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::AngleControl => Ok(0),
            Self::HeadLock => Ok(0),
            Self::HeadFollow => Ok(0),
            Self::Orthoview => Ok(0),
            Self::EulerControl => Ok(0),
            Self::GazeGuide(p) => p.check(Error::InvalidValue).map(|()| 12),
            Self::GazeLock => Ok(0),
            Self::Track(p) => p.check(Error::InvalidValue).map(|()| 10),
            Self::ClickToAim(p) => p.check(Error::InvalidValue).map(|()| 5),
            Self::Fpv => Ok(0),
            Self::Shutter(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Record(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomIn(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomOut(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomStop(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::ZoomTo(p) => p.check(Error::InvalidValue).map(|()| 3),
            Self::Focus => Ok(1),
            Self::Palette(p) => p.check(Error::InvalidValue).map(|()| 2),
            Self::NightVision(p) => p.check(Error::InvalidValue).map(|()| 2),
            Self::AreaTemp(p) => p.check(Error::InvalidValue).map(|()| 10),
            Self::TempAlert(p) => p.check(Error::InvalidValue).map(|()| 6),
            Self::Isotherm(p) => p.check(Error::InvalidValue).map(|()| 6),
            Self::SpotTemp(p) => p.check(Error::InvalidValue).map(|()| 6),
            Self::Osd(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Pip(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::Detection(p) => p.check(Error::InvalidValue).map(|()| 1),
            Self::DigitalZoom(p) => p.check(Error::InvalidValue).map(|()| 1),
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
            Self::OsdCoordinate(p) => p.write(out),
            Self::ImageReverse(p) => p.write(out),
            Self::TimeZone(p) => p.write(out),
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
            Self::AreaTemp(p) => p.write(out),
            Self::TempAlert(p) => p.write(out),
            Self::Isotherm(p) => p.write(out),
            Self::SpotTemp(p) => p.write(out),
            Self::Osd(p) => p.write(out),
            Self::Pip(p) => p.write(out),
            Self::Detection(p) => p.write(out),
            Self::DigitalZoom(p) => p.write(out),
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
            0x06 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("osd_coordinate", p.len(), 1));
                };
                Self::OsdCoordinate(OsdCoordinate::read(p)?)
            }
            0x07 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("image_reverse", p.len(), 1));
                };
                Self::ImageReverse(ImageReverse::read(p)?)
            }
            0x08 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("time_zone", p.len(), 1));
                };
                Self::TimeZone(TimeZone::read(p)?)
            }
            0x10 => {
                if !p.is_empty() {
                    return Err(bad_size("angle_control", p.len(), 0));
                }
                Self::AngleControl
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
            0x1C => {
                if !p.is_empty() {
                    return Err(bad_size("fpv", p.len(), 0));
                }
                Self::Fpv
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
            0x30 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 10]>::try_from(p) else {
                    return Err(bad_size("area_temp", p.len(), 10));
                };
                Self::AreaTemp(AreaTemp::read(p)?)
            }
            0x31 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 6]>::try_from(p) else {
                    return Err(bad_size("temp_alert", p.len(), 6));
                };
                Self::TempAlert(TempAlert::read(p)?)
            }
            0x32 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 6]>::try_from(p) else {
                    return Err(bad_size("isotherm", p.len(), 6));
                };
                Self::Isotherm(Isotherm::read(p)?)
            }
            0x33 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 6]>::try_from(p) else {
                    return Err(bad_size("spot_temp", p.len(), 6));
                };
                Self::SpotTemp(SpotTemp::read(p)?)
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
            0x75 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("detection", p.len(), 1));
                };
                Self::Detection(Detection::read(p)?)
            }
            0x76 => {
                // One length check; the reads after it are at constant offsets of an array.
                let Ok(p) = <&[u8; 1]>::try_from(p) else {
                    return Err(bad_size("digital_zoom", p.len(), 1));
                };
                Self::DigitalZoom(DigitalZoom::read(p)?)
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
/// use xfgcu::v0_2::{ExecutionState, Feedback, Order};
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
