//! Conformance driver for the generated Rust codec (see conformance/README.md).
//!
//! One JSON request per line on stdin, one JSON answer per line on stdout. The JSON <->
//! struct mapping is generic: it walks the spec's fields and parameters through the crate's
//! generated reflection (`xfgcu::reflect`), so nothing here names a frame field or a command
//! parameter. The checks follow the order of the Python codec's `from_dict`, so that every
//! request gets the same error kind in every language.

use std::io::{BufRead, Write};

use serde_json::{Map, Value};
use xfgcu::reflect::{params, Fields, Kind, Value as FieldValue};
use xfgcu::{
    Command, Feedback, GcuMain, GcuPacket, GcuSub, HostMain, HostPacket, HostSub, Order, Packet,
    Payload, StreamParser,
};

/// A failed request: the error kind of the contract and a message.
struct Fail {
    kind: &'static str,
    message: String,
}

type Res<T> = Result<T, Fail>;

fn fail(kind: &'static str, message: impl Into<String>) -> Fail {
    Fail { kind, message: message.into() }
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
    let op = req.as_object().and_then(|o| o.get("op")).and_then(Value::as_str);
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
    req.get(key).ok_or_else(|| fail("bad_request", format!("missing '{key}'")))
}

fn run(req: &Map<String, Value>, op: &str) -> Res<Value> {
    match op {
        "decode" => {
            let data = hex_arg(arg(req, "data")?, "data")?;
            let packet = xfgcu::decode(&data)?;
            Ok(ok_json(vec![("packet", packet_json(&packet))]))
        }
        "encode" => {
            let packet = packet_from_json(arg(req, "packet")?)?;
            let mut buf = [0u8; xfgcu::MAX_LENGTH];
            let n = xfgcu::encode(&packet, &mut buf)?;
            Ok(ok_json(vec![("data", to_hex(buf.get(..n).unwrap_or(&[])).into())]))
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
            Ok(ok_json(vec![("time", xfgcu::gpst2time(clamp(week), clamp(sec))?.into())]))
        }
        "time2gps" => {
            let time = integer(arg(req, "time")?)
                .ok_or_else(|| invalid("time2gps: expected an integer time"))?;
            let gps = xfgcu::time2gps(clamp(time))?;
            Ok(ok_json(vec![("week", gps.week.into()), ("msec", gps.msec.into())]))
        }
        "stream" => {
            let data = hex_arg(arg(req, "data")?, "data")?;
            stream(&data, req.get("chunks"))
        }
        "fingerprint" => {
            let commands = Order::ALL.iter().map(|o| (o.name().to_string(), o.fingerprint().into()));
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
            Ok(ok_json(vec![("supported", xfgcu::supports(pod, order).into())]))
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
                integer(v).filter(|n| *n >= 0).map(|n| usize::try_from(n).unwrap_or(usize::MAX))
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
        Value::Number(n) => n.as_i64().map(i128::from).or_else(|| n.as_u64().map(i128::from)),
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
    v.as_object().ok_or_else(|| invalid(format!("{path}: expected an object, got {v}")))
}

fn take<'a>(d: &'a Map<String, Value>, key: &str, path: &str) -> Res<&'a Value> {
    d.get(key).ok_or_else(|| fail("missing_field", format!("{path}.{key}: missing")))
}

fn no_unknown(d: &Map<String, Value>, known: &[&str], path: &str) -> Res<()> {
    match d.keys().find(|k| !known.contains(&k.as_str())) {
        Some(key) => Err(fail("unknown_field", format!("{path}.{key}: no such field"))),
        None => Ok(()),
    }
}

// ---- packets to JSON ----

fn frame_json<F: Fields>(frame: &F) -> Value {
    let mut m = Map::new();
    for (i, info) in F::FIELDS.iter().enumerate() {
        let v = match (frame.get(i), info.kind) {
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

fn packet_json(packet: &Packet) -> Value {
    let mut m = Map::new();
    m.insert("direction".into(), packet.direction().name().into());
    m.insert("version".into(), packet.version().into());
    m.insert("order".into(), packet.order().into());
    match packet {
        Packet::Host(p) => {
            m.insert("main".into(), frame_json(&p.main));
            m.insert("sub".into(), p.sub.as_ref().map_or(Value::Null, frame_json));
            m.insert("command".into(), p.command.name().map_or(Value::Null, Value::from));
            match (&p.command, p.command.known_order()) {
                (Command::Unknown { payload, .. }, _) => {
                    m.insert("params".into(), Value::Null);
                    m.insert("raw".into(), to_hex(payload).into());
                }
                (cmd, Some(order)) => {
                    let values = cmd.param_values();
                    let named = params(order).iter().zip(values.as_slice());
                    let obj = named.map(|(info, v)| (info.name.to_string(), Value::from(*v)));
                    m.insert("params".into(), Value::Object(obj.collect()));
                }
                (_, None) => {
                    m.insert("params".into(), Value::Null);
                }
            }
        }
        Packet::Gcu(p) => {
            m.insert("main".into(), frame_json(&p.main));
            m.insert("sub".into(), p.sub.as_ref().map_or(Value::Null, frame_json));
            m.insert("command".into(), p.feedback.command_name().map_or(Value::Null, Value::from));
            m.insert("state".into(), p.feedback.state().map_or(Value::Null, Value::from));
            if let Feedback::Unknown { raw, .. } = &p.feedback {
                m.insert("raw".into(), to_hex(raw).into());
            }
        }
    }
    Value::Object(m)
}

// ---- JSON to packets (the order of checks of Python's from_dict) ----

fn frame_from_json<F: Fields>(v: &Value, path: &str) -> Res<F> {
    let d = object(v, path)?;
    let names: Vec<&str> = F::FIELDS.iter().map(|f| f.name).collect();
    no_unknown(d, &names, path)?;
    let mut frame = F::default();
    for (i, info) in F::FIELDS.iter().enumerate() {
        let here = format!("{path}.{}", info.name);
        let x = take(d, info.name, path)?;
        let set = match info.kind {
            Kind::Bytes => {
                let b = hex_arg(x, &here)?;
                if b.len() != info.size {
                    return Err(invalid(format!(
                        "{here}: expected {} bytes, got {}",
                        info.size,
                        b.len()
                    )));
                }
                frame.set(i, FieldValue::Bytes(&b))
            }
            Kind::Bits(bits) => {
                let bd = object(x, &here)?;
                let bit_names: Vec<&str> = bits.iter().map(|b| b.name).collect();
                no_unknown(bd, &bit_names, &here)?;
                // Every member must be present and an integer before any is checked for width.
                let mut values = Vec::with_capacity(bits.len());
                for b in bits {
                    let path = format!("{here}.{}", b.name);
                    values.push(int_in(take(bd, b.name, &here)?, &path, 0, i64::from(u32::MAX))?);
                }
                let mut raw = 0u32;
                for (b, v) in bits.iter().zip(values) {
                    let v = u32::try_from(v).unwrap_or(u32::MAX);
                    raw = b.put(raw, v).ok_or_else(|| {
                        invalid(format!("{here}.{}: {v} is outside [0, {}]", b.name, b.mask()))
                    })?;
                }
                frame.set(i, FieldValue::Int(i64::from(raw)))
            }
            Kind::Int | Kind::Enum => frame.set(i, FieldValue::Int(int_in(x, &here, info.min, info.max)?)),
        };
        set?;
    }
    Ok(frame)
}

fn sub_from_json<F: Fields>(d: &Map<String, Value>) -> Res<Option<F>> {
    match d.get("sub") {
        None | Some(Value::Null) => Ok(None),
        Some(v) => frame_from_json(v, "sub").map(Some),
    }
}

/// What both directions share after the frames: version, order, command name and raw bytes.
struct Common {
    version: u8,
    order: u8,
    known: Option<Order>,
    raw: Option<Vec<u8>>,
}

fn common(d: &Map<String, Value>) -> Res<Common> {
    let version = int_in(take(d, "version", "packet")?, "version", 0, 255)?;
    let order = int_in(take(d, "order", "packet")?, "order", 0, 255)?;
    let (version, order) = (u8::try_from(version).unwrap_or(0), u8::try_from(order).unwrap_or(0));
    let known = Order::from_raw(order);
    let name = take(d, "command", "packet")?;
    let matches = match (name, known) {
        (Value::String(s), Some(o)) => s == o.name(),
        (Value::Null, None) => true,
        _ => false,
    };
    if !matches {
        let defined = known.map_or("undefined", Order::name);
        return Err(invalid(format!("command: {name} does not match order 0x{order:02X} ({defined})")));
    }
    let raw = d.get("raw").filter(|v| !v.is_null());
    match (known, raw) {
        (Some(o), Some(_)) => {
            return Err(fail(
                "unknown_field",
                format!("raw: only an undefined order carries raw bytes (order 0x{order:02X} is {})", o.name()),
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
    let raw = raw.map(|r| hex_arg(r, "raw")).transpose()?;
    Ok(Common { version, order, known, raw })
}

fn payload(raw: Option<Vec<u8>>) -> Res<Payload> {
    Ok(Payload::from_slice(&raw.unwrap_or_default())?)
}

fn packet_from_json(v: &Value) -> Res<Packet> {
    let d = object(v, "packet")?;
    let direction = take(d, "direction", "packet")?;
    let host = match direction.as_str() {
        Some("host") => true,
        Some("gcu") => false,
        _ => return Err(invalid(format!("direction: {direction} is not 'host' or 'gcu'"))),
    };
    let extra = if host { "params" } else { "state" };
    no_unknown(d, &["direction", "version", "main", "sub", "order", "command", "raw", extra], "packet")?;
    let main = take(d, "main", "packet")?;
    if host {
        let main: HostMain = frame_from_json(main, "main")?;
        let sub: Option<HostSub> = sub_from_json(d)?;
        let c = common(d)?;
        let params_v = take(d, "params", "packet")?;
        let command = match c.known {
            None => {
                if !params_v.is_null() {
                    return Err(invalid("params: must be null for an undefined order"));
                }
                Command::Unknown { order: c.order, payload: payload(c.raw)? }
            }
            Some(order) => command_from_json(order, params_v)?,
        };
        Ok(Packet::Host(HostPacket { version: c.version, main, sub, command }))
    } else {
        let main: GcuMain = frame_from_json(main, "main")?;
        let sub: Option<GcuSub> = sub_from_json(d)?;
        let c = common(d)?;
        let state_v = take(d, "state", "packet")?;
        let state = if state_v.is_null() { None } else { Some(int_in(state_v, "state", 0, 255)?) };
        let state = state.map(|s| u8::try_from(s).unwrap_or(0));
        let feedback = match c.known {
            None => {
                if state.is_some() {
                    return Err(invalid(format!(
                        "order 0x{:02X} is not defined; give its bytes as raw, not state",
                        c.order
                    )));
                }
                Feedback::Unknown { order: c.order, raw: payload(c.raw)? }
            }
            Some(order) => Feedback::Known { order, state },
        };
        feedback.validate()?;
        Ok(Packet::Gcu(GcuPacket { version: c.version, main, sub, feedback }))
    }
}

fn command_from_json(order: Order, v: &Value) -> Res<Command> {
    let p = object(v, "params")?;
    let infos = params(order);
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
    Ok(Command::from_param_values(order, &values)?)
}
