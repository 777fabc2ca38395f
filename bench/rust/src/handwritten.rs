//! The hand-written baseline: what a careful programmer writes without a generator. It
//! fills and writes the types of `model` with `from_le_bytes` / `to_le_bytes` at constant
//! offsets into fixed-size arrays (so the compiler drops the bounds checks), shifts and masks
//! for the bitfields, a match on the order for the parameters, and the same CRC and length
//! rules as the deku baseline: header, length field equal to the size, CRC, version byte,
//! parameter size of the order, constant parameter bytes.

use crate::model::*;

#[inline(always)]
fn u16le(b: &[u8], at: usize) -> u16 {
    u16::from_le_bytes([b[at], b[at + 1]])
}
#[inline(always)]
fn i16le(b: &[u8], at: usize) -> i16 {
    i16::from_le_bytes([b[at], b[at + 1]])
}
#[inline(always)]
fn i32le(b: &[u8], at: usize) -> i32 {
    i32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}
#[inline(always)]
fn u32le(b: &[u8], at: usize) -> u32 {
    u32::from_le_bytes([b[at], b[at + 1], b[at + 2], b[at + 3]])
}
#[inline(always)]
fn arr<const N: usize>(b: &[u8], at: usize) -> [u8; N] {
    let mut out = [0u8; N];
    out.copy_from_slice(&b[at..at + N]);
    out
}
#[inline(always)]
fn bit(raw: u16, at: u32) -> bool {
    (raw >> at) & 1 != 0
}

/// Decodes one complete packet of protocol V0.2.
pub fn decode(data: &[u8]) -> Result<Packet, Reject> {
    let n = data.len();
    if !(72..=257).contains(&n) {
        return Err(Reject::Frame);
    }
    let head: &[u8; 72] = data[..72].try_into().map_err(|_| Reject::Frame)?;
    let host = match (head[0], head[1]) {
        (0xA8, 0xE5) => true,
        (0x8A, 0x5E) => false,
        _ => return Err(Reject::Frame),
    };
    let length = u16le(head, 2);
    if usize::from(length) != n {
        return Err(Reject::Frame);
    }
    let sent = u16::from_be_bytes([data[n - 2], data[n - 1]]);
    if crc16(&data[..n - 2]) != sent {
        return Err(Reject::Crc);
    }
    let version = head[4];
    if version != 2 {
        return Err(Reject::Version);
    }
    let m: &[u8; 32] = head[5..37].try_into().map_err(|_| Reject::Frame)?;
    let s: &[u8; 32] = head[37..69].try_into().map_err(|_| Reject::Frame)?;
    let order = head[69];
    let p = &data[70..n - 2];
    if host {
        let st = m[6];
        let main = HostMain {
            roll_control: i16le(m, 0),
            pitch_control: i16le(m, 2),
            yaw_control: i16le(m, 4),
            status: HostStatus {
                ins_valid: st & 0x01 != 0,
                reserved_b1: (st >> 1) & 1,
                control_valid: st & 0x04 != 0,
                reserved_b3_7: st >> 3,
            },
            carrier_roll: i16le(m, 7),
            carrier_pitch: i16le(m, 9),
            carrier_yaw: u16le(m, 11),
            carrier_accel_north: i16le(m, 13),
            carrier_accel_east: i16le(m, 15),
            carrier_accel_up: i16le(m, 17),
            carrier_vel_north: i16le(m, 19),
            carrier_vel_east: i16le(m, 21),
            carrier_vel_up: i16le(m, 23),
            sub_request: m[25],
            reserved_31_36: arr(m, 26),
        };
        let sub = HostSub {
            header: s[0],
            carrier_lon: i32le(s, 1),
            carrier_lat: i32le(s, 5),
            carrier_alt: i32le(s, 9),
            satellites: s[13],
            gnss_time_ms: u32le(s, 14),
            gnss_week: i16le(s, 18),
            relative_height: i32le(s, 20),
            reserved_61_68: arr(s, 24),
        };
        let command = command(order, p)?;
        if !valid(&command) {
            return Err(Reject::Params);
        }
        Ok(Packet::Host(HostPacket {
            length,
            version,
            main,
            sub,
            command,
            crc: sent,
        }))
    } else {
        let ps = u16le(m, 1);
        let main = GcuMain {
            mode: m[0],
            pod_status: PodStatus {
                tracking_success: bit(ps, 0),
                reserved_b1_6: ((ps >> 1) & 0x3F) as u8,
                range_valid: bit(ps, 7),
                ranging_on: bit(ps, 8),
                night_vision_on: bit(ps, 9),
                lighting_on: bit(ps, 10),
                reserved_b11: ((ps >> 11) & 1) as u8,
                upward_power_on: bit(ps, 12),
                reserved_b13_15: (ps >> 13) as u8,
            },
            miss_horizontal: i16le(m, 3),
            miss_vertical: i16le(m, 5),
            rel_angle_x: i16le(m, 7),
            rel_angle_y: i16le(m, 9),
            rel_angle_z: i16le(m, 11),
            abs_roll: i16le(m, 13),
            abs_pitch: i16le(m, 15),
            abs_yaw: u16le(m, 17),
            ang_vel_x: i16le(m, 19),
            ang_vel_y: i16le(m, 21),
            ang_vel_z: i16le(m, 23),
            reserved_30_36: arr(m, 25),
        };
        let ec = u16le(s, 4);
        let ts = s[26];
        let cs = u16le(s, 27);
        let sub = GcuSub {
            header: s[0],
            hw_version: s[1],
            fw_version: s[2],
            pod_code: s[3],
            error_code: ErrorCode {
                reserved_b0_6: (ec & 0x7F) as u8,
                pod_hw_error: bit(ec, 7),
                reserved_b8_12: ((ec >> 8) & 0x1F) as u8,
                mavlink_freq_anomaly: bit(ec, 13),
                gnss_unpositioned: bit(ec, 14),
                gcu_hw_error: bit(ec, 15),
            },
            target_distance: i32le(s, 6),
            target_lon: i32le(s, 10),
            target_lat: i32le(s, 14),
            target_alt: i32le(s, 18),
            zoom_cam1: u16le(s, 22),
            zoom_cam2: u16le(s, 24),
            thermal_status: ThermalStatus {
                low_temp_alert: ts & 0x01 != 0,
                high_temp_alert: ts & 0x02 != 0,
                reserved_b2: (ts >> 2) & 1,
                spot_temp_on: ts & 0x08 != 0,
                isotherm_on: ts & 0x10 != 0,
                temp_alert_on: ts & 0x20 != 0,
                area_temp_on: ts & 0x40 != 0,
                temp_measure_available: ts & 0x80 != 0,
            },
            camera_status: CameraStatus {
                pip_mode: (cs & 0x07) as u8,
                reserved_b3: ((cs >> 3) & 1) as u8,
                recording: bit(cs, 4),
                reserved_b5_10: ((cs >> 5) & 0x3F) as u8,
                image_reverse_off: bit(cs, 11),
                osd_target_coord: bit(cs, 12),
                osd_on: bit(cs, 13),
                digital_zoom_on: bit(cs, 14),
                detection_on: bit(cs, 15),
            },
            time_zone: s[29] as i8,
            reserved_67_68: arr(s, 30),
        };
        // A defined order answers with at most its execution state (none for null); an
        // undefined one keeps whatever bytes it carries.
        let mut raw = Vec::new();
        let state = match (defined(order), p) {
            (_, []) => None,
            (true, [state]) if order != 0x00 => Some(*state),
            (true, _) => return Err(Reject::Params),
            (false, [state]) => Some(*state),
            (false, more) => {
                raw = more.to_vec();
                None
            }
        };
        Ok(Packet::Gcu(GcuPacket {
            length,
            version,
            main,
            sub,
            order,
            state,
            raw,
            crc: sent,
        }))
    }
}

/// True for the orders V0.2 defines.
#[inline(always)]
fn defined(order: u8) -> bool {
    matches!(
        order,
        0x00 | 0x01 | 0x03 | 0x06 | 0x07 | 0x08 | 0x10..=0x17 | 0x1A | 0x1C | 0x20..=0x26
            | 0x2A | 0x2B | 0x30..=0x33 | 0x73..=0x76 | 0x80 | 0x81
    )
}

/// The document's ranges and enum values of the parameters (the constant bytes are
/// checked while reading): the same checks as xfgcu's, for decode and encode alike.
#[inline(always)]
fn valid(c: &Command) -> bool {
    let xy = |v: u16| v <= 10000;
    match *c {
        Command::OsdCoordinate { coord: v }
        | Command::ImageReverse { reverse: v }
        | Command::Osd { display: v }
        | Command::Detection { enable: v }
        | Command::DigitalZoom { enable: v } => v <= 1,
        // gaze_guide: the document states no lon/lat range
        Command::Track {
            action,
            x0,
            y0,
            x1,
            y1,
        }
        | Command::AreaTemp {
            action,
            x0,
            y0,
            x1,
            y1,
        } => action <= 1 && xy(x0) && xy(y0) && xy(x1) && xy(y1),
        Command::ClickToAim { x, y } => xy(x) && xy(y),
        Command::ZoomTo { zoom, .. } => zoom <= -10 || (1..=10000).contains(&zoom),
        Command::Palette { palette } => palette <= 10,
        Command::NightVision { mode } => mode <= 2,
        Command::TempAlert { action: v, .. } | Command::Isotherm { mode: v, .. } => v <= 1,
        Command::SpotTemp { action, x, y } => action <= 1 && xy(x) && xy(y),
        Command::Pip { mode } => mode <= 4,
        Command::Ranging { mode } => mode == 0 || mode == 2,
        _ => true,
    }
}

/// The parameters of `order`: exactly its size, constant bytes checked.
#[inline(always)]
fn command(order: u8, p: &[u8]) -> Result<Command, Reject> {
    #[inline(always)]
    fn sized<const N: usize>(p: &[u8]) -> Result<&[u8; N], Reject> {
        p.try_into().map_err(|_| Reject::Params)
    }
    #[inline(always)]
    fn konst(got: u8, want: u8) -> Result<(), Reject> {
        if got == want {
            Ok(())
        } else {
            Err(Reject::Params)
        }
    }
    Ok(match order {
        0x00 | 0x01 | 0x03 | 0x10 | 0x11 | 0x12 | 0x13 | 0x14 | 0x16 | 0x1C => {
            sized::<0>(p)?;
            match order {
                0x00 => Command::Null,
                0x01 => Command::Calibration,
                0x03 => Command::Neutral,
                0x10 => Command::AngleControl,
                0x11 => Command::HeadLock,
                0x12 => Command::HeadFollow,
                0x13 => Command::Orthoview,
                0x14 => Command::EulerControl,
                0x16 => Command::GazeLock,
                _ => Command::Fpv,
            }
        }
        0x06 => Command::OsdCoordinate {
            coord: sized::<1>(p)?[0],
        },
        0x07 => Command::ImageReverse {
            reverse: sized::<1>(p)?[0],
        },
        0x08 => Command::TimeZone {
            zone: sized::<1>(p)?[0] as i8,
        },
        0x15 => {
            let b = sized::<12>(p)?;
            Command::GazeGuide {
                lon: i32le(b, 0),
                lat: i32le(b, 4),
                alt: i32le(b, 8),
            }
        }
        0x17 => {
            let b = sized::<10>(p)?;
            konst(b[0], 0x01)?;
            Command::Track {
                action: b[1],
                x0: u16le(b, 2),
                y0: u16le(b, 4),
                x1: u16le(b, 6),
                y1: u16le(b, 8),
            }
        }
        0x1A => {
            let b = sized::<5>(p)?;
            konst(b[0], 0x01)?;
            Command::ClickToAim {
                x: u16le(b, 1),
                y: u16le(b, 3),
            }
        }
        0x20 => Command::Shutter {
            cameras: sized::<1>(p)?[0],
        },
        0x21 => Command::Record {
            cameras: sized::<1>(p)?[0],
        },
        0x26 => {
            konst(sized::<1>(p)?[0], 0x01)?;
            Command::Focus(())
        }
        0x22 => Command::ZoomIn {
            cameras: sized::<1>(p)?[0],
        },
        0x23 => Command::ZoomOut {
            cameras: sized::<1>(p)?[0],
        },
        0x24 => Command::ZoomStop {
            cameras: sized::<1>(p)?[0],
        },
        0x25 => {
            let b = sized::<3>(p)?;
            Command::ZoomTo {
                cameras: b[0],
                zoom: i16le(b, 1),
            }
        }
        0x2A => {
            let b = sized::<2>(p)?;
            konst(b[0], 0x02)?;
            Command::Palette { palette: b[1] }
        }
        0x2B => {
            let b = sized::<2>(p)?;
            konst(b[0], 0x01)?;
            Command::NightVision { mode: b[1] }
        }
        0x30 => {
            let b = sized::<10>(p)?;
            konst(b[0], 0x02)?;
            Command::AreaTemp {
                action: b[1],
                x0: u16le(b, 2),
                y0: u16le(b, 4),
                x1: u16le(b, 6),
                y1: u16le(b, 8),
            }
        }
        0x31 | 0x32 => {
            let b = sized::<6>(p)?;
            konst(b[0], 0x02)?;
            let (high, low) = (i16le(b, 2), i16le(b, 4));
            if order == 0x31 {
                Command::TempAlert {
                    action: b[1],
                    high,
                    low,
                }
            } else {
                Command::Isotherm {
                    mode: b[1],
                    high,
                    low,
                }
            }
        }
        0x33 => {
            let b = sized::<6>(p)?;
            konst(b[0], 0x02)?;
            Command::SpotTemp {
                action: b[1],
                x: u16le(b, 2),
                y: u16le(b, 4),
            }
        }
        0x73 => Command::Osd {
            display: sized::<1>(p)?[0],
        },
        0x74 => Command::Pip {
            mode: sized::<1>(p)?[0],
        },
        0x75 => Command::Detection {
            enable: sized::<1>(p)?[0],
        },
        0x76 => Command::DigitalZoom {
            enable: sized::<1>(p)?[0],
        },
        0x80 => Command::Lighting {
            intensity: sized::<1>(p)?[0],
        },
        0x81 => Command::Ranging {
            mode: sized::<1>(p)?[0],
        },
        _ => Command::Unknown {
            order,
            payload: p.to_vec(),
        },
    })
}

#[inline(always)]
fn put16(b: &mut [u8], at: usize, v: [u8; 2]) {
    b[at..at + 2].copy_from_slice(&v);
}
#[inline(always)]
fn put32(b: &mut [u8], at: usize, v: [u8; 4]) {
    b[at..at + 4].copy_from_slice(&v);
}

/// Encodes into `out` (at least the packet's length); returns the length.
pub fn encode(packet: &Packet, out: &mut [u8]) -> Result<usize, Reject> {
    let (n, order) = match packet {
        Packet::Host(p) => (72 + params_len(&p.command), order_of(&p.command)),
        Packet::Gcu(p) => (72 + usize::from(p.state.is_some()) + p.raw.len(), p.order),
    };
    if out.len() < n {
        return Err(Reject::Frame);
    }
    if let Packet::Host(p) = packet {
        if !valid(&p.command) {
            return Err(Reject::Params);
        }
    }
    let buf: &mut [u8; 72] = (&mut out[..72]).try_into().map_err(|_| Reject::Frame)?;
    buf[2..4].copy_from_slice(&(n as u16).to_le_bytes());
    buf[69] = order;
    match packet {
        Packet::Host(p) => {
            buf[..2].copy_from_slice(&[0xA8, 0xE5]);
            buf[4] = p.version;
            let m = &p.main;
            let b = &mut buf[5..37];
            put16(b, 0, m.roll_control.to_le_bytes());
            put16(b, 2, m.pitch_control.to_le_bytes());
            put16(b, 4, m.yaw_control.to_le_bytes());
            let st = &m.status;
            b[6] = u8::from(st.ins_valid)
                | (st.reserved_b1 & 1) << 1
                | u8::from(st.control_valid) << 2
                | (st.reserved_b3_7 & 0x1F) << 3;
            put16(b, 7, m.carrier_roll.to_le_bytes());
            put16(b, 9, m.carrier_pitch.to_le_bytes());
            put16(b, 11, m.carrier_yaw.to_le_bytes());
            put16(b, 13, m.carrier_accel_north.to_le_bytes());
            put16(b, 15, m.carrier_accel_east.to_le_bytes());
            put16(b, 17, m.carrier_accel_up.to_le_bytes());
            put16(b, 19, m.carrier_vel_north.to_le_bytes());
            put16(b, 21, m.carrier_vel_east.to_le_bytes());
            put16(b, 23, m.carrier_vel_up.to_le_bytes());
            b[25] = m.sub_request;
            b[26..32].copy_from_slice(&m.reserved_31_36);
            let s = &p.sub;
            let b = &mut buf[37..69];
            b[0] = s.header;
            put32(b, 1, s.carrier_lon.to_le_bytes());
            put32(b, 5, s.carrier_lat.to_le_bytes());
            put32(b, 9, s.carrier_alt.to_le_bytes());
            b[13] = s.satellites;
            put32(b, 14, s.gnss_time_ms.to_le_bytes());
            put16(b, 18, s.gnss_week.to_le_bytes());
            put32(b, 20, s.relative_height.to_le_bytes());
            b[24..32].copy_from_slice(&s.reserved_61_68);
            write_params(&p.command, &mut out[70..n - 2]);
        }
        Packet::Gcu(p) => {
            buf[..2].copy_from_slice(&[0x8A, 0x5E]);
            buf[4] = p.version;
            let m = &p.main;
            let b = &mut buf[5..37];
            b[0] = m.mode;
            let s = &m.pod_status;
            let ps = u16::from(s.tracking_success)
                | u16::from(s.reserved_b1_6 & 0x3F) << 1
                | u16::from(s.range_valid) << 7
                | u16::from(s.ranging_on) << 8
                | u16::from(s.night_vision_on) << 9
                | u16::from(s.lighting_on) << 10
                | u16::from(s.reserved_b11 & 1) << 11
                | u16::from(s.upward_power_on) << 12
                | u16::from(s.reserved_b13_15 & 7) << 13;
            put16(b, 1, ps.to_le_bytes());
            put16(b, 3, m.miss_horizontal.to_le_bytes());
            put16(b, 5, m.miss_vertical.to_le_bytes());
            put16(b, 7, m.rel_angle_x.to_le_bytes());
            put16(b, 9, m.rel_angle_y.to_le_bytes());
            put16(b, 11, m.rel_angle_z.to_le_bytes());
            put16(b, 13, m.abs_roll.to_le_bytes());
            put16(b, 15, m.abs_pitch.to_le_bytes());
            put16(b, 17, m.abs_yaw.to_le_bytes());
            put16(b, 19, m.ang_vel_x.to_le_bytes());
            put16(b, 21, m.ang_vel_y.to_le_bytes());
            put16(b, 23, m.ang_vel_z.to_le_bytes());
            b[25..32].copy_from_slice(&m.reserved_30_36);
            let s = &p.sub;
            let b = &mut buf[37..69];
            b[0] = s.header;
            b[1] = s.hw_version;
            b[2] = s.fw_version;
            b[3] = s.pod_code;
            let e = &s.error_code;
            let ec = u16::from(e.reserved_b0_6 & 0x7F)
                | u16::from(e.pod_hw_error) << 7
                | u16::from(e.reserved_b8_12 & 0x1F) << 8
                | u16::from(e.mavlink_freq_anomaly) << 13
                | u16::from(e.gnss_unpositioned) << 14
                | u16::from(e.gcu_hw_error) << 15;
            put16(b, 4, ec.to_le_bytes());
            put32(b, 6, s.target_distance.to_le_bytes());
            put32(b, 10, s.target_lon.to_le_bytes());
            put32(b, 14, s.target_lat.to_le_bytes());
            put32(b, 18, s.target_alt.to_le_bytes());
            put16(b, 22, s.zoom_cam1.to_le_bytes());
            put16(b, 24, s.zoom_cam2.to_le_bytes());
            let t = &s.thermal_status;
            b[26] = u8::from(t.low_temp_alert)
                | u8::from(t.high_temp_alert) << 1
                | (t.reserved_b2 & 1) << 2
                | u8::from(t.spot_temp_on) << 3
                | u8::from(t.isotherm_on) << 4
                | u8::from(t.temp_alert_on) << 5
                | u8::from(t.area_temp_on) << 6
                | u8::from(t.temp_measure_available) << 7;
            let c = &s.camera_status;
            let cs = u16::from(c.pip_mode & 7)
                | u16::from(c.reserved_b3 & 1) << 3
                | u16::from(c.recording) << 4
                | u16::from(c.reserved_b5_10 & 0x3F) << 5
                | u16::from(c.image_reverse_off) << 11
                | u16::from(c.osd_target_coord) << 12
                | u16::from(c.osd_on) << 13
                | u16::from(c.digital_zoom_on) << 14
                | u16::from(c.detection_on) << 15;
            put16(b, 27, cs.to_le_bytes());
            b[29] = s.time_zone as u8;
            b[30..32].copy_from_slice(&s.reserved_67_68);
            if let Some(state) = p.state {
                out[70] = state;
            }
            out[70..70 + p.raw.len()].copy_from_slice(&p.raw);
        }
    }
    let crc = crc16(&out[..n - 2]);
    out[n - 2..n].copy_from_slice(&crc.to_be_bytes());
    Ok(n)
}

fn order_of(c: &Command) -> u8 {
    match c {
        Command::Null => 0x00,
        Command::Calibration => 0x01,
        Command::Neutral => 0x03,
        Command::OsdCoordinate { .. } => 0x06,
        Command::ImageReverse { .. } => 0x07,
        Command::TimeZone { .. } => 0x08,
        Command::AngleControl => 0x10,
        Command::HeadLock => 0x11,
        Command::HeadFollow => 0x12,
        Command::Orthoview => 0x13,
        Command::EulerControl => 0x14,
        Command::GazeGuide { .. } => 0x15,
        Command::GazeLock => 0x16,
        Command::Track { .. } => 0x17,
        Command::ClickToAim { .. } => 0x1A,
        Command::Fpv => 0x1C,
        Command::Shutter { .. } => 0x20,
        Command::Record { .. } => 0x21,
        Command::ZoomIn { .. } => 0x22,
        Command::ZoomOut { .. } => 0x23,
        Command::ZoomStop { .. } => 0x24,
        Command::ZoomTo { .. } => 0x25,
        Command::Focus(()) => 0x26,
        Command::Palette { .. } => 0x2A,
        Command::NightVision { .. } => 0x2B,
        Command::AreaTemp { .. } => 0x30,
        Command::TempAlert { .. } => 0x31,
        Command::Isotherm { .. } => 0x32,
        Command::SpotTemp { .. } => 0x33,
        Command::Osd { .. } => 0x73,
        Command::Pip { .. } => 0x74,
        Command::Detection { .. } => 0x75,
        Command::DigitalZoom { .. } => 0x76,
        Command::Lighting { .. } => 0x80,
        Command::Ranging { .. } => 0x81,
        Command::Unknown { order, .. } => *order,
    }
}

fn params_len(c: &Command) -> usize {
    match c {
        Command::GazeGuide { .. } => 12,
        Command::Track { .. } | Command::AreaTemp { .. } => 10,
        Command::TempAlert { .. } | Command::Isotherm { .. } | Command::SpotTemp { .. } => 6,
        Command::ClickToAim { .. } => 5,
        Command::ZoomTo { .. } => 3,
        Command::Palette { .. } | Command::NightVision { .. } => 2,
        Command::Unknown { payload, .. } => payload.len(),
        Command::Null
        | Command::Calibration
        | Command::Neutral
        | Command::AngleControl
        | Command::HeadLock
        | Command::HeadFollow
        | Command::Orthoview
        | Command::EulerControl
        | Command::GazeLock
        | Command::Fpv => 0,
        _ => 1,
    }
}

/// Writes the parameter bytes into `b` (exactly `params_len` bytes).
fn write_params(c: &Command, b: &mut [u8]) {
    match c {
        Command::OsdCoordinate { coord: v }
        | Command::ImageReverse { reverse: v }
        | Command::Shutter { cameras: v }
        | Command::Record { cameras: v }
        | Command::ZoomIn { cameras: v }
        | Command::ZoomOut { cameras: v }
        | Command::ZoomStop { cameras: v }
        | Command::Osd { display: v }
        | Command::Pip { mode: v }
        | Command::Detection { enable: v }
        | Command::DigitalZoom { enable: v }
        | Command::Lighting { intensity: v }
        | Command::Ranging { mode: v } => b[0] = *v,
        Command::TimeZone { zone } => b[0] = *zone as u8,
        Command::GazeGuide { lon, lat, alt } => {
            put32(b, 0, lon.to_le_bytes());
            put32(b, 4, lat.to_le_bytes());
            put32(b, 8, alt.to_le_bytes());
        }
        Command::Track {
            action,
            x0,
            y0,
            x1,
            y1,
        } => {
            b[0] = 0x01;
            b[1] = *action;
            put16(b, 2, x0.to_le_bytes());
            put16(b, 4, y0.to_le_bytes());
            put16(b, 6, x1.to_le_bytes());
            put16(b, 8, y1.to_le_bytes());
        }
        Command::AreaTemp {
            action,
            x0,
            y0,
            x1,
            y1,
        } => {
            b[0] = 0x02;
            b[1] = *action;
            put16(b, 2, x0.to_le_bytes());
            put16(b, 4, y0.to_le_bytes());
            put16(b, 6, x1.to_le_bytes());
            put16(b, 8, y1.to_le_bytes());
        }
        Command::ClickToAim { x, y } => {
            b[0] = 0x01;
            put16(b, 1, x.to_le_bytes());
            put16(b, 3, y.to_le_bytes());
        }
        Command::Focus(()) => b[0] = 0x01,
        Command::ZoomTo { cameras, zoom } => {
            b[0] = *cameras;
            put16(b, 1, zoom.to_le_bytes());
        }
        Command::Palette { palette } => b[..2].copy_from_slice(&[0x02, *palette]),
        Command::NightVision { mode } => b[..2].copy_from_slice(&[0x01, *mode]),
        Command::TempAlert {
            action: t,
            high,
            low,
        }
        | Command::Isotherm { mode: t, high, low } => {
            b[0] = 0x02;
            b[1] = *t;
            put16(b, 2, high.to_le_bytes());
            put16(b, 4, low.to_le_bytes());
        }
        Command::SpotTemp { action, x, y } => {
            b[0] = 0x02;
            b[1] = *action;
            put16(b, 2, x.to_le_bytes());
            put16(b, 4, y.to_le_bytes());
        }
        Command::Unknown { payload, .. } => b.copy_from_slice(payload),
        _ => {}
    }
}
