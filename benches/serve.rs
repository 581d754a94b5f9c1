//! A bounded load test of `polygrasp serve`: `CLIENTS` clients on keep-alive connections to
//! 127.0.0.1 each send `REQUESTS` `POST /api/check` of the hexagon's three-finger grasp, one
//! after another; the run reports requests a second, the latency's median and 99th percentile,
//! and the server's CPU time a request (from /proc, on Linux).
//!
//! `cargo bench --bench serve` (it runs the release binary it builds).

// The report is the bench's output.
#![allow(clippy::print_stdout)]

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const CLIENTS: usize = 4;
const REQUESTS: usize = 5_000;

/// One request and its answer's body on a kept-alive connection.
fn ask(stream: &mut BufReader<TcpStream>, request: &[u8]) -> Vec<u8> {
    stream
        .get_mut()
        .write_all(request)
        .expect("the request is sent");
    let mut length = 0usize;
    let mut status = String::new();
    stream.read_line(&mut status).expect("a status line");
    assert!(status.starts_with("HTTP/1.1 200"), "{status}");
    loop {
        let mut line = String::new();
        stream.read_line(&mut line).expect("a header");
        if line == "\r\n" {
            break;
        }
        if let Some(v) = line.to_ascii_lowercase().strip_prefix("content-length:") {
            length = v.trim().parse().expect("a length");
        }
    }
    let mut body = vec![0; length];
    stream.read_exact(&mut body).expect("the body");
    body
}

/// The CPU seconds (user and system) process `pid` has used.
fn cpu_seconds(pid: u32) -> Option<f64> {
    let stat = std::fs::read_to_string(format!("/proc/{pid}/stat")).ok()?;
    let after = stat.rsplit_once(')')?.1;
    let fields: Vec<&str> = after.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    Some(ticks / 100.0)
}

fn main() {
    let binary = env!("CARGO_BIN_EXE_polygrasp");
    let mut server = Command::new(binary)
        .args(["serve", "--port", "0"])
        .stdout(Stdio::piped())
        .stderr(Stdio::null())
        .spawn()
        .expect("the server starts");
    let mut line = String::new();
    BufReader::new(server.stdout.take().expect("its stdout"))
        .read_line(&mut line)
        .expect("its URL");
    let address = line
        .split_whitespace()
        .nth(2)
        .and_then(|u| u.strip_prefix("http://"))
        .map(|u| u.trim_end_matches('/').to_string())
        .expect("polygrasp: serving http://HOST:PORT/");
    let scene = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/assets/grasps/hexagon-three.json"
    ))
    .expect("the shipped grasp");
    let mut request = format!(
        "POST /api/check HTTP/1.1\r\nHost: {address}\r\nContent-Type: application/json\r\nContent-Length: {}\r\n\r\n",
        scene.len()
    )
    .into_bytes();
    request.extend_from_slice(&scene);
    // Warm up: one request.
    let mut warm = BufReader::new(TcpStream::connect(&address).expect("a connection"));
    assert!(String::from_utf8(ask(&mut warm, &request))
        .unwrap()
        .contains("\"closure\""));
    let cpu_before = cpu_seconds(server.id());
    let started = Instant::now();
    let latencies: Vec<Duration> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..CLIENTS)
            .map(|_| {
                let (address, request) = (&address, &request);
                s.spawn(move || {
                    let stream = TcpStream::connect(address).expect("a connection");
                    stream.set_nodelay(true).expect("nodelay");
                    let mut stream = BufReader::new(stream);
                    (0..REQUESTS)
                        .map(|_| {
                            let t = Instant::now();
                            ask(&mut stream, request);
                            t.elapsed()
                        })
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().expect("a client"))
            .collect()
    });
    let wall = started.elapsed().as_secs_f64();
    let cpu = cpu_before.zip(cpu_seconds(server.id())).map(|(a, b)| b - a);
    let _ = server.kill();
    let _ = server.wait();
    let mut sorted = latencies;
    sorted.sort();
    let n = sorted.len();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!(
        "serve/check: {n} requests from {CLIENTS} keep-alive clients in {wall:.2} s: {:.0} requests/s, latency median {:.3} ms, p99 {:.3} ms, max {:.3} ms{}",
        n as f64 / wall,
        ms(sorted[n / 2]),
        ms(sorted[n * 99 / 100]),
        ms(sorted[n - 1]),
        cpu.map_or(String::new(), |c| format!(
            ", server CPU {:.1} us a request",
            c / n as f64 * 1e6
        ))
    );
}
