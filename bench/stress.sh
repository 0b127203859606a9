#!/usr/bin/env bash
# Stress tests of numerical stability and scaling (docs/performance.md, section 4.4; the
# figures are in bench/results/cpp-2core-stress-*.csv). Each case runs `chainscope simulate`
# on the base case with overrides and prints one line: exit code (0 ok, 2 blow-up detected),
# wall time, ns per grain-step, awake fraction, mean drag and, on a blow-up, chainscope's
# message.
#
#   bash bench/stress.sh [all|ladder|cases|scaling]     (default all; about 15 minutes)
# Needs a release build (scripts/build.sh).
set -uo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
what="${1:-all}"
bin="${CHAINSCOPE_BIN:-$root/build/release/chainscope}"  # or a build of your own
[ -x "$bin" ] || bash "$root/scripts/build.sh" release >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
base="$root/data/scenes/base_case.toml"

# run NAME ARGS...: one simulate, one summary line.
run() {
  local name="$1"; shift
  rm -f "$work/run.h5" "$work/run.h5.part"  # a blow-up leaves the .part, which the next run will not overwrite
  local t0 t1
  t0=$(date +%s.%N)
  /usr/bin/time -f '%M' -o "$work/rss" "$bin" simulate "$@" -o "$work/run.h5" > "$work/out" 2> "$work/err"
  local code=$?
  t1=$(date +%s.%N)
  local ns awake drag mem rss
  ns=$(sed -nE 's/^done:.* ([0-9.]+) ns per grain-step.*/\1/p' "$work/out")
  awake=$(sed -nE 's/^awake fraction ([0-9.]+).*/\1/p' "$work/out")
  drag=$(sed -nE 's/^mean drag \|F_D\| = ([0-9.e+-]+) N.*/\1/p' "$work/out")
  mem=$(sed -nE 's/^memory: ([0-9.]+) bytes per grain.*/\1/p' "$work/out")
  rss=$(tail -1 "$work/rss")
  printf '%-34s exit %d  wall %7.1f s  ns/grain-step %6s  awake %5s  <|F_D|> %9s N  state %5s B/grain  peak RSS %7s kB\n' \
    "$name" "$code" "$(echo "$t1 - $t0" | bc)" "${ns:--}" "${awake:--}" "${drag:--}" "${mem:--}" "$rss"
  if [ "$code" -ne 0 ]; then sed 's/^/    /' "$work/err" | head -3; fi
  return 0
}

if [ "$what" = all ] || [ "$what" = ladder ]; then
  echo "== dt ladder: the relaxed base case, intruder at 2.7 mm/s, 0.5 s of travel, dt = 3.2e-6 s times k"
  "$bin" scene "$base" --pack "$work/base.csv" > /dev/null
  for k in 1 2 4 8 16 32 64 128; do
    dt=$(awk -v k="$k" 'BEGIN { printf "%.6g", 3.2e-6 * k }')
    run "dt = $dt s (x$k)" "$base" --set grains.file="$work/base.csv" --set run.dt="$dt" --set run.duration=0.5
  done
  echo "== dt ladder at V0 = 100 mm/s (0.1 s, the intruder ploughs 10 mm)"
  for k in 1 2 4 8 16 32 64; do
    dt=$(awk -v k="$k" 'BEGIN { printf "%.6g", 3.2e-6 * k }')
    run "V0 0.1, dt = $dt s (x$k)" "$base" --set grains.file="$work/base.csv" --set run.dt="$dt" \
      --set intruder.speed=0.1 --set run.duration=0.1
  done
fi

if [ "$what" = all ] || [ "$what" = cases ]; then
  echo "== hard cases at dt = 3.2e-6 s (0.3 s of travel each)"
  run "phi = 0.83 (near jamming)" "$base" --set grains.packing_fraction=0.83 --set run.duration=0.3
  run "V0 = 100 mm/s" "$base" --set intruder.speed=0.1 --set run.duration=0.3
  run "friction 0 (all pairs)" "$base" --set contacts.grain_grain.friction=0 --set contacts.grain_wall.friction=0 \
    --set contacts.grain_intruder.friction=0 --set run.duration=0.3
  run "friction 1.8 (all pairs)" "$base" --set contacts.grain_grain.friction=1.8 --set contacts.grain_wall.friction=1.8 \
    --set contacts.grain_intruder.friction=1.8 --set run.duration=0.3
  run "basal.scale = 0.001" "$base" --set basal.scale=0.001 --set run.duration=0.3
  run "V0 = 100 mm/s, phi = 0.83" "$base" --set intruder.speed=0.1 --set grains.packing_fraction=0.83 --set run.duration=0.3
fi

if [ "$what" = all ] || [ "$what" = scaling ]; then
  echo "== scaling: N grains on a jittered square lattice at phi ~ 0.6, random speeds up to 0.02 m/s,"
  echo "   basal friction on, no intruder, 2,000 steps, every grain integrated (speed.sleep = false), 1 and 2 threads"
  for n in 1000 10000 100000 1000000; do
    side=$(awk -v n="$n" 'BEGIN { printf "%d", int(sqrt(n) + 0.999) }')
    L=$(awk -v s="$side" 'BEGIN { printf "%.6f", s * 0.00515 + 0.002 }')
    awk -v s="$side" -v n="$n" -v L="$L" 'BEGIN {
      srand(7); print "x,y,r,vx,vy,omega"; c = 0
      for (i = 0; i < s && c < n; i++) for (j = 0; j < s && c < n; j++) {
        r = (c % 8 < 5) ? 0.002 : 0.0025
        printf "%.9f,%.9f,%g,%.6f,%.6f,0\n", -L/2 + 0.0035 + i * 0.00515, -L/2 + 0.0035 + j * 0.00515, r, \
               0.02 * (rand() - 0.5), 0.02 * (rand() - 0.5); c++ } }' > "$work/lattice.csv"
    printf '[cell]\nwidth = %s\nheight = %s\n[grains]\nfile = "%s"\n[intruder]\nenabled = false\n[run]\nduration = 0.0064\n' \
      "$L" "$L" "$work/lattice.csv" > "$work/lattice.toml"
    for t in 1 2; do
      run "N = $n, $t thread(s)" "$work/lattice.toml" --threads "$t" --set speed.sleep=false
    done
  done
fi
