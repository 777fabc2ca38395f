// SPDX-License-Identifier: MIT OR Apache-2.0
/**
 * The hand-written baseline of the TypeScript benchmark: what a performance-minded engineer
 * writes by hand with a DataView, for protocol V0.2 only.
 *
 * Plain object literals with the field names of xfgcu, read and written with DataView at
 * constant offsets; bitfields kept as the raw integers (as the Python, C and Rust baselines
 * keep them); one switch on the order for the multi-byte parameters, a 256-entry validity
 * table per one-byte parameter; the same byte-table CRC-16/XMODEM loop as xfgcu. It checks
 * exactly what xfgcu checks, decoding and encoding (tests/test_bench_baselines.py proves the
 * same accept/reject on CRC-valid mutants, bench/mutants.py), and does no other work: no
 * typed errors with messages, no bitfield objects, no names for the commands.
 *
 * A packet is `{ host, main, sub, order, params }`. From the host, `params` is null (no
 * parameters), the number of a one-byte parameter, an object of the parameters of a
 * multi-byte set, or the bytes of an undefined order; from the GCU it is the execution state
 * (a number or null), or the bytes of an undefined order.
 */

/** What the baseline throws on any bad packet or value. */
export class BaselineError extends Error {}

const TABLE = new Uint16Array(256);
for (let i = 0; i < 256; i++) {
  let c = i << 8;
  for (let k = 0; k < 8; k++) c = c & 0x8000 ? ((c << 1) ^ 0x1021) & 0xffff : (c << 1) & 0xffff;
  TABLE[i] = c;
}

/** CRC-16/XMODEM of data[start .. end). */
function crcRange(data, start, end) {
  let crc = 0;
  for (let i = start; i < end; i++) crc = ((crc << 8) & 0xffff) ^ TABLE[((crc >>> 8) ^ data[i]) & 0xff];
  return crc;
}

/** CRC-16/XMODEM of data[0 .. end), the same loop as xfgcu's crc16. */
export function crc16(data, end) {
  let crc = 0;
  for (let i = 0; i < end; i++) crc = ((crc << 8) & 0xffff) ^ TABLE[((crc >>> 8) ^ data[i]) & 0xff];
  return crc;
}

// Parameter bytes of every order V0.2 defines (document V2.0.6 section 4); -1: undefined.
const SIZE = new Int8Array(256).fill(-1);
for (const o of [0x00, 0x01, 0x03, 0x10, 0x11, 0x12, 0x13, 0x14, 0x16, 0x1c]) SIZE[o] = 0;
for (const o of [0x06, 0x07, 0x08, 0x20, 0x21, 0x22, 0x23, 0x24, 0x26, 0x73, 0x74, 0x75, 0x76, 0x80, 0x81]) SIZE[o] = 1;
for (const [o, s] of [[0x2a, 2], [0x2b, 2], [0x25, 3], [0x1a, 5], [0x31, 6], [0x32, 6], [0x33, 6], [0x17, 10], [0x30, 10], [0x15, 12]]) SIZE[o] = s;

// One-byte parameters: ONE_OK[order << 8 | value] is 1 where the value is accepted.
const ONE_OK = new Uint8Array(65536);
for (let o = 0; o < 256; o++) if (SIZE[o] === 1) ONE_OK.fill(1, o << 8, (o + 1) << 8);
const only = (o, values) => {
  ONE_OK.fill(0, o << 8, (o + 1) << 8);
  for (const v of values) ONE_OK[(o << 8) | v] = 1;
};
only(0x06, [0, 1]); // osd_coordinate
only(0x07, [0, 1]); // image_reverse
only(0x26, [1]); // focus: the constant 0x01
only(0x73, [0, 1]); // osd
only(0x74, [0, 1, 2, 3, 4]); // pip
only(0x75, [0, 1]); // detection
only(0x76, [0, 1]); // digital_zoom
only(0x81, [0, 2]); // ranging
// time_zone (s8), shutter, record, the zooms (camera masks) and lighting take every value.

const MAX_PAYLOAD = 185; // 257 - 72

const u8 = (v) => (v & 0xff) === v;
const s8 = (v) => (v << 24) >> 24 === v;
const u16 = (v) => (v & 0xffff) === v;
const s16 = (v) => (v << 16) >> 16 === v;
const u32 = (v) => v >>> 0 === v;
const s32 = (v) => (v | 0) === v;
const pos = (v) => u16(v) && v <= 10000; // a u16 screen position or zoom in [0, 10000]
const bytes = (v, n) => v instanceof Uint8Array && v.length === n;

function fail(what) {
  throw new BaselineError(what);
}

/** The multi-byte parameters of `order` at byte 70, checked. */
function readParams(order, v) {
  switch (order) {
    case 0x15: // gaze_guide: the document states no lon/lat range
      return { lon: v.getInt32(70, true), lat: v.getInt32(74, true), alt: v.getInt32(78, true) };
    case 0x17: {
      // track
      const p = { action: v.getUint8(71), x0: v.getUint16(72, true), y0: v.getUint16(74, true), x1: v.getUint16(76, true), y1: v.getUint16(78, true) };
      if (v.getUint8(70) !== 1 || p.action > 1 || p.x0 > 10000 || p.y0 > 10000 || p.x1 > 10000 || p.y1 > 10000) fail("bad parameter");
      return p;
    }
    case 0x30: {
      // area_temp
      const p = { action: v.getUint8(71), x0: v.getUint16(72, true), y0: v.getUint16(74, true), x1: v.getUint16(76, true), y1: v.getUint16(78, true) };
      if (v.getUint8(70) !== 2 || p.action > 1 || p.x0 > 10000 || p.y0 > 10000 || p.x1 > 10000 || p.y1 > 10000) fail("bad parameter");
      return p;
    }
    case 0x1a: {
      // click_to_aim
      const p = { x: v.getUint16(71, true), y: v.getUint16(73, true) };
      if (v.getUint8(70) !== 1 || p.x > 10000 || p.y > 10000) fail("bad parameter");
      return p;
    }
    case 0x25: {
      // zoom_to
      const p = { cameras: v.getUint8(70), zoom: v.getInt16(71, true) };
      if (p.zoom > -10 && (p.zoom < 1 || p.zoom > 10000)) fail("bad parameter");
      return p;
    }
    case 0x2a: {
      // palette
      const p = { palette: v.getUint8(71) };
      if (v.getUint8(70) !== 2 || p.palette > 10) fail("bad parameter");
      return p;
    }
    case 0x2b: {
      // night_vision
      const p = { mode: v.getUint8(71) };
      if (v.getUint8(70) !== 1 || p.mode > 2) fail("bad parameter");
      return p;
    }
    case 0x31: {
      // temp_alert
      const p = { action: v.getUint8(71), high: v.getInt16(72, true), low: v.getInt16(74, true) };
      if (v.getUint8(70) !== 2 || p.action > 1) fail("bad parameter");
      return p;
    }
    case 0x32: {
      // isotherm
      const p = { mode: v.getUint8(71), high: v.getInt16(72, true), low: v.getInt16(74, true) };
      if (v.getUint8(70) !== 2 || p.mode > 1) fail("bad parameter");
      return p;
    }
    default: {
      // 0x33 spot_temp, the last multi-byte set
      const p = { action: v.getUint8(71), x: v.getUint16(72, true), y: v.getUint16(74, true) };
      if (v.getUint8(70) !== 2 || p.action > 1 || p.x > 10000 || p.y > 10000) fail("bad parameter");
      return p;
    }
  }
}

/** The multi-byte parameters `p` of `order`, checked and written at byte 70. */
function writeParams(order, p, v) {
  switch (order) {
    case 0x15:
      if (!(s32(p.lon) && s32(p.lat) && s32(p.alt))) fail("bad parameter");
      v.setInt32(70, p.lon, true);
      v.setInt32(74, p.lat, true);
      v.setInt32(78, p.alt, true);
      return;
    case 0x17:
    case 0x30:
      if (!(u8(p.action) && p.action <= 1 && pos(p.x0) && pos(p.y0) && pos(p.x1) && pos(p.y1))) fail("bad parameter");
      v.setUint8(70, order === 0x17 ? 1 : 2);
      v.setUint8(71, p.action);
      v.setUint16(72, p.x0, true);
      v.setUint16(74, p.y0, true);
      v.setUint16(76, p.x1, true);
      v.setUint16(78, p.y1, true);
      return;
    case 0x1a:
      if (!(pos(p.x) && pos(p.y))) fail("bad parameter");
      v.setUint8(70, 1);
      v.setUint16(71, p.x, true);
      v.setUint16(73, p.y, true);
      return;
    case 0x25:
      if (!(u8(p.cameras) && s16(p.zoom) && (p.zoom <= -10 || (p.zoom >= 1 && p.zoom <= 10000)))) fail("bad parameter");
      v.setUint8(70, p.cameras);
      v.setInt16(71, p.zoom, true);
      return;
    case 0x2a:
      if (!(u8(p.palette) && p.palette <= 10)) fail("bad parameter");
      v.setUint8(70, 2);
      v.setUint8(71, p.palette);
      return;
    case 0x2b:
      if (!(u8(p.mode) && p.mode <= 2)) fail("bad parameter");
      v.setUint8(70, 1);
      v.setUint8(71, p.mode);
      return;
    case 0x31:
    case 0x32: {
      const first = order === 0x31 ? p.action : p.mode;
      if (!(u8(first) && first <= 1 && s16(p.high) && s16(p.low))) fail("bad parameter");
      v.setUint8(70, 2);
      v.setUint8(71, first);
      v.setInt16(72, p.high, true);
      v.setInt16(74, p.low, true);
      return;
    }
    default: // 0x33 spot_temp
      if (!(u8(p.action) && p.action <= 1 && pos(p.x) && pos(p.y))) fail("bad parameter");
      v.setUint8(70, 2);
      v.setUint8(71, p.action);
      v.setUint16(72, p.x, true);
      v.setUint16(74, p.y, true);
  }
}

/**
 * Decodes one V0.2 packet; BaselineError for anything xfgcu's V0.2 decoder rejects: the
 * header pair, 72 <= length <= 257 and equal to the size, the CRC, version byte 2, the
 * parameter size of the order, its constant bytes, enum values and ranges, and from the GCU
 * an execution state only where the order has one.
 */
export function decode(data) {
  const n = data.length;
  if (n < 72 || n > 257 || (data[2] | (data[3] << 8)) !== n) fail("bad length");
  const host = data[0] === 0xa8;
  if (host ? data[1] !== 0xe5 : data[0] !== 0x8a || data[1] !== 0x5e) fail("bad header");
  if (crc16(data, n - 2) !== ((data[n - 2] << 8) | data[n - 1])) fail("bad CRC");
  if (data[4] !== 2) fail("unsupported version");
  const v = new DataView(data.buffer, data.byteOffset, n);
  const order = data[69];
  const size = SIZE[order];
  const hasSub = (v.getUint32(37) | v.getUint32(41) | v.getUint32(45) | v.getUint32(49) | v.getUint32(53) | v.getUint32(57) | v.getUint32(61) | v.getUint32(65)) !== 0;
  if (host) {
    let params = null;
    if (size < 0) {
      params = data.slice(70, n - 2); // an undefined order: its bytes as they are
    } else if (n - 72 !== size) {
      fail("bad parameter size");
    } else if (size === 1) {
      params = data[70];
      if (ONE_OK[(order << 8) | params] === 0) fail("bad parameter");
      if (order === 0x08) params = (params << 24) >> 24; // time_zone is s8
    } else if (size > 1) {
      params = readParams(order, v);
    }
    return {
      host: true,
      main: {
        roll_control: v.getInt16(5, true),
        pitch_control: v.getInt16(7, true),
        yaw_control: v.getInt16(9, true),
        status: data[11],
        carrier_roll: v.getInt16(12, true),
        carrier_pitch: v.getInt16(14, true),
        carrier_yaw: v.getUint16(16, true),
        carrier_accel_north: v.getInt16(18, true),
        carrier_accel_east: v.getInt16(20, true),
        carrier_accel_up: v.getInt16(22, true),
        carrier_vel_north: v.getInt16(24, true),
        carrier_vel_east: v.getInt16(26, true),
        carrier_vel_up: v.getInt16(28, true),
        sub_request: data[30],
        reserved_31_36: data.slice(31, 37),
      },
      sub: hasSub
        ? {
            header: data[37],
            carrier_lon: v.getInt32(38, true),
            carrier_lat: v.getInt32(42, true),
            carrier_alt: v.getInt32(46, true),
            satellites: data[50],
            gnss_time_ms: v.getUint32(51, true),
            gnss_week: v.getInt16(55, true),
            relative_height: v.getInt32(57, true),
            reserved_61_68: data.slice(61, 69),
          }
        : null,
      order,
      params,
    };
  }
  let state = null;
  if (size < 0) {
    state = data.slice(70, n - 2); // an undefined order: its bytes as they are
  } else if (n === 73 && order !== 0) {
    state = data[70];
  } else if (n !== 72) {
    fail("bad execution state");
  }
  return {
    host: false,
    main: {
      mode: data[5],
      pod_status: v.getUint16(6, true),
      miss_horizontal: v.getInt16(8, true),
      miss_vertical: v.getInt16(10, true),
      rel_angle_x: v.getInt16(12, true),
      rel_angle_y: v.getInt16(14, true),
      rel_angle_z: v.getInt16(16, true),
      abs_roll: v.getInt16(18, true),
      abs_pitch: v.getInt16(20, true),
      abs_yaw: v.getUint16(22, true),
      ang_vel_x: v.getInt16(24, true),
      ang_vel_y: v.getInt16(26, true),
      ang_vel_z: v.getInt16(28, true),
      reserved_30_36: data.slice(30, 37),
    },
    sub: hasSub
      ? {
          header: data[37],
          hw_version: data[38],
          fw_version: data[39],
          pod_code: data[40],
          error_code: v.getUint16(41, true),
          target_distance: v.getInt32(43, true),
          target_lon: v.getInt32(47, true),
          target_lat: v.getInt32(51, true),
          target_alt: v.getInt32(55, true),
          zoom_cam1: v.getUint16(59, true),
          zoom_cam2: v.getUint16(61, true),
          thermal_status: data[63],
          camera_status: v.getUint16(64, true),
          time_zone: v.getInt8(66),
          reserved_67_68: data.slice(67, 69),
        }
      : null,
    order,
    params: state,
  };
}

/**
 * The bytes of a packet in decode's shape, CRC included; BaselineError for any value xfgcu's
 * encode rejects: every field an integer its type holds (the raw bitfields included, which
 * is every bit field fitting its width), reserved bytes of their size, the parameters in
 * their ranges and enums, an undefined order's bytes at most 185, an execution state only
 * where the order has one.
 */
export function encode(p) {
  const order = p.order;
  const params = p.params;
  if (!u8(order)) fail("bad order");
  const size = SIZE[order];
  let n = 72;
  if (size < 0) {
    if (!(params instanceof Uint8Array) || params.length > MAX_PAYLOAD) fail("bad payload");
    n += params.length;
  } else if (p.host) {
    n += size;
  } else if (params !== null) {
    if (order === 0 || !u8(params)) fail("bad execution state");
    n = 73;
  }
  const data = new Uint8Array(n);
  const v = new DataView(data.buffer);
  const m = p.main;
  const s = p.sub;
  if (p.host) {
    if (
      !(
        s16(m.roll_control) && s16(m.pitch_control) && s16(m.yaw_control) && u8(m.status) &&
        s16(m.carrier_roll) && s16(m.carrier_pitch) && u16(m.carrier_yaw) &&
        s16(m.carrier_accel_north) && s16(m.carrier_accel_east) && s16(m.carrier_accel_up) &&
        s16(m.carrier_vel_north) && s16(m.carrier_vel_east) && s16(m.carrier_vel_up) &&
        u8(m.sub_request) && bytes(m.reserved_31_36, 6)
      )
    ) {
      fail("bad host main frame");
    }
    data[0] = 0xa8;
    data[1] = 0xe5;
    v.setInt16(5, m.roll_control, true);
    v.setInt16(7, m.pitch_control, true);
    v.setInt16(9, m.yaw_control, true);
    data[11] = m.status;
    v.setInt16(12, m.carrier_roll, true);
    v.setInt16(14, m.carrier_pitch, true);
    v.setUint16(16, m.carrier_yaw, true);
    v.setInt16(18, m.carrier_accel_north, true);
    v.setInt16(20, m.carrier_accel_east, true);
    v.setInt16(22, m.carrier_accel_up, true);
    v.setInt16(24, m.carrier_vel_north, true);
    v.setInt16(26, m.carrier_vel_east, true);
    v.setInt16(28, m.carrier_vel_up, true);
    data[30] = m.sub_request;
    data.set(m.reserved_31_36, 31);
    if (s !== null) {
      if (
        !(
          u8(s.header) && s32(s.carrier_lon) && s32(s.carrier_lat) && s32(s.carrier_alt) && u8(s.satellites) &&
          u32(s.gnss_time_ms) && s16(s.gnss_week) && s32(s.relative_height) && bytes(s.reserved_61_68, 8)
        )
      ) {
        fail("bad host sub frame");
      }
      data[37] = s.header;
      v.setInt32(38, s.carrier_lon, true);
      v.setInt32(42, s.carrier_lat, true);
      v.setInt32(46, s.carrier_alt, true);
      data[50] = s.satellites;
      v.setUint32(51, s.gnss_time_ms, true);
      v.setInt16(55, s.gnss_week, true);
      v.setInt32(57, s.relative_height, true);
      data.set(s.reserved_61_68, 61);
    }
    if (size < 0) {
      data.set(params, 70);
    } else if (size === 1) {
      if (order === 0x08 ? !s8(params) : !(u8(params) && ONE_OK[(order << 8) | params] === 1)) fail("bad parameter");
      data[70] = params;
    } else if (size > 1) {
      writeParams(order, params, v);
    }
  } else {
    if (
      !(
        u8(m.mode) && u16(m.pod_status) && s16(m.miss_horizontal) && s16(m.miss_vertical) &&
        s16(m.rel_angle_x) && s16(m.rel_angle_y) && s16(m.rel_angle_z) && s16(m.abs_roll) && s16(m.abs_pitch) &&
        u16(m.abs_yaw) && s16(m.ang_vel_x) && s16(m.ang_vel_y) && s16(m.ang_vel_z) && bytes(m.reserved_30_36, 7)
      )
    ) {
      fail("bad GCU main frame");
    }
    data[0] = 0x8a;
    data[1] = 0x5e;
    data[5] = m.mode;
    v.setUint16(6, m.pod_status, true);
    v.setInt16(8, m.miss_horizontal, true);
    v.setInt16(10, m.miss_vertical, true);
    v.setInt16(12, m.rel_angle_x, true);
    v.setInt16(14, m.rel_angle_y, true);
    v.setInt16(16, m.rel_angle_z, true);
    v.setInt16(18, m.abs_roll, true);
    v.setInt16(20, m.abs_pitch, true);
    v.setUint16(22, m.abs_yaw, true);
    v.setInt16(24, m.ang_vel_x, true);
    v.setInt16(26, m.ang_vel_y, true);
    v.setInt16(28, m.ang_vel_z, true);
    data.set(m.reserved_30_36, 30);
    if (s !== null) {
      if (
        !(
          u8(s.header) && u8(s.hw_version) && u8(s.fw_version) && u8(s.pod_code) && u16(s.error_code) &&
          s32(s.target_distance) && s32(s.target_lon) && s32(s.target_lat) && s32(s.target_alt) &&
          u16(s.zoom_cam1) && u16(s.zoom_cam2) && u8(s.thermal_status) && u16(s.camera_status) &&
          s8(s.time_zone) && bytes(s.reserved_67_68, 2)
        )
      ) {
        fail("bad GCU sub frame");
      }
      data[37] = s.header;
      data[38] = s.hw_version;
      data[39] = s.fw_version;
      data[40] = s.pod_code;
      v.setUint16(41, s.error_code, true);
      v.setInt32(43, s.target_distance, true);
      v.setInt32(47, s.target_lon, true);
      v.setInt32(51, s.target_lat, true);
      v.setInt32(55, s.target_alt, true);
      v.setUint16(59, s.zoom_cam1, true);
      v.setUint16(61, s.zoom_cam2, true);
      data[63] = s.thermal_status;
      v.setUint16(64, s.camera_status, true);
      v.setInt8(66, s.time_zone);
      data.set(s.reserved_67_68, 67);
    }
    if (size < 0) data.set(params, 70);
    else if (n === 73) data[70] = params;
  }
  data[2] = n & 0xff;
  data[3] = n >>> 8;
  data[4] = 2;
  data[69] = order;
  const crc = crc16(data, n - 2);
  data[n - 2] = crc >>> 8;
  data[n - 1] = crc & 0xff;
  return data;
}

// The longest packet of each order (V0.2; host orders, then GCU orders at 256 + order): an
// undefined order may carry up to 257 bytes; a GCU packet has one execution state byte at most,
// none for the null order (as decode reads them).
const LIMIT = new Uint16Array(512).fill(257);
for (let o = 0; o < 256; o++) {
  if (SIZE[o] >= 0) {
    LIMIT[o] = 72 + SIZE[o];
    LIMIT[256 + o] = o === 0 ? 72 : 73;
  }
}

/**
 * The stream baseline: what a performance-minded engineer writes by hand to cut packets out of
 * a byte stream with the checks of xfgcu's StreamParser: a header pair (0xA8 0xE5 or 0x8A 0x5E),
 * found with indexOf; a length in [72, 257] and within the order's limit; the CRC. A rejected
 * candidate drops one byte and the scan goes on from the next. The same counters. The held
 * tail (a candidate cut off by the end of a chunk) is joined to the next chunk.
 */
export class StreamScanner {
  packets = 0;
  skippedBytes = 0;
  garbageRuns = 0;
  crcErrors = 0;
  badLengths = 0;
  incomplete = 0;
  held = new Uint8Array(0);
  inGarbage = false;

  skip(n) {
    this.skippedBytes += n;
    if (!this.inGarbage) {
      this.garbageRuns += 1;
      this.inGarbage = true;
    }
  }

  feed(chunk) {
    let data = chunk;
    if (this.held.length > 0) {
      data = new Uint8Array(this.held.length + chunk.length);
      data.set(this.held);
      data.set(chunk, this.held.length);
    }
    const out = [];
    const stop = this.scan(data, 0, out);
    this.held = data.slice(stop);
    return out;
  }

  finish() {
    const out = [];
    const data = this.held;
    let pos = 0;
    for (;;) {
      pos = this.scan(data, pos, out);
      if (pos === data.length) break;
      this.incomplete += 1;
      this.skip(1);
      pos += 1;
    }
    this.held = new Uint8Array(0);
    return out;
  }

  /** Cuts the packets out of data[pos ..]; returns where the bytes still waiting for more begin. */
  scan(data, pos, out) {
    const end = data.length;
    let host = -2; // the next 0xA8 at or after pos (-1: none), -2: not looked for yet
    let gcu = -2;
    while (pos < end) {
      if (host !== -1 && host < pos) host = data.indexOf(0xa8, pos);
      if (gcu !== -1 && gcu < pos) gcu = data.indexOf(0x8a, pos);
      const start = host === -1 ? gcu : gcu === -1 ? host : Math.min(host, gcu);
      if (start === -1) {
        this.skip(end - pos);
        return end;
      }
      if (start > pos) {
        this.skip(start - pos);
        pos = start;
      }
      if (pos + 1 === end) return pos; // a first header byte at the end: wait for the second
      const isHost = data[pos] === 0xa8;
      if (data[pos + 1] !== (isHost ? 0xe5 : 0x5e)) {
        this.skip(1);
        pos += 1;
        continue;
      }
      if (end - pos < 4) return pos;
      const length = data[pos + 2] | (data[pos + 3] << 8);
      if (length < 72 || length > 257) {
        this.badLengths += 1;
        this.skip(1);
        pos += 1;
        continue;
      }
      if (end - pos < 70) return pos;
      const limit = data[pos + 4] === 2 ? LIMIT[(isHost ? 0 : 256) + data[pos + 69]] : 257;
      if (length > limit) {
        this.badLengths += 1;
        this.skip(1);
        pos += 1;
        continue;
      }
      if (end - pos < length) return pos;
      const crcAt = pos + length - 2;
      if (crcRange(data, pos, crcAt) !== ((data[crcAt] << 8) | data[crcAt + 1])) {
        this.crcErrors += 1;
        this.skip(1);
        pos += 1;
        continue;
      }
      out.push(data.slice(pos, pos + length));
      pos += length;
      this.inGarbage = false;
      this.packets += 1;
    }
    return pos;
  }
}
