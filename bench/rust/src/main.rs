//! The Rust benchmark (issue 7): the generated crate `xfgcu` (default features, or `fast-crc`) against a
//! `deku` description of the same packets and a careful hand-written `from_le_bytes` codec,
//! both written here (`model`, `deku_codec`, `handwritten`).
//!
//! 1. Verification, before anything is timed (`verify`): on every golden packet of
//!    conformance/vectors/packets.yaml both baselines decode the same values as xfgcu (every
//!    frame field, bitfield member, parameter, execution state), encode them back byte for
//!    byte, and reject a bad CRC, a version byte other than 2, a wrong constant parameter
//!    byte and a parameter byte too many, as xfgcu does. Any difference aborts the run.
//! 2. Timing with Criterion (pinned): every benchmark is measured by Criterion, in ROUNDS
//!    rounds; each round runs every benchmark once (a short Criterion measurement) in a
//!    shuffled order, so that ours and the baselines are interleaved in this one process and
//!    a burst of load on the shared machine hits them alike. A figure is the median over the
//!    rounds of Criterion's median estimate, read from the `estimates.json` files Criterion
//!    writes under $CRITERION_HOME (default $CARGO_TARGET_DIR/criterion-xfgcu, emptied first).
//! 3. Output: Criterion's report on stdout, a summary table on stderr, and last on stdout ONE
//!    JSON line in the shape bench/run.py merges:
//!    `{"ratios":[{"name","ours_ns","baseline","baseline_ns","speedup"}...],"absolute":{...}}`.
//!
//! Workloads: decode = every golden packet from bytes to typed values (ns per packet);
//! decode-into = the same with `xfgcu::decode_into`, into one packet kept across the calls
//! (the `-decode-into-over-bare-crc` figure; a baseline has no such function); encode = every golden packet from typed values to bytes, CRC included (ns per packet);
//! stream = the StreamParser over the golden packets x20, fed in 4096-byte chunks, clean, and
//! with as many random bytes as the packet has in front of each packet (50% garbage; the
//! garbage has no header byte 0xA8 / 0x8A, as in bench/python_bench.py) (MB/s of input);
//! crc = crc16 over 16 KiB (MB/s).
//!
//! Environment: XFGCU_BENCH_ROUNDS (default 5), XFGCU_BENCH_MEASURE_MS (default 300),
//! XFGCU_BENCH_WARMUP_MS (default 100). `xfgcu-bench --profile NAME [PASSES]` runs one
//! workload alone, for `perf record` or `valgrind --tool=callgrind`.

mod deku_codec;
mod handwritten;
mod model;
mod verify;

use criterion::{BenchmarkId, Criterion, Throughput};
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Duration;

/// The deku version the baseline is pinned to (Cargo.toml, Cargo.lock).
const DEKU: &str = "deku 0.20.3";
/// The hand-written baseline: `from_le_bytes` / `to_le_bytes`, with the same CRC as xfgcu in
/// this build: the byte table, or slice-by-8 with `fast-crc` (model::crc16).
#[cfg(not(feature = "fast-crc"))]
const HANDWRITTEN: &str = "from_le_bytes, byte-table CRC";
#[cfg(feature = "fast-crc")]
const HANDWRITTEN: &str = "from_le_bytes, slice-by-8 CRC";
/// The stream benchmarks: the golden packets REPEAT times, fed in CHUNK-byte chunks.
const REPEAT: usize = 20;
const CHUNK: usize = 4096;

/// The golden packets: the `hex:` lines of the conformance vectors, embedded at build time.
fn golden() -> Vec<Vec<u8>> {
    let text = include_str!("../../../conformance/vectors/packets.yaml");
    let packets: Vec<Vec<u8>> = text
        .lines()
        .filter_map(|line| line.trim().strip_prefix("hex: "))
        .map(|hex| {
            let hex = hex.trim_matches('"');
            (0..hex.len())
                .step_by(2)
                .map(|i| u8::from_str_radix(&hex[i..i + 2], 16).expect("hex"))
                .collect()
        })
        .collect();
    assert!(
        packets.len() >= 60,
        "expected the golden packets, found {}",
        packets.len()
    );
    packets
}

/// xorshift64*: deterministic garbage and shuffles without a dependency.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }
}

fn env_num(name: &str, default: u64) -> u64 {
    std::env::var(name)
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// Packets found and bytes skipped by a fresh StreamParser fed `data` in `CHUNK`-byte chunks.
fn stream(data: &[u8]) -> (usize, usize) {
    let mut parser = xfgcu::StreamParser::new();
    let mut found = 0usize;
    for chunk in data.chunks(CHUNK) {
        parser.feed(chunk, |p| {
            black_box(p);
            found += 1;
        });
    }
    parser.finish(|p| {
        black_box(p);
        found += 1;
    });
    (found, parser.skipped_bytes())
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    let n = v.len();
    if n % 2 == 1 {
        v[n / 2]
    } else {
        (v[n / 2 - 1] + v[n / 2]) / 2.0
    }
}

/// Criterion's median estimate (ns per iteration) of one benchmark of one round.
fn estimate(dir: &Path, round: usize, name: &str) -> f64 {
    let path = dir
        .join(format!("round{round}"))
        .join(name)
        .join("new")
        .join("estimates.json");
    let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let json: serde_json::Value = serde_json::from_str(&text).expect("estimates.json");
    json["median"]["point_estimate"]
        .as_f64()
        .expect("median.point_estimate")
}

fn main() {
    let golden = golden();
    let fields = verify::all(&golden);
    eprintln!(
        "verified: {} golden packets, {fields} decoded values each equal in xfgcu, deku and \
         handwritten; byte-identical re-encodes; bad CRC, version, constant and size rejected",
        golden.len()
    );

    // The typed packets each codec encodes from.
    let ours_pk: Vec<xfgcu::Packet> = golden
        .iter()
        .map(|d| xfgcu::decode(d).expect("ours"))
        .collect();
    let deku_pk: Vec<model::Packet> = golden
        .iter()
        .map(|d| deku_codec::decode(d).expect("deku"))
        .collect();
    let hand_pk: Vec<model::Packet> = golden
        .iter()
        .map(|d| handwritten::decode(d).expect("hand"))
        .collect();

    // Streams: clean, and each packet preceded by as many random bytes (none a header byte).
    let clean: Vec<u8> = golden
        .iter()
        .cycle()
        .take(golden.len() * REPEAT)
        .flatten()
        .copied()
        .collect();
    let mut rng = Rng(0x5EED_0007_0000_0001);
    let mut noisy = Vec::new();
    for p in golden.iter().cycle().take(golden.len() * REPEAT) {
        let start = noisy.len();
        while noisy.len() < start + p.len() {
            let b = (rng.next() >> 56) as u8;
            if b != 0xA8 && b != 0x8A {
                noisy.push(b);
            }
        }
        noisy.extend_from_slice(p);
    }
    for (name, data, skipped) in [
        ("clean", &clean, 0),
        ("garbage50", &noisy, noisy.len() - clean.len()),
    ] {
        assert_eq!(
            stream(data),
            (golden.len() * REPEAT, skipped),
            "stream {name}"
        );
    }
    let blob: Vec<u8> = (0..=255u8).cycle().take(256 * 64).collect();
    // Both CRCs agree, and with `fast-crc` on every length of the bytes left over after the
    // 8-byte blocks.
    for n in (0..64).chain([blob.len()]) {
        assert_eq!(
            xfgcu::crc16(&blob[..n]),
            model::crc16(&blob[..n]),
            "crc16 of {n} bytes"
        );
    }

    // `xfgcu-bench --mutants FILE`: the accept/reject test of the hand-written baseline.
    let args: Vec<String> = std::env::args().collect();
    if args.len() == 3 && args[1] == "--mutants" {
        let text = std::fs::read_to_string(&args[2]).expect("mutants file");
        let (total, accepted, differences) = verify::mutants(&text);
        println!("{total} {accepted} {differences}");
        std::process::exit(i32::from(differences > 0));
    }

    // One pass of one workload over its data, outside Criterion: for `--profile` and `--blocks`.
    let pass = |name: &str, buf: &mut [u8; 512], into: &mut xfgcu::Packet| match name {
        "decode-ours" => golden.iter().for_each(|d| {
            let _ = black_box(xfgcu::decode(black_box(d)));
        }),
        "decode-into-ours" => golden.iter().for_each(|d| {
            let _ = black_box(xfgcu::decode_into(black_box(d), black_box(&mut *into)));
        }),
        "decode-handwritten" => golden.iter().for_each(|d| {
            let _ = black_box(handwritten::decode(black_box(d)));
        }),
        "decode-deku" => golden.iter().for_each(|d| {
            let _ = black_box(deku_codec::decode(black_box(d)));
        }),
        "encode-ours" => ours_pk.iter().for_each(|p| {
            let _ = black_box(xfgcu::encode(black_box(p), black_box(&mut buf[..])));
        }),
        "encode-handwritten" => hand_pk.iter().for_each(|p| {
            let _ = black_box(handwritten::encode(black_box(p), black_box(&mut buf[..])));
        }),
        "encode-deku" => deku_pk.iter().for_each(|p| {
            let _ = black_box(deku_codec::encode(black_box(p), black_box(&mut buf[..])));
        }),
        "stream-clean" => drop(black_box(stream(black_box(&clean)))),
        "stream-garbage50" => drop(black_box(stream(black_box(&noisy)))),
        "crc" => drop(black_box(xfgcu::crc16(black_box(&blob)))),
        "frame-ours" => golden.iter().for_each(|d| {
            let _ = black_box(xfgcu::check_frame(black_box(d)));
        }),
        "crc-handwritten" => drop(black_box(model::crc16(black_box(&blob)))),
        // the bare CRC pass over every golden packet of the `-over-bare-crc` figure
        "crc-golden" => golden.iter().for_each(|d| {
            black_box(xfgcu::crc16(black_box(d)));
        }),
        _ => panic!("unknown workload {name}"),
    };

    // `xfgcu-bench --blocks [ROUNDS]`: the decode and encode pairs and the bare CRC pass
    // timed in short blocks of BLOCK passes, interleaved (one block of each per round, ROUNDS
    // rounds, default 2000); the minimum block of each, which a burst of load on a shared
    // machine does not move as it moves a median. A quick check between two builds; the
    // figures of record are Criterion's, below.
    if args.len() > 1 && args[1] == "--blocks" {
        const BLOCK: u32 = 20;
        let rounds: u32 = args.get(2).map_or(2000, |n| n.parse().expect("rounds"));
        let names = [
            "decode-ours",
            "decode-handwritten",
            "encode-ours",
            "encode-handwritten",
            "crc-golden",
            "decode-into-ours",
        ];
        let mut times: Vec<Vec<f64>> = vec![Vec::new(); names.len()];
        let mut buf = [0u8; 512];
        let mut into = xfgcu::Packet::Host(Default::default());
        for _ in 0..rounds {
            for (k, name) in names.iter().enumerate() {
                let start = std::time::Instant::now();
                for _ in 0..BLOCK {
                    pass(name, &mut buf, &mut into);
                }
                let ns = start.elapsed().as_secs_f64() * 1e9 / f64::from(BLOCK);
                times[k].push(ns / golden.len() as f64);
            }
        }
        let best: Vec<f64> = times
            .iter()
            .map(|t| t.iter().copied().fold(f64::INFINITY, f64::min))
            .collect();
        let mid: Vec<f64> = times.into_iter().map(median).collect();
        for ((name, ns), m) in names.iter().zip(&best).zip(&mid) {
            eprintln!(
                "{name:20} {ns:7.1} ns per packet (minimum of {rounds} blocks; median {m:.1})"
            );
        }
        for (what, v) in [("minimum", &best), ("median", &mid)] {
            eprintln!(
                "{what}: decode / handwritten {:.3}, encode / handwritten {:.3}, decode / bare CRC {:.3}, decode_into / bare CRC {:.3}",
                v[1] / v[0],
                v[3] / v[2],
                v[0] / v[4],
                v[5] / v[4]
            );
        }
        return;
    }

    // `xfgcu-bench --profile NAME [PASSES]`: one workload alone, without Criterion, for 5 s
    // or for PASSES passes over its data (`perf record`, `valgrind --tool=callgrind`).
    if args.len() > 1 {
        let usage = "usage: xfgcu-bench [--profile NAME [PASSES] | --blocks [ROUNDS]]";
        assert!(args.len() <= 4 && args[1] == "--profile", "{usage}");
        let name = args.get(2).expect(usage).as_str();
        let passes: Option<u64> = args.get(3).map(|n| n.parse().expect(usage));
        let end = std::time::Instant::now() + Duration::from_secs(5);
        let mut buf = [0u8; 512];
        let mut into = xfgcu::Packet::Host(Default::default());
        let mut done = 0u64;
        while passes.map_or(std::time::Instant::now() < end, |n| done < n) {
            done += 1;
            pass(name, &mut buf, &mut into);
        }
        eprintln!("{name}: {done} passes");
        return;
    }

    let dir: PathBuf = std::env::var_os("CRITERION_HOME")
        .map(PathBuf::from)
        .unwrap_or_else(|| {
            let target = std::env::var_os("CARGO_TARGET_DIR")
                .map_or_else(|| PathBuf::from("target"), PathBuf::from);
            target.join("criterion-xfgcu")
        });
    let _ = std::fs::remove_dir_all(&dir);
    let rounds = env_num("XFGCU_BENCH_ROUNDS", 5).max(1) as usize;
    let mut c = Criterion::default()
        .output_directory(&dir)
        .warm_up_time(Duration::from_millis(env_num("XFGCU_BENCH_WARMUP_MS", 100)))
        .measurement_time(Duration::from_millis(env_num(
            "XFGCU_BENCH_MEASURE_MS",
            300,
        )))
        .sample_size(10)
        .nresamples(2_000)
        .without_plots();

    let names = [
        "decode-ours",
        "decode-into-ours",
        "decode-deku",
        "decode-handwritten",
        "encode-ours",
        "encode-deku",
        "encode-handwritten",
        "stream-clean",
        "stream-garbage50",
        "crc",
        "crc-golden",
    ];
    let packets = Throughput::Elements(golden.len() as u64);
    let mut buf = [0u8; 512];
    let mut into = xfgcu::Packet::Host(Default::default());
    let mut order: Vec<usize> = (0..names.len()).collect();
    for round in 0..rounds {
        for i in (1..order.len()).rev() {
            order.swap(i, (rng.next() % (i as u64 + 1)) as usize);
        }
        let mut group = c.benchmark_group(format!("round{round}"));
        for &k in &order {
            let name = names[k];
            let id = BenchmarkId::from_parameter(name);
            match name {
                "decode-ours" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        golden.iter().for_each(|d| {
                            let _ = black_box(xfgcu::decode(black_box(d)));
                        })
                    })
                }),
                // the same decode into one packet that the caller keeps
                "decode-into-ours" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        golden.iter().for_each(|d| {
                            let _ =
                                black_box(xfgcu::decode_into(black_box(d), black_box(&mut into)));
                        })
                    })
                }),
                "decode-deku" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        golden.iter().for_each(|d| {
                            let _ = black_box(deku_codec::decode(black_box(d)));
                        })
                    })
                }),
                "decode-handwritten" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        golden.iter().for_each(|d| {
                            let _ = black_box(handwritten::decode(black_box(d)));
                        })
                    })
                }),
                "encode-ours" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        for p in &ours_pk {
                            black_box(xfgcu::encode(black_box(p), black_box(&mut buf[..])).ok());
                        }
                    })
                }),
                "encode-deku" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        for p in &deku_pk {
                            black_box(
                                deku_codec::encode(black_box(p), black_box(&mut buf[..])).ok(),
                            );
                        }
                    })
                }),
                "encode-handwritten" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        for p in &hand_pk {
                            black_box(
                                handwritten::encode(black_box(p), black_box(&mut buf[..])).ok(),
                            );
                        }
                    })
                }),
                "stream-clean" => group
                    .throughput(Throughput::Bytes(clean.len() as u64))
                    .bench_function(id, |b| b.iter(|| stream(black_box(&clean)))),
                "stream-garbage50" => group
                    .throughput(Throughput::Bytes(noisy.len() as u64))
                    .bench_function(id, |b| b.iter(|| stream(black_box(&noisy)))),
                // a bare CRC pass over every golden packet: what a decode cannot go below
                "crc-golden" => group.throughput(packets.clone()).bench_function(id, |b| {
                    b.iter(|| {
                        golden.iter().for_each(|d| {
                            black_box(xfgcu::crc16(black_box(d)));
                        })
                    })
                }),
                _ => group
                    .throughput(Throughput::Bytes(blob.len() as u64))
                    .bench_function(id, |b| b.iter(|| xfgcu::crc16(black_box(&blob)))),
            };
        }
        group.finish();
    }

    let per_iter = |name: &str| median((0..rounds).map(|r| estimate(&dir, r, name)).collect());
    let per_packet = |name: &str| per_iter(name) / golden.len() as f64;
    let mbps = |name: &str, bytes: usize| bytes as f64 / per_iter(name) * 1e3;
    let ratio = |name: &str, ours: &str, baseline: &str, base: &str| {
        let (o, b) = (per_packet(ours), per_packet(base));
        serde_json::json!({"name": name, "ours_ns": o, "baseline": baseline, "baseline_ns": b, "speedup": b / o})
    };
    // The crate's default CRC is the byte table; `--features fast-crc` times slice-by-8, under
    // names of their own, so that bench/run.py can hold both runs.
    let lang = if cfg!(feature = "fast-crc") {
        "rust-fast-crc"
    } else {
        "rust"
    };
    let ratios = vec![
        ratio(
            &format!("{lang}-decode/deku"),
            "decode-ours",
            DEKU,
            "decode-deku",
        ),
        ratio(
            &format!("{lang}-decode/handwritten"),
            "decode-ours",
            HANDWRITTEN,
            "decode-handwritten",
        ),
        ratio(
            &format!("{lang}-encode/handwritten"),
            "encode-ours",
            HANDWRITTEN,
            "encode-handwritten",
        ),
        ratio(
            &format!("{lang}-encode/deku"),
            "encode-ours",
            DEKU,
            "encode-deku",
        ),
    ];
    let mut absolute = serde_json::Map::new();
    absolute.insert(
        format!("{lang}-stream-clean-MBps"),
        mbps("stream-clean", clean.len()).into(),
    );
    absolute.insert(
        format!("{lang}-stream-garbage50-MBps"),
        mbps("stream-garbage50", noisy.len()).into(),
    );
    absolute.insert(format!("{lang}-crc-MBps"), mbps("crc", blob.len()).into());
    absolute.insert(
        format!("{lang}-decode-over-bare-crc"),
        (per_iter("decode-ours") / per_iter("crc-golden")).into(),
    );
    absolute.insert(
        format!("{lang}-decode-into-over-bare-crc"),
        (per_iter("decode-into-ours") / per_iter("crc-golden")).into(),
    );
    eprintln!(
        "\n{:28} {:>9} {:>12} {:>8}  baseline (median of {rounds} rounds)",
        "comparison", "ours ns", "baseline ns", "speedup"
    );
    for r in &ratios {
        eprintln!(
            "{:28} {:9.1} {:12.1} {:8.2}  {}",
            r["name"].as_str().unwrap_or(""),
            r["ours_ns"].as_f64().unwrap_or(0.0),
            r["baseline_ns"].as_f64().unwrap_or(0.0),
            r["speedup"].as_f64().unwrap_or(0.0),
            r["baseline"].as_str().unwrap_or("")
        );
    }
    for (k, v) in &absolute {
        eprintln!("{k:28} {:9.1}", v.as_f64().unwrap_or(0.0));
    }
    println!(
        "{}",
        serde_json::json!({"ratios": ratios, "absolute": absolute})
    );
}
