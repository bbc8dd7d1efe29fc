#!/bin/sh
# The movie benchmark (docs/benchmarks.md, issue 15): the paper's SPH run (N = 1000) to
# t~ = 1 with a 300-frame 1280x720 movie, against the same run without pictures. Prints a
# Markdown row per run: wall and CPU seconds (adlayer with its threads and ffmpeg), the
# frames ffprobe counts, the load average before it, and adlayer's own account of the
# movie (frames built, rendered, waiting for the encoder).
#   bench/movie_bench.sh [BINARY [OUT [REPEATS [MOVIE OPTIONS...]]]]
#   bench/movie_bench.sh build/adlayer /tmp/mb 3                    # --frame-count 300
#   bench/movie_bench.sh old/adlayer /tmp/mb 3 --frame-every 5      # a binary without it
set -eu
bin=${1:-build/adlayer}
out=${2:-/tmp/adlayer_movie_bench}
repeats=${3:-3}
[ $# -ge 3 ] && shift 3 || shift $#
[ $# -eq 0 ] && set -- --frame-count 300
mkdir -p "$out"
frames() {
  ffprobe -v error -count_frames -select_streams v:0 -show_entries stream=nb_read_frames \
    -of csv=p=0 "$1" 2>/dev/null || echo "?"
}
echo "| run | wall (s) | CPU (s) | frames | load | adlayer's account |"
echo "|---|---:|---:|---:|---:|---|"
i=0
while [ "$i" -lt "$repeats" ]; do
  i=$((i + 1))
  load=$(cut -d' ' -f1 /proc/loadavg)
  t=$( { /usr/bin/time -f "%e %U %S" "$bin" sph --times 1 --out "$out/plain" --quiet >/dev/null; } 2>&1 | tail -1)
  echo "$t" | awk -v l="$load" '{printf "| no pictures | %.2f | %.2f | - | %s | |\n", $1, $2 + $3, l}'
  load=$(cut -d' ' -f1 /proc/loadavg)
  rm -f "$out/m.mp4"
  log=$( { /usr/bin/time -f "%e %U %S" "$bin" sph --times 1 --out "$out/movie" --quiet \
           --movie "$out/m.mp4" --size 1280x720 "$@" 2>&1; } 2>&1)
  account=$(echo "$log" | grep -o "(.*frames built.*)" || true)
  n=$(frames "$out/m.mp4")
  echo "$log" | tail -1 | awk -v l="$load" -v n="$n" -v a="$account" -v o="$*" \
    '{printf "| movie %s | %.2f | %.2f | %s | %s | %s |\n", o, $1, $2 + $3, n, l, a}'
done
