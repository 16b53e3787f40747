#!/usr/bin/env bash
# Dependency drift (issue 18): a project that depends on illume today resolves the newest
# semver-compatible versions of illume's dependencies, not the ones in Cargo.lock. Build
# the workspace against those, in a scratch copy, with warnings denied, so that a
# deprecation or a break in a new release fails here instead of in users' builds.
#
# The resolver is told to ignore rust-version (as a new project on a newer toolchain does),
# and the copy has its own target directory; the repository and its Cargo.lock are not
# touched.
set -euo pipefail
cd "$(dirname "$0")/.."
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
git ls-files -z | tar --null -T - -cf - | tar -xf - -C "$scratch"
cd "$scratch"
echo "drift: resolving the newest compatible versions"
CARGO_RESOLVER_INCOMPATIBLE_RUST_VERSIONS=allow cargo update 2>&1 | grep -vE '^\s*(Updating crates.io index|Locking)' || true
echo "drift: clippy --workspace --all-targets -D warnings against them"
CARGO_TARGET_DIR="${DRIFT_TARGET_DIR:-$scratch/target}" cargo clippy --workspace --all-targets --locked -- -D warnings
echo "drift: clean"
