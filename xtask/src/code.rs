//! Tests of `cargo xtask code` (the command is `illume_cli::code`, shared with `illume
//! code`): the recorder's C programs built with gcc and run on Mesa under Xvfb.

#[cfg(test)]
use illume_cli::code::program;

#[cfg(test)]
#[path = "../../examples/seed.rs"]
#[allow(dead_code)]
mod seed;

#[cfg(test)]
mod tests;
