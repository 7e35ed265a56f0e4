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
