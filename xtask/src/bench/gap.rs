//! `cargo xtask bench --gap`: what a frame pays after the program has been idle.
//!
//! A program drawing frame after frame, as `bench` times it, keeps illume's threads awake
//! and its buffers in the caches. A frame after an idle gap (the alternating column: a
//! Mesa frame in between; an interactive program waiting for input) can pay for:
//!
//! - **wake-up**: the pool's threads went to sleep; timed as an empty
//!   `rayon::ThreadPool::broadcast` on a pool of the same size after the same gap;
//! - **page faults**: the minor faults the frame takes (from `/proc/self/stat`), which a
//!   frame in a row does not;
//! - **caches**: the same gap spent writing a 64 MiB buffer (as another renderer's frame
//!   evicts illume's colour, depth and vertex data) against the gap spent asleep.
//!
//! Each cell is the median of `--frames` frames, each after its own gap, on one
//! [`illume::gl::Context`] kept for the whole table (the path a program takes).

use std::time::{Duration, Instant};

use illume::scene::Scene;

use super::median;

/// The gaps timed, in ms.
const GAPS: [u64; 4] = [0, 2, 20, 100];

/// Bytes written during a "busy" gap: more than this machine's last-level cache.
const EVICT_BYTES: usize = 64 << 20;

/// One scene's row: the frame after each gap asleep and busy, its faults, and the wake-up.
pub fn row(name: &str, scene: &Scene, frames: u32) -> String {
    let (w, h) = (scene.output.width, scene.output.height);
    let mut gl = illume::gl::Context::new(w, h);
    let mut out = Vec::with_capacity(w as usize * h as usize);
    let mut frame = |gl: &mut illume::gl::Context| {
        let start = Instant::now();
        let faults = minor_faults();
        illume::render::draw_scene(gl, std::hint::black_box(scene));
        gl.read_top_down(&mut out);
        std::hint::black_box(&out);
        (
            start.elapsed().as_secs_f64() * 1e3,
            minor_faults().saturating_sub(faults),
        )
    };
    frame(&mut gl);
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get());
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .expect("a rayon pool");
    let mut evict = vec![0u8; EVICT_BYTES];
    let mut cells = Vec::new();
    for &gap in &GAPS {
        for busy in [false, true] {
            if gap == 0 && busy {
                continue;
            }
            let mut times = Vec::new();
            let mut faults = Vec::new();
            for i in 0..frames.max(1) {
                if busy {
                    busy_for(Duration::from_millis(gap), &mut evict, i as u8);
                } else {
                    std::thread::sleep(Duration::from_millis(gap));
                }
                let (ms, f) = frame(&mut gl);
                times.push(ms);
                faults.push(f as f64);
            }
            cells.push(format!("{:.1} ({:.0})", median(times), median(faults)));
        }
    }
    let wake: Vec<f64> = GAPS
        .iter()
        .map(|&gap| {
            let times = (0..frames.max(1))
                .map(|_| {
                    std::thread::sleep(Duration::from_millis(gap));
                    let start = Instant::now();
                    pool.broadcast(|_| ());
                    start.elapsed().as_secs_f64() * 1e3
                })
                .collect();
            median(times)
        })
        .collect();
    format!(
        "| {name} | {} | {} |",
        cells.join(" | "),
        wake.iter()
            .map(|ms| format!("{ms:.3}"))
            .collect::<Vec<_>>()
            .join(" / ")
    )
}

/// The table's header.
pub fn header() -> String {
    let mut cols = Vec::new();
    for &gap in &GAPS {
        cols.push(format!("{gap} ms asleep"));
        if gap > 0 {
            cols.push(format!("{gap} ms busy"));
        }
    }
    let wake = GAPS.map(|g| g.to_string()).join(" / ");
    format!(
        "| scene | {} | wake-up after {wake} ms |\n|---|{}---:|",
        cols.join(" | "),
        "---:|".repeat(cols.len())
    )
}

/// Writes `buf` over and over for `gap` (at least once), evicting the caches.
fn busy_for(gap: Duration, buf: &mut [u8], value: u8) {
    let start = Instant::now();
    loop {
        buf.fill(value);
        std::hint::black_box(&buf);
        if start.elapsed() >= gap {
            break;
        }
    }
}

/// This process's minor page faults so far (`/proc/self/stat` field 10), or 0.
fn minor_faults() -> u64 {
    std::fs::read_to_string("/proc/self/stat")
        .ok()
        .and_then(|s| {
            // The command name (field 2) is in parentheses and may hold spaces.
            let rest = &s[s.rfind(')')? + 2..];
            rest.split(' ').nth(7)?.parse().ok()
        })
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    #[test]
    fn minor_faults_are_read_and_grow() {
        let before = super::minor_faults();
        assert!(before > 0, "a running process has faulted pages in");
        let v = vec![1u8; 16 << 20];
        std::hint::black_box(&v);
        assert!(super::minor_faults() > before);
    }

    #[test]
    fn the_header_has_a_column_per_cell() {
        let h = super::header();
        let first = h.lines().next().unwrap();
        let second = h.lines().nth(1).unwrap();
        assert_eq!(first.matches('|').count(), second.matches('|').count());
    }
}
