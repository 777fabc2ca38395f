//! The four 32-byte frames: main and sub, from the host and from the GCU.
//!
//! Generated from spec/gcu-v2.0.6.yaml (document V2.0.6, protocol V0.2) by generator/. Do not edit. SPDX-License-Identifier: MIT OR Apache-2.0
//!
//! Fields hold the raw integers of the wire; methods named `<field>_<unit>` give engineering
//! units and `set_<field>_<unit>` set the raw value from them (rounded). Bitfields are
//! newtypes over their raw integer with one accessor per member, reserved bits included, so
//! decoding loses nothing. The ranges the document gives for frame fields are documented but
//! not enforced: a pod reporting a value outside one still decodes.

#[allow(unused_imports)]
use super::enums::*;
use crate::error::{Error, Invalid, Reason};
use crate::wire::{put, take};

/// `host_main.status` (byte 11): Status
///
/// The raw u8 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HostMainStatus(pub u8);

impl HostMainStatus {
    /// Every member: (name, least significant bit, width in bits), in bit order.
    pub const MEMBERS: [(&'static str, u8, u8); 4] = [
        ("ins_valid", 0, 1),
        ("reserved_b1", 1, 1),
        ("control_valid", 2, 1),
        ("reserved_b3_7", 3, 5),
    ];

    /// B0: 0 - carrier's INS invalid; 1 - carrier's INS valid
    pub const fn ins_valid(self) -> bool {
        self.0 & 0x01 != 0
    }

    /// Sets B0: 0 - carrier's INS invalid; 1 - carrier's INS valid
    pub fn set_ins_valid(&mut self, on: bool) {
        if on {
            self.0 |= 0x01;
        } else {
            self.0 &= !0x01;
        }
    }

    /// B1 (reserved): Reserved, 0
    pub const fn reserved_b1(self) -> bool {
        self.0 & 0x02 != 0
    }

    /// Sets B1 (reserved): Reserved, 0
    pub fn set_reserved_b1(&mut self, on: bool) {
        if on {
            self.0 |= 0x02;
        } else {
            self.0 &= !0x02;
        }
    }

    /// B2: 0 - control values invalid; 1 - control values valid
    pub const fn control_valid(self) -> bool {
        self.0 & 0x04 != 0
    }

    /// Sets B2: 0 - control values invalid; 1 - control values valid
    pub fn set_control_valid(&mut self, on: bool) {
        if on {
            self.0 |= 0x04;
        } else {
            self.0 &= !0x04;
        }
    }

    /// B3~B7 (reserved): Reserved, 0
    pub const fn reserved_b3_7(self) -> u8 {
        (self.0 >> 3) & 0x1F
    }

    /// Sets B3~B7 (reserved): Reserved, 0
    ///
    /// A value wider than 5 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b3_7(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x1F {
            return Err(Error::InvalidValue(Invalid {
                field: "host_main.status.reserved_b3_7",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0xF8) | value.wrapping_shl(3);
        Ok(())
    }
}

/// Main data frame from the host computer. Bytes 12-29 are very important: incorrect data
/// cause errors in the pod's attitude calculation.
///
/// Bytes 5-36 of a host packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HostMain {
    /// Bytes 5-6, s16. Roll control value; its meaning depends on the pod operating
    /// mode (see control\_values and each control mode command). Works only in modes
    /// that use it. See erratum E-ROLL-CONTROL-MODES.
    pub roll_control: i16,
    /// Bytes 7-8, s16. Pitch control value; meaning per operating mode.
    pub pitch_control: i16,
    /// Bytes 9-10, s16. Yaw control value; meaning per operating mode.
    pub yaw_control: i16,
    /// Byte 11, u8. Status See erratum E-AREA-TEMP-EXAMPLE-STATUS.
    pub status: HostMainStatus,
    /// Bytes 12-13, s16, resolution 0.01 deg, range \[-18000, 17999\]. Absolute roll
    /// angle of carrier, Euler angle, \[-18000,18000). Carrier coordinate system per
    /// Appendix 3 (the document's Appendix 2 reference). See erratum
    /// E-ROLL-PITCH-RANGES.
    pub carrier_roll: i16,
    /// Bytes 14-15, s16, resolution 0.01 deg, range \[-9000, 9000\]. Absolute pitch
    /// angle of carrier, Euler angle, \[-9000,9000\]. See erratum E-ROLL-PITCH-RANGES.
    pub carrier_pitch: i16,
    /// Bytes 16-17, u16, resolution 0.01 deg, range \[0, 35999\]. Absolute yaw angle of
    /// carrier, Euler angle, \[0,36000).
    pub carrier_yaw: u16,
    /// Bytes 18-19, s16, resolution 0.01 m/s^2. Northward acceleration of carrier,
    /// northwards positive. The three accelerations are all 0 while the carrier flies
    /// straight at constant speed.
    pub carrier_accel_north: i16,
    /// Bytes 20-21, s16, resolution 0.01 m/s^2. Eastward acceleration of carrier,
    /// eastwards positive.
    pub carrier_accel_east: i16,
    /// Bytes 22-23, s16, resolution 0.01 m/s^2. Upward acceleration of carrier, upwards
    /// positive.
    pub carrier_accel_up: i16,
    /// Bytes 24-25, s16, resolution 0.1 m/s. Northward velocity of carrier, northwards
    /// positive. See erratum E-CARRIER-VELOCITY-RESOLUTION.
    pub carrier_vel_north: i16,
    /// Bytes 26-27, s16, resolution 0.1 m/s. Eastward velocity of carrier, eastwards
    /// positive. See erratum E-CARRIER-VELOCITY-RESOLUTION.
    pub carrier_vel_east: i16,
    /// Bytes 28-29, s16, resolution 0.1 m/s. Upward velocity of carrier, upwards
    /// positive. See erratum E-CARRIER-VELOCITY-RESOLUTION.
    pub carrier_vel_up: i16,
    /// Byte 30, u8. Request code of sub frame: the header of the requested sub data
    /// frame from the GCU. See erratum E-SUB-REQUEST-ZERO.
    pub sub_request: SubRequest,
    /// Bytes 31-36, bytes\[6\]. Reserved, 0x00
    pub reserved_31_36: [u8; 6],
}

impl HostMain {
    /// The frame's first byte in the packet.
    pub const OFFSET: usize = 5;
    /// The frame's size in bytes.
    pub const SIZE: usize = 32;

    /// The frame from its 32 bytes.
    pub fn from_bytes(b: &[u8; 32]) -> Self {
        Self {
            roll_control: i16::from_le_bytes(take(b, 0)),
            pitch_control: i16::from_le_bytes(take(b, 2)),
            yaw_control: i16::from_le_bytes(take(b, 4)),
            status: HostMainStatus(u8::from_le_bytes(take(b, 6))),
            carrier_roll: i16::from_le_bytes(take(b, 7)),
            carrier_pitch: i16::from_le_bytes(take(b, 9)),
            carrier_yaw: u16::from_le_bytes(take(b, 11)),
            carrier_accel_north: i16::from_le_bytes(take(b, 13)),
            carrier_accel_east: i16::from_le_bytes(take(b, 15)),
            carrier_accel_up: i16::from_le_bytes(take(b, 17)),
            carrier_vel_north: i16::from_le_bytes(take(b, 19)),
            carrier_vel_east: i16::from_le_bytes(take(b, 21)),
            carrier_vel_up: i16::from_le_bytes(take(b, 23)),
            sub_request: SubRequest::from_raw(u8::from_le_bytes(take(b, 25))),
            reserved_31_36: take(b, 26),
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
        put(b, 0, &self.roll_control.to_le_bytes());
        put(b, 2, &self.pitch_control.to_le_bytes());
        put(b, 4, &self.yaw_control.to_le_bytes());
        put(b, 6, &self.status.0.to_le_bytes());
        put(b, 7, &self.carrier_roll.to_le_bytes());
        put(b, 9, &self.carrier_pitch.to_le_bytes());
        put(b, 11, &self.carrier_yaw.to_le_bytes());
        put(b, 13, &self.carrier_accel_north.to_le_bytes());
        put(b, 15, &self.carrier_accel_east.to_le_bytes());
        put(b, 17, &self.carrier_accel_up.to_le_bytes());
        put(b, 19, &self.carrier_vel_north.to_le_bytes());
        put(b, 21, &self.carrier_vel_east.to_le_bytes());
        put(b, 23, &self.carrier_vel_up.to_le_bytes());
        put(b, 25, &self.sub_request.raw().to_le_bytes());
        put(b, 26, &self.reserved_31_36);
    }

    /// `carrier_roll` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_roll = 1234;
    /// assert_eq!(x.carrier_roll_deg(), 12.34);
    /// x.set_carrier_roll_deg(12.34).unwrap();
    /// assert_eq!(x.carrier_roll, 1234);
    /// ```
    pub fn carrier_roll_deg(&self) -> f32 {
        f32::from(self.carrier_roll) / 100.0
    }

    /// Sets `carrier_roll` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_roll_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_roll = crate::wire::round_to(scaled, "host_main.carrier_roll")?;
        Ok(())
    }

    /// `carrier_pitch` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_pitch = 1234;
    /// assert_eq!(x.carrier_pitch_deg(), 12.34);
    /// x.set_carrier_pitch_deg(12.34).unwrap();
    /// assert_eq!(x.carrier_pitch, 1234);
    /// ```
    pub fn carrier_pitch_deg(&self) -> f32 {
        f32::from(self.carrier_pitch) / 100.0
    }

    /// Sets `carrier_pitch` from deg, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_pitch_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_pitch = crate::wire::round_to(scaled, "host_main.carrier_pitch")?;
        Ok(())
    }

    /// `carrier_yaw` in deg (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_yaw = 1234;
    /// assert_eq!(x.carrier_yaw_deg(), 12.34);
    /// x.set_carrier_yaw_deg(12.34).unwrap();
    /// assert_eq!(x.carrier_yaw, 1234);
    /// ```
    pub fn carrier_yaw_deg(&self) -> f32 {
        f32::from(self.carrier_yaw) / 100.0
    }

    /// Sets `carrier_yaw` from deg, rounded half to even; a value
    /// the raw u16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_yaw_deg(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_yaw = crate::wire::round_to(scaled, "host_main.carrier_yaw")?;
        Ok(())
    }

    /// `carrier_accel_north` in m/s^2 (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_accel_north = 1234;
    /// assert_eq!(x.carrier_accel_north_mps2(), 12.34);
    /// x.set_carrier_accel_north_mps2(12.34).unwrap();
    /// assert_eq!(x.carrier_accel_north, 1234);
    /// ```
    pub fn carrier_accel_north_mps2(&self) -> f32 {
        f32::from(self.carrier_accel_north) / 100.0
    }

    /// Sets `carrier_accel_north` from m/s^2, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_accel_north_mps2(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_accel_north = crate::wire::round_to(scaled, "host_main.carrier_accel_north")?;
        Ok(())
    }

    /// `carrier_accel_east` in m/s^2 (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_accel_east = 1234;
    /// assert_eq!(x.carrier_accel_east_mps2(), 12.34);
    /// x.set_carrier_accel_east_mps2(12.34).unwrap();
    /// assert_eq!(x.carrier_accel_east, 1234);
    /// ```
    pub fn carrier_accel_east_mps2(&self) -> f32 {
        f32::from(self.carrier_accel_east) / 100.0
    }

    /// Sets `carrier_accel_east` from m/s^2, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_accel_east_mps2(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_accel_east = crate::wire::round_to(scaled, "host_main.carrier_accel_east")?;
        Ok(())
    }

    /// `carrier_accel_up` in m/s^2 (raw / 100).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_accel_up = 1234;
    /// assert_eq!(x.carrier_accel_up_mps2(), 12.34);
    /// x.set_carrier_accel_up_mps2(12.34).unwrap();
    /// assert_eq!(x.carrier_accel_up, 1234);
    /// ```
    pub fn carrier_accel_up_mps2(&self) -> f32 {
        f32::from(self.carrier_accel_up) / 100.0
    }

    /// Sets `carrier_accel_up` from m/s^2, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_accel_up_mps2(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 100.0;
        self.carrier_accel_up = crate::wire::round_to(scaled, "host_main.carrier_accel_up")?;
        Ok(())
    }

    /// `carrier_vel_north` in m/s (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_vel_north = 1234;
    /// assert_eq!(x.carrier_vel_north_mps(), 123.4);
    /// x.set_carrier_vel_north_mps(123.4).unwrap();
    /// assert_eq!(x.carrier_vel_north, 1234);
    /// ```
    pub fn carrier_vel_north_mps(&self) -> f32 {
        f32::from(self.carrier_vel_north) / 10.0
    }

    /// Sets `carrier_vel_north` from m/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_vel_north_mps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.carrier_vel_north = crate::wire::round_to(scaled, "host_main.carrier_vel_north")?;
        Ok(())
    }

    /// `carrier_vel_east` in m/s (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_vel_east = 1234;
    /// assert_eq!(x.carrier_vel_east_mps(), 123.4);
    /// x.set_carrier_vel_east_mps(123.4).unwrap();
    /// assert_eq!(x.carrier_vel_east, 1234);
    /// ```
    pub fn carrier_vel_east_mps(&self) -> f32 {
        f32::from(self.carrier_vel_east) / 10.0
    }

    /// Sets `carrier_vel_east` from m/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_vel_east_mps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.carrier_vel_east = crate::wire::round_to(scaled, "host_main.carrier_vel_east")?;
        Ok(())
    }

    /// `carrier_vel_up` in m/s (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostMain::default();
    /// x.carrier_vel_up = 1234;
    /// assert_eq!(x.carrier_vel_up_mps(), 123.4);
    /// x.set_carrier_vel_up_mps(123.4).unwrap();
    /// assert_eq!(x.carrier_vel_up, 1234);
    /// ```
    pub fn carrier_vel_up_mps(&self) -> f32 {
        f32::from(self.carrier_vel_up) / 10.0
    }

    /// Sets `carrier_vel_up` from m/s, rounded half to even; a value
    /// the raw s16 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_vel_up_mps(&mut self, value: f32) -> Result<(), Error> {
        let scaled = f64::from(value) * 10.0;
        self.carrier_vel_up = crate::wire::round_to(scaled, "host_main.carrier_vel_up")?;
        Ok(())
    }
}

/// Sub data frame from the host computer. Bytes 37-68 are all 0x00 if there is no sub-frame
/// data.
///
/// Bytes 37-68 of a host packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct HostSub {
    /// Byte 37, u8. Sub-frame header, 0x01 See erratum E-THERMOMETRY-EXAMPLE-SUBFRAME.
    pub header: u8,
    /// Bytes 38-41, s32, resolution 1e-07 deg, range \[-1800000000, 1800000000\].
    /// Longitude of carrier.
    pub carrier_lon: i32,
    /// Bytes 42-45, s32, resolution 1e-07 deg, range \[-900000000, 900000000\].
    /// Latitude of carrier.
    pub carrier_lat: i32,
    /// Bytes 46-49, s32, resolution 0.001 m. Altitude of carrier, resolution 1 mm.
    pub carrier_alt: i32,
    /// Byte 50, u8. Available satellites.
    pub satellites: u8,
    /// Bytes 51-54, u32, resolution 0.001 s, range \[0, 604799999\]. GNSS time of week
    /// in milliseconds (the table says 'GNSS microsecond'). See erratum
    /// E-GNSS-TIME-UNIT.
    pub gnss_time_ms: u32,
    /// Bytes 55-56, s16. GNSS week.
    pub gnss_week: i16,
    /// Bytes 57-60, s32, resolution 0.001 m. Relative height, resolution 1 mm. May be 0
    /// if unneeded.
    pub relative_height: i32,
    /// Bytes 61-68, bytes\[8\]. Reserved, 0x00
    pub reserved_61_68: [u8; 8],
}

impl HostSub {
    /// The frame's first byte in the packet.
    pub const OFFSET: usize = 37;
    /// The frame's size in bytes.
    pub const SIZE: usize = 32;

    /// The frame from its 32 bytes.
    pub fn from_bytes(b: &[u8; 32]) -> Self {
        Self {
            header: u8::from_le_bytes(take(b, 0)),
            carrier_lon: i32::from_le_bytes(take(b, 1)),
            carrier_lat: i32::from_le_bytes(take(b, 5)),
            carrier_alt: i32::from_le_bytes(take(b, 9)),
            satellites: u8::from_le_bytes(take(b, 13)),
            gnss_time_ms: u32::from_le_bytes(take(b, 14)),
            gnss_week: i16::from_le_bytes(take(b, 18)),
            relative_height: i32::from_le_bytes(take(b, 20)),
            reserved_61_68: take(b, 24),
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
        put(b, 1, &self.carrier_lon.to_le_bytes());
        put(b, 5, &self.carrier_lat.to_le_bytes());
        put(b, 9, &self.carrier_alt.to_le_bytes());
        put(b, 13, &self.satellites.to_le_bytes());
        put(b, 14, &self.gnss_time_ms.to_le_bytes());
        put(b, 18, &self.gnss_week.to_le_bytes());
        put(b, 20, &self.relative_height.to_le_bytes());
        put(b, 24, &self.reserved_61_68);
    }

    /// `carrier_lon` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostSub::default();
    /// x.carrier_lon = 123456789;
    /// assert_eq!(x.carrier_lon_deg(), 12.3456789);
    /// x.set_carrier_lon_deg(12.3456789).unwrap();
    /// assert_eq!(x.carrier_lon, 123456789);
    /// ```
    pub fn carrier_lon_deg(&self) -> f64 {
        f64::from(self.carrier_lon) / 10000000.0
    }

    /// Sets `carrier_lon` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_lon_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.carrier_lon = crate::wire::round_to(scaled, "host_sub.carrier_lon")?;
        Ok(())
    }

    /// `carrier_lat` in deg (raw / 10000000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostSub::default();
    /// x.carrier_lat = 123456789;
    /// assert_eq!(x.carrier_lat_deg(), 12.3456789);
    /// x.set_carrier_lat_deg(12.3456789).unwrap();
    /// assert_eq!(x.carrier_lat, 123456789);
    /// ```
    pub fn carrier_lat_deg(&self) -> f64 {
        f64::from(self.carrier_lat) / 10000000.0
    }

    /// Sets `carrier_lat` from deg, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_lat_deg(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 10000000.0;
        self.carrier_lat = crate::wire::round_to(scaled, "host_sub.carrier_lat")?;
        Ok(())
    }

    /// `carrier_alt` in m (raw / 1000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostSub::default();
    /// x.carrier_alt = 123456789;
    /// assert_eq!(x.carrier_alt_m(), 123456.789);
    /// x.set_carrier_alt_m(123456.789).unwrap();
    /// assert_eq!(x.carrier_alt, 123456789);
    /// ```
    pub fn carrier_alt_m(&self) -> f64 {
        f64::from(self.carrier_alt) / 1000.0
    }

    /// Sets `carrier_alt` from m, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_carrier_alt_m(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 1000.0;
        self.carrier_alt = crate::wire::round_to(scaled, "host_sub.carrier_alt")?;
        Ok(())
    }

    /// `gnss_time_ms` in s (raw / 1000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostSub::default();
    /// x.gnss_time_ms = 123456789;
    /// assert_eq!(x.gnss_time_ms_s(), 123456.789);
    /// x.set_gnss_time_ms_s(123456.789).unwrap();
    /// assert_eq!(x.gnss_time_ms, 123456789);
    /// ```
    pub fn gnss_time_ms_s(&self) -> f64 {
        f64::from(self.gnss_time_ms) / 1000.0
    }

    /// Sets `gnss_time_ms` from s, rounded half to even; a value
    /// the raw u32 cannot hold is [`Error::InvalidValue`].
    pub fn set_gnss_time_ms_s(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 1000.0;
        self.gnss_time_ms = crate::wire::round_to(scaled, "host_sub.gnss_time_ms")?;
        Ok(())
    }

    /// `relative_height` in m (raw / 1000).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::HostSub::default();
    /// x.relative_height = 123456789;
    /// assert_eq!(x.relative_height_m(), 123456.789);
    /// x.set_relative_height_m(123456.789).unwrap();
    /// assert_eq!(x.relative_height, 123456789);
    /// ```
    pub fn relative_height_m(&self) -> f64 {
        f64::from(self.relative_height) / 1000.0
    }

    /// Sets `relative_height` from m, rounded half to even; a value
    /// the raw s32 cannot hold is [`Error::InvalidValue`].
    pub fn set_relative_height_m(&mut self, value: f64) -> Result<(), Error> {
        let scaled = value * 1000.0;
        self.relative_height = crate::wire::round_to(scaled, "host_sub.relative_height")?;
        Ok(())
    }
}

/// `gcu_main.pod_status` (bytes 6-7): Pod status (named camera status before V2.0.5).
///
/// The raw u16 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuMainPodStatus(pub u16);

impl GcuMainPodStatus {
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
                field: "gcu_main.pod_status.reserved_b1_6",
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
                field: "gcu_main.pod_status.reserved_b13_15",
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
    pub pod_status: GcuMainPodStatus,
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
            pod_status: GcuMainPodStatus(u16::from_le_bytes(take(b, 1))),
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
        put(b, 1, &self.pod_status.0.to_le_bytes());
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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
    /// let mut x = xfgcu::v0_2::GcuMain::default();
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

/// `gcu_sub.error_code` (bytes 41-42): Error code (since V2.0.5).
///
/// The raw u16 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuSubErrorCode(pub u16);

impl GcuSubErrorCode {
    /// Every member: (name, least significant bit, width in bits), in bit order.
    pub const MEMBERS: [(&'static str, u8, u8); 6] = [
        ("reserved_b0_6", 0, 7),
        ("pod_hw_error", 7, 1),
        ("reserved_b8_12", 8, 5),
        ("mavlink_freq_anomaly", 13, 1),
        ("gnss_unpositioned", 14, 1),
        ("gcu_hw_error", 15, 1),
    ];

    /// B0~B6 (reserved): Reserved
    pub const fn reserved_b0_6(self) -> u8 {
        (self.0 & 0x7F) as u8
    }

    /// Sets B0~B6 (reserved): Reserved
    ///
    /// A value wider than 7 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b0_6(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x7F {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_sub.error_code.reserved_b0_6",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0x7F) | u16::from(value).wrapping_shl(0);
        Ok(())
    }

    /// B7: Pod hardware error
    pub const fn pod_hw_error(self) -> bool {
        self.0 & 0x80 != 0
    }

    /// Sets B7: Pod hardware error
    pub fn set_pod_hw_error(&mut self, on: bool) {
        if on {
            self.0 |= 0x80;
        } else {
            self.0 &= !0x80;
        }
    }

    /// B8~B12 (reserved): Reserved
    pub const fn reserved_b8_12(self) -> u8 {
        ((self.0 >> 8) & 0x1F) as u8
    }

    /// Sets B8~B12 (reserved): Reserved
    ///
    /// A value wider than 5 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b8_12(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x1F {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_sub.error_code.reserved_b8_12",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0x1F00) | u16::from(value).wrapping_shl(8);
        Ok(())
    }

    /// B13: MAVLink communication frequency anomaly
    pub const fn mavlink_freq_anomaly(self) -> bool {
        self.0 & 0x2000 != 0
    }

    /// Sets B13: MAVLink communication frequency anomaly
    pub fn set_mavlink_freq_anomaly(&mut self, on: bool) {
        if on {
            self.0 |= 0x2000;
        } else {
            self.0 &= !0x2000;
        }
    }

    /// B14: GNSS unpositioned
    pub const fn gnss_unpositioned(self) -> bool {
        self.0 & 0x4000 != 0
    }

    /// Sets B14: GNSS unpositioned
    pub fn set_gnss_unpositioned(&mut self, on: bool) {
        if on {
            self.0 |= 0x4000;
        } else {
            self.0 &= !0x4000;
        }
    }

    /// B15: GCU hardware error
    pub const fn gcu_hw_error(self) -> bool {
        self.0 & 0x8000 != 0
    }

    /// Sets B15: GCU hardware error
    pub fn set_gcu_hw_error(&mut self, on: bool) {
        if on {
            self.0 |= 0x8000;
        } else {
            self.0 &= !0x8000;
        }
    }
}

/// `gcu_sub.thermal_status` (byte 63): Thermal camera status (since V2.0.5).
///
/// The raw u8 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuSubThermalStatus(pub u8);

impl GcuSubThermalStatus {
    /// Every member: (name, least significant bit, width in bits), in bit order.
    pub const MEMBERS: [(&'static str, u8, u8); 8] = [
        ("low_temp_alert", 0, 1),
        ("high_temp_alert", 1, 1),
        ("reserved_b2", 2, 1),
        ("spot_temp_on", 3, 1),
        ("isotherm_on", 4, 1),
        ("temp_alert_on", 5, 1),
        ("area_temp_on", 6, 1),
        ("temp_measure_available", 7, 1),
    ];

    /// B0: Low temperature alert
    pub const fn low_temp_alert(self) -> bool {
        self.0 & 0x01 != 0
    }

    /// Sets B0: Low temperature alert
    pub fn set_low_temp_alert(&mut self, on: bool) {
        if on {
            self.0 |= 0x01;
        } else {
            self.0 &= !0x01;
        }
    }

    /// B1: High temperature alert
    pub const fn high_temp_alert(self) -> bool {
        self.0 & 0x02 != 0
    }

    /// Sets B1: High temperature alert
    pub fn set_high_temp_alert(&mut self, on: bool) {
        if on {
            self.0 |= 0x02;
        } else {
            self.0 &= !0x02;
        }
    }

    /// B2 (reserved): Reserved
    pub const fn reserved_b2(self) -> bool {
        self.0 & 0x04 != 0
    }

    /// Sets B2 (reserved): Reserved
    pub fn set_reserved_b2(&mut self, on: bool) {
        if on {
            self.0 |= 0x04;
        } else {
            self.0 &= !0x04;
        }
    }

    /// B3: 0 - spot temperature measurement off; 1 - on
    pub const fn spot_temp_on(self) -> bool {
        self.0 & 0x08 != 0
    }

    /// Sets B3: 0 - spot temperature measurement off; 1 - on
    pub fn set_spot_temp_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x08;
        } else {
            self.0 &= !0x08;
        }
    }

    /// B4: 0 - isotherm off; 1 - on
    pub const fn isotherm_on(self) -> bool {
        self.0 & 0x10 != 0
    }

    /// Sets B4: 0 - isotherm off; 1 - on
    pub fn set_isotherm_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x10;
        } else {
            self.0 &= !0x10;
        }
    }

    /// B5: 0 - temperature alert off; 1 - on
    pub const fn temp_alert_on(self) -> bool {
        self.0 & 0x20 != 0
    }

    /// Sets B5: 0 - temperature alert off; 1 - on
    pub fn set_temp_alert_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x20;
        } else {
            self.0 &= !0x20;
        }
    }

    /// B6: 0 - area temperature measurement off; 1 - on
    pub const fn area_temp_on(self) -> bool {
        self.0 & 0x40 != 0
    }

    /// Sets B6: 0 - area temperature measurement off; 1 - on
    pub fn set_area_temp_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x40;
        } else {
            self.0 &= !0x40;
        }
    }

    /// B7: 0 - temperature measurement unavailable; 1 - available
    pub const fn temp_measure_available(self) -> bool {
        self.0 & 0x80 != 0
    }

    /// Sets B7: 0 - temperature measurement unavailable; 1 - available
    pub fn set_temp_measure_available(&mut self, on: bool) {
        if on {
            self.0 |= 0x80;
        } else {
            self.0 &= !0x80;
        }
    }
}

/// `gcu_sub.camera_status` (bytes 64-65): Camera status (since V2.0.5).
///
/// The raw u16 is public; the accessors read and write its members.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub struct GcuSubCameraStatus(pub u16);

impl GcuSubCameraStatus {
    /// Every member: (name, least significant bit, width in bits), in bit order.
    pub const MEMBERS: [(&'static str, u8, u8); 9] = [
        ("pip_mode", 0, 3),
        ("reserved_b3", 3, 1),
        ("recording", 4, 1),
        ("reserved_b5_10", 5, 6),
        ("image_reverse_off", 11, 1),
        ("osd_target_coord", 12, 1),
        ("osd_on", 13, 1),
        ("digital_zoom_on", 14, 1),
        ("detection_on", 15, 1),
    ];

    /// B0~B2: Pic-in-pic mode (unsigned)
    pub const fn pip_mode(self) -> u8 {
        (self.0 & 0x07) as u8
    }

    /// Sets B0~B2: Pic-in-pic mode (unsigned)
    ///
    /// A value wider than 3 bits is [`Error::InvalidValue`].
    pub fn set_pip_mode(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x07 {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_sub.camera_status.pip_mode",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0x07) | u16::from(value).wrapping_shl(0);
        Ok(())
    }

    /// B3 (reserved): Reserved
    pub const fn reserved_b3(self) -> bool {
        self.0 & 0x08 != 0
    }

    /// Sets B3 (reserved): Reserved
    pub fn set_reserved_b3(&mut self, on: bool) {
        if on {
            self.0 |= 0x08;
        } else {
            self.0 &= !0x08;
        }
    }

    /// B4: 0 - not recording; 1 - recording
    pub const fn recording(self) -> bool {
        self.0 & 0x10 != 0
    }

    /// Sets B4: 0 - not recording; 1 - recording
    pub fn set_recording(&mut self, on: bool) {
        if on {
            self.0 |= 0x10;
        } else {
            self.0 &= !0x10;
        }
    }

    /// B5~B10 (reserved): Reserved
    pub const fn reserved_b5_10(self) -> u8 {
        ((self.0 >> 5) & 0x3F) as u8
    }

    /// Sets B5~B10 (reserved): Reserved
    ///
    /// A value wider than 6 bits is [`Error::InvalidValue`].
    pub fn set_reserved_b5_10(&mut self, value: u8) -> Result<(), Error> {
        if value > 0x3F {
            return Err(Error::InvalidValue(Invalid {
                field: "gcu_sub.camera_status.reserved_b5_10",
                value: i64::from(value),
                reason: Reason::OutOfRange,
            }));
        }
        self.0 = (self.0 & !0x07E0) | u16::from(value).wrapping_shl(5);
        Ok(())
    }

    /// B11: 0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter)
    pub const fn image_reverse_off(self) -> bool {
        self.0 & 0x0800 != 0
    }

    /// Sets B11: 0 - image auto reverse on; 1 - image auto reverse off (inverted, as the 0x07 parameter)
    pub fn set_image_reverse_off(&mut self, on: bool) {
        if on {
            self.0 |= 0x0800;
        } else {
            self.0 &= !0x0800;
        }
    }

    /// B12: 0 - OSD displays the carrier's coordinate; 1 - the target's
    pub const fn osd_target_coord(self) -> bool {
        self.0 & 0x1000 != 0
    }

    /// Sets B12: 0 - OSD displays the carrier's coordinate; 1 - the target's
    pub fn set_osd_target_coord(&mut self, on: bool) {
        if on {
            self.0 |= 0x1000;
        } else {
            self.0 &= !0x1000;
        }
    }

    /// B13: 0 - OSD off; 1 - OSD on
    pub const fn osd_on(self) -> bool {
        self.0 & 0x2000 != 0
    }

    /// Sets B13: 0 - OSD off; 1 - OSD on
    pub fn set_osd_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x2000;
        } else {
            self.0 &= !0x2000;
        }
    }

    /// B14: 0 - digital zoom off; 1 - on
    pub const fn digital_zoom_on(self) -> bool {
        self.0 & 0x4000 != 0
    }

    /// Sets B14: 0 - digital zoom off; 1 - on
    pub fn set_digital_zoom_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x4000;
        } else {
            self.0 &= !0x4000;
        }
    }

    /// B15: 0 - target detection off; 1 - on
    pub const fn detection_on(self) -> bool {
        self.0 & 0x8000 != 0
    }

    /// Sets B15: 0 - target detection off; 1 - on
    pub fn set_detection_on(&mut self, on: bool) {
        if on {
            self.0 |= 0x8000;
        } else {
            self.0 &= !0x8000;
        }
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
    /// Bytes 41-42, u16. Error code (since V2.0.5).
    pub error_code: GcuSubErrorCode,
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
    /// Byte 63, u8. Thermal camera status (since V2.0.5).
    pub thermal_status: GcuSubThermalStatus,
    /// Bytes 64-65, u16. Camera status (since V2.0.5).
    pub camera_status: GcuSubCameraStatus,
    /// Byte 66, s8. Time zone, hours from UTC (since V2.0.5).
    pub time_zone: i8,
    /// Bytes 67-68, bytes\[2\]. Reserved
    pub reserved_67_68: [u8; 2],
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
            error_code: GcuSubErrorCode(u16::from_le_bytes(take(b, 4))),
            target_distance: i32::from_le_bytes(take(b, 6)),
            target_lon: i32::from_le_bytes(take(b, 10)),
            target_lat: i32::from_le_bytes(take(b, 14)),
            target_alt: i32::from_le_bytes(take(b, 18)),
            zoom_cam1: u16::from_le_bytes(take(b, 22)),
            zoom_cam2: u16::from_le_bytes(take(b, 24)),
            thermal_status: GcuSubThermalStatus(u8::from_le_bytes(take(b, 26))),
            camera_status: GcuSubCameraStatus(u16::from_le_bytes(take(b, 27))),
            time_zone: i8::from_le_bytes(take(b, 29)),
            reserved_67_68: take(b, 30),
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
        put(b, 4, &self.error_code.0.to_le_bytes());
        put(b, 6, &self.target_distance.to_le_bytes());
        put(b, 10, &self.target_lon.to_le_bytes());
        put(b, 14, &self.target_lat.to_le_bytes());
        put(b, 18, &self.target_alt.to_le_bytes());
        put(b, 22, &self.zoom_cam1.to_le_bytes());
        put(b, 24, &self.zoom_cam2.to_le_bytes());
        put(b, 26, &self.thermal_status.0.to_le_bytes());
        put(b, 27, &self.camera_status.0.to_le_bytes());
        put(b, 29, &self.time_zone.to_le_bytes());
        put(b, 30, &self.reserved_67_68);
    }

    /// `hw_version` in units (raw / 10).
    ///
    /// ```
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
    /// let mut x = xfgcu::v0_2::GcuSub::default();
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
