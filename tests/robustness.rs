//! Robustness (issue 8): bad input gets a clear message and leaves the disk as it was; hard
//! numbers never panic the rasterizer or the shading; closed meshes cover their silhouette
//! exactly once.
//!
//! - [`cli`]: the catalogue of bad scene files and meshes, each run through the real
//!   command (`xtask render`, built once by the first test that needs it) with an existing
//!   output file: exit code 1, no panic, a message naming file, line, column and field and
//!   saying what was expected, the output byte for byte untouched, no temporary file left.
//! - [`triangles`]: property tests over arbitrary triangle lists (any f32 bit pattern) drawn
//!   by the rasterizer and rendered through the whole pipeline; depth clipping as GL's.
//! - [`coverage`]: random closed convex meshes under random views: every pixel of the
//!   silhouette (computed independently, as the 2D convex hull of the projected vertices)
//!   is hit exactly once by front faces and once by back faces, and no other pixel is hit.
//! - [`regressions`]: inputs found by fuzzing (`fuzz/`), kept as plain tests.

#[path = "robustness/cli.rs"]
mod cli;
#[path = "robustness/coverage.rs"]
mod coverage;
#[path = "robustness/regressions.rs"]
mod regressions;
#[path = "robustness/triangles.rs"]
mod triangles;
