#!/usr/bin/env bash
# Side-by-side speed of chainscope and LAMMPS (Debian's `lammps`) on the relaxed base-case
# packing, or on a state of the base case given as a grain file (a loaded state, such as the
# compacted front of bench/front_snapshot.py): the same Hertz-Mindlin law (pair_style granular hertz/material + mindlin, every
# type pair explicit), 2D, no basal friction, the intruder dragged at V0, same dt, skin and
# steps, one core each. Runs the two codes interleaved ROUNDS times and prints each run,
# the medians and the ratio. Before timing it checks LAMMPS's restitution (head-on) and
# its wall stiffness (largest overlap against Hertz) and prints what was corrected.
#
#   bash bench/lammps_side_by_side.sh [ROUNDS=5] [STEPS=20000] [GRAINS.csv INTRUDER_X]
# GRAINS.csv: grains.file columns x,y,r[,vx,vy,omega] (docs/scene.md, section 4), both codes
# starting from its positions and velocities (no contact history on either side);
# INTRUDER_X: the intruder's centre x (m) in that state, on y = 0.
# Needs: a release build (scripts/build.sh), `apt-get install -y lammps`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
source "$here/lib.sh"
rounds="${1:-5}"
steps="${2:-20000}"
dt=3.2e-6
state="${3:-}"
intruder_x="${4:--0.16}"
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS = $rounds: expected a whole number >= 1" >&2; exit 1; }
[[ "$steps" =~ ^[1-9][0-9]*$ ]] || { echo "STEPS = $steps: expected a whole number >= 1" >&2; exit 1; }
[[ "$intruder_x" =~ $number_pattern ]] || { echo "INTRUDER_X = $intruder_x: expected a number (m)" >&2; exit 1; }
if [ -n "$state" ]; then
  [ -f "$state" ] || { echo "GRAINS.csv = $state: no such file" >&2; exit 1; }
  [ -n "${4:-}" ] || { echo "a grain file needs the intruder's x as well: ... $state INTRUDER_X" >&2; exit 1; }
  state="$(cd "$(dirname "$state")" && pwd)/$(basename "$state")"
fi
bin="${CHAINSCOPE_BIN:-$root/build/release/chainscope}"  # or a build of your own
[ -e "$bin" ] && bin="$(cd "$(dirname "$bin")" && pwd)/$(basename "$bin")"  # the script changes folder
[ -x "$bin" ] || bash "$root/scripts/build.sh" release >/dev/null
command -v lmp >/dev/null || { echo "lammps is missing: apt-get install -y lammps" >&2; exit 1; }
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

if [ -n "$state" ]; then
  echo "== 1. the state $state, the intruder at x = $intruder_x m"
  cp "$state" "$work/base.csv"
else
  echo "== 1. the relaxed base-case packing (chainscope scene --pack)"
  "$bin" scene "$root/data/scenes/base_case.toml" --pack "$work/base.csv"
fi
# LAMMPS data file: type 1 small (d 4 mm), 2 large (5 mm), 3 the intruder; the grains'
# velocities when the grain file has them (the intruder's is set by the deck's fix move).
awk -F, -v L=0.4 -v xi="$intruder_x" 'NR == 1 { next }
  { n++; x[n] = $1; y[n] = $2; r[n] = $3; vx[n] = $4 + 0; vy[n] = $5 + 0; w[n] = $6 + 0 }
  END {
    printf "chainscope base case\n\n%d atoms\n3 atom types\n\n", n + 1
    printf "%g %g xlo xhi\n%g %g ylo yhi\n-0.001 0.001 zlo zhi\n\nAtoms # sphere\n\n", -L/2, L/2, -L/2, L/2
    for (k = 1; k <= n; k++)
      printf "%d %d %.17g 1000 %.17g %.17g 0\n", k, (r[k] < 0.00225 ? 1 : 2), 2 * r[k], x[k], y[k]
    printf "%d 3 0.016 1000 %.17g 0 0\n", n + 1, xi
    printf "\nVelocities\n\n"
    for (k = 1; k <= n; k++) printf "%d %.17g %.17g 0 0 0 %.17g\n", k, vx[k], vy[k], w[k]
    printf "%d 0 0 0 0 0 0\n", n + 1
  }' "$work/base.csv" > "$work/base.data"
grains=$(($(wc -l < "$work/base.csv") - 1))
cs_grains="${state:-$work/base.csv}"  # chainscope reads the user's file, so its errors name it
echo "$grains grains"

echo "== 2. checks of the LAMMPS models (bench/lammps/in.headon, r = 2 mm grains at 0.1 m/s)"
cd "$work"
check() { lmp -in "$here/lammps/in.headon" -var e "$1" -var Ew "$2" 2>&1 | grep -E '^(HEADON|WALL)'; }
echo "asking damping tsuji for 0.3 (the grain-grain e):"
check 0.3 2.93e6 | grep HEADON
echo "with the parameter 0.158 used here (target e = 0.300):"
out=$(check 0.158 2.93e6)
echo "$out"
# Hertz, undamped: delta_max = (15 m v^2 / (16 E* sqrt(R)))^(2/5), with the polyurethane-glass
# E* of docs/physics.md, section 2.1.
awk -v m=5.14719e-05 -v v=0.1 -v E=5.5196e6 -v R=0.002 'BEGIN {
  printf "Hertz largest wall overlap for E* = %.4g Pa: %.4g m (the damped one is a little smaller)\n", E,
         exp(0.4 * log(15 * m * v * v / (16 * E * sqrt(R)))) }'
echo "(the wall's Young modulus 2.93e6 Pa is what gives that E* in this version; E = 5.52e6 Pa gives a"
echo " wall about 1.9 times too stiff)"

echo "== 3. timing: $steps steps at dt = $dt s, $rounds rounds interleaved, 1 core each"
lmp_ns=()
cs_ns=()
duration=$(awk -v n="$steps" -v dt="$dt" 'BEGIN { printf "%.10g", n * dt }')
for ((k = 1; k <= rounds; k++)); do
  lmp -in "$here/lammps/in.side_by_side" -var data "$work/base.data" -var dt "$dt" -var nrun "$steps" \
    -var egg 0.158 -var egx 0.6 > "$work/lmp.log" 2>&1 || fail_with_log "LAMMPS (round $k)" "$work/lmp.log" || exit 1
  loop=$(grep 'Loop time of' "$work/lmp.log" | tail -1 | awk '{ print $4 }')
  l=$(awk -v t="$loop" -v n="$steps" -v g="$grains" 'BEGIN { printf "%.2f", 1e9 * t / (n * g) }')
  lmp_ns+=("$l")
  rm -f "$work/cs.h5"
  "$bin" simulate "$root/data/scenes/base_case.toml" -o "$work/cs.h5" --threads 1 \
    --set grains.file="$cs_grains" --set "intruder.start=[$intruder_x,0.0]" --set basal.scale=0 --set speed.sleep=false \
    --set run.duration="$duration" --set output.frames=false --set output.contacts=false > "$work/cs.log" 2>&1 ||
    fail_with_log "chainscope simulate (round $k)" "$work/cs.log" || exit 1
  c=$(grep '^done:' "$work/cs.log" | sed -E 's/.* ([0-9.]+) ns per grain-step.*/\1/')
  cs_ns+=("$c")
  echo "round $k: LAMMPS $l ns per grain-step, chainscope $c ns per grain-step"
done
ml=$(median "${lmp_ns[@]}")
mc=$(median "${cs_ns[@]}")
awk -v l="$ml" -v c="$mc" 'BEGIN { printf "median: LAMMPS %.2f ns, chainscope %.2f ns per grain-step; chainscope is %.2fx faster\n", l, c, l / c }'
