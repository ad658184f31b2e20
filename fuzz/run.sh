#!/usr/bin/env bash
# Runs every fuzz target for SECONDS each (default 30) from a corpus seeded with the repository's
# own floor plans and the regression corpus. A crash fails the run, and its input is copied into
# fuzz/regression/<target>/ so that the tests replay it from then on.
# Usage: fuzz/run.sh BUILD_DIR [SECONDS [RUNS]]   (BUILD_DIR configured with -DGUARDSPEED_BUILD_FUZZ=ON)
# RUNS stops a target after that many executions if it comes first (a long run: 900 1000000);
# TARGETS="wkt csv" picks the targets (default: all).
set -uo pipefail
BUILD=$(realpath "${1:?usage: fuzz/run.sh BUILD_DIR [SECONDS]}")
SECONDS_EACH=${2:-30}
RUNS=${3:-}
ROOT=$(realpath "$(dirname "$0")/..")
DATA=$ROOT/tests/data/polygons
WORK=$(mktemp -d)
trap 'rm -rf "$WORK"' EXIT
status=0
seed() {  # target -> files to seed it with
  case $1 in
    pol) find "$DATA" -name '*.pol' ;;
    poly) find "$DATA" -name '*.poly' ;;
    wkt) find "$ROOT/examples" "$ROOT/tests/data" -maxdepth 1 -name '*.wkt' ;;
    geojson) find "$DATA" "$ROOT/examples" -name '*.geojson' ;;
    csv) find "$DATA" -name '*.csv' ;;
    graphml) for f in $(find "$DATA" -name '*.graphml.xz' -size -20k); do xz -dc "$f" > "$WORK/$(basename "$f" .xz)"; echo "$WORK/$(basename "$f" .xz)"; done ;;
    graphml_xz) find "$DATA" -name '*.graphml.xz' ;;
    outlines) printf '\x00\x00\x0a\x00\x0a\x0a\x00\x0a\x80\x02\x02\x02\x04\x04\x04\x04\x02' > "$WORK/outlines.bin"; echo "$WORK/outlines.bin" ;;
    pipeline|cover) find "$DATA/agplib" -name '*-[0-9]*-1.pol' -size -4k; find "$ROOT/tests/data/holes" -name '*.wkt' ;;
  esac
}
for target in ${TARGETS:-pol poly wkt geojson csv graphml graphml_xz pipeline cover outlines}; do
  corpus=$WORK/corpus-$target
  mkdir -p "$corpus" "$WORK/crashes-$target"
  for f in $(seed "$target"); do
    if [ "$target" = pipeline ] || [ "$target" = cover ]; then  # first byte: even for .pol, odd for .wkt
      case $f in *.wkt) byte='\001' ;; *) byte='\0' ;; esac
      { printf "$byte"; cat "$f"; } > "$corpus/$(basename "$f")"
    else cp "$f" "$corpus/"; fi
  done
  [ -d "$ROOT/fuzz/regression/$target" ] && cp "$ROOT/fuzz/regression/$target"/* "$corpus/" 2>/dev/null
  echo "fuzz: $target for ${SECONDS_EACH}s" >&2
  "$BUILD/fuzz/fuzz_$target" -max_total_time="$SECONDS_EACH" ${RUNS:+-runs=$RUNS} -timeout=20 -rss_limit_mb=2048 -max_len=65536 \
    -artifact_prefix="$WORK/crashes-$target/" -print_final_stats=1 "$corpus" > "$WORK/log-$target" 2>&1
  rc=$?
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$WORK/log-$target" | sed "s/^/  $target /" >&2
  if [ $rc -ne 0 ]; then
    status=1
    mkdir -p "$ROOT/fuzz/regression/$target"
    cp "$WORK/crashes-$target"/* "$ROOT/fuzz/regression/$target/" 2>/dev/null
    echo "fuzz: $target FAILED (exit $rc); inputs copied to fuzz/regression/$target:" >&2
    tail -40 "$WORK/log-$target" >&2
  fi
done
exit $status
