//! Conformance driver for the generated Rust codec (see conformance/README.md).
//!
//! One JSON request per line on stdin, one JSON answer per line on stdout. The JSON <->
//! struct mapping is generic: it walks the spec's fields and parameters through the crate's
//! generated reflection (`xfgcu::reflect`), so nothing here names a frame field or a command
//! parameter. The checks follow the order of the Python codec's `from_dict`, so that every
//! request gets the same error kind in every language.

use std::io::{BufRead, Write};

use serde_json::{Map, Value};
use xfgcu::reflect::{DynFields, Kind, ParamInfo, Value as FieldValue};
use xfgcu::{AnyPacket, Direction, Order, StreamParser};

/// A failed request: the error kind of the contract and a message.
struct Fail {
    kind: &'static str,
    message: String,
}

type Res<T> = Result<T, Fail>;

fn fail(kind: &'static str, message: impl Into<String>) -> Fail {
    Fail {
        kind,
        message: message.into(),
    }
}

fn invalid(message: impl Into<String>) -> Fail {
    fail("invalid_value", message)
}

impl From<xfgcu::Error> for Fail {
    fn from(e: xfgcu::Error) -> Self {
        fail(e.kind(), e.to_string())
    }
}

fn main() {
    let stdin = std::io::stdin();
    let mut input = stdin.lock();
    let stdout = std::io::stdout();
    let mut out = std::io::BufWriter::new(stdout.lock());
    let mut line = Vec::new();
    loop {
        line.clear();
        match input.read_until(b'\n', &mut line) {
            Ok(0) | Err(_) => break,
            Ok(_) => {}
        }
        let text = String::from_utf8_lossy(&line);
        let text = text.trim();
        if text.is_empty() {
            continue;
        }
        let reply = match serde_json::from_str::<Value>(text) {
            Ok(req) => answer(&req),
            Err(e) => error_json(&fail("bad_request", format!("not JSON: {e}"))),
        };
        let written = writeln!(out, "{reply}").and_then(|()| out.flush());
        if written.is_err() {
            break;
        }
    }
}

fn error_json(f: &Fail) -> Value {
    let mut m = Map::new();
    m.insert("ok".into(), Value::Bool(false));
    m.insert("error".into(), f.kind.into());
    m.insert("message".into(), f.message.clone().into());
    Value::Object(m)
}

fn ok_json(fields: Vec<(&str, Value)>) -> Value {
    let mut m = Map::new();
    m.insert("ok".into(), Value::Bool(true));
    for (k, v) in fields {
        m.insert(k.into(), v);
    }
    Value::Object(m)
}

fn answer(req: &Value) -> Value {
    let op = req
        .as_object()
        .and_then(|o| o.get("op"))
        .and_then(Value::as_str);
    let (Some(obj), Some(op)) = (req.as_object(), op) else {
        return error_json(&fail("bad_request", "a request is an object with an 'op'"));
    };
    match run(obj, op) {
        Ok(v) => v,
        Err(f) => error_json(&f),
    }
}

/// `req[key]`, a missing key being a malformed request (as the Python driver's KeyError).
fn arg<'a>(req: &'a Map<String, Value>, key: &str) -> Res<&'a Value> {
    req.get(key)
        .ok_or_else(|| fail("bad_request", format!("missing '{key}'")))
}

fn run(req: &Map<String, Value>, op: &str) -> Res<Value> {
    match op {
        "decode" => {
            let data = hex_arg(arg(req, "data")?, "data")?;
            let packet = xfgcu::decode_any(&data)?;
            Ok(ok_json(vec![("packet", packet_json(&packet))]))
        }
        "encode" => {
            let packet = packet_from_json(arg(req, "packet")?)?;
            let mut buf = [0u8; xfgcu::MAX_LENGTH];
            let n = packet.encode(&mut buf)?;
            Ok(ok_json(vec![(
                "data",
                to_hex(buf.get(..n).unwrap_or(&[])).into(),
            )]))
        }
        "crc16" => {
            let data = hex_arg(arg(req, "data")?, "data")?;
            Ok(ok_json(vec![("crc", xfgcu::crc16(&data).into())]))
        }
        "epoch2time" => {
            let Value::Array(items) = arg(req, "ep")? else {
                return Err(invalid("ep: expected a list"));
            };
            let ints: Option<Vec<i128>> = items.iter().map(integer).collect();
            let ep: [i128; 6] = ints
                .and_then(|v| v.try_into().ok())
                .ok_or_else(|| invalid("epoch2time: expected six integers [Y, M, D, h, m, s]"))?;
            let ep = ep.map(clamp);
            Ok(ok_json(vec![("time", xfgcu::epoch2time(ep)?.into())]))
        }
        "gpst2time" => {
            let (week, sec) = (arg(req, "week")?, arg(req, "sec")?);
            let week = integer(week).ok_or_else(|| invalid("gpst2time: week is not an integer"))?;
            let sec = integer(sec).ok_or_else(|| invalid("gpst2time: sec is not an integer"))?;
            Ok(ok_json(vec![(
                "time",
                xfgcu::gpst2time(clamp(week), clamp(sec))?.into(),
            )]))
        }
        "time2gps" => {
            let time = integer(arg(req, "time")?)
                .ok_or_else(|| invalid("time2gps: expected an integer time"))?;
            let gps = xfgcu::time2gps(clamp(time))?;
            Ok(ok_json(vec![
                ("week", gps.week.into()),
                ("msec", gps.msec.into()),
            ]))
        }
        "stream" => {
            let data = hex_arg(arg(req, "data")?, "data")?;
            stream(&data, req.get("chunks"))
        }
        "fingerprint" => {
            let commands = Order::ALL
                .iter()
                .map(|o| (o.name().to_string(), o.fingerprint().into()));
            Ok(ok_json(vec![
                ("revision", xfgcu::FINGERPRINT.into()),
                ("commands", Value::Object(commands.collect())),
            ]))
        }
        "supports" => {
            let (pod, order) = (arg(req, "pod")?, arg(req, "order")?);
            let byte = |v: &Value| integer(v).and_then(|n| u8::try_from(n).ok());
            let (Some(pod), Some(order)) = (byte(pod), byte(order)) else {
                return Err(invalid("pod and order are integers 0..255"));
            };
            Ok(ok_json(vec![(
                "supported",
                xfgcu::supports(pod, order).into(),
            )]))
        }
        _ => Err(fail("bad_request", format!("unknown op '{op}'"))),
    }
}

fn stream(data: &[u8], chunks: Option<&Value>) -> Res<Value> {
    let bad = || fail("bad_request", "chunks: a list of non-negative integers");
    let sizes: Vec<usize> = match chunks {
        None | Some(Value::Null) => Vec::new(),
        Some(Value::Array(items)) => items
            .iter()
            .map(|v| {
                integer(v)
                    .filter(|n| *n >= 0)
                    .map(|n| usize::try_from(n).unwrap_or(usize::MAX))
            })
            .collect::<Option<_>>()
            .ok_or_else(bad)?,
        Some(_) => return Err(bad()),
    };
    let mut parser = StreamParser::new();
    let mut frames: Vec<Value> = Vec::new();
    let mut pos = 0usize;
    let mut feed = |parser: &mut StreamParser, chunk: &[u8]| {
        parser.feed(chunk, |p| frames.push(to_hex(p).into()));
    };
    for n in sizes {
        let start = pos.min(data.len());
        let end = pos.saturating_add(n).min(data.len());
        feed(&mut parser, data.get(start..end).unwrap_or(&[]));
        pos = pos.saturating_add(n);
    }
    feed(&mut parser, data.get(pos.min(data.len())..).unwrap_or(&[]));
    parser.finish(|p| frames.push(to_hex(p).into()));
    Ok(ok_json(vec![
        ("frames", Value::Array(frames)),
        ("skipped_bytes", parser.skipped_bytes().into()),
        ("crc_errors", parser.crc_errors().into()),
    ]))
}

// ---- JSON values ----

/// A JSON integer (not a bool, not a float), widened so that every u64 and i64 fits.
fn integer(v: &Value) -> Option<i128> {
    match v {
        Value::Number(n) => n
            .as_i64()
            .map(i128::from)
            .or_else(|| n.as_u64().map(i128::from)),
        _ => None,
    }
}

/// An integer argument for a helper that checks its own range: anything beyond i64 is out of
/// every range, so clamping keeps the error without overflow.
fn clamp(n: i128) -> i64 {
    i64::try_from(n).unwrap_or(if n < 0 { i64::MIN } else { i64::MAX })
}

fn int_in(v: &Value, path: &str, lo: i64, hi: i64) -> Res<i64> {
    let n = integer(v).ok_or_else(|| invalid(format!("{path}: expected an integer, got {v}")))?;
    if n < i128::from(lo) || n > i128::from(hi) {
        return Err(invalid(format!("{path}: {n} is outside [{lo}, {hi}]")));
    }
    Ok(clamp(n))
}

fn to_hex(data: &[u8]) -> String {
    data.iter().map(|b| format!("{b:02x}")).collect()
}

/// Python's `bytes.fromhex`: pairs of hex digits, ASCII whitespace allowed before each pair.
fn from_hex(text: &str) -> Option<Vec<u8>> {
    let digit = |c: u8| (c as char).to_digit(16).and_then(|d| u8::try_from(d).ok());
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len() / 2);
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes.get(i).copied()?;
        if matches!(c, b' ' | b'\t' | b'\n' | b'\r' | 0x0b | 0x0c) {
            i += 1;
            continue;
        }
        let hi = digit(c)?;
        let lo = digit(bytes.get(i + 1).copied()?)?;
        out.push(hi << 4 | lo);
        i += 2;
    }
    Some(out)
}

fn hex_arg(v: &Value, path: &str) -> Res<Vec<u8>> {
    let Value::String(s) = v else {
        return Err(invalid(format!("{path}: expected a hex string")));
    };
    from_hex(s).ok_or_else(|| invalid(format!("{path}: not a hex string")))
}

fn object<'a>(v: &'a Value, path: &str) -> Res<&'a Map<String, Value>> {
    v.as_object()
        .ok_or_else(|| invalid(format!("{path}: expected an object, got {v}")))
}

fn take<'a>(d: &'a Map<String, Value>, key: &str, path: &str) -> Res<&'a Value> {
    d.get(key)
        .ok_or_else(|| fail("missing_field", format!("{path}.{key}: missing")))
}

fn no_unknown(d: &Map<String, Value>, known: &[&str], path: &str) -> Res<()> {
    match d.keys().find(|k| !known.contains(&k.as_str())) {
        Some(key) => Err(fail(
            "unknown_field",
            format!("{path}.{key}: no such field"),
        )),
        None => Ok(()),
    }
}

// ---- packets to JSON ----

fn frame_json(frame: &dyn DynFields) -> Value {
    let mut m = Map::new();
    for (i, info) in frame.fields().iter().enumerate() {
        let v = match (frame.get_field(i), info.kind) {
            (Some(FieldValue::Bytes(b)), _) => to_hex(b).into(),
            (Some(FieldValue::Int(raw)), Kind::Bits(bits)) => {
                let raw = u32::try_from(raw).unwrap_or(0);
                let members = bits.iter().map(|b| (b.name.to_string(), b.get(raw).into()));
                Value::Object(members.collect())
            }
            (Some(FieldValue::Int(raw)), _) => raw.into(),
            (None, _) => Value::Null,
        };
        m.insert(info.name.into(), v);
    }
    Value::Object(m)
}

fn packet_json(packet: &AnyPacket) -> Value {
    let mut m = Map::new();
    m.insert("direction".into(), packet.direction().name().into());
    m.insert("version".into(), packet.version().into());
    m.insert("main".into(), frame_json(packet.main()));
    m.insert("sub".into(), packet.sub().map_or(Value::Null, frame_json));
    m.insert("order".into(), packet.order().into());
    m.insert(
        "command".into(),
        packet.command_name().map_or(Value::Null, Value::from),
    );
    match packet.direction() {
        Direction::Host => {
            let params = packet.params().map_or(Value::Null, |(infos, values)| {
                let named = infos.iter().zip(values.as_slice());
                Value::Object(
                    named
                        .map(|(info, v)| (info.name.to_string(), Value::from(*v)))
                        .collect(),
                )
            });
            m.insert("params".into(), params);
        }
        Direction::Gcu => {
            m.insert(
                "state".into(),
                packet.state().map_or(Value::Null, Value::from),
            );
        }
    }
    if let Some(raw) = packet.raw() {
        m.insert("raw".into(), to_hex(raw).into());
    }
    Value::Object(m)
}

// ---- JSON to packets (the order of checks of Python's from_dict) ----

fn frame_from_json(frame: &mut dyn DynFields, v: &Value, path: &str) -> Res<()> {
    let d = object(v, path)?;
    let fields = frame.fields();
    let names: Vec<&str> = fields.iter().map(|f| f.name).collect();
    no_unknown(d, &names, path)?;
    for (i, info) in fields.iter().enumerate() {
        let here = format!("{path}.{}", info.name);
        let x = take(d, info.name, path)?;
        match info.kind {
            Kind::Bytes => {
                let b = hex_arg(x, &here)?;
                if b.len() != info.size {
                    return Err(invalid(format!(
                        "{here}: expected {} bytes, got {}",
                        info.size,
                        b.len()
                    )));
                }
                frame.set_field(i, FieldValue::Bytes(&b))?;
            }
            Kind::Bits(bits) => {
                let bd = object(x, &here)?;
                let bit_names: Vec<&str> = bits.iter().map(|b| b.name).collect();
                no_unknown(bd, &bit_names, &here)?;
                // Every member must be present and an integer before any is checked for width.
                let mut values = Vec::with_capacity(bits.len());
                for b in bits {
                    let path = format!("{here}.{}", b.name);
                    values.push(int_in(
                        take(bd, b.name, &here)?,
                        &path,
                        0,
                        i64::from(u32::MAX),
                    )?);
                }
                let mut raw = 0u32;
                for (b, v) in bits.iter().zip(values) {
                    let v = u32::try_from(v).unwrap_or(u32::MAX);
                    raw = b.put(raw, v).ok_or_else(|| {
                        invalid(format!(
                            "{here}.{}: {v} is outside [0, {}]",
                            b.name,
                            b.mask()
                        ))
                    })?;
                }
                frame.set_field(i, FieldValue::Int(i64::from(raw)))?;
            }
            Kind::Int | Kind::Enum => {
                frame.set_field(i, FieldValue::Int(int_in(x, &here, info.min, info.max)?))?;
            }
        }
    }
    Ok(())
}

fn packet_from_json(v: &Value) -> Res<AnyPacket> {
    // The version comes first: it chooses the layout (Python's codec.from_dict).
    let d = object(v, "packet").map_err(|_| invalid("version: the packet is not an object"))?;
    let version_v = take(d, "version", "packet")?;
    let version = integer(version_v)
        .and_then(|n| u8::try_from(n).ok())
        .filter(|n| xfgcu::VERSIONS.contains(n))
        .ok_or_else(|| {
            invalid(format!(
                "version: {version_v} is not a protocol version this crate writes"
            ))
        })?;
    let direction_v = take(d, "direction", "packet")?;
    let direction = match direction_v.as_str() {
        Some("host") => Direction::Host,
        Some("gcu") => Direction::Gcu,
        _ => {
            return Err(invalid(format!(
                "direction: {direction_v} is not 'host' or 'gcu'"
            )))
        }
    };
    let extra = if direction == Direction::Host {
        "params"
    } else {
        "state"
    };
    no_unknown(
        d,
        &[
            "direction",
            "version",
            "main",
            "sub",
            "order",
            "command",
            "raw",
            extra,
        ],
        "packet",
    )?;
    let mut packet = AnyPacket::new(version, direction)
        .ok_or_else(|| invalid(format!("version: {version} is not implemented")))?;
    frame_from_json(packet.main_mut(), take(d, "main", "packet")?, "main")?;
    match d.get("sub") {
        None | Some(Value::Null) => {}
        Some(sub) => frame_from_json(packet.sub_mut(), sub, "sub")?,
    }
    int_in(version_v, "version", 0, 255)?;
    let order = int_in(take(d, "order", "packet")?, "order", 0, 255)?;
    let order = u8::try_from(order).unwrap_or(0);
    let known = xfgcu::order_name(version, order);
    let name = take(d, "command", "packet")?;
    let matches = match (name, known) {
        (Value::String(s), Some(k)) => s == k,
        (Value::Null, None) => true,
        _ => false,
    };
    if !matches {
        let defined = known.unwrap_or("undefined");
        return Err(invalid(format!(
            "command: {name} does not match order 0x{order:02X} ({defined})"
        )));
    }
    let raw = d.get("raw").filter(|v| !v.is_null());
    match (known, raw) {
        (Some(k), Some(_)) => {
            return Err(fail(
                "unknown_field",
                format!(
                    "raw: only an undefined order carries raw bytes (order 0x{order:02X} is {k})"
                ),
            ))
        }
        (None, None) => {
            return Err(fail(
                "missing_field",
                format!("raw: order 0x{order:02X} is undefined, its bytes must be given as raw"),
            ))
        }
        _ => {}
    }
    let raw = raw
        .map(|r| hex_arg(r, "raw"))
        .transpose()?
        .unwrap_or_default();
    match direction {
        Direction::Host => {
            let params_v = take(d, "params", "packet")?;
            let values = match xfgcu::order_params(version, order) {
                None if !params_v.is_null() => {
                    return Err(invalid("params: must be null for an undefined order"))
                }
                None => Vec::new(),
                Some(infos) => param_values(infos, params_v)?,
            };
            packet.set_command(order, &values, &raw)?;
        }
        Direction::Gcu => {
            let state_v = take(d, "state", "packet")?;
            let state = if state_v.is_null() {
                None
            } else {
                Some(int_in(state_v, "state", 0, 255)?)
            };
            let state = state.map(|s| u8::try_from(s).unwrap_or(0));
            packet.set_feedback(order, state, &raw)?;
        }
    }
    Ok(packet)
}

fn param_values(infos: &[ParamInfo], v: &Value) -> Res<Vec<i64>> {
    let p = object(v, "params")?;
    let names: Vec<&str> = infos.iter().map(|i| i.name).collect();
    no_unknown(p, &names, "params")?;
    let mut values = Vec::with_capacity(infos.len());
    for info in infos {
        let path = format!("params.{}", info.name);
        let x = take(p, info.name, "params")?;
        let n = int_in(x, &path, -(1 << 31), (1 << 32) - 1)?;
        if info.is_enum() && !(info.min..=info.max).contains(&n) {
            return Err(invalid(format!("{path}: {n} does not fit the enum")));
        }
        values.push(n);
    }
    Ok(values)
}
