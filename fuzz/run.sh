#!/usr/bin/env bash
# Run one fuzz target for N seconds (default 600), nice'd, new inputs in corpus/<target>
# (not committed), seeds from seeds/<target> (committed). Needs cargo-fuzz; on a stable
# toolchain RUSTC_BOOTSTRAP=1 enables the nightly flags cargo-fuzz passes.
#   fuzz/run.sh pipeline 600
set -euo pipefail
cd "$(dirname "$0")"
target=$1
secs=${2:-600}
mkdir -p "corpus/$target" logs
RUSTC_BOOTSTRAP=1 nice -n 10 cargo fuzz run -O "$target" "corpus/$target" "seeds/$target" -- \
  -max_total_time="$secs" -timeout=20 -rss_limit_mb=4096 -max_len=262144 -print_final_stats=1 \
  2>&1 | tee "logs/$target.log" | grep -E "^(#[0-9]+.*(pulse|DONE)|==|stat::|SUMMARY|Test unit|panicked)" || true
