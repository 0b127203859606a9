# Helpers the bench scripts share (sourced, not run).

# median VALUES...: the median of the numbers given (the mean of the two middle ones for an
# even count).
median() { printf '%s\n' "$@" | sort -g | awk '{ a[NR] = $1 } END { print (NR % 2 ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1])) }'; }

# A number as the scene file takes it (m, s): -0.16, 1e-5, 3.
number_pattern='^-?[0-9]+([.][0-9]*)?([eE][-+]?[0-9]+)?$'

# fail_with_log WHAT LOG: says which run failed, shows the end of its log, returns 1.
fail_with_log() {
  echo "$1 failed:" >&2
  tail -5 "$2" >&2
  return 1
}
