#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 60) on the stable toolchain, without a
# sanitizer (`-s none`): `bash fuzz/run.sh [SECONDS]`. Installs cargo-fuzz if missing.
# Each target starts from its corpus (fuzz/corpus/TARGET, kept between runs, not committed)
# and the project's own files as seeds; a crash fails the run and leaves its input in
# fuzz/artifacts/TARGET/ (turn it into a test in tests/robustness/regressions.rs).
set -euo pipefail
cd "$(dirname "$0")"
seconds="${1:-60}"
# FUZZ_SEED pins libFuzzer's random seed (CI sets it, so a CI run is reproducible);
# unset or 0, libFuzzer picks a new seed every run.
seed="${FUZZ_SEED:-0}"
if ! command -v cargo-fuzz >/dev/null 2>&1; then
    cargo install cargo-fuzz --locked
fi
cargo fuzz build -s none
declare -A seeds=(
    [scene]="../examples ../crates/scene/tests/data"
    [obj]="../examples/meshes ../crates/scene/tests/data"
    [raster]=""
)
declare -A dicts=([scene]="-dict=scene.dict" [obj]="-dict=obj.dict" [raster]="")
for target in scene obj raster; do
    mkdir -p "corpus/$target"
    echo "fuzz: $target for ${seconds}s"
    log="$(mktemp)"
    status=0
    # shellcheck disable=SC2086 # the seed list and dictionary option split on purpose
    cargo fuzz run "$target" -s none "corpus/$target" ${seeds[$target]} -- \
        -max_total_time="$seconds" -seed="$seed" -rss_limit_mb=4096 -timeout=10 -print_final_stats=1 \
        ${dicts[$target]} >"$log" 2>&1 || status=$?
    grep -E "^(#[0-9]+ *(INITED|DONE)|Done |stat::number_of_executed_units|stat::peak_rss_mb|==[0-9]+== ERROR|SUMMARY|thread .* panicked|.*Test unit written)" "$log" || true
    if [ "$status" -ne 0 ]; then
        tail -n 40 "$log"
        echo "fuzz: $target failed (exit $status)"
        rm -f "$log"
        exit 1
    fi
    rm -f "$log"
done
