//! The baselines' data model: the protocol V0.2 packets as plain Rust types, described
//! with `deku` derive. The deku baseline (`deku_codec`) parses and writes these types with
//! deku; the hand-written baseline (`handwritten`) fills and writes the same types with
//! `from_le_bytes` / `to_le_bytes`. Sharing one model keeps the two baselines decoding
//! exactly the same fields: every frame field, every bitfield member (one field each,
//! reserved bits included), and the command parameters or the execution state.
//!
//! What deku cannot express, both baselines do by hand the same way: the CRC (checked
//! over bytes 0..S-3 before parsing, written after encoding) and the length rules (the
//! length field equals the packet's size; deku must consume every byte).

use deku::prelude::*;

// ---- bitfields (bit order LSB first, B0 is the first member) -----------------------------

/// host_main.status (u8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb")]
pub struct HostStatus {
    #[deku(bits = 1)]
    pub ins_valid: bool,
    #[deku(bits = 1)]
    pub reserved_b1: u8,
    #[deku(bits = 1)]
    pub control_valid: bool,
    #[deku(bits = 5)]
    pub reserved_b3_7: u8,
}

/// gcu_main.pod_status (u16, little-endian).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb")]
pub struct PodStatus {
    #[deku(bits = 1)]
    pub tracking_success: bool,
    #[deku(bits = 6)]
    pub reserved_b1_6: u8,
    #[deku(bits = 1)]
    pub range_valid: bool,
    #[deku(bits = 1)]
    pub ranging_on: bool,
    #[deku(bits = 1)]
    pub night_vision_on: bool,
    #[deku(bits = 1)]
    pub lighting_on: bool,
    #[deku(bits = 1)]
    pub reserved_b11: u8,
    #[deku(bits = 1)]
    pub upward_power_on: bool,
    #[deku(bits = 3)]
    pub reserved_b13_15: u8,
}

/// gcu_sub.error_code (u16, little-endian).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb")]
pub struct ErrorCode {
    #[deku(bits = 7)]
    pub reserved_b0_6: u8,
    #[deku(bits = 1)]
    pub pod_hw_error: bool,
    #[deku(bits = 5)]
    pub reserved_b8_12: u8,
    #[deku(bits = 1)]
    pub mavlink_freq_anomaly: bool,
    #[deku(bits = 1)]
    pub gnss_unpositioned: bool,
    #[deku(bits = 1)]
    pub gcu_hw_error: bool,
}

/// gcu_sub.thermal_status (u8).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb")]
pub struct ThermalStatus {
    #[deku(bits = 1)]
    pub low_temp_alert: bool,
    #[deku(bits = 1)]
    pub high_temp_alert: bool,
    #[deku(bits = 1)]
    pub reserved_b2: u8,
    #[deku(bits = 1)]
    pub spot_temp_on: bool,
    #[deku(bits = 1)]
    pub isotherm_on: bool,
    #[deku(bits = 1)]
    pub temp_alert_on: bool,
    #[deku(bits = 1)]
    pub area_temp_on: bool,
    #[deku(bits = 1)]
    pub temp_measure_available: bool,
}

/// gcu_sub.camera_status (u16, little-endian).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
#[deku(bit_order = "lsb")]
pub struct CameraStatus {
    #[deku(bits = 3)]
    pub pip_mode: u8,
    #[deku(bits = 1)]
    pub reserved_b3: u8,
    #[deku(bits = 1)]
    pub recording: bool,
    #[deku(bits = 6)]
    pub reserved_b5_10: u8,
    #[deku(bits = 1)]
    pub image_reverse_off: bool,
    #[deku(bits = 1)]
    pub osd_target_coord: bool,
    #[deku(bits = 1)]
    pub osd_on: bool,
    #[deku(bits = 1)]
    pub digital_zoom_on: bool,
    #[deku(bits = 1)]
    pub detection_on: bool,
}

// ---- the four 32-byte frames ------------------------------------------------------------

/// Bytes 5-36 of a host packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
pub struct HostMain {
    #[deku(endian = "little")]
    pub roll_control: i16,
    #[deku(endian = "little")]
    pub pitch_control: i16,
    #[deku(endian = "little")]
    pub yaw_control: i16,
    pub status: HostStatus,
    #[deku(endian = "little")]
    pub carrier_roll: i16,
    #[deku(endian = "little")]
    pub carrier_pitch: i16,
    #[deku(endian = "little")]
    pub carrier_yaw: u16,
    #[deku(endian = "little")]
    pub carrier_accel_north: i16,
    #[deku(endian = "little")]
    pub carrier_accel_east: i16,
    #[deku(endian = "little")]
    pub carrier_accel_up: i16,
    #[deku(endian = "little")]
    pub carrier_vel_north: i16,
    #[deku(endian = "little")]
    pub carrier_vel_east: i16,
    #[deku(endian = "little")]
    pub carrier_vel_up: i16,
    pub sub_request: u8,
    pub reserved_31_36: [u8; 6],
}

/// Bytes 37-68 of a host packet (all zero: no sub frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
pub struct HostSub {
    pub header: u8,
    #[deku(endian = "little")]
    pub carrier_lon: i32,
    #[deku(endian = "little")]
    pub carrier_lat: i32,
    #[deku(endian = "little")]
    pub carrier_alt: i32,
    pub satellites: u8,
    #[deku(endian = "little")]
    pub gnss_time_ms: u32,
    #[deku(endian = "little")]
    pub gnss_week: i16,
    #[deku(endian = "little")]
    pub relative_height: i32,
    pub reserved_61_68: [u8; 8],
}

/// Bytes 5-36 of a GCU packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
pub struct GcuMain {
    pub mode: u8,
    pub pod_status: PodStatus,
    #[deku(endian = "little")]
    pub miss_horizontal: i16,
    #[deku(endian = "little")]
    pub miss_vertical: i16,
    #[deku(endian = "little")]
    pub rel_angle_x: i16,
    #[deku(endian = "little")]
    pub rel_angle_y: i16,
    #[deku(endian = "little")]
    pub rel_angle_z: i16,
    #[deku(endian = "little")]
    pub abs_roll: i16,
    #[deku(endian = "little")]
    pub abs_pitch: i16,
    #[deku(endian = "little")]
    pub abs_yaw: u16,
    #[deku(endian = "little")]
    pub ang_vel_x: i16,
    #[deku(endian = "little")]
    pub ang_vel_y: i16,
    #[deku(endian = "little")]
    pub ang_vel_z: i16,
    pub reserved_30_36: [u8; 7],
}

/// Bytes 37-68 of a GCU packet (all zero: no sub frame).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, DekuRead, DekuWrite)]
pub struct GcuSub {
    pub header: u8,
    pub hw_version: u8,
    pub fw_version: u8,
    pub pod_code: u8,
    pub error_code: ErrorCode,
    #[deku(endian = "little")]
    pub target_distance: i32,
    #[deku(endian = "little")]
    pub target_lon: i32,
    #[deku(endian = "little")]
    pub target_lat: i32,
    #[deku(endian = "little")]
    pub target_alt: i32,
    #[deku(endian = "little")]
    pub zoom_cam1: u16,
    #[deku(endian = "little")]
    pub zoom_cam2: u16,
    pub thermal_status: ThermalStatus,
    pub camera_status: CameraStatus,
    pub time_zone: i8,
    pub reserved_67_68: [u8; 2],
}

// ---- commands (host order byte 69 and its parameters) ----------------------------------

/// The order byte and the parameters. Constant parameter bytes are deku `magic`: checked
/// when reading, written when writing. An undefined order keeps its raw bytes.
#[derive(Debug, Clone, PartialEq, Eq, DekuRead, DekuWrite)]
#[deku(id_type = "u8", ctx = "length: u16")]
pub enum Command {
    #[deku(id = 0x00)]
    Null,
    #[deku(id = 0x01)]
    Calibration,
    #[deku(id = 0x03)]
    Neutral,
    #[deku(id = 0x06)]
    OsdCoordinate { coord: u8 },
    #[deku(id = 0x07)]
    ImageReverse { reverse: u8 },
    #[deku(id = 0x08)]
    TimeZone { zone: i8 },
    #[deku(id = 0x10)]
    AngleControl,
    #[deku(id = 0x11)]
    HeadLock,
    #[deku(id = 0x12)]
    HeadFollow,
    #[deku(id = 0x13)]
    Orthoview,
    #[deku(id = 0x14)]
    EulerControl,
    #[deku(id = 0x15)]
    GazeGuide {
        #[deku(endian = "little")]
        lon: i32,
        #[deku(endian = "little")]
        lat: i32,
        #[deku(endian = "little")]
        alt: i32,
    },
    #[deku(id = 0x16)]
    GazeLock,
    #[deku(id = 0x17)]
    Track {
        #[deku(magic = b"\x01")]
        action: u8,
        #[deku(endian = "little")]
        x0: u16,
        #[deku(endian = "little")]
        y0: u16,
        #[deku(endian = "little")]
        x1: u16,
        #[deku(endian = "little")]
        y1: u16,
    },
    #[deku(id = 0x1A)]
    ClickToAim {
        #[deku(magic = b"\x01", endian = "little")]
        x: u16,
        #[deku(endian = "little")]
        y: u16,
    },
    #[deku(id = 0x1C)]
    Fpv,
    #[deku(id = 0x20)]
    Shutter { cameras: u8 },
    #[deku(id = 0x21)]
    Record { cameras: u8 },
    #[deku(id = 0x22)]
    ZoomIn { cameras: u8 },
    #[deku(id = 0x23)]
    ZoomOut { cameras: u8 },
    #[deku(id = 0x24)]
    ZoomStop { cameras: u8 },
    #[deku(id = 0x25)]
    ZoomTo {
        cameras: u8,
        #[deku(endian = "little")]
        zoom: i16,
    },
    #[deku(id = 0x26)]
    Focus(#[deku(magic = b"\x01")] ()),
    #[deku(id = 0x2A)]
    Palette {
        #[deku(magic = b"\x02")]
        palette: u8,
    },
    #[deku(id = 0x2B)]
    NightVision {
        #[deku(magic = b"\x01")]
        mode: u8,
    },
    #[deku(id = 0x30)]
    AreaTemp {
        #[deku(magic = b"\x02")]
        action: u8,
        #[deku(endian = "little")]
        x0: u16,
        #[deku(endian = "little")]
        y0: u16,
        #[deku(endian = "little")]
        x1: u16,
        #[deku(endian = "little")]
        y1: u16,
    },
    #[deku(id = 0x31)]
    TempAlert {
        #[deku(magic = b"\x02")]
        action: u8,
        #[deku(endian = "little")]
        high: i16,
        #[deku(endian = "little")]
        low: i16,
    },
    #[deku(id = 0x32)]
    Isotherm {
        #[deku(magic = b"\x02")]
        mode: u8,
        #[deku(endian = "little")]
        high: i16,
        #[deku(endian = "little")]
        low: i16,
    },
    #[deku(id = 0x33)]
    SpotTemp {
        #[deku(magic = b"\x02")]
        action: u8,
        #[deku(endian = "little")]
        x: u16,
        #[deku(endian = "little")]
        y: u16,
    },
    #[deku(id = 0x73)]
    Osd { display: u8 },
    #[deku(id = 0x74)]
    Pip { mode: u8 },
    #[deku(id = 0x75)]
    Detection { enable: u8 },
    #[deku(id = 0x76)]
    DigitalZoom { enable: u8 },
    #[deku(id = 0x80)]
    Lighting { intensity: u8 },
    #[deku(id = 0x81)]
    Ranging { mode: u8 },
    #[deku(id_pat = "_")]
    Unknown {
        order: u8,
        #[deku(count = "usize::from(length).saturating_sub(72)")]
        payload: Vec<u8>,
    },
}

// ---- packets ----------------------------------------------------------------------------

/// A packet from the host: header A8 E5, length S, version, main, sub, order and
/// parameters, CRC-16 big-endian.
#[derive(Debug, Clone, PartialEq, Eq, DekuRead, DekuWrite)]
#[deku(magic = b"\xA8\xE5")]
pub struct HostPacket {
    #[deku(endian = "little")]
    pub length: u16,
    pub version: u8,
    pub main: HostMain,
    pub sub: HostSub,
    #[deku(ctx = "*length")]
    pub command: Command,
    #[deku(endian = "big")]
    pub crc: u16,
}

/// A packet from the GCU: header 8A 5E, ..., order and (when S is 73) the execution state.
#[derive(Debug, Clone, PartialEq, Eq, DekuRead, DekuWrite)]
#[deku(magic = b"\x8A\x5E")]
pub struct GcuPacket {
    #[deku(endian = "little")]
    pub length: u16,
    pub version: u8,
    pub main: GcuMain,
    pub sub: GcuSub,
    pub order: u8,
    #[deku(cond = "*length > 72")]
    pub state: Option<u8>,
    /// The payload of an order V0.2 does not define, when longer than one byte (the
    /// hand-written baseline keeps it, as xfgcu does; deku reads at most the state byte).
    #[deku(skip)]
    pub raw: Vec<u8>,
    #[deku(endian = "big")]
    pub crc: u16,
}

/// A packet of either direction.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum Packet {
    Host(HostPacket),
    Gcu(GcuPacket),
}

/// Why a baseline rejected a packet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Reject {
    Frame,
    Crc,
    Version,
    Params,
}

/// CRC-16/XMODEM with the classic 256-entry table, computed at compile time; both
/// baselines use it.
pub const CRC_TABLE: [u16; 256] = {
    let mut table = [0u16; 256];
    let mut i = 0;
    while i < 256 {
        let mut crc = (i as u16) << 8;
        let mut bit = 0;
        while bit < 8 {
            crc = if crc & 0x8000 != 0 {
                (crc << 1) ^ 0x1021
            } else {
                crc << 1
            };
            bit += 1;
        }
        table[i] = crc;
        i += 1;
    }
    table
};

/// The CRC both baselines use: the byte table, or with the `fast-crc` feature (which also
/// builds xfgcu with its fast CRC) slice-by-8, so that each pair times the same CRC.
#[cfg(not(feature = "fast-crc"))]
#[inline]
pub fn crc16(data: &[u8]) -> u16 {
    let mut crc = 0u16;
    for &b in data {
        crc = (crc << 8) ^ CRC_TABLE[usize::from((crc >> 8) as u8 ^ b)];
    }
    crc
}

/// `SLICES[k][i]`: the register after byte `i` and `k` zero bytes (slice-by-8).
#[cfg(feature = "fast-crc")]
const SLICES: [[u16; 256]; 8] = {
    let mut t = [CRC_TABLE; 8];
    let mut k = 1;
    while k < 8 {
        let mut i = 0;
        while i < 256 {
            let prev = t[k - 1][i];
            t[k][i] = (prev << 8) ^ CRC_TABLE[(prev >> 8) as usize];
            i += 1;
        }
        k += 1;
    }
    t
};

#[cfg(feature = "fast-crc")]
#[inline]
pub fn crc16(data: &[u8]) -> u16 {
    let mut crc = 0u16;
    let mut blocks = data.chunks_exact(8);
    for b in &mut blocks {
        let b: &[u8; 8] = b.try_into().unwrap();
        let [hi, lo] = crc.to_be_bytes();
        crc = SLICES[7][usize::from(hi ^ b[0])]
            ^ SLICES[6][usize::from(lo ^ b[1])]
            ^ SLICES[5][usize::from(b[2])]
            ^ SLICES[4][usize::from(b[3])]
            ^ SLICES[3][usize::from(b[4])]
            ^ SLICES[2][usize::from(b[5])]
            ^ SLICES[1][usize::from(b[6])]
            ^ SLICES[0][usize::from(b[7])];
    }
    // The 0-7 bytes left over as one shorter block (the byte with k bytes after it through
    // SLICES[k]), as xfgcu's fast-crc does: the same CRC on both sides.
    let [hi, lo] = crc.to_be_bytes();
    match blocks.remainder() {
        [] => crc,
        [a] => (u16::from(lo) << 8) ^ SLICES[0][usize::from(hi ^ a)],
        [a, b, more @ ..] => {
            let k = more.len();
            let mut crc = SLICES[k + 1][usize::from(hi ^ a)] ^ SLICES[k][usize::from(lo ^ b)];
            for (k, &byte) in more.iter().rev().enumerate() {
                crc ^= SLICES[k][usize::from(byte)];
            }
            crc
        }
    }
}
