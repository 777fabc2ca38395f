//! Before anything is timed: both baselines must decode every golden packet to the same
//! values as xfgcu (every frame field, every bitfield member, the parameters or the
//! execution state), re-encode it byte for byte, and reject what xfgcu rejects (a bad CRC,
//! a wrong constant parameter byte, a length that does not fit the order).

use crate::model::{self, Command, Packet};
use crate::{deku_codec, handwritten};
use std::collections::BTreeMap;
use xfgcu::reflect::{Fields, Kind, Value};

/// Every decoded value by a dotted name: `main.status.ins_valid`, `param.zoom`, ...
type Flat = BTreeMap<String, i64>;

fn ours_frame<T: Fields>(prefix: &str, frame: &T, out: &mut Flat) {
    for (i, f) in T::FIELDS.iter().enumerate() {
        match (f.kind, frame.get(i)) {
            (Kind::Bits(bits), Some(Value::Int(raw))) => {
                for b in bits {
                    let raw = u32::try_from(raw).expect("bitfield raw value");
                    out.insert(
                        format!("{prefix}.{}.{}", f.name, b.name),
                        i64::from(b.get(raw)),
                    );
                }
            }
            (_, Some(Value::Int(v))) => {
                out.insert(format!("{prefix}.{}", f.name), v);
            }
            (_, Some(Value::Bytes(bytes))) => {
                for (j, &x) in bytes.iter().enumerate() {
                    out.insert(format!("{prefix}.{}[{j}]", f.name), i64::from(x));
                }
            }
            (_, None) => panic!("{prefix}.{}: no value", f.name),
        }
    }
}

/// xfgcu's packet, flattened through its generated reflection (no code per field here).
fn ours(packet: &xfgcu::Packet) -> Flat {
    let mut out = Flat::new();
    match packet {
        xfgcu::Packet::Host(p) => {
            out.insert("version".into(), i64::from(p.version));
            ours_frame("main", &p.main, &mut out);
            let sub = p
                .sub
                .unwrap_or_else(|| xfgcu::HostSub::from_bytes(&[0; 32]));
            ours_frame("sub", &sub, &mut out);
            let order = p.command.order();
            out.insert("order".into(), i64::from(order));
            match (xfgcu::Order::from_raw(order), &p.command) {
                (_, xfgcu::Command::Unknown { payload, .. }) => {
                    for (j, &x) in payload.iter().enumerate() {
                        out.insert(format!("payload[{j}]"), i64::from(x));
                    }
                }
                (Some(known), cmd) => {
                    let values = cmd.param_values();
                    let infos = xfgcu::params(known);
                    assert_eq!(infos.len(), values.as_slice().len());
                    for (info, &v) in infos.iter().zip(values.as_slice()) {
                        out.insert(format!("param.{}", info.name), v);
                    }
                }
                (None, _) => unreachable!("a known command with an undefined order"),
            }
        }
        xfgcu::Packet::Gcu(p) => {
            out.insert("version".into(), i64::from(p.version));
            ours_frame("main", &p.main, &mut out);
            let sub = p.sub.unwrap_or_else(|| xfgcu::GcuSub::from_bytes(&[0; 32]));
            ours_frame("sub", &sub, &mut out);
            out.insert("order".into(), i64::from(p.feedback.order()));
            match &p.feedback {
                xfgcu::Feedback::Unknown { raw, .. } => {
                    for (j, &x) in raw.iter().enumerate() {
                        out.insert(format!("payload[{j}]"), i64::from(x));
                    }
                }
                fb => {
                    out.insert("state".into(), fb.state().map_or(-1, i64::from));
                }
            }
        }
    }
    out
}

macro_rules! ints {
    ($out:ident, $prefix:expr, $s:expr; $($f:ident),* $(,)?) => {
        $( $out.insert(format!("{}.{}", $prefix, stringify!($f)), $s.$f as i64); )*
    };
}
macro_rules! bytes {
    ($out:ident, $prefix:expr, $s:expr; $($f:ident),* $(,)?) => {
        $( for (j, &x) in $s.$f.iter().enumerate() {
            $out.insert(format!("{}.{}[{j}]", $prefix, stringify!($f)), i64::from(x));
        } )*
    };
}
macro_rules! params {
    ($out:ident; $($f:ident),* $(,)?) => {
        $( $out.insert(format!("param.{}", stringify!($f)), *$f as i64); )*
    };
}

/// A baseline's packet (both baselines share `model`), flattened by hand.
fn baseline(packet: &Packet) -> Flat {
    let mut out = Flat::new();
    match packet {
        Packet::Host(p) => {
            out.insert("version".into(), i64::from(p.version));
            let m = &p.main;
            ints!(out, "main", m; roll_control, pitch_control, yaw_control, carrier_roll,
                carrier_pitch, carrier_yaw, carrier_accel_north, carrier_accel_east,
                carrier_accel_up, carrier_vel_north, carrier_vel_east, carrier_vel_up, sub_request);
            ints!(out, "main.status", m.status; ins_valid, reserved_b1, control_valid, reserved_b3_7);
            bytes!(out, "main", m; reserved_31_36);
            let s = &p.sub;
            ints!(out, "sub", s; header, carrier_lon, carrier_lat, carrier_alt, satellites,
                gnss_time_ms, gnss_week, relative_height);
            bytes!(out, "sub", s; reserved_61_68);
            command(&p.command, &mut out);
        }
        Packet::Gcu(p) => {
            out.insert("version".into(), i64::from(p.version));
            let m = &p.main;
            ints!(out, "main", m; mode, miss_horizontal, miss_vertical, rel_angle_x, rel_angle_y,
                rel_angle_z, abs_roll, abs_pitch, abs_yaw, ang_vel_x, ang_vel_y, ang_vel_z);
            ints!(out, "main.pod_status", m.pod_status; tracking_success, reserved_b1_6,
                range_valid, ranging_on, night_vision_on, lighting_on, reserved_b11,
                upward_power_on, reserved_b13_15);
            bytes!(out, "main", m; reserved_30_36);
            let s = &p.sub;
            ints!(out, "sub", s; header, hw_version, fw_version, pod_code, target_distance,
                target_lon, target_lat, target_alt, zoom_cam1, zoom_cam2, time_zone);
            ints!(out, "sub.error_code", s.error_code; reserved_b0_6, pod_hw_error,
                reserved_b8_12, mavlink_freq_anomaly, gnss_unpositioned, gcu_hw_error);
            ints!(out, "sub.thermal_status", s.thermal_status; low_temp_alert, high_temp_alert,
                reserved_b2, spot_temp_on, isotherm_on, temp_alert_on, area_temp_on,
                temp_measure_available);
            ints!(out, "sub.camera_status", s.camera_status; pip_mode, reserved_b3, recording,
                reserved_b5_10, image_reverse_off, osd_target_coord, osd_on, digital_zoom_on,
                detection_on);
            bytes!(out, "sub", s; reserved_67_68);
            out.insert("order".into(), i64::from(p.order));
            if xfgcu::Order::from_raw(p.order).is_some() {
                out.insert("state".into(), p.state.map_or(-1, i64::from));
            } else if let Some(x) = p.state {
                out.insert("payload[0]".into(), i64::from(x));
            } else {
                for (j, &x) in p.raw.iter().enumerate() {
                    out.insert(format!("payload[{j}]"), i64::from(x));
                }
            }
        }
    }
    out
}

fn command(c: &Command, out: &mut Flat) {
    use Command as C;
    let order: u8 = match c {
        C::Null => 0x00,
        C::Calibration => 0x01,
        C::Neutral => 0x03,
        C::OsdCoordinate { coord } => {
            params!(out; coord);
            0x06
        }
        C::ImageReverse { reverse } => {
            params!(out; reverse);
            0x07
        }
        C::TimeZone { zone } => {
            params!(out; zone);
            0x08
        }
        C::AngleControl => 0x10,
        C::HeadLock => 0x11,
        C::HeadFollow => 0x12,
        C::Orthoview => 0x13,
        C::EulerControl => 0x14,
        C::GazeGuide { lon, lat, alt } => {
            params!(out; lon, lat, alt);
            0x15
        }
        C::GazeLock => 0x16,
        C::Track {
            action,
            x0,
            y0,
            x1,
            y1,
        } => {
            params!(out; action, x0, y0, x1, y1);
            0x17
        }
        C::ClickToAim { x, y } => {
            params!(out; x, y);
            0x1A
        }
        C::Fpv => 0x1C,
        C::Shutter { cameras } => {
            params!(out; cameras);
            0x20
        }
        C::Record { cameras } => {
            params!(out; cameras);
            0x21
        }
        C::ZoomIn { cameras } => {
            params!(out; cameras);
            0x22
        }
        C::ZoomOut { cameras } => {
            params!(out; cameras);
            0x23
        }
        C::ZoomStop { cameras } => {
            params!(out; cameras);
            0x24
        }
        C::ZoomTo { cameras, zoom } => {
            params!(out; cameras, zoom);
            0x25
        }
        C::Focus(()) => 0x26,
        C::Palette { palette } => {
            params!(out; palette);
            0x2A
        }
        C::NightVision { mode } => {
            params!(out; mode);
            0x2B
        }
        C::AreaTemp {
            action,
            x0,
            y0,
            x1,
            y1,
        } => {
            params!(out; action, x0, y0, x1, y1);
            0x30
        }
        C::TempAlert { action, high, low } => {
            params!(out; action, high, low);
            0x31
        }
        C::Isotherm { mode, high, low } => {
            params!(out; mode, high, low);
            0x32
        }
        C::SpotTemp { action, x, y } => {
            params!(out; action, x, y);
            0x33
        }
        C::Osd { display } => {
            params!(out; display);
            0x73
        }
        C::Pip { mode } => {
            params!(out; mode);
            0x74
        }
        C::Detection { enable } => {
            params!(out; enable);
            0x75
        }
        C::DigitalZoom { enable } => {
            params!(out; enable);
            0x76
        }
        C::Lighting { intensity } => {
            params!(out; intensity);
            0x80
        }
        C::Ranging { mode } => {
            params!(out; mode);
            0x81
        }
        C::Unknown { order, payload } => {
            for (j, &x) in payload.iter().enumerate() {
                out.insert(format!("payload[{j}]"), i64::from(x));
            }
            *order
        }
    };
    out.insert("order".into(), i64::from(order));
}

fn diff(a: &Flat, b: &Flat) -> String {
    let mut lines = Vec::new();
    for (k, v) in a {
        match b.get(k) {
            Some(w) if w == v => {}
            other => lines.push(format!("  {k}: xfgcu {v}, baseline {other:?}")),
        }
    }
    for k in b.keys().filter(|k| !a.contains_key(*k)) {
        lines.push(format!("  {k}: only in the baseline"));
    }
    lines.join("\n")
}

fn with_crc(mut data: Vec<u8>) -> Vec<u8> {
    let n = data.len();
    let crc = model::crc16(&data[..n - 2]);
    data[n - 2..].copy_from_slice(&crc.to_be_bytes());
    data
}

/// Checks both baselines against xfgcu on every golden packet; panics with the difference.
pub fn all(golden: &[Vec<u8>]) -> usize {
    let mut fields = 0;
    let mut buf = [0u8; 512];
    // decode_into, timed as `decode-into-ours`: into one packet, which holds the one before
    let mut into = xfgcu::Packet::Host(Default::default());
    for (i, data) in golden.iter().enumerate() {
        let ours_pkt = xfgcu::decode(data).unwrap_or_else(|e| panic!("golden #{i}: xfgcu: {e}"));
        xfgcu::decode_into(data, &mut into).unwrap_or_else(|e| panic!("golden #{i}: into: {e}"));
        assert_eq!(into, ours_pkt, "golden #{i}: decode_into");
        let n = ours_pkt.encode(&mut buf).expect("xfgcu re-encodes");
        assert_eq!(&buf[..n], &data[..], "golden #{i}: xfgcu re-encode");
        let expected = ours(&ours_pkt);
        fields += expected.len();
        let d = deku_codec::decode(data).unwrap_or_else(|e| panic!("golden #{i}: deku: {e:?}"));
        let h = handwritten::decode(data).unwrap_or_else(|e| panic!("golden #{i}: hand: {e:?}"));
        for (name, p) in [("deku", &d), ("handwritten", &h)] {
            let got = baseline(p);
            assert!(
                got == expected,
                "golden #{i}: {name} decodes differently:\n{}",
                diff(&expected, &got)
            );
        }
        assert_eq!(d, h, "golden #{i}: the two baselines disagree");
        let n = deku_codec::encode(&d, &mut buf).expect("deku encodes");
        assert_eq!(&buf[..n], &data[..], "golden #{i}: deku re-encode");
        buf.fill(0xEE);
        let n = handwritten::encode(&h, &mut buf).expect("handwritten encodes");
        assert_eq!(&buf[..n], &data[..], "golden #{i}: handwritten re-encode");

        // What xfgcu rejects, the baselines reject: a bad CRC, ...
        let mut bad = data.clone();
        *bad.last_mut().expect("non-empty") ^= 1;
        assert!(matches!(
            xfgcu::decode(&bad),
            Err(xfgcu::Error::BadCrc { .. })
        ));
        assert_eq!(
            deku_codec::decode(&bad),
            Err(model::Reject::Crc),
            "golden #{i}: deku bad CRC"
        );
        assert_eq!(
            handwritten::decode(&bad),
            Err(model::Reject::Crc),
            "golden #{i}: hand bad CRC"
        );
        // ... a version byte other than 2, ...
        let mut bad = data.clone();
        bad[4] = 3;
        let bad = with_crc(bad);
        assert!(xfgcu::decode(&bad).is_err());
        assert!(
            deku_codec::decode(&bad).is_err(),
            "golden #{i}: deku version 3"
        );
        assert!(
            handwritten::decode(&bad).is_err(),
            "golden #{i}: hand version 3"
        );
        // ... a wrong constant parameter byte, and one parameter byte too many (CRC valid).
        let order = data[69];
        if data[0] == 0xA8
            && [0x17, 0x1A, 0x26, 0x2A, 0x2B, 0x30, 0x31, 0x32, 0x33].contains(&order)
        {
            let mut bad = data.clone();
            bad[70] ^= 0x40;
            let bad = with_crc(bad);
            assert!(matches!(
                xfgcu::decode(&bad),
                Err(xfgcu::Error::BadParams(_))
            ));
            assert!(
                deku_codec::decode(&bad).is_err(),
                "golden #{i}: deku constant byte"
            );
            assert!(
                handwritten::decode(&bad).is_err(),
                "golden #{i}: hand constant byte"
            );
        }
        if xfgcu::Order::from_raw(order).is_some() {
            let mut bad = data.clone();
            bad.insert(data.len() - 2, 0x01);
            let len = bad.len() as u16;
            bad[2..4].copy_from_slice(&len.to_le_bytes());
            let bad = with_crc(bad);
            assert!(xfgcu::decode(&bad).is_err());
            assert!(
                deku_codec::decode(&bad).is_err(),
                "golden #{i}: deku long params"
            );
            assert!(
                handwritten::decode(&bad).is_err(),
                "golden #{i}: hand long params"
            );
        }
    }
    fields
}

/// `xfgcu-bench --mutants FILE`: xfgcu and the hand-written baseline over every packet of
/// FILE (hex, one a line; bench/mutants.py writes them): the same accept/reject on each,
/// and on an accepted one the same values and byte-identical re-encodes in both. The
/// baseline reads V0.2 only, so a packet of another version byte counts as rejected by
/// xfgcu too. Returns (mutants, accepted, differences); each difference goes to stderr.
pub fn mutants(text: &str) -> (usize, usize, usize) {
    let (mut total, mut accepted, mut differences) = (0, 0, 0);
    let mut buf = [0u8; 512];
    for line in text.lines().map(str::trim).filter(|l| !l.is_empty()) {
        let data: Vec<u8> = (0..line.len())
            .step_by(2)
            .map(|i| u8::from_str_radix(&line[i..i + 2], 16).expect("hex"))
            .collect();
        total += 1;
        let ours_pkt = xfgcu::decode(&data).ok().filter(|_| data[4] == 2);
        let hand = handwritten::decode(&data).ok();
        match (&ours_pkt, &hand) {
            (None, None) => {}
            (Some(o), Some(h)) => {
                accepted += 1;
                let (expected, got) = (ours(o), baseline(h));
                let n = handwritten::encode(h, &mut buf).expect("handwritten encodes");
                if got != expected || buf[..n] != data[..] {
                    differences += 1;
                    eprintln!(
                        "{line}: decoded or re-encoded differently:\n{}",
                        diff(&expected, &got)
                    );
                }
            }
            _ => {
                differences += 1;
                eprintln!(
                    "{line}: xfgcu {}, handwritten {:?}",
                    if ours_pkt.is_some() {
                        "accepts"
                    } else {
                        "rejects"
                    },
                    handwritten::decode(&data).err()
                );
            }
        }
    }
    (total, accepted, differences)
}
