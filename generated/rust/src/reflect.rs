//! Dependency-free reflection: every frame field and command parameter by its spec name,
//! with get and set by index, so that generic code (a JSON mapping, a logger, a display)
//! needs no code per field.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit.
//!
//! ```
//! use xfgcu::reflect::{Fields, Value};
//! use xfgcu::HostMain;
//! let mut main = HostMain::default();
//! let i = HostMain::index_of("carrier_roll").unwrap();
//! main.set(i, Value::Int(-1132)).unwrap();
//! assert_eq!(main.carrier_roll, -1132);
//! assert_eq!(main.get(i), Some(Value::Int(-1132)));
//! assert!(main.set(i, Value::Int(40_000)).is_err()); // does not fit the s16
//! ```

use crate::commands::*;
#[allow(unused_imports)]
use crate::enums::*;
use crate::error::{Error, Invalid, Reason};
use crate::frames::*;

/// How a field is held.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// A plain integer.
    Int,
    /// An open enum, read and written as its raw integer.
    Enum,
    /// A bitfield, read and written as its raw integer; these are its members in bit order.
    Bits(&'static [Bit]),
    /// A run of bytes (reserved bytes).
    Bytes,
}

/// A member of a bitfield.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Bit {
    /// The spec name.
    pub name: &'static str,
    /// The least significant bit.
    pub lsb: u8,
    /// The width in bits.
    pub width: u8,
    /// True for reserved bits.
    pub reserved: bool,
}

impl Bit {
    /// The largest value of the member: `2^width - 1`.
    pub const fn mask(&self) -> u32 {
        match 1u32.checked_shl(self.width as u32) {
            Some(v) => v.wrapping_sub(1),
            None => u32::MAX,
        }
    }

    /// The member's value in the bitfield's raw integer `raw`.
    pub const fn get(&self, raw: u32) -> u32 {
        raw.wrapping_shr(self.lsb as u32) & self.mask()
    }

    /// `raw` with the member set to `value`; a value wider than the member is `None`.
    pub const fn put(&self, raw: u32, value: u32) -> Option<u32> {
        if value > self.mask() {
            return None;
        }
        let shifted = self.mask().wrapping_shl(self.lsb as u32);
        Some((raw & !shifted) | value.wrapping_shl(self.lsb as u32))
    }
}

/// A frame field.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FieldInfo {
    /// The spec name.
    pub name: &'static str,
    /// How the field is held.
    pub kind: Kind,
    /// The spec type: `u8`, `s8`, `u16`, `s16`, `u32`, `s32` or `bytes`.
    pub ty: &'static str,
    /// The offset in the packet.
    pub offset: usize,
    /// The size in bytes.
    pub size: usize,
    /// The smallest raw value the type holds (0 for bytes).
    pub min: i64,
    /// The largest raw value the type holds (0 for bytes).
    pub max: i64,
    /// The ranges the document gives (documented, not enforced for frame fields).
    pub ranges: &'static [(i64, i64)],
    /// Engineering value = raw * scale, in `unit`.
    pub scale: Option<f64>,
    /// The unit of the engineering value.
    pub unit: &'static str,
}

/// A field's value: an integer (raw), or bytes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Value<'a> {
    /// The raw integer of an integer, enum or bitfield field.
    Int(i64),
    /// The bytes of a bytes field.
    Bytes(&'a [u8]),
}

/// A frame whose fields can be listed, read and written by index.
pub trait Fields: Sized + Default {
    /// The spec name of the frame, e.g. `"host_main"`.
    const NAME: &'static str;
    /// Every field, in wire order.
    const FIELDS: &'static [FieldInfo];

    /// The value of field `index`, or `None` past the last field.
    fn get(&self, index: usize) -> Option<Value<'_>>;

    /// Sets field `index`. A value its type cannot hold, bytes of the wrong count, or a value
    /// of the wrong kind is [`Error::InvalidValue`]; an index past the last field too.
    fn set(&mut self, index: usize, value: Value<'_>) -> Result<(), Error>;

    /// The index of the field named `name`.
    fn index_of(name: &str) -> Option<usize> {
        Self::FIELDS.iter().position(|f| f.name == name)
    }
}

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

/// A named command parameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ParamInfo {
    /// The spec name.
    pub name: &'static str,
    /// The spec type.
    pub ty: &'static str,
    /// The smallest raw value the type holds.
    pub min: i64,
    /// The largest raw value the type holds.
    pub max: i64,
    /// The values of its enum (empty when it has none): encode and decode allow only these.
    pub members: &'static [i64],
    /// The ranges encode and decode enforce (empty when the type's limits suffice).
    pub ranges: &'static [(i64, i64)],
    /// True for a camera mask.
    pub camera_mask: bool,
    /// Engineering value = raw * scale, in `unit`.
    pub scale: Option<f64>,
    /// The unit of the engineering value.
    pub unit: &'static str,
}

impl ParamInfo {
    /// True when the parameter is an enum.
    pub const fn is_enum(&self) -> bool {
        !self.members.is_empty()
    }
}

/// The named parameters of `order`, in wire order (constant bytes are not listed).
pub const fn params(order: Order) -> &'static [ParamInfo] {
    match order {
        Order::OsdCoordinate => &[ParamInfo {
            name: "coord",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::ImageReverse => &[ParamInfo {
            name: "reverse",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::TimeZone => &[ParamInfo {
            name: "zone",
            ty: "s8",
            min: -128,
            max: 127,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "h",
        }],
        Order::GazeGuide => &[
            ParamInfo {
                name: "lon",
                ty: "s32",
                min: -2_147_483_648,
                max: 2_147_483_647,
                members: &[],
                ranges: &[(-1_800_000_000, 1_800_000_000)],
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
                ranges: &[(-900_000_000, 900_000_000)],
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
        ],
        Order::Track => &[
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
        ],
        Order::ClickToAim => &[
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
        ],
        Order::ZoomIn => &[ParamInfo {
            name: "cameras",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[],
            camera_mask: true,
            scale: None,
            unit: "",
        }],
        Order::ZoomOut => &[ParamInfo {
            name: "cameras",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[],
            camera_mask: true,
            scale: None,
            unit: "",
        }],
        Order::ZoomStop => &[ParamInfo {
            name: "cameras",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[],
            camera_mask: true,
            scale: None,
            unit: "",
        }],
        Order::ZoomTo => &[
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
        ],
        Order::Palette => &[ParamInfo {
            name: "palette",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[(0, 10)],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::NightVision => &[ParamInfo {
            name: "mode",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1, 2],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::AreaTemp => &[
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
        ],
        Order::TempAlert => &[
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
        ],
        Order::Isotherm => &[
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
        ],
        Order::SpotTemp => &[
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
        ],
        Order::Osd => &[ParamInfo {
            name: "display",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::Pip => &[ParamInfo {
            name: "mode",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[(0, 4)],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::Detection => &[ParamInfo {
            name: "enable",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::DigitalZoom => &[ParamInfo {
            name: "enable",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 1],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::Lighting => &[ParamInfo {
            name: "intensity",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        Order::Ranging => &[ParamInfo {
            name: "mode",
            ty: "u8",
            min: 0,
            max: 255,
            members: &[0, 2],
            ranges: &[],
            camera_mask: false,
            scale: None,
            unit: "",
        }],
        _ => &[],
    }
}

/// The raw values of a command's named parameters, in wire order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ParamValues {
    values: [i64; MAX_PARAMS],
    len: usize,
}

impl ParamValues {
    /// The values.
    pub fn as_slice(&self) -> &[i64] {
        self.values.get(..self.len).unwrap_or(&[])
    }
}

impl Command {
    /// The raw values of the named parameters, in the order of [`params`] (none for
    /// [`Command::Unknown`]).
    ///
    /// ```
    /// use xfgcu::{Command, Track, TrackAction};
    /// let cmd = Command::Track(Track { action: TrackAction::Start, x0: 1, y0: 2, x1: 3, y1: 4 });
    /// assert_eq!(cmd.param_values().as_slice(), &[1, 1, 2, 3, 4]);
    /// ```
    pub fn param_values(&self) -> ParamValues {
        let mut out = ParamValues::default();
        let values: &[i64] = match self {
            Self::OsdCoordinate(p) => &[i64::from(p.coord.raw())],
            Self::ImageReverse(p) => &[i64::from(p.reverse.raw())],
            Self::TimeZone(p) => &[i64::from(p.zone)],
            Self::GazeGuide(p) => &[i64::from(p.lon), i64::from(p.lat), i64::from(p.alt)],
            Self::Track(p) => &[
                i64::from(p.action.raw()),
                i64::from(p.x0),
                i64::from(p.y0),
                i64::from(p.x1),
                i64::from(p.y1),
            ],
            Self::ClickToAim(p) => &[i64::from(p.x), i64::from(p.y)],
            Self::ZoomIn(p) => &[i64::from(p.cameras.0)],
            Self::ZoomOut(p) => &[i64::from(p.cameras.0)],
            Self::ZoomStop(p) => &[i64::from(p.cameras.0)],
            Self::ZoomTo(p) => &[i64::from(p.cameras.0), i64::from(p.zoom)],
            Self::Palette(p) => &[i64::from(p.palette)],
            Self::NightVision(p) => &[i64::from(p.mode.raw())],
            Self::AreaTemp(p) => &[
                i64::from(p.action.raw()),
                i64::from(p.x0),
                i64::from(p.y0),
                i64::from(p.x1),
                i64::from(p.y1),
            ],
            Self::TempAlert(p) => &[
                i64::from(p.action.raw()),
                i64::from(p.high),
                i64::from(p.low),
            ],
            Self::Isotherm(p) => &[i64::from(p.mode.raw()), i64::from(p.high), i64::from(p.low)],
            Self::SpotTemp(p) => &[i64::from(p.action.raw()), i64::from(p.x), i64::from(p.y)],
            Self::Osd(p) => &[i64::from(p.display.raw())],
            Self::Pip(p) => &[i64::from(p.mode)],
            Self::Detection(p) => &[i64::from(p.enable.raw())],
            Self::DigitalZoom(p) => &[i64::from(p.enable.raw())],
            Self::Lighting(p) => &[i64::from(p.intensity)],
            Self::Ranging(p) => &[i64::from(p.mode.raw())],
            _ => &[],
        };
        if let Some(dst) = out.values.get_mut(..values.len()) {
            dst.copy_from_slice(values);
            out.len = values.len();
        }
        out
    }

    /// The command of `order` from the raw values of its named parameters, in the order of
    /// [`params`]. A value its type cannot hold, the wrong number of values, or a value outside
    /// the spec's ranges and enums is [`Error::InvalidValue`].
    ///
    /// ```
    /// use xfgcu::{Command, Order};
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
            Order::OsdCoordinate => match *values {
                [v0] => Self::OsdCoordinate(OsdCoordinate {
                    coord: OsdCoordSource::from_raw(int(v0, "osd_coordinate.coord")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::ImageReverse => match *values {
                [v0] => Self::ImageReverse(ImageReverse {
                    reverse: ImageReverseMode::from_raw(int(v0, "image_reverse.reverse")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::TimeZone => match *values {
                [v0] => Self::TimeZone(TimeZone {
                    zone: int(v0, "time_zone.zone")?,
                }),
                _ => return Err(wrong_count()),
            },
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
            Order::GazeGuide => match *values {
                [v0, v1, v2] => Self::GazeGuide(GazeGuide {
                    lon: int(v0, "gaze_guide.lon")?,
                    lat: int(v1, "gaze_guide.lat")?,
                    alt: int(v2, "gaze_guide.alt")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::GazeLock => match values {
                [] => Self::GazeLock,
                _ => return Err(wrong_count()),
            },
            Order::Track => match *values {
                [v0, v1, v2, v3, v4] => Self::Track(Track {
                    action: TrackAction::from_raw(int(v0, "track.action")?),
                    x0: int(v1, "track.x0")?,
                    y0: int(v2, "track.y0")?,
                    x1: int(v3, "track.x1")?,
                    y1: int(v4, "track.y1")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::ClickToAim => match *values {
                [v0, v1] => Self::ClickToAim(ClickToAim {
                    x: int(v0, "click_to_aim.x")?,
                    y: int(v1, "click_to_aim.y")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Fpv => match values {
                [] => Self::Fpv,
                _ => return Err(wrong_count()),
            },
            Order::Shutter => match values {
                [] => Self::Shutter,
                _ => return Err(wrong_count()),
            },
            Order::Record => match values {
                [] => Self::Record,
                _ => return Err(wrong_count()),
            },
            Order::ZoomIn => match *values {
                [v0] => Self::ZoomIn(ZoomIn {
                    cameras: CameraMask(int(v0, "zoom_in.cameras")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::ZoomOut => match *values {
                [v0] => Self::ZoomOut(ZoomOut {
                    cameras: CameraMask(int(v0, "zoom_out.cameras")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::ZoomStop => match *values {
                [v0] => Self::ZoomStop(ZoomStop {
                    cameras: CameraMask(int(v0, "zoom_stop.cameras")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::ZoomTo => match *values {
                [v0, v1] => Self::ZoomTo(ZoomTo {
                    cameras: CameraMask(int(v0, "zoom_to.cameras")?),
                    zoom: int(v1, "zoom_to.zoom")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Focus => match values {
                [] => Self::Focus,
                _ => return Err(wrong_count()),
            },
            Order::Palette => match *values {
                [v0] => Self::Palette(Palette {
                    palette: int(v0, "palette.palette")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::NightVision => match *values {
                [v0] => Self::NightVision(NightVision {
                    mode: NightVisionMode::from_raw(int(v0, "night_vision.mode")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::AreaTemp => match *values {
                [v0, v1, v2, v3, v4] => Self::AreaTemp(AreaTemp {
                    action: OnOff::from_raw(int(v0, "area_temp.action")?),
                    x0: int(v1, "area_temp.x0")?,
                    y0: int(v2, "area_temp.y0")?,
                    x1: int(v3, "area_temp.x1")?,
                    y1: int(v4, "area_temp.y1")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::TempAlert => match *values {
                [v0, v1, v2] => Self::TempAlert(TempAlert {
                    action: OnOff::from_raw(int(v0, "temp_alert.action")?),
                    high: int(v1, "temp_alert.high")?,
                    low: int(v2, "temp_alert.low")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Isotherm => match *values {
                [v0, v1, v2] => Self::Isotherm(Isotherm {
                    mode: IsothermMode::from_raw(int(v0, "isotherm.mode")?),
                    high: int(v1, "isotherm.high")?,
                    low: int(v2, "isotherm.low")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::SpotTemp => match *values {
                [v0, v1, v2] => Self::SpotTemp(SpotTemp {
                    action: OnOff::from_raw(int(v0, "spot_temp.action")?),
                    x: int(v1, "spot_temp.x")?,
                    y: int(v2, "spot_temp.y")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Osd => match *values {
                [v0] => Self::Osd(Osd {
                    display: OnOff::from_raw(int(v0, "osd.display")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::Pip => match *values {
                [v0] => Self::Pip(Pip {
                    mode: int(v0, "pip.mode")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Detection => match *values {
                [v0] => Self::Detection(Detection {
                    enable: OnOff::from_raw(int(v0, "detection.enable")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::DigitalZoom => match *values {
                [v0] => Self::DigitalZoom(DigitalZoom {
                    enable: OnOff::from_raw(int(v0, "digital_zoom.enable")?),
                }),
                _ => return Err(wrong_count()),
            },
            Order::Lighting => match *values {
                [v0] => Self::Lighting(Lighting {
                    intensity: int(v0, "lighting.intensity")?,
                }),
                _ => return Err(wrong_count()),
            },
            Order::Ranging => match *values {
                [v0] => Self::Ranging(Ranging {
                    mode: RangingMode::from_raw(int(v0, "ranging.mode")?),
                }),
                _ => return Err(wrong_count()),
            },
        };
        cmd.validate()?;
        Ok(cmd)
    }
}
