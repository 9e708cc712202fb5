# Shared by the whole-process benchmarks (source it): a command's wall time
# and the median of a list of times.

# wall_seconds CMD...: runs CMD (its output discarded), prints its wall time
# in seconds and returns CMD's status (under set -e, t=$(wall_seconds ...)
# stops the caller when CMD fails).
wall_seconds() {
  local start end status=0
  start=$(date +%s.%N)
  "$@" >/dev/null 2>&1 || status=$?
  end=$(date +%s.%N)
  awk -v a="$start" -v b="$end" 'BEGIN {print b - a}'
  return "$status"
}

# median "T1 T2 ...": the median of space-separated numbers.
median() { tr ' ' '\n' <<<"$1" | grep -v '^$' | sort -g | awk '{a[NR]=$1} END {print (NR % 2) ? a[(NR+1)/2] : (a[NR/2] + a[NR/2+1]) / 2}'; }
