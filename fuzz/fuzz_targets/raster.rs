//! The rasterizer fed arbitrary triangles; the decoding and the checks are in
//! `raster_input.rs`, shared with the regression replay in `tests/robustness/`.

#![no_main]

mod raster_input;

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| raster_input::check(data));
