#!/usr/bin/env bash
# What an awake grain costs with sleeping on, against the same state with every grain
# integrated (docs/performance.md, section 4.2): runs a state of the base case (a grain
# file, such as the compacted front of bench/front_snapshot.py) with speed.sleep on and off,
# interleaved ROUNDS times, and prints each run's ns per grain-step, awake fraction and ns
# per awake grain-step, the work of a mean step (grains finished, pairs tested, contacts
# evaluated), the medians and their ratio.
#
#   bash bench/awake_cost.sh GRAINS.csv INTRUDER_X [ROUNDS=5] [DURATION=0.1] [THREADS=2] [RULE=coulomb] [WALK=true]
# INTRUDER_X: the intruder's centre x (m) in that state, on y = 0 (front_snapshot.py prints it).
# WALK: speed.walk_all of the runs with sleeping on (docs/performance.md, section 1.2).
# Needs a release build (scripts/build.sh); CHAINSCOPE_BIN names another binary.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
source "$here/lib.sh"
[ $# -ge 2 ] || { echo "usage: bash bench/awake_cost.sh GRAINS.csv INTRUDER_X [ROUNDS] [DURATION] [THREADS] [RULE]" >&2; exit 1; }
state="$1"
intruder_x="$2"
rounds="${3:-5}"
duration="${4:-0.1}"
threads="${5:-2}"
rule="${6:-coulomb}"
walk="${7:-true}"
[ -f "$state" ] || { echo "GRAINS.csv = $state: no such file" >&2; exit 1; }
[[ "$intruder_x" =~ $number_pattern ]] || { echo "INTRUDER_X = $intruder_x: expected a number (m)" >&2; exit 1; }
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS = $rounds: expected a whole number >= 1" >&2; exit 1; }
[[ "$duration" =~ $number_pattern ]] || { echo "DURATION = $duration: expected a number (s)" >&2; exit 1; }
[[ "$threads" =~ ^[0-9]+$ ]] || { echo "THREADS = $threads: expected a whole number (0: every processor)" >&2; exit 1; }
[[ "$walk" =~ ^(true|false)$ ]] || { echo "WALK = $walk: expected true or false" >&2; exit 1; }
state="$(cd "$(dirname "$state")" && pwd)/$(basename "$state")"
bin="${CHAINSCOPE_BIN:-$root/build/release/chainscope}"
[ -x "$bin" ] || bash "$root/scripts/build.sh" release >/dev/null
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT

run() {  # $1 = true or false (speed.sleep); prints "ns_per_grain_step awake_fraction ns_per_awake_grain_step WORK"
  rm -f "$work/run.h5"
  "$bin" simulate "$root/data/scenes/base_case.toml" -o "$work/run.h5" --threads "$threads" \
    --set grains.file="$state" --set "intruder.start=[$intruder_x,0.0]" --set basal.rule="$rule" \
    --set run.duration="$duration" --set speed.sleep="$1" --set output.frames=false --set speed.walk_all="$walk" > "$work/log" 2>&1 ||
    fail_with_log "chainscope simulate (speed.sleep = $1)" "$work/log" || return 1
  local per awake load
  per=$(sed -nE 's/^done: .* ([0-9.]+) ns per grain-step.*/\1/p' "$work/log")
  awake=$(sed -nE 's/^awake fraction ([0-9.]+) .* ([0-9.]+) ns per awake grain-step$/\1 \2/p' "$work/log")
  load=$(sed -nE 's/^per step: ([0-9]+) grains finished, ([0-9]+) grain pairs tested, ([0-9]+) contacts evaluated$/\1\/\2\/\3/p' "$work/log")
  echo "$per $awake $load"
}

echo "state $state, intruder at x = $intruder_x m, $duration s, $threads threads, basal.rule = $rule, speed.walk_all = $walk"
on_awake=()
off_awake=()
for ((k = 1; k <= rounds; k++)); do
  on=$(run true) || exit 1
  off=$(run false) || exit 1
  read -r p_on f_on a_on w_on <<< "$on"
  read -r p_off f_off a_off w_off <<< "$off"
  on_awake+=("$a_on")
  off_awake+=("$a_off")
  echo "round $k: sleeping on $p_on ns per grain-step, awake fraction $f_on, $a_on ns per awake grain-step;" \
       "off $p_off ns per grain-step; a step's grains finished / pairs tested / contacts evaluated: on $w_on, off $w_off"
done
mon=$(median "${on_awake[@]}")
moff=$(median "${off_awake[@]}")
awk -v a="$mon" -v b="$moff" 'BEGIN { printf "median: an awake grain costs %.2f ns a step with sleeping on, %.2f with every grain integrated: %.2fx\n", a, b, a / b }'
