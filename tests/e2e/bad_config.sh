#!/usr/bin/env bash
# Malformed configurations are rejected before any process starts, each with a message that
# names the file, the key and what is accepted.
source "$(dirname "$0")/lib.sh"
src="$FSI_SOURCE/cases/lumped_bileaflet"
expect_error() { # name, expected text, fsi-run arguments...
  local name=$1 text=$2; shift 2
  local out="$work/out-$name"
  set +e
  run "$@" --out "$out" > "$work/$name.txt" 2>&1
  local code=$?
  set -e
  [ "$code" -eq 2 ] || { cat "$work/$name.txt"; fail "$name: exit code $code, expected 2"; }
  grep -qF -- "$text" "$work/$name.txt" || { cat "$work/$name.txt"; fail "$name: message lacks '$text'"; }
  [ ! -e "$out" ] || fail "$name: the output folder was created"
  pgrep -f -- "--out $out" > /dev/null && fail "$name: a process was started"
  pass "$name: $(grep -o 'error: .*' "$work/$name.txt" | head -1)"
}
copy_case() { mkdir -p "$work/$1"; cp "$src"/case.toml "$src"/pressure.csv "$work/$1/"; echo "$work/$1"; }

c=$(copy_case unknown); sed -i 's/^w = 0.01/w = 0.01\nrelax = 0.5/' "$c/case.toml"
expect_error unknown-key "$c/case.toml: [coupling] relax: unknown key; accepted keys here are" "$c"

c=$(copy_case type); sed -i 's/^dt = 2.0e-5 .*/dt = "0.02 ms"/' "$c/case.toml"
expect_error wrong-type "$c/case.toml: [time] dt is a string: a real number > 0 s is accepted" "$c"

c=$(copy_case file); rm "$c/pressure.csv"
expect_error missing-file "$c/case.toml: [fluid] waveform = \"pressure.csv\": no such file" "$c"

c=$(copy_case negative)
expect_error negative-dt "[time] dt = -2e-05 is out of range: accepted values are > 0 s" "$c" --set time.dt=-2e-5

expect_error unknown-scheme "[coupling] scheme = \"tight\" is not known: accepted values are \"weak\", \"strong\"" \
  "$src" --set coupling.scheme=tight
expect_error unknown-model "[structure] model = \"trileaflet\" is not known" "$src" --set structure.model=trileaflet
expect_error bad-inertia "[structure] inertia" "$src" --set structure.inertia=-1
expect_error no-case "no such case file" "$work/nowhere"
echo "$checks passed, 0 failed"
