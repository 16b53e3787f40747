//! The pipeline: a scene in, an RGBA frame out.

pub mod compare;
