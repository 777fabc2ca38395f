//! The reflection of this protocol version's frames and commands: [`crate::reflect::Fields`]
//! for each frame, the named parameters of each order, and raw parameter values.
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! The frames that are the newest version's types (`HostMain`, `HostSub`) have that
//! version's [`crate::reflect::Fields`].

use super::commands::*;
#[allow(unused_imports)]
use super::enums::*;
use super::frames::*;
use crate::error::{Error, Invalid, Reason};
use crate::reflect::{Bit, FieldInfo, Fields, Kind, ParamInfo, ParamValues, Value};

fn int<T: TryFrom<i64>>(value: i64, field: &'static str) -> Result<T, Error> {
    T::try_from(value).map_err(|_| Error::InvalidValue(Invalid::out_of_range(field, value)))
}

fn bytes<const N: usize>(value: &[u8], field: &'static str) -> Result<[u8; N], Error> {
    value.try_into().map_err(|_| {
        Error::InvalidValue(Invalid {
            field,
            value: i64::try_from(value.len()).unwrap_or(i64::MAX),
            reason: Reason::WrongSize(N),
        })
    })
}

fn wrong_kind(field: &'static str) -> Error {
    Error::InvalidValue(Invalid {
        field,
        value: 0,
        reason: Reason::OutOfRange,
    })
}

const GCU_MAIN_CAMERA_STATUS: [Bit; 9] = [
    Bit {
        name: "tracking_success",
        lsb: 0,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b1_6",
        lsb: 1,
        width: 6,
        reserved: true,
    },
    Bit {
        name: "range_valid",
        lsb: 7,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "ranging_on",
        lsb: 8,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "night_vision_on",
        lsb: 9,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "lighting_on",
        lsb: 10,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b11",
        lsb: 11,
        width: 1,
        reserved: true,
    },
    Bit {
        name: "upward_power_on",
        lsb: 12,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b13_15",
        lsb: 13,
        width: 3,
        reserved: true,
    },
];

impl Fields for GcuMain {
    const NAME: &'static str = "gcu_main";
    const FIELDS: &'static [FieldInfo] = &[
        FieldInfo {
            name: "mode",
            kind: Kind::Enum,
            ty: "u8",
            offset: 5,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "camera_status",
            kind: Kind::Bits(&GCU_MAIN_CAMERA_STATUS),
            ty: "u16",
            offset: 6,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 65_535)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "miss_horizontal",
            kind: Kind::Int,
            ty: "s16",
            offset: 8,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-1000, 1000)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "miss_vertical",
            kind: Kind::Int,
            ty: "s16",
            offset: 10,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-1000, 1000)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "rel_angle_x",
            kind: Kind::Int,
            ty: "s16",
            offset: 12,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-18_000, 17_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "rel_angle_y",
            kind: Kind::Int,
            ty: "s16",
            offset: 14,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-18_000, 17_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "rel_angle_z",
            kind: Kind::Int,
            ty: "s16",
            offset: 16,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-18_000, 17_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "abs_roll",
            kind: Kind::Int,
            ty: "s16",
            offset: 18,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-9000, 9000)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "abs_pitch",
            kind: Kind::Int,
            ty: "s16",
            offset: 20,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-18_000, 17_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "abs_yaw",
            kind: Kind::Int,
            ty: "u16",
            offset: 22,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 35_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "ang_vel_x",
            kind: Kind::Int,
            ty: "s16",
            offset: 24,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "deg/s",
        },
        FieldInfo {
            name: "ang_vel_y",
            kind: Kind::Int,
            ty: "s16",
            offset: 26,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "deg/s",
        },
        FieldInfo {
            name: "ang_vel_z",
            kind: Kind::Int,
            ty: "s16",
            offset: 28,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "deg/s",
        },
        FieldInfo {
            name: "reserved_30_36",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 30,
            size: 7,
            min: 0,
            max: 0,
            ranges: &[],
            scale: None,
            unit: "",
        },
    ];

    fn get(&self, index: usize) -> Option<Value<'_>> {
        match index {
            0 => Some(Value::Int(i64::from(self.mode.raw()))),
            1 => Some(Value::Int(i64::from(self.camera_status.0))),
            2 => Some(Value::Int(i64::from(self.miss_horizontal))),
            3 => Some(Value::Int(i64::from(self.miss_vertical))),
            4 => Some(Value::Int(i64::from(self.rel_angle_x))),
            5 => Some(Value::Int(i64::from(self.rel_angle_y))),
            6 => Some(Value::Int(i64::from(self.rel_angle_z))),
            7 => Some(Value::Int(i64::from(self.abs_roll))),
            8 => Some(Value::Int(i64::from(self.abs_pitch))),
            9 => Some(Value::Int(i64::from(self.abs_yaw))),
            10 => Some(Value::Int(i64::from(self.ang_vel_x))),
            11 => Some(Value::Int(i64::from(self.ang_vel_y))),
            12 => Some(Value::Int(i64::from(self.ang_vel_z))),
            13 => Some(Value::Bytes(&self.reserved_30_36)),
            _ => None,
        }
    }

    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error> {
        match (index, value) {
            (0, Value::Int(v)) => self.mode = PodMode::from_raw(int(v, "gcu_main.mode")?),
            (0, _) => return Err(wrong_kind("gcu_main.mode")),
            (1, Value::Int(v)) => {
                self.camera_status = GcuMainCameraStatus(int(v, "gcu_main.camera_status")?)
            }
            (1, _) => return Err(wrong_kind("gcu_main.camera_status")),
            (2, Value::Int(v)) => self.miss_horizontal = int(v, "gcu_main.miss_horizontal")?,
            (2, _) => return Err(wrong_kind("gcu_main.miss_horizontal")),
            (3, Value::Int(v)) => self.miss_vertical = int(v, "gcu_main.miss_vertical")?,
            (3, _) => return Err(wrong_kind("gcu_main.miss_vertical")),
            (4, Value::Int(v)) => self.rel_angle_x = int(v, "gcu_main.rel_angle_x")?,
            (4, _) => return Err(wrong_kind("gcu_main.rel_angle_x")),
            (5, Value::Int(v)) => self.rel_angle_y = int(v, "gcu_main.rel_angle_y")?,
            (5, _) => return Err(wrong_kind("gcu_main.rel_angle_y")),
            (6, Value::Int(v)) => self.rel_angle_z = int(v, "gcu_main.rel_angle_z")?,
            (6, _) => return Err(wrong_kind("gcu_main.rel_angle_z")),
            (7, Value::Int(v)) => self.abs_roll = int(v, "gcu_main.abs_roll")?,
            (7, _) => return Err(wrong_kind("gcu_main.abs_roll")),
            (8, Value::Int(v)) => self.abs_pitch = int(v, "gcu_main.abs_pitch")?,
            (8, _) => return Err(wrong_kind("gcu_main.abs_pitch")),
            (9, Value::Int(v)) => self.abs_yaw = int(v, "gcu_main.abs_yaw")?,
            (9, _) => return Err(wrong_kind("gcu_main.abs_yaw")),
            (10, Value::Int(v)) => self.ang_vel_x = int(v, "gcu_main.ang_vel_x")?,
            (10, _) => return Err(wrong_kind("gcu_main.ang_vel_x")),
            (11, Value::Int(v)) => self.ang_vel_y = int(v, "gcu_main.ang_vel_y")?,
            (11, _) => return Err(wrong_kind("gcu_main.ang_vel_y")),
            (12, Value::Int(v)) => self.ang_vel_z = int(v, "gcu_main.ang_vel_z")?,
            (12, _) => return Err(wrong_kind("gcu_main.ang_vel_z")),
            (13, Value::Bytes(v)) => self.reserved_30_36 = bytes(v, "gcu_main.reserved_30_36")?,
            (13, _) => return Err(wrong_kind("gcu_main.reserved_30_36")),
            _ => return Err(wrong_kind(Self::NAME)),
        }
        Ok(())
    }
}

impl Fields for GcuSub {
    const NAME: &'static str = "gcu_sub";
    const FIELDS: &'static [FieldInfo] = &[
        FieldInfo {
            name: "header",
            kind: Kind::Int,
            ty: "u8",
            offset: 37,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "hw_version",
            kind: Kind::Int,
            ty: "u8",
            offset: 38,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: Some(0.1),
            unit: "",
        },
        FieldInfo {
            name: "fw_version",
            kind: Kind::Int,
            ty: "u8",
            offset: 39,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: Some(0.1),
            unit: "",
        },
        FieldInfo {
            name: "pod_code",
            kind: Kind::Enum,
            ty: "u8",
            offset: 40,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "reserved_41_42",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 41,
            size: 2,
            min: 0,
            max: 0,
            ranges: &[],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "target_distance",
            kind: Kind::Int,
            ty: "s32",
            offset: 43,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-2_147_483_648, 2_147_483_647)],
            scale: Some(0.1),
            unit: "m",
        },
        FieldInfo {
            name: "target_lon",
            kind: Kind::Int,
            ty: "s32",
            offset: 47,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-1_800_000_000, 1_800_000_000)],
            scale: Some(1e-07),
            unit: "deg",
        },
        FieldInfo {
            name: "target_lat",
            kind: Kind::Int,
            ty: "s32",
            offset: 51,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-900_000_000, 900_000_000)],
            scale: Some(1e-07),
            unit: "deg",
        },
        FieldInfo {
            name: "target_alt",
            kind: Kind::Int,
            ty: "s32",
            offset: 55,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-2_147_483_648, 2_147_483_647)],
            scale: Some(0.001),
            unit: "m",
        },
        FieldInfo {
            name: "zoom_cam1",
            kind: Kind::Int,
            ty: "u16",
            offset: 59,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 65_535)],
            scale: Some(0.1),
            unit: "x",
        },
        FieldInfo {
            name: "zoom_cam2",
            kind: Kind::Int,
            ty: "u16",
            offset: 61,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 65_535)],
            scale: Some(0.1),
            unit: "x",
        },
        FieldInfo {
            name: "reserved_63_68",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 63,
            size: 6,
            min: 0,
            max: 0,
            ranges: &[],
            scale: None,
            unit: "",
        },
    ];

    fn get(&self, index: usize) -> Option<Value<'_>> {
        match index {
            0 => Some(Value::Int(i64::from(self.header))),
            1 => Some(Value::Int(i64::from(self.hw_version))),
            2 => Some(Value::Int(i64::from(self.fw_version))),
            3 => Some(Value::Int(i64::from(self.pod_code.raw()))),
            4 => Some(Value::Bytes(&self.reserved_41_42)),
            5 => Some(Value::Int(i64::from(self.target_distance))),
            6 => Some(Value::Int(i64::from(self.target_lon))),
            7 => Some(Value::Int(i64::from(self.target_lat))),
            8 => Some(Value::Int(i64::from(self.target_alt))),
            9 => Some(Value::Int(i64::from(self.zoom_cam1))),
            10 => Some(Value::Int(i64::from(self.zoom_cam2))),
            11 => Some(Value::Bytes(&self.reserved_63_68)),
            _ => None,
        }
    }

    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error> {
        match (index, value) {
            (0, Value::Int(v)) => self.header = int(v, "gcu_sub.header")?,
            (0, _) => return Err(wrong_kind("gcu_sub.header")),
            (1, Value::Int(v)) => self.hw_version = int(v, "gcu_sub.hw_version")?,
            (1, _) => return Err(wrong_kind("gcu_sub.hw_version")),
            (2, Value::Int(v)) => self.fw_version = int(v, "gcu_sub.fw_version")?,
            (2, _) => return Err(wrong_kind("gcu_sub.fw_version")),
            (3, Value::Int(v)) => self.pod_code = PodCode::from_raw(int(v, "gcu_sub.pod_code")?),
            (3, _) => return Err(wrong_kind("gcu_sub.pod_code")),
            (4, Value::Bytes(v)) => self.reserved_41_42 = bytes(v, "gcu_sub.reserved_41_42")?,
            (4, _) => return Err(wrong_kind("gcu_sub.reserved_41_42")),
            (5, Value::Int(v)) => self.target_distance = int(v, "gcu_sub.target_distance")?,
            (5, _) => return Err(wrong_kind("gcu_sub.target_distance")),
            (6, Value::Int(v)) => self.target_lon = int(v, "gcu_sub.target_lon")?,
            (6, _) => return Err(wrong_kind("gcu_sub.target_lon")),
            (7, Value::Int(v)) => self.target_lat = int(v, "gcu_sub.target_lat")?,
            (7, _) => return Err(wrong_kind("gcu_sub.target_lat")),
            (8, Value::Int(v)) => self.target_alt = int(v, "gcu_sub.target_alt")?,
            (8, _) => return Err(wrong_kind("gcu_sub.target_alt")),
            (9, Value::Int(v)) => self.zoom_cam1 = int(v, "gcu_sub.zoom_cam1")?,
            (9, _) => return Err(wrong_kind("gcu_sub.zoom_cam1")),
            (10, Value::Int(v)) => self.zoom_cam2 = int(v, "gcu_sub.zoom_cam2")?,
            (10, _) => return Err(wrong_kind("gcu_sub.zoom_cam2")),
            (11, Value::Bytes(v)) => self.reserved_63_68 = bytes(v, "gcu_sub.reserved_63_68")?,
            (11, _) => return Err(wrong_kind("gcu_sub.reserved_63_68")),
            _ => return Err(wrong_kind(Self::NAME)),
        }
        Ok(())
    }
}

impl Palette {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "palette",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[(0, 100)],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.palette)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            palette: int(v0, "palette.palette")?,
        }))
    }
}

impl Pip {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "mode",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[(0, 0)],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.mode)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            mode: int(v0, "pip.mode")?,
        }))
    }
}

/// The named parameters of `order`, in wire order (constant bytes are not listed).
pub const fn params(order: Order) -> &'static [ParamInfo] {
    match order {
        Order::GazeGuide => GazeGuide::PARAMS,
        Order::Track => Track::PARAMS,
        Order::ClickToAim => ClickToAim::PARAMS,
        Order::Shutter => Shutter::PARAMS,
        Order::Record => Record::PARAMS,
        Order::ZoomIn => ZoomIn::PARAMS,
        Order::ZoomOut => ZoomOut::PARAMS,
        Order::ZoomStop => ZoomStop::PARAMS,
        Order::ZoomTo => ZoomTo::PARAMS,
        Order::Palette => Palette::PARAMS,
        Order::NightVision => NightVision::PARAMS,
        Order::Osd => Osd::PARAMS,
        Order::Pip => Pip::PARAMS,
        Order::Lighting => Lighting::PARAMS,
        Order::Ranging => Ranging::PARAMS,
        _ => &[],
    }
}

impl Command {
    /// The raw values of the named parameters, in the order of [`params`] (none for
    /// [`Command::Unknown`]).
    ///
    /// ```
    /// use xfgcu::v0_1::{Command, Track, TrackAction};
    /// let cmd = Command::Track(Track { action: TrackAction::Start, x0: 1, y0: 2, x1: 3, y1: 4 });
    /// assert_eq!(cmd.param_values().as_slice(), &[1, 1, 2, 3, 4]);
    /// ```
    pub fn param_values(&self) -> ParamValues {
        match self {
            Self::GazeGuide(p) => p.values(),
            Self::Track(p) => p.values(),
            Self::ClickToAim(p) => p.values(),
            Self::Shutter(p) => p.values(),
            Self::Record(p) => p.values(),
            Self::ZoomIn(p) => p.values(),
            Self::ZoomOut(p) => p.values(),
            Self::ZoomStop(p) => p.values(),
            Self::ZoomTo(p) => p.values(),
            Self::Palette(p) => p.values(),
            Self::NightVision(p) => p.values(),
            Self::Osd(p) => p.values(),
            Self::Pip(p) => p.values(),
            Self::Lighting(p) => p.values(),
            Self::Ranging(p) => p.values(),
            _ => ParamValues::from_slice(&[]),
        }
    }

    /// The command of `order` from the raw values of its named parameters, in the order of
    /// [`params`]. A value its type cannot hold, the wrong number of values, or a value outside
    /// the spec's ranges and enums is [`Error::InvalidValue`].
    ///
    /// ```
    /// use xfgcu::v0_1::{Command, Order};
    /// let cmd = Command::from_param_values(Order::ZoomTo, &[1, 5000]).unwrap();
    /// assert_eq!(cmd.param_values().as_slice(), &[1, 5000]);
    /// assert!(Command::from_param_values(Order::ZoomTo, &[1, 0]).is_err());
    /// ```
    pub fn from_param_values(order: Order, values: &[i64]) -> Result<Self, Error> {
        let wrong_count = || {
            Error::InvalidValue(Invalid {
                field: order.name(),
                value: i64::try_from(values.len()).unwrap_or(i64::MAX),
                reason: Reason::WrongSize(params(order).len()),
            })
        };
        let cmd = match order {
            Order::Null => match values {
                [] => Self::Null,
                _ => return Err(wrong_count()),
            },
            Order::Calibration => match values {
                [] => Self::Calibration,
                _ => return Err(wrong_count()),
            },
            Order::Neutral => match values {
                [] => Self::Neutral,
                _ => return Err(wrong_count()),
            },
            Order::Fpv => match values {
                [] => Self::Fpv,
                _ => return Err(wrong_count()),
            },
            Order::HeadLock => match values {
                [] => Self::HeadLock,
                _ => return Err(wrong_count()),
            },
            Order::HeadFollow => match values {
                [] => Self::HeadFollow,
                _ => return Err(wrong_count()),
            },
            Order::Orthoview => match values {
                [] => Self::Orthoview,
                _ => return Err(wrong_count()),
            },
            Order::EulerControl => match values {
                [] => Self::EulerControl,
                _ => return Err(wrong_count()),
            },
            Order::GazeGuide => {
                Self::GazeGuide(GazeGuide::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::GazeLock => match values {
                [] => Self::GazeLock,
                _ => return Err(wrong_count()),
            },
            Order::Track => Self::Track(Track::from_values(values)?.ok_or_else(wrong_count)?),
            Order::ClickToAim => {
                Self::ClickToAim(ClickToAim::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Shutter => Self::Shutter(Shutter::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Record => Self::Record(Record::from_values(values)?.ok_or_else(wrong_count)?),
            Order::ZoomIn => Self::ZoomIn(ZoomIn::from_values(values)?.ok_or_else(wrong_count)?),
            Order::ZoomOut => Self::ZoomOut(ZoomOut::from_values(values)?.ok_or_else(wrong_count)?),
            Order::ZoomStop => {
                Self::ZoomStop(ZoomStop::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::ZoomTo => Self::ZoomTo(ZoomTo::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Focus => match values {
                [] => Self::Focus,
                _ => return Err(wrong_count()),
            },
            Order::Palette => Self::Palette(Palette::from_values(values)?.ok_or_else(wrong_count)?),
            Order::NightVision => {
                Self::NightVision(NightVision::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Osd => Self::Osd(Osd::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Pip => Self::Pip(Pip::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Lighting => {
                Self::Lighting(Lighting::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Ranging => Self::Ranging(Ranging::from_values(values)?.ok_or_else(wrong_count)?),
        };
        cmd.validate()?;
        Ok(cmd)
    }
}
