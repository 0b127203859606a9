#!/usr/bin/env bash
# What a checkpoint costs (docs/run_file.md, section 6): the base case's first second of
# travel (312,500 steps, 306 blocks of steps; data/scenes/base_case.toml) on one thread,
# with a checkpoint after every block (output.checkpoint_interval = 0) and with none, REPEATS
# times each, interleaved. Prints one CSV row per run: checkpoint interval, stepping wall
# time (the summary's), process wall time. The datasets of the two runs are the same
# (checkpoints only read the state).
#   bash bench/checkpoint_cost.sh [CHAINSCOPE] [REPEATS]
set -euo pipefail
cd "$(dirname "$0")/.."
bin="${1:-build/release/chainscope}"
repeats="${2:-3}"
scratch="$(mktemp -d)"
trap 'rm -rf "$scratch"' EXIT
echo "checkpoint_interval,stepping_seconds,process_seconds"
for ((i = 1; i <= repeats; ++i)); do
  for ck in 0 1e9; do
    /usr/bin/time -f "%e" -o "$scratch/time" "$bin" simulate data/scenes/base_case.toml --set run.duration=1 \
      --set output.checkpoint_interval="$ck" --threads 1 -o "$scratch/ck_$ck.h5" > "$scratch/log" 2>&1
    stepping="$(sed -n 's/^done: .* \([0-9.]*\) s wall.*/\1/p' "$scratch/log")"
    echo "$ck,$stepping,$(cat "$scratch/time")"
    rm -f "$scratch/ck_$ck.h5" "$scratch/ck_$ck.xmf"
  done
done
