//! The reflection of this protocol version's frames and commands: [`crate::reflect::Fields`]
//! for each frame, the named parameters of each order, and raw parameter values.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0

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

const HOST_MAIN_STATUS: [Bit; 4] = [
    Bit {
        name: "ins_valid",
        lsb: 0,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b1",
        lsb: 1,
        width: 1,
        reserved: true,
    },
    Bit {
        name: "control_valid",
        lsb: 2,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b3_7",
        lsb: 3,
        width: 5,
        reserved: true,
    },
];

impl Fields for HostMain {
    const NAME: &'static str = "host_main";
    const FIELDS: &'static [FieldInfo] = &[
        FieldInfo {
            name: "roll_control",
            kind: Kind::Int,
            ty: "s16",
            offset: 5,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "pitch_control",
            kind: Kind::Int,
            ty: "s16",
            offset: 7,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "yaw_control",
            kind: Kind::Int,
            ty: "s16",
            offset: 9,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "status",
            kind: Kind::Bits(&HOST_MAIN_STATUS),
            ty: "u8",
            offset: 11,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "carrier_roll",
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
            name: "carrier_pitch",
            kind: Kind::Int,
            ty: "s16",
            offset: 14,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-9000, 9000)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "carrier_yaw",
            kind: Kind::Int,
            ty: "u16",
            offset: 16,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 35_999)],
            scale: Some(0.01),
            unit: "deg",
        },
        FieldInfo {
            name: "carrier_accel_north",
            kind: Kind::Int,
            ty: "s16",
            offset: 18,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "m/s^2",
        },
        FieldInfo {
            name: "carrier_accel_east",
            kind: Kind::Int,
            ty: "s16",
            offset: 20,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "m/s^2",
        },
        FieldInfo {
            name: "carrier_accel_up",
            kind: Kind::Int,
            ty: "s16",
            offset: 22,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.01),
            unit: "m/s^2",
        },
        FieldInfo {
            name: "carrier_vel_north",
            kind: Kind::Int,
            ty: "s16",
            offset: 24,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.1),
            unit: "m/s",
        },
        FieldInfo {
            name: "carrier_vel_east",
            kind: Kind::Int,
            ty: "s16",
            offset: 26,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.1),
            unit: "m/s",
        },
        FieldInfo {
            name: "carrier_vel_up",
            kind: Kind::Int,
            ty: "s16",
            offset: 28,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: Some(0.1),
            unit: "m/s",
        },
        FieldInfo {
            name: "sub_request",
            kind: Kind::Enum,
            ty: "u8",
            offset: 30,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "reserved_31_36",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 31,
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
            0 => Some(Value::Int(i64::from(self.roll_control))),
            1 => Some(Value::Int(i64::from(self.pitch_control))),
            2 => Some(Value::Int(i64::from(self.yaw_control))),
            3 => Some(Value::Int(i64::from(self.status.0))),
            4 => Some(Value::Int(i64::from(self.carrier_roll))),
            5 => Some(Value::Int(i64::from(self.carrier_pitch))),
            6 => Some(Value::Int(i64::from(self.carrier_yaw))),
            7 => Some(Value::Int(i64::from(self.carrier_accel_north))),
            8 => Some(Value::Int(i64::from(self.carrier_accel_east))),
            9 => Some(Value::Int(i64::from(self.carrier_accel_up))),
            10 => Some(Value::Int(i64::from(self.carrier_vel_north))),
            11 => Some(Value::Int(i64::from(self.carrier_vel_east))),
            12 => Some(Value::Int(i64::from(self.carrier_vel_up))),
            13 => Some(Value::Int(i64::from(self.sub_request.raw()))),
            14 => Some(Value::Bytes(&self.reserved_31_36)),
            _ => None,
        }
    }

    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error> {
        match (index, value) {
            (0, Value::Int(v)) => self.roll_control = int(v, "host_main.roll_control")?,
            (0, _) => return Err(wrong_kind("host_main.roll_control")),
            (1, Value::Int(v)) => self.pitch_control = int(v, "host_main.pitch_control")?,
            (1, _) => return Err(wrong_kind("host_main.pitch_control")),
            (2, Value::Int(v)) => self.yaw_control = int(v, "host_main.yaw_control")?,
            (2, _) => return Err(wrong_kind("host_main.yaw_control")),
            (3, Value::Int(v)) => self.status = HostMainStatus(int(v, "host_main.status")?),
            (3, _) => return Err(wrong_kind("host_main.status")),
            (4, Value::Int(v)) => self.carrier_roll = int(v, "host_main.carrier_roll")?,
            (4, _) => return Err(wrong_kind("host_main.carrier_roll")),
            (5, Value::Int(v)) => self.carrier_pitch = int(v, "host_main.carrier_pitch")?,
            (5, _) => return Err(wrong_kind("host_main.carrier_pitch")),
            (6, Value::Int(v)) => self.carrier_yaw = int(v, "host_main.carrier_yaw")?,
            (6, _) => return Err(wrong_kind("host_main.carrier_yaw")),
            (7, Value::Int(v)) => {
                self.carrier_accel_north = int(v, "host_main.carrier_accel_north")?
            }
            (7, _) => return Err(wrong_kind("host_main.carrier_accel_north")),
            (8, Value::Int(v)) => self.carrier_accel_east = int(v, "host_main.carrier_accel_east")?,
            (8, _) => return Err(wrong_kind("host_main.carrier_accel_east")),
            (9, Value::Int(v)) => self.carrier_accel_up = int(v, "host_main.carrier_accel_up")?,
            (9, _) => return Err(wrong_kind("host_main.carrier_accel_up")),
            (10, Value::Int(v)) => self.carrier_vel_north = int(v, "host_main.carrier_vel_north")?,
            (10, _) => return Err(wrong_kind("host_main.carrier_vel_north")),
            (11, Value::Int(v)) => self.carrier_vel_east = int(v, "host_main.carrier_vel_east")?,
            (11, _) => return Err(wrong_kind("host_main.carrier_vel_east")),
            (12, Value::Int(v)) => self.carrier_vel_up = int(v, "host_main.carrier_vel_up")?,
            (12, _) => return Err(wrong_kind("host_main.carrier_vel_up")),
            (13, Value::Int(v)) => {
                self.sub_request = SubRequest::from_raw(int(v, "host_main.sub_request")?)
            }
            (13, _) => return Err(wrong_kind("host_main.sub_request")),
            (14, Value::Bytes(v)) => self.reserved_31_36 = bytes(v, "host_main.reserved_31_36")?,
            (14, _) => return Err(wrong_kind("host_main.reserved_31_36")),
            _ => return Err(wrong_kind(Self::NAME)),
        }
        Ok(())
    }
}

impl Fields for HostSub {
    const NAME: &'static str = "host_sub";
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
            name: "carrier_lon",
            kind: Kind::Int,
            ty: "s32",
            offset: 38,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-1_800_000_000, 1_800_000_000)],
            scale: Some(1e-07),
            unit: "deg",
        },
        FieldInfo {
            name: "carrier_lat",
            kind: Kind::Int,
            ty: "s32",
            offset: 42,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-900_000_000, 900_000_000)],
            scale: Some(1e-07),
            unit: "deg",
        },
        FieldInfo {
            name: "carrier_alt",
            kind: Kind::Int,
            ty: "s32",
            offset: 46,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-2_147_483_648, 2_147_483_647)],
            scale: Some(0.001),
            unit: "m",
        },
        FieldInfo {
            name: "satellites",
            kind: Kind::Int,
            ty: "u8",
            offset: 50,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "gnss_time_ms",
            kind: Kind::Int,
            ty: "u32",
            offset: 51,
            size: 4,
            min: 0,
            max: 4_294_967_295,
            ranges: &[(0, 604_799_999)],
            scale: Some(0.001),
            unit: "s",
        },
        FieldInfo {
            name: "gnss_week",
            kind: Kind::Int,
            ty: "s16",
            offset: 55,
            size: 2,
            min: -32_768,
            max: 32_767,
            ranges: &[(-32_768, 32_767)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "relative_height",
            kind: Kind::Int,
            ty: "s32",
            offset: 57,
            size: 4,
            min: -2_147_483_648,
            max: 2_147_483_647,
            ranges: &[(-2_147_483_648, 2_147_483_647)],
            scale: Some(0.001),
            unit: "m",
        },
        FieldInfo {
            name: "reserved_61_68",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 61,
            size: 8,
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
            1 => Some(Value::Int(i64::from(self.carrier_lon))),
            2 => Some(Value::Int(i64::from(self.carrier_lat))),
            3 => Some(Value::Int(i64::from(self.carrier_alt))),
            4 => Some(Value::Int(i64::from(self.satellites))),
            5 => Some(Value::Int(i64::from(self.gnss_time_ms))),
            6 => Some(Value::Int(i64::from(self.gnss_week))),
            7 => Some(Value::Int(i64::from(self.relative_height))),
            8 => Some(Value::Bytes(&self.reserved_61_68)),
            _ => None,
        }
    }

    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error> {
        match (index, value) {
            (0, Value::Int(v)) => self.header = int(v, "host_sub.header")?,
            (0, _) => return Err(wrong_kind("host_sub.header")),
            (1, Value::Int(v)) => self.carrier_lon = int(v, "host_sub.carrier_lon")?,
            (1, _) => return Err(wrong_kind("host_sub.carrier_lon")),
            (2, Value::Int(v)) => self.carrier_lat = int(v, "host_sub.carrier_lat")?,
            (2, _) => return Err(wrong_kind("host_sub.carrier_lat")),
            (3, Value::Int(v)) => self.carrier_alt = int(v, "host_sub.carrier_alt")?,
            (3, _) => return Err(wrong_kind("host_sub.carrier_alt")),
            (4, Value::Int(v)) => self.satellites = int(v, "host_sub.satellites")?,
            (4, _) => return Err(wrong_kind("host_sub.satellites")),
            (5, Value::Int(v)) => self.gnss_time_ms = int(v, "host_sub.gnss_time_ms")?,
            (5, _) => return Err(wrong_kind("host_sub.gnss_time_ms")),
            (6, Value::Int(v)) => self.gnss_week = int(v, "host_sub.gnss_week")?,
            (6, _) => return Err(wrong_kind("host_sub.gnss_week")),
            (7, Value::Int(v)) => self.relative_height = int(v, "host_sub.relative_height")?,
            (7, _) => return Err(wrong_kind("host_sub.relative_height")),
            (8, Value::Bytes(v)) => self.reserved_61_68 = bytes(v, "host_sub.reserved_61_68")?,
            (8, _) => return Err(wrong_kind("host_sub.reserved_61_68")),
            _ => return Err(wrong_kind(Self::NAME)),
        }
        Ok(())
    }
}

const GCU_MAIN_POD_STATUS: [Bit; 9] = [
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
            name: "pod_status",
            kind: Kind::Bits(&GCU_MAIN_POD_STATUS),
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
            1 => Some(Value::Int(i64::from(self.pod_status.0))),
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
                self.pod_status = GcuMainPodStatus(int(v, "gcu_main.pod_status")?)
            }
            (1, _) => return Err(wrong_kind("gcu_main.pod_status")),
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

const GCU_SUB_ERROR_CODE: [Bit; 6] = [
    Bit {
        name: "reserved_b0_6",
        lsb: 0,
        width: 7,
        reserved: true,
    },
    Bit {
        name: "pod_hw_error",
        lsb: 7,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b8_12",
        lsb: 8,
        width: 5,
        reserved: true,
    },
    Bit {
        name: "mavlink_freq_anomaly",
        lsb: 13,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "gnss_unpositioned",
        lsb: 14,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "gcu_hw_error",
        lsb: 15,
        width: 1,
        reserved: false,
    },
];

const GCU_SUB_THERMAL_STATUS: [Bit; 8] = [
    Bit {
        name: "low_temp_alert",
        lsb: 0,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "high_temp_alert",
        lsb: 1,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b2",
        lsb: 2,
        width: 1,
        reserved: true,
    },
    Bit {
        name: "spot_temp_on",
        lsb: 3,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "isotherm_on",
        lsb: 4,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "temp_alert_on",
        lsb: 5,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "area_temp_on",
        lsb: 6,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "temp_measure_available",
        lsb: 7,
        width: 1,
        reserved: false,
    },
];

const GCU_SUB_CAMERA_STATUS: [Bit; 9] = [
    Bit {
        name: "pip_mode",
        lsb: 0,
        width: 3,
        reserved: false,
    },
    Bit {
        name: "reserved_b3",
        lsb: 3,
        width: 1,
        reserved: true,
    },
    Bit {
        name: "recording",
        lsb: 4,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "reserved_b5_10",
        lsb: 5,
        width: 6,
        reserved: true,
    },
    Bit {
        name: "image_reverse_off",
        lsb: 11,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "osd_target_coord",
        lsb: 12,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "osd_on",
        lsb: 13,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "digital_zoom_on",
        lsb: 14,
        width: 1,
        reserved: false,
    },
    Bit {
        name: "detection_on",
        lsb: 15,
        width: 1,
        reserved: false,
    },
];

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
            name: "error_code",
            kind: Kind::Bits(&GCU_SUB_ERROR_CODE),
            ty: "u16",
            offset: 41,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 65_535)],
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
            name: "thermal_status",
            kind: Kind::Bits(&GCU_SUB_THERMAL_STATUS),
            ty: "u8",
            offset: 63,
            size: 1,
            min: 0,
            max: 255,
            ranges: &[(0, 255)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "camera_status",
            kind: Kind::Bits(&GCU_SUB_CAMERA_STATUS),
            ty: "u16",
            offset: 64,
            size: 2,
            min: 0,
            max: 65_535,
            ranges: &[(0, 65_535)],
            scale: None,
            unit: "",
        },
        FieldInfo {
            name: "time_zone",
            kind: Kind::Int,
            ty: "s8",
            offset: 66,
            size: 1,
            min: -128,
            max: 127,
            ranges: &[(-128, 127)],
            scale: None,
            unit: "h",
        },
        FieldInfo {
            name: "reserved_67_68",
            kind: Kind::Bytes,
            ty: "bytes",
            offset: 67,
            size: 2,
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
            4 => Some(Value::Int(i64::from(self.error_code.0))),
            5 => Some(Value::Int(i64::from(self.target_distance))),
            6 => Some(Value::Int(i64::from(self.target_lon))),
            7 => Some(Value::Int(i64::from(self.target_lat))),
            8 => Some(Value::Int(i64::from(self.target_alt))),
            9 => Some(Value::Int(i64::from(self.zoom_cam1))),
            10 => Some(Value::Int(i64::from(self.zoom_cam2))),
            11 => Some(Value::Int(i64::from(self.thermal_status.0))),
            12 => Some(Value::Int(i64::from(self.camera_status.0))),
            13 => Some(Value::Int(i64::from(self.time_zone))),
            14 => Some(Value::Bytes(&self.reserved_67_68)),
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
            (4, Value::Int(v)) => self.error_code = GcuSubErrorCode(int(v, "gcu_sub.error_code")?),
            (4, _) => return Err(wrong_kind("gcu_sub.error_code")),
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
            (11, Value::Int(v)) => {
                self.thermal_status = GcuSubThermalStatus(int(v, "gcu_sub.thermal_status")?)
            }
            (11, _) => return Err(wrong_kind("gcu_sub.thermal_status")),
            (12, Value::Int(v)) => {
                self.camera_status = GcuSubCameraStatus(int(v, "gcu_sub.camera_status")?)
            }
            (12, _) => return Err(wrong_kind("gcu_sub.camera_status")),
            (13, Value::Int(v)) => self.time_zone = int(v, "gcu_sub.time_zone")?,
            (13, _) => return Err(wrong_kind("gcu_sub.time_zone")),
            (14, Value::Bytes(v)) => self.reserved_67_68 = bytes(v, "gcu_sub.reserved_67_68")?,
            (14, _) => return Err(wrong_kind("gcu_sub.reserved_67_68")),
            _ => return Err(wrong_kind(Self::NAME)),
        }
        Ok(())
    }
}

impl GazeGuide {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "lon",
            ty: "s32",
            min: -2_147_483_648,
            max: 2_147_483_647,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(1e-07),
            unit: "deg",
        },
        ParamInfo {
            name: "lat",
            ty: "s32",
            min: -2_147_483_648,
            max: 2_147_483_647,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(1e-07),
            unit: "deg",
        },
        ParamInfo {
            name: "alt",
            ty: "s32",
            min: -2_147_483_648,
            max: 2_147_483_647,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(0.001),
            unit: "m",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.lon),
            i64::from(self.lat),
            i64::from(self.alt),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            lon: int(v0, "gaze_guide.lon")?,
            lat: int(v1, "gaze_guide.lat")?,
            alt: int(v2, "gaze_guide.alt")?,
        }))
    }
}

impl Track {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "action",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "x0",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y0",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "x1",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y1",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.action.raw()),
            i64::from(self.x0),
            i64::from(self.y0),
            i64::from(self.x1),
            i64::from(self.y1),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2, v3, v4] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            action: TrackAction::from_raw(int(v0, "track.action")?),
            x0: int(v1, "track.x0")?,
            y0: int(v2, "track.y0")?,
            x1: int(v3, "track.x1")?,
            y1: int(v4, "track.y1")?,
        }))
    }
}

impl ClickToAim {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "x",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.x), i64::from(self.y)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            x: int(v0, "click_to_aim.x")?,
            y: int(v1, "click_to_aim.y")?,
        }))
    }
}

impl OsdCoordinate {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "coord",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.coord.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            coord: OsdCoordSource::from_raw(int(v0, "osd_coordinate.coord")?),
        }))
    }
}

impl ImageReverse {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "reverse",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.reverse.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            reverse: ImageReverseMode::from_raw(int(v0, "image_reverse.reverse")?),
        }))
    }
}

impl TimeZone {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "zone",
        ty: "s8",
        min: -128,
        max: 127,
        members: &[],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "h",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.zone)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            zone: int(v0, "time_zone.zone")?,
        }))
    }
}

impl Shutter {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "cameras",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: true,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "shutter.cameras")?),
        }))
    }
}

impl Record {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "cameras",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: true,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "record.cameras")?),
        }))
    }
}

impl ZoomIn {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "cameras",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: true,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "zoom_in.cameras")?),
        }))
    }
}

impl ZoomOut {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "cameras",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: true,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "zoom_out.cameras")?),
        }))
    }
}

impl ZoomStop {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "cameras",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: true,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "zoom_stop.cameras")?),
        }))
    }
}

impl ZoomTo {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "cameras",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[],
            camera_mask: true,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "zoom",
            ty: "s16",
            min: -32_768,
            max: 32_767,
            members: &[],
            ranges: &[(-32_768, -10), (1, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.cameras.0), i64::from(self.zoom)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            cameras: CameraMask(int(v0, "zoom_to.cameras")?),
            zoom: int(v1, "zoom_to.zoom")?,
        }))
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
        ranges: &[(0, 10)],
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

impl NightVision {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "mode",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1, 2],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.mode.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            mode: NightVisionMode::from_raw(int(v0, "night_vision.mode")?),
        }))
    }
}

impl AreaTemp {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "action",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "x0",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y0",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "x1",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y1",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.action.raw()),
            i64::from(self.x0),
            i64::from(self.y0),
            i64::from(self.x1),
            i64::from(self.y1),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2, v3, v4] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            action: OnOff::from_raw(int(v0, "area_temp.action")?),
            x0: int(v1, "area_temp.x0")?,
            y0: int(v2, "area_temp.y0")?,
            x1: int(v3, "area_temp.x1")?,
            y1: int(v4, "area_temp.y1")?,
        }))
    }
}

impl TempAlert {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "action",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "high",
            ty: "s16",
            min: -32_768,
            max: 32_767,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(0.1),
            unit: "degC",
        },
        ParamInfo {
            name: "low",
            ty: "s16",
            min: -32_768,
            max: 32_767,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(0.1),
            unit: "degC",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.action.raw()),
            i64::from(self.high),
            i64::from(self.low),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            action: OnOff::from_raw(int(v0, "temp_alert.action")?),
            high: int(v1, "temp_alert.high")?,
            low: int(v2, "temp_alert.low")?,
        }))
    }
}

impl Isotherm {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "mode",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "high",
            ty: "s16",
            min: -32_768,
            max: 32_767,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(0.1),
            unit: "degC",
        },
        ParamInfo {
            name: "low",
            ty: "s16",
            min: -32_768,
            max: 32_767,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: Some(0.1),
            unit: "degC",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.mode.raw()),
            i64::from(self.high),
            i64::from(self.low),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            mode: IsothermMode::from_raw(int(v0, "isotherm.mode")?),
            high: int(v1, "isotherm.high")?,
            low: int(v2, "isotherm.low")?,
        }))
    }
}

impl SpotTemp {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[
        ParamInfo {
            name: "action",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "x",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
        ParamInfo {
            name: "y",
            ty: "u16",
            min: 0,
            max: 65_535,
            members: &[],
            ranges: &[(0, 10_000)],
            camera_mask: false,
            scale: None,
            unit: "",
        },
    ];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[
            i64::from(self.action.raw()),
            i64::from(self.x),
            i64::from(self.y),
        ])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0, v1, v2] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            action: OnOff::from_raw(int(v0, "spot_temp.action")?),
            x: int(v1, "spot_temp.x")?,
            y: int(v2, "spot_temp.y")?,
        }))
    }
}

impl Osd {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "display",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.display.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            display: OnOff::from_raw(int(v0, "osd.display")?),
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
        ranges: &[(0, 4)],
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

impl Detection {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "enable",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.enable.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            enable: OnOff::from_raw(int(v0, "detection.enable")?),
        }))
    }
}

impl DigitalZoom {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "enable",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 1],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.enable.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            enable: OnOff::from_raw(int(v0, "digital_zoom.enable")?),
        }))
    }
}

impl Lighting {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "intensity",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.intensity)])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            intensity: int(v0, "lighting.intensity")?,
        }))
    }
}

impl Ranging {
    /// The named parameters, in wire order (constant bytes are not listed).
    pub(crate) const PARAMS: &'static [ParamInfo] = &[ParamInfo {
        name: "mode",
        ty: "u8",
        min: 0,
        max: 255,
        members: &[0, 2],
        ranges: &[],
        camera_mask: false,
        scale: None,
        unit: "",
    }];

    /// The raw values of the named parameters, in that order.
    pub(crate) fn values(&self) -> ParamValues {
        ParamValues::from_slice(&[i64::from(self.mode.raw())])
    }

    /// The parameters from raw values in that order, unchecked; `None` for the wrong number.
    pub(crate) fn from_values(values: &[i64]) -> Result<Option<Self>, Error> {
        let [v0] = *values else {
            return Ok(None);
        };
        Ok(Some(Self {
            mode: RangingMode::from_raw(int(v0, "ranging.mode")?),
        }))
    }
}

/// The named parameters of `order`, in wire order (constant bytes are not listed).
pub const fn params(order: Order) -> &'static [ParamInfo] {
    match order {
        Order::OsdCoordinate => OsdCoordinate::PARAMS,
        Order::ImageReverse => ImageReverse::PARAMS,
        Order::TimeZone => TimeZone::PARAMS,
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
        Order::AreaTemp => AreaTemp::PARAMS,
        Order::TempAlert => TempAlert::PARAMS,
        Order::Isotherm => Isotherm::PARAMS,
        Order::SpotTemp => SpotTemp::PARAMS,
        Order::Osd => Osd::PARAMS,
        Order::Pip => Pip::PARAMS,
        Order::Detection => Detection::PARAMS,
        Order::DigitalZoom => DigitalZoom::PARAMS,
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
    /// use xfgcu::v0_2::{Command, Track, TrackAction};
    /// let cmd = Command::Track(Track { action: TrackAction::Start, x0: 1, y0: 2, x1: 3, y1: 4 });
    /// assert_eq!(cmd.param_values().as_slice(), &[1, 1, 2, 3, 4]);
    /// ```
    pub fn param_values(&self) -> ParamValues {
        match self {
            Self::OsdCoordinate(p) => p.values(),
            Self::ImageReverse(p) => p.values(),
            Self::TimeZone(p) => p.values(),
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
            Self::AreaTemp(p) => p.values(),
            Self::TempAlert(p) => p.values(),
            Self::Isotherm(p) => p.values(),
            Self::SpotTemp(p) => p.values(),
            Self::Osd(p) => p.values(),
            Self::Pip(p) => p.values(),
            Self::Detection(p) => p.values(),
            Self::DigitalZoom(p) => p.values(),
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
    /// use xfgcu::v0_2::{Command, Order};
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
            Order::OsdCoordinate => {
                Self::OsdCoordinate(OsdCoordinate::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::ImageReverse => {
                Self::ImageReverse(ImageReverse::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::TimeZone => {
                Self::TimeZone(TimeZone::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::AngleControl => match values {
                [] => Self::AngleControl,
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
            Order::Fpv => match values {
                [] => Self::Fpv,
                _ => return Err(wrong_count()),
            },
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
            Order::AreaTemp => {
                Self::AreaTemp(AreaTemp::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::TempAlert => {
                Self::TempAlert(TempAlert::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Isotherm => {
                Self::Isotherm(Isotherm::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::SpotTemp => {
                Self::SpotTemp(SpotTemp::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Osd => Self::Osd(Osd::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Pip => Self::Pip(Pip::from_values(values)?.ok_or_else(wrong_count)?),
            Order::Detection => {
                Self::Detection(Detection::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::DigitalZoom => {
                Self::DigitalZoom(DigitalZoom::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Lighting => {
                Self::Lighting(Lighting::from_values(values)?.ok_or_else(wrong_count)?)
            }
            Order::Ranging => Self::Ranging(Ranging::from_values(values)?.ok_or_else(wrong_count)?),
        };
        cmd.validate()?;
        Ok(cmd)
    }
}
