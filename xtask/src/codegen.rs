//! A check of the machine code `cargo xtask test` runs in: no AVX2 masked store
//! (`vpmaskmovd`, `vmaskmovps`, ...) in illume's own functions.
//!
//! LLVM 22 (rustc 1.95) turns a store of `select(mask, new, load p)` back to `p` into such
//! a store, which AMD's Zen 1-3 run as microcode (llvm-project#213195, fixed for Zen in
//! LLVM 23): in the raster loop's depth and colour rows it cost a quarter of a Gouraud
//! frame (README, Speed, "No masked stores"). Any new code that writes a loaded row back
//! under a mask can bring it back; this check names the function. It reads the running
//! executable, the release build of xtask (`cargo xtask` is `cargo run --release`),
//! which holds illume's rasterizer, shaders and kernels as the command line runs them.
//! It runs only where the lanes compile for AVX2 without AVX-512 (with AVX-512, masked
//! stores are the fast `{k}` form and LLVM does not emit these).

use std::process::Command;

/// The AVX masked-store and masked-load mnemonics (`vpmaskmovd/q`, `vmaskmovps/pd`).
const MASKED: [&str; 2] = ["vpmaskmov", "vmaskmov"];

/// The illume functions of an `objdump -d` listing (names mangled or not) that contain a
/// masked move, each with how many (sorted by name; instances of one generic function
/// share a demangled name, and their counts add up).
pub fn masked_moves(listing: &str) -> Vec<(String, usize)> {
    let mut found = std::collections::BTreeMap::<String, usize>::new();
    let mut function: Option<&str> = None;
    for line in listing.lines() {
        // A function starts with `0000000000463d40 <symbol>:`.
        if let Some(name) = line
            .strip_suffix(">:")
            .and_then(|l| l.split_once(" <"))
            .map(|(_, name)| name)
        {
            function = Some(name);
            continue;
        }
        let Some(name) = function.filter(|n| n.contains("illume")) else {
            continue;
        };
        if MASKED.iter().any(|m| line.contains(m)) {
            *found.entry(name.to_string()).or_default() += 1;
        }
    }
    found.into_iter().collect()
}

/// Fails when the running executable's illume functions contain a masked move (see the
/// module documentation); does nothing off x86-64 AVX2, or where `objdump` is missing.
pub fn check_no_masked_stores() -> anyhow::Result<()> {
    if !(cfg!(target_arch = "x86_64")
        && cfg!(target_feature = "avx2")
        && !cfg!(target_feature = "avx512f"))
    {
        return Ok(());
    }
    let exe = std::env::current_exe()?;
    let output = match Command::new("objdump")
        .args(["-d", "--demangle", "--no-show-raw-insn"])
        .arg(&exe)
        .output()
    {
        Ok(o) if o.status.success() => o,
        Ok(o) => anyhow::bail!("objdump -d {} failed: {}", exe.display(), o.status),
        Err(e) => {
            eprintln!("codegen check skipped: objdump not found ({e})");
            return Ok(());
        }
    };
    let listing = String::from_utf8_lossy(&output.stdout);
    let found = masked_moves(&listing);
    anyhow::ensure!(
        found.is_empty(),
        "masked moves (microcode on AMD Zen 1-3, see xtask/src/codegen.rs) in {} of illume's \
         functions of {}: {}",
        found.len(),
        exe.display(),
        found
            .iter()
            .map(|(f, n)| format!("{f} ({n})"))
            .collect::<Vec<_>>()
            .join(", ")
    );
    eprintln!("codegen check: no masked moves in illume's functions");
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn masked_moves_are_found_in_illume_functions_only() {
        let listing = "\
0000000000001000 <_ZN13illume_raster4draw13rasterize_all17h0E>:
    1000:\tvmovdqu 0x0(%rbp,%rdi,4),%ymm8
    1006:\tvpmaskmovd %ymm3,%ymm5,0x20(%rbp,%rdi,4)
    100c:\tvpmaskmovd %ymm4,%ymm6,0x0(%rbp,%rdi,4)

0000000000002000 <_ZN5other4copy17h1E>:
    2000:\tvpmaskmovd %ymm3,%ymm5,0x20(%rbp)

0000000000003000 <_ZN12illume_shade7shaders4span17h2E>:
    3000:\tvmaskmovps %ymm1,%ymm2,(%rax)
    3004:\tvmulps %ymm1,%ymm2,%ymm3
0000000000004000 <_ZN13illume_raster5clean17h3E>:
    4000:\tvblendvps %ymm1,%ymm2,%ymm3,%ymm4
";
        assert_eq!(
            masked_moves(listing),
            [
                ("_ZN12illume_shade7shaders4span17h2E".to_string(), 1),
                ("_ZN13illume_raster4draw13rasterize_all17h0E".to_string(), 2),
            ]
        );
        assert!(masked_moves("").is_empty());
    }
}
