# Helpers for the end-to-end tests. Needs FSI_BIN (folder of the programs) and FSI_SOURCE.
set -euo pipefail
: "${FSI_BIN:?}" "${FSI_SOURCE:?}"
PY=/usr/bin/python3
work=$(mktemp -d /tmp/fsi-e2e.XXXXXX)
trap 'rm -rf "$work"' EXIT
checks=0
fail() { echo "FAIL: $*" >&2; exit 1; }
pass() { checks=$((checks + 1)); echo "ok: $*"; }
run() { "$FSI_BIN/fsi-run" "$@"; }
# Every column of two history.csv files but wall_time, bit for bit (the texts of the numbers).
# With ROWS: the other has ROWS rows, equal to the reference's first ROWS.
same_history() { # reference, other, what[, rows]
  $PY - "$1" "$2" "$3" "${4:-}" <<'PYEOF'
import csv, sys
a, b = (list(csv.DictReader(open(f))) for f in sys.argv[1:3])
if sys.argv[4]:
    a = a[:int(sys.argv[4])]
if len(a) != len(b):
    sys.exit(f"{sys.argv[3]}: {len(b)} rows, the reference has {len(a)}")
for r, s in zip(a, b):
    for k in r:
        if k != "wall_time" and r[k] != s[k]:
            sys.exit(f"{sys.argv[3]}: window {r['window']} column {k}: {s[k]} instead of {r[k]}")
PYEOF
}
# Rows of a CSV file (without its header).
rows() { echo $(( $(wc -l < "$1") - 1 )); }
# Waits until FILE has more than N lines, at most ~60 s: longer than the 30 s a process may take
# to hear its peers, so a run that cannot start fails on its own first. On a time-out the tails of
# the logs next to FILE are printed.
wait_rows() { # file, n
  for _ in $(seq 1 6000); do
    [ -f "$1" ] && [ "$(wc -l < "$1")" -gt "$2" ] && return 0
    sleep 0.01
  done
  for f in "$(dirname "$1")"/*.log; do [ -f "$f" ] && { echo "--- $f" >&2; tail -15 "$f" >&2; }; done
  return 1
}
# Seconds since a `date +%s.%N` time stamp.
since() { $PY -c "import sys,time; print(round(time.time() - float(sys.argv[1]), 3))" "$1"; }
# fsi-run with a time limit in seconds; past it the run is stopped (exit 124) and the tails of
# its logs are printed, so a hang shows where it stood.
run_within() { # limit, fsi-run arguments...
  local limit=$1; shift
  local code=0
  timeout --kill-after=5 "$limit" "$FSI_BIN/fsi-run" "$@" || code=$?
  if [ "$code" -eq 124 ] || [ "$code" -eq 137 ]; then
    echo "fsi-run $* did not end within $limit s" >&2
    local dir="" prev=""
    for a in "$@"; do
      { [ "$prev" = --out ] || [ "$prev" = --resume ]; } && dir=$a
      prev=$a
    done
    [ -n "$dir" ] && for f in "$dir"/*.log; do echo "--- $f" >&2; tail -15 "$f" >&2; done
  fi
  return "$code"
}
