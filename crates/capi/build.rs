//! The library's soname is `libGL.so.1`, the name programs linked with `-lGL` look for;
//! libGLU.so.1 and libglut.so.3.12 are links to the same file (see README.md).

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-soname,libGL.so.1");
}
