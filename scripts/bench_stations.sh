#!/usr/bin/env bash
# `wingbox size` on N-station copies of Baruna-1 (issue 19 item 3: cost linear in stations):
# wall time, CPU time (user + system) and peak memory (max RSS) of the whole process, from GNU
# time -v, REPEATS runs each, median (and min–max) reported. On a shared machine the CPU time
# is the steadier figure.
#
# For each N (default 1000 10000 100000), scripts/refine_stations.py writes a copy of
# aircraft/baruna with N stations (the 42 original ones kept, the rest spaced evenly in y, every
# column interpolated linearly), then these runs are timed:
#
#   compute  wingbox size DIR --no-workbook            (read, envelope, 52 cases, loads, sizing,
#                                                        beam modes, summary; no file written)
#   json     wingbox size DIR --no-workbook --json F   (the same and the JSON)
#   full     wingbox size DIR -o F.xlsx --json F.json  (the same, the workbook and the JSON)
#
# A run that wingbox refuses (the Loads sheet or the JSON would exceed its limit for 52 cases on
# N stations: docs/design.md §7) is reported with its exit code and its first line of error.
#
# Usage: scripts/bench_stations.sh [OUT_DIR]        (default outputs/bench-stations)
# Environment: STATIONS (default "1000 10000 100000"), REPEATS (default 3),
#              CARGO_TARGET_DIR (where the release binary is built), NO_BUILD=1.
set -euo pipefail
cd "$(dirname "$0")/.."

OUT=${1:-outputs/bench-stations}
STATIONS=${STATIONS:-1000 10000 100000}
REPEATS=${REPEATS:-3}
TARGET=${CARGO_TARGET_DIR:-target}
[ -x /usr/bin/time ] || { echo "GNU time is needed: apt-get install -y time" >&2; exit 1; }
[ -n "${NO_BUILD:-}" ] || cargo build --release --quiet
BIN=$(pwd)/$TARGET/release/wingbox
mkdir -p "$OUT"
OUT=$(cd "$OUT" && pwd)
REPORT=$OUT/report.md

{
  echo "# wingbox size on N stations"
  echo
  echo "$(date -u +%FT%TZ), $(git rev-parse --short HEAD), $(nproc) cores, load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  echo
  echo "| stations | run | exit | wall median [s] | wall min–max [s] | CPU median [s] | peak RSS median [MB] | RSS min–max [MB] |"
  echo "|---:|---|---:|---:|---:|---:|---:|---:|"
} >"$REPORT"

# median of the numbers on standard input
median() { sort -g | awk '{a[NR]=$1} END {print (NR%2 ? a[(NR+1)/2] : (a[NR/2]+a[NR/2+1])/2)}'; }

for n in $STATIONS; do
  work=$OUT/n$n
  rm -rf "$work"
  mkdir -p "$work"
  python3 scripts/refine_stations.py aircraft/baruna "$n" "$work/baruna"
  for mode in compute json full; do
    case $mode in
      compute) args=(size baruna --no-workbook) ;;
      json) args=(size baruna --no-workbook --json out.json --force) ;;
      full) args=(size baruna -o out.xlsx --json out.json --force) ;;
    esac
    walls=() cpus=() rss=() code=0
    for r in $(seq "$REPEATS"); do
      rm -f "$work/out.json" "$work/out.xlsx"
      set +e
      (cd "$work" && /usr/bin/time -v "$BIN" "${args[@]}" >"$work/$mode.out" 2>"$work/$mode.err")
      code=$?
      set -e
      wall=$(grep 'Elapsed (wall clock)' "$work/$mode.err" | awk '{print $NF}' |
        awk -F: '{ if (NF == 3) print $1*3600 + $2*60 + $3; else print $1*60 + $2 }')
      kb=$(grep 'Maximum resident set size' "$work/$mode.err" | awk '{print $NF}')
      cpu=$(grep -E '(User|System) time \(seconds\)' "$work/$mode.err" | awk '{s += $NF} END {print s}')
      walls+=("$wall")
      cpus+=("$cpu")
      rss+=("$(awk -v k="$kb" 'BEGIN {printf "%.1f", k / 1024}')")
      echo "N=$n $mode run $r: exit $code, ${wall} s wall, ${cpu} s CPU, $kb kB" >&2
    done
    wm=$(printf '%s\n' "${walls[@]}" | median)
    wr="$(printf '%s\n' "${walls[@]}" | sort -g | head -1)–$(printf '%s\n' "${walls[@]}" | sort -g | tail -1)"
    cm=$(printf '%s\n' "${cpus[@]}" | median)
    rm_=$(printf '%s\n' "${rss[@]}" | median)
    rr="$(printf '%s\n' "${rss[@]}" | sort -g | head -1)–$(printf '%s\n' "${rss[@]}" | sort -g | tail -1)"
    echo "| $n | $mode | $code | $wm | $wr | $cm | $rm_ | $rr |" >>"$REPORT"
    if [ "$code" != 0 ]; then
      echo "|  | ↳ | | $(grep -m1 '^error' "$work/$mode.err" | cut -c1-400 | tr '|' '/') | | | | |" >>"$REPORT"
    fi
  done
  rm -f "$work/out.json" "$work/out.xlsx"
done
cat "$REPORT"
