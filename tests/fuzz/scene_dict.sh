#!/usr/bin/env bash
# Writes the libFuzzer dictionary of fuzz_scene_loader (tests/fuzz/scene.dict) on stdout: the
# sections and keys the given chainscope prints with `chainscope scene` (docs/scene.md,
# section 2), each key also as a dotted `--set` prefix, then a few values some keys take and
# the override separator of fuzz_scene_loader.cpp.
#   tests/fuzz/scene_dict.sh build/release/chainscope > tests/fuzz/scene.dict
set -euo pipefail
chainscope="${1:?usage: scene_dict.sh CHAINSCOPE}"
echo "# libFuzzer dictionary of the scene file, made by tests/fuzz/scene_dict.sh from"
echo "# \`chainscope scene\`: sections, keys, --set prefixes, some values, the override separator."
"$chainscope" scene | awk '
  function emit(tok) { if (!(tok in seen)) { seen[tok] = 1; gsub(/\\/, "\\\\", tok); gsub(/"/, "\\\"", tok); print "\"" tok "\"" } }
  /^\[[^]]+\]/ { sub(/[ \t]*#.*/, ""); emit($0); section = substr($0, 2, length($0) - 2); next }
  /^[a-z_]+ = / { key = $1; emit(key); emit(section "." key "=") }'
for word in restitution friction '"auto"' '"travel"' '"coulomb"' '"stop"' '"creep"' '"polyurethane"' '"steel"' \
            '"glass"' true false inf nan 1e-3 0.5 '[0.004, 0.005]' '{ restitution = 0.9, friction = 0.5 }' ' = '; do
  word="${word//\\/\\\\}"
  echo "\"${word//\"/\\\"}\""
done
echo '"\x0a#--set\x0a"'
