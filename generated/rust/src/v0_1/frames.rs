//! The four 32-byte frames: main and sub, from the host and from the GCU.
//!
//! Generated from spec/gcu-v2.0.2.yaml (document V2.0.2, protocol V0.1) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Fields hold the raw integers of the wire; methods named `<field>_<unit>` give engineering
//! units and `set_<field>_<unit>` set the raw value from them (rounded). Bitfields are
//! newtypes over their raw integer with one accessor per member, reserved bits included, so
//! decoding loses nothing. The ranges the document gives for frame fields are documented but
//! not enforced: a pod reporting a value outside one still decodes.
//!
//! A frame or bitfield the newest version (v0_2) has with the same name, layout,
//! ranges and enums is that version's type (generator/model.py `Spec.frame_same`,
//! `bitfield_same`).

pub use crate::v0_2::{HostMain, HostMainStatus, HostSub};

#[allow(unused_imports)]
use super::enums::*;
use crate::error::{Error, Invalid, Reason};
use crate::wire::{put, take};

/// `gcu_main.camera_status` (bytes 6-7): Pod status (named camera status before V2.0.5).
///
/// The raw u16 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuMainCameraStatus(pub u16);

impl GcuMainCameraStatus {
    /// Every member: (name, least significant bit, width in bits), in bit order.
    pub const MEMBERS: [(&'static str, u8, u8); 9] = [
        ("tracking_success", 0, 1),
        ("reserved_b1_6", 1, 6),
        ("range_valid", 7, 1),
        ("ranging_on", 8, 1),
        ("night_vision_on", 9, 1),
        ("lighting_on", 10, 1),
        ("reserved_b11", 11, 1),
        ("upward_power_on", 12, 1),
        ("reserved_b13_15", 13, 3),
    ];

    /// B0: 0 - tracking fail; 1 - tracking success
    pub const fn tracking_success(self) -> bool {
        self.0 & 0x01 != 0
    }

    /// Sets B0: 0 - tracking fail; 1 - tracking success
    pub fn set_tracking_success(&mut self, on: bool) {
        if on {
            self.0 |= 0x01;
        } else {
            self.0 &= !0x01;
        }
    }

    /// B1~B6 (reserved): Reserved
    pub const fn reserved_b1_6(self) -> u8 {
        ((self.0 >> 1) & 0x3F) as u8
    }

    /// Sets B1~B6 (reserved): Reserved
    ///
    /// A value wider than 6 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b1_6(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x3F {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_main.camera_status.reserved_b1_6",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0x7E) | u16::from(value).wrapping_shl(1);
        Ok(())
    }

    /// B7: 0 - range and target coordinate invalid; 1 - valid
    pub const fn range_valid(self) -> bool {
        self.0 & 0x80 != 0
    }

    /// Sets B7: 0 - range and target coordinate invalid; 1 - valid
    pub fn set_range_valid(&mut self, on: bool) {
        if on {
            self.0 |= 0x80;
        } else {
            self.0 &= !0x80;
        }
    }

    /// B8: 0 - ranging off; 1 - ranging on
    pub const fn ranging_on(self) -> bool {
        self.0 & 0x0100 != 0
    }

    /// Sets B8: 0 - ranging off; 1 - ranging on
    pub fn set_ranging_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x0100;
        } else {
            self.0 &= !0x0100;
        }
    }

    /// B9: 0 - night vision off; 1 - night vision on
    pub const fn night_vision_on(self) -> bool {
        self.0 & 0x0200 != 0
    }

    /// Sets B9: 0 - night vision off; 1 - night vision on
    pub fn set_night_vision_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x0200;
        } else {
            self.0 &= !0x0200;
        }
    }

    /// B10: 0 - lighting off; 1 - lighting on
    pub const fn lighting_on(self) -> bool {
        self.0 & 0x0400 != 0
    }

    /// Sets B10: 0 - lighting off; 1 - lighting on
    pub fn set_lighting_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x0400;
        } else {
            self.0 &= !0x0400;
        }
    }

    /// B11 (reserved): Reserved (exposure mode before V0.1)
    pub const fn reserved_b11(self) -> bool {
        self.0 & 0x0800 != 0
    }

    /// Sets B11 (reserved): Reserved (exposure mode before V0.1)
    pub fn set_reserved_b11(&mut self, on: bool) {
        if on {
            self.0 |= 0x0800;
        } else {
            self.0 &= !0x0800;
        }
    }

    /// B12: 0 - downward power-on; 1 - upward power-on
    pub const fn upward_power_on(self) -> bool {
        self.0 & 0x1000 != 0
    }

    /// Sets B12: 0 - downward power-on; 1 - upward power-on
    pub fn set_upward_power_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x1000;
        } else {
            self.0 &= !0x1000;
        }
    }

    /// B13~B15 (reserved): Reserved
    pub const fn reserved_b13_15(self) -> u8 {
        ((self.0 >> 13) & 0x07) as u8
    }

    /// Sets B13~B15 (reserved): Reserved
    ///
    /// A value wider than 3 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b13_15(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x07 {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_main.camera_status.reserved_b13_15",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0xE000) | u16::from(value).wrapping_shl(13);
        Ok(())
    }
}

/// Main data frame from the GCU.
///
/// Bytes 5-36 of a gcu packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuMain {
    /// Byte 5, u8. Pod operating mode.
    pub mode: PodMode,
    /// Bytes 6-7, u16. Pod status (named camera status before V2.0.5). See erratum
    /// E-POD-STATUS-BYTE-ORDER.
    pub camera_status: GcuMainCameraStatus,
    /// Bytes 8-9, s16, range \[-1000, 1000\]. Horizontal target-missing; origin at the
    /// screen centre, rightward positive.
    pub miss_horizontal: i16,
    /// Bytes 10-11, s16, range \[-1000, 1000\]. Vertical target-missing; origin at the
    /// screen centre, downward positive.
    pub miss_vertical: i16,
    /// Bytes 12-13, s16, resolution 0.01 deg, range \[-18000, 17999\]. X-axis angle of
    /// the camera relative to the carrier, \[-18000,18000). From the motor encoders,
    /// independent of the carrier's INS. Camera coordinate system and rotate order per
    /// Appendix 4.
    pub rel_angle_x: i16,
    /// Bytes 14-15, s16, resolution 0.01 deg, range \[-18000, 17999\]. Y-axis angle of
    /// the camera relative to the carrier.
    pub rel_angle_y: i16,
    /// Bytes 16-17, s16, resolution 0.01 deg, range \[-18000, 17999\]. Z-axis angle of
    /// the camera relative to the carrier.
    pub rel_angle_z: i16,
    /// Bytes 18-19, s16, resolution 0.01 deg, range \[-9000, 9000\]. Absolute roll
    /// angle of camera; depends on the carrier's INS data. See erratum
    /// E-ROLL-PITCH-RANGES.
    pub abs_roll: i16,
    /// Bytes 20-21, s16, resolution 0.01 deg, range \[-18000, 17999\]. Absolute pitch
    /// angle of camera, \[-18000,18000). See erratum E-ROLL-PITCH-RANGES.
    pub abs_pitch: i16,
    /// Bytes 22-23, u16, resolution 0.01 deg, range \[0, 35999\]. Absolute yaw angle of
    /// camera, \[0,36000). Two real pods have sent it signed. See erratum
    /// E-CAMERA-YAW-SIGNED.
    pub abs_yaw: u16,
    /// Bytes 24-25, s16, resolution 0.01 deg/s. X-axis absolute angular velocity of
    /// camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION.
    pub ang_vel_x: i16,
    /// Bytes 26-27, s16, resolution 0.01 deg/s. Y-axis absolute angular velocity of
    /// camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION.
    pub ang_vel_y: i16,
    /// Bytes 28-29, s16, resolution 0.01 deg/s. Z-axis absolute angular velocity of
    /// camera. See erratum E-CAMERA-ANGULAR-VELOCITY-RESOLUTION.
    pub ang_vel_z: i16,
    /// Bytes 30-36, bytes\[7\]. Reserved
    pub reserved_30_36: [u8; 7],
}

impl GcuMain {
    /// The frame's first byte in the packet.
    pub const OFFSET: usize = 5;
    /// The frame's size in bytes.
    pub const SIZE: usize = 32;

    /// The frame from its 32 bytes.
    pub fn from_bytes(b: &[u8; 32]) -> Self {
        Self {
            mode: PodMode::from_raw(u8::from_le_bytes(take(b, 0))),
            camera_status: GcuMainCameraStatus(u16::from_le_bytes(take(b, 1))),
            miss_horizontal: i16::from_le_bytes(take(b, 3)),
            miss_vertical: i16::from_le_bytes(take(b, 5)),
            rel_angle_x: i16::from_le_bytes(take(b, 7)),
            rel_angle_y: i16::from_le_bytes(take(b, 9)),
            rel_angle_z: i16::from_le_bytes(take(b, 11)),
            abs_roll: i16::from_le_bytes(take(b, 13)),
            abs_pitch: i16::from_le_bytes(take(b, 15)),
            abs_yaw: u16::from_le_bytes(take(b, 17)),
            ang_vel_x: i16::from_le_bytes(take(b, 19)),
            ang_vel_y: i16::from_le_bytes(take(b, 21)),
            ang_vel_z: i16::from_le_bytes(take(b, 23)),
            reserved_30_36: take(b, 25),
        }
    }

    /// The frame's 32 bytes.
    pub fn to_bytes(&self) -> [u8; 32] {
        let mut b = [0u8; 32];
        self.write_into(&mut b);
        b
    }

    /// Writes the frame's 32 bytes into `b` (every byte: the fields cover the frame).
    pub(crate) fn write_into(&self, b: &mut [u8; 32]) {
        put(b, 0, &self.mode.raw().to_le_bytes());
        put(b, 1, &self.camera_status.0.to_le_bytes());
        put(b, 3, &self.miss_horizontal.to_le_bytes());
        put(b, 5, &self.miss_vertical.to_le_bytes());
        put(b, 7, &self.rel_angle_x.to_le_bytes());
        put(b, 9, &self.rel_angle_y.to_le_bytes());
        put(b, 11, &self.rel_angle_z.to_le_bytes());
        put(b, 13, &self.abs_roll.to_le_bytes());
        put(b, 15, &self.abs_pitch.to_le_bytes());
        put(b, 17, &self.abs_yaw.to_le_bytes());
        put(b, 19, &self.ang_vel_x.to_le_bytes());
        put(b, 21, &self.ang_vel_y.to_le_bytes());
        put(b, 23, &self.ang_vel_z.to_le_bytes());
        put(b, 25, &self.reserved_30_36);
    }

    /// `rel_angle_x` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.rel_angle_x = 1234;
    /// assert_eq!(x.rel_angle_x_deg(), 12.34);
    /// x.set_rel_angle_x_deg(12.34).unwrap();
    /// assert_eq!(x.rel_angle_x, 1234);
    /// ```
    pub fn rel_angle_x_deg(&self) -> f32 {
        f32::from(self.rel_angle_x) / 100.0
    }

    /// Sets `rel_angle_x` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_rel_angle_x_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.rel_angle_x = crate::wire::round_to(scaled, "gcu_main.rel_angle_x")?;
        Ok(())
    }

    /// `rel_angle_y` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.rel_angle_y = 1234;
    /// assert_eq!(x.rel_angle_y_deg(), 12.34);
    /// x.set_rel_angle_y_deg(12.34).unwrap();
    /// assert_eq!(x.rel_angle_y, 1234);
    /// ```
    pub fn rel_angle_y_deg(&self) -> f32 {
        f32::from(self.rel_angle_y) / 100.0
    }

    /// Sets `rel_angle_y` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_rel_angle_y_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.rel_angle_y = crate::wire::round_to(scaled, "gcu_main.rel_angle_y")?;
        Ok(())
    }

    /// `rel_angle_z` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.rel_angle_z = 1234;
    /// assert_eq!(x.rel_angle_z_deg(), 12.34);
    /// x.set_rel_angle_z_deg(12.34).unwrap();
    /// assert_eq!(x.rel_angle_z, 1234);
    /// ```
    pub fn rel_angle_z_deg(&self) -> f32 {
        f32::from(self.rel_angle_z) / 100.0
    }

    /// Sets `rel_angle_z` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_rel_angle_z_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.rel_angle_z = crate::wire::round_to(scaled, "gcu_main.rel_angle_z")?;
        Ok(())
    }

    /// `abs_roll` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.abs_roll = 1234;
    /// assert_eq!(x.abs_roll_deg(), 12.34);
    /// x.set_abs_roll_deg(12.34).unwrap();
    /// assert_eq!(x.abs_roll, 1234);
    /// ```
    pub fn abs_roll_deg(&self) -> f32 {
        f32::from(self.abs_roll) / 100.0
    }

    /// Sets `abs_roll` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_abs_roll_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.abs_roll = crate::wire::round_to(scaled, "gcu_main.abs_roll")?;
        Ok(())
    }

    /// `abs_pitch` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.abs_pitch = 1234;
    /// assert_eq!(x.abs_pitch_deg(), 12.34);
    /// x.set_abs_pitch_deg(12.34).unwrap();
    /// assert_eq!(x.abs_pitch, 1234);
    /// ```
    pub fn abs_pitch_deg(&self) -> f32 {
        f32::from(self.abs_pitch) / 100.0
    }

    /// Sets `abs_pitch` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_abs_pitch_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.abs_pitch = crate::wire::round_to(scaled, "gcu_main.abs_pitch")?;
        Ok(())
    }

    /// `abs_yaw` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.abs_yaw = 1234;
    /// assert_eq!(x.abs_yaw_deg(), 12.34);
    /// x.set_abs_yaw_deg(12.34).unwrap();
    /// assert_eq!(x.abs_yaw, 1234);
    /// ```
    pub fn abs_yaw_deg(&self) -> f32 {
        f32::from(self.abs_yaw) / 100.0
    }

    /// Sets `abs_yaw` from deg, rounded half to even; a value
    /// the raw u16 cannot hold is [`Error::InvalidValue`].
    pub fn set_abs_yaw_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.abs_yaw = crate::wire::round_to(scaled, "gcu_main.abs_yaw")?;
        Ok(())
    }

    /// `ang_vel_x` in deg/s (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.ang_vel_x = 1234;
    /// assert_eq!(x.ang_vel_x_dps(), 12.34);
    /// x.set_ang_vel_x_dps(12.34).unwrap();
    /// assert_eq!(x.ang_vel_x, 1234);
    /// ```
    pub fn ang_vel_x_dps(&self) -> f32 {
        f32::from(self.ang_vel_x) / 100.0
    }

    /// Sets `ang_vel_x` from deg/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_ang_vel_x_dps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.ang_vel_x = crate::wire::round_to(scaled, "gcu_main.ang_vel_x")?;
        Ok(())
    }

    /// `ang_vel_y` in deg/s (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.ang_vel_y = 1234;
    /// assert_eq!(x.ang_vel_y_dps(), 12.34);
    /// x.set_ang_vel_y_dps(12.34).unwrap();
    /// assert_eq!(x.ang_vel_y, 1234);
    /// ```
    pub fn ang_vel_y_dps(&self) -> f32 {
        f32::from(self.ang_vel_y) / 100.0
    }

    /// Sets `ang_vel_y` from deg/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_ang_vel_y_dps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.ang_vel_y = crate::wire::round_to(scaled, "gcu_main.ang_vel_y")?;
        Ok(())
    }

    /// `ang_vel_z` in deg/s (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuMain::default();
    /// x.ang_vel_z = 1234;
    /// assert_eq!(x.ang_vel_z_dps(), 12.34);
    /// x.set_ang_vel_z_dps(12.34).unwrap();
    /// assert_eq!(x.ang_vel_z, 1234);
    /// ```
    pub fn ang_vel_z_dps(&self) -> f32 {
        f32::from(self.ang_vel_z) / 100.0
    }

    /// Sets `ang_vel_z` from deg/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_ang_vel_z_dps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.ang_vel_z = crate::wire::round_to(scaled, "gcu_main.ang_vel_z")?;
        Ok(())
    }
}

/// Sub data frame from the GCU (header 0x01). Bytes 37-68 are all 0x00 when an illegal
/// sub-frame header was requested.
///
/// Bytes 37-68 of a gcu packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuSub {
    /// Byte 37, u8. Sub-frame header, 0x01
    pub header: u8,
    /// Byte 38, u8, resolution 0.1. Hardware version (0x1F reads 3.1). See erratum
    /// E-VERSION-SCALE.
    pub hw_version: u8,
    /// Byte 39, u8, resolution 0.1. Firmware version (0x32 reads 5.0). See erratum
    /// E-VERSION-SCALE.
    pub fw_version: u8,
    /// Byte 40, u8. Pod code, Appendix 7.
    pub pod_code: PodCode,
    /// Bytes 41-42, bytes\[2\]. Reserved (error code since V2.0.5)
    pub reserved_41_42: [u8; 2],
    /// Bytes 43-46, s32, resolution 0.1 m. Distance from target, from the range finder.
    /// -1 m or 0 m means an invalid measurement. See erratum E-DISTANCE-INVALID-VALUE.
    pub target_distance: i32,
    /// Bytes 47-50, s32, resolution 1e-07 deg, range \[-1800000000, 1800000000\].
    /// Longitude of target; depends on the carrier's INS data.
    pub target_lon: i32,
    /// Bytes 51-54, s32, resolution 1e-07 deg, range \[-900000000, 900000000\].
    /// Latitude of target; depends on the carrier's INS data. See erratum
    /// E-A2-LATITUDE-BYTES.
    pub target_lat: i32,
    /// Bytes 55-58, s32, resolution 0.001 m. Altitude of target, resolution 1 mm;
    /// depends on the carrier's INS data.
    pub target_alt: i32,
    /// Bytes 59-60, u16, resolution 0.1 x. Current zoom rate of camera 1 (the
    /// visible-light zoom camera by default).
    pub zoom_cam1: u16,
    /// Bytes 61-62, u16, resolution 0.1 x. Current zoom rate of camera 2 (the thermal
    /// camera by default).
    pub zoom_cam2: u16,
    /// Bytes 63-68, bytes\[6\]. Reserved (thermal camera status, camera status and time
    /// zone since V2.0.5)
    pub reserved_63_68: [u8; 6],
}

impl GcuSub {
    /// The frame's first byte in the packet.
    pub const OFFSET: usize = 37;
    /// The frame's size in bytes.
    pub const SIZE: usize = 32;

    /// The frame from its 32 bytes.
    pub fn from_bytes(b: &[u8; 32]) -> Self {
        Self {
            header: u8::from_le_bytes(take(b, 0)),
            hw_version: u8::from_le_bytes(take(b, 1)),
            fw_version: u8::from_le_bytes(take(b, 2)),
            pod_code: PodCode::from_raw(u8::from_le_bytes(take(b, 3))),
            reserved_41_42: take(b, 4),
            target_distance: i32::from_le_bytes(take(b, 6)),
            target_lon: i32::from_le_bytes(take(b, 10)),
            target_lat: i32::from_le_bytes(take(b, 14)),
            target_alt: i32::from_le_bytes(take(b, 18)),
            zoom_cam1: u16::from_le_bytes(take(b, 22)),
            zoom_cam2: u16::from_le_bytes(take(b, 24)),
            reserved_63_68: take(b, 26),
        }
    }

    /// The frame's 32 bytes.
    pub fn to_bytes(&self) -> [u8; 32] {
        let mut b = [0u8; 32];
        self.write_into(&mut b);
        b
    }

    /// Writes the frame's 32 bytes into `b` (every byte: the fields cover the frame).
    pub(crate) fn write_into(&self, b: &mut [u8; 32]) {
        put(b, 0, &self.header.to_le_bytes());
        put(b, 1, &self.hw_version.to_le_bytes());
        put(b, 2, &self.fw_version.to_le_bytes());
        put(b, 3, &self.pod_code.raw().to_le_bytes());
        put(b, 4, &self.reserved_41_42);
        put(b, 6, &self.target_distance.to_le_bytes());
        put(b, 10, &self.target_lon.to_le_bytes());
        put(b, 14, &self.target_lat.to_le_bytes());
        put(b, 18, &self.target_alt.to_le_bytes());
        put(b, 22, &self.zoom_cam1.to_le_bytes());
        put(b, 24, &self.zoom_cam2.to_le_bytes());
        put(b, 26, &self.reserved_63_68);
    }

    /// `hw_version` in units (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.hw_version = 123;
    /// assert_eq!(x.hw_version_value(), 12.3);
    /// x.set_hw_version_value(12.3).unwrap();
    /// assert_eq!(x.hw_version, 123);
    /// ```
    pub fn hw_version_value(&self) -> f32 {
        f32::from(self.hw_version) / 10.0
    }

    /// Sets `hw_version` from units, rounded half to even; a value
    /// the raw u8 cannot hold is [`Error::InvalidValue`].
    pub fn set_hw_version_value(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.hw_version = crate::wire::round_to(scaled, "gcu_sub.hw_version")?;
        Ok(())
    }

    /// `fw_version` in units (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.fw_version = 123;
    /// assert_eq!(x.fw_version_value(), 12.3);
    /// x.set_fw_version_value(12.3).unwrap();
    /// assert_eq!(x.fw_version, 123);
    /// ```
    pub fn fw_version_value(&self) -> f32 {
        f32::from(self.fw_version) / 10.0
    }

    /// Sets `fw_version` from units, rounded half to even; a value
    /// the raw u8 cannot hold is [`Error::InvalidValue`].
    pub fn set_fw_version_value(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.fw_version = crate::wire::round_to(scaled, "gcu_sub.fw_version")?;
        Ok(())
    }

    /// `target_distance` in m (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.target_distance = 123456789;
    /// assert_eq!(x.target_distance_m(), 12345678.9);
    /// x.set_target_distance_m(12345678.9).unwrap();
    /// assert_eq!(x.target_distance, 123456789);
    /// ```
    pub fn target_distance_m(&self) -> f64 {
        f64::from(self.target_distance) / 10.0
    }

    /// Sets `target_distance` from m, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_target_distance_m(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10.0;
        self.target_distance = crate::wire::round_to(scaled, "gcu_sub.target_distance")?;
        Ok(())
    }

    /// `target_lon` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.target_lon = 123456789;
    /// assert_eq!(x.target_lon_deg(), 12.3456789);
    /// x.set_target_lon_deg(12.3456789).unwrap();
    /// assert_eq!(x.target_lon, 123456789);
    /// ```
    pub fn target_lon_deg(&self) -> f64 {
        f64::from(self.target_lon) / 10000000.0
    }

    /// Sets `target_lon` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_target_lon_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.target_lon = crate::wire::round_to(scaled, "gcu_sub.target_lon")?;
        Ok(())
    }

    /// `target_lat` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.target_lat = 123456789;
    /// assert_eq!(x.target_lat_deg(), 12.3456789);
    /// x.set_target_lat_deg(12.3456789).unwrap();
    /// assert_eq!(x.target_lat, 123456789);
    /// ```
    pub fn target_lat_deg(&self) -> f64 {
        f64::from(self.target_lat) / 10000000.0
    }

    /// Sets `target_lat` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_target_lat_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.target_lat = crate::wire::round_to(scaled, "gcu_sub.target_lat")?;
        Ok(())
    }

    /// `target_alt` in m (raw / 1000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.target_alt = 123456789;
    /// assert_eq!(x.target_alt_m(), 123456.789);
    /// x.set_target_alt_m(123456.789).unwrap();
    /// assert_eq!(x.target_alt, 123456789);
    /// ```
    pub fn target_alt_m(&self) -> f64 {
        f64::from(self.target_alt) / 1000.0
    }

    /// Sets `target_alt` from m, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_target_alt_m(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 1000.0;
        self.target_alt = crate::wire::round_to(scaled, "gcu_sub.target_alt")?;
        Ok(())
    }

    /// `zoom_cam1` in x (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.zoom_cam1 = 1234;
    /// assert_eq!(x.zoom_cam1_x(), 123.4);
    /// x.set_zoom_cam1_x(123.4).unwrap();
    /// assert_eq!(x.zoom_cam1, 1234);
    /// ```
    pub fn zoom_cam1_x(&self) -> f32 {
        f32::from(self.zoom_cam1) / 10.0
    }

    /// Sets `zoom_cam1` from x, rounded half to even; a value
    /// the raw u16 cannot hold is [`Error::InvalidValue`].
    pub fn set_zoom_cam1_x(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.zoom_cam1 = crate::wire::round_to(scaled, "gcu_sub.zoom_cam1")?;
        Ok(())
    }

    /// `zoom_cam2` in x (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_1::GcuSub::default();
    /// x.zoom_cam2 = 1234;
    /// assert_eq!(x.zoom_cam2_x(), 123.4);
    /// x.set_zoom_cam2_x(123.4).unwrap();
    /// assert_eq!(x.zoom_cam2, 1234);
    /// ```
    pub fn zoom_cam2_x(&self) -> f32 {
        f32::from(self.zoom_cam2) / 10.0
    }

    /// Sets `zoom_cam2` from x, rounded half to even; a value
    /// the raw u16 cannot hold is [`Error::InvalidValue`].
    pub fn set_zoom_cam2_x(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.zoom_cam2 = crate::wire::round_to(scaled, "gcu_sub.zoom_cam2")?;
        Ok(())
    }

    /// False for the "-1 m or 0 m" invalid measurement: any raw value <= 0 (erratum
    /// E-DISTANCE-INVALID-VALUE).
    pub const fn target_distance_valid(&self) -> bool {
        self.target_distance > 0
    }
}
