#!/usr/bin/env bash
# DDS Security (fsi-run --secure / --security DIR): in a network namespace of its own (only lo),
# - a participant without a certificate, one with a valid certificate but no permission, and one
#   with a valid certificate and permissions it signed itself all try a sample that a run without
#   security accepts (a Status saying fsi-fluid failed, published before the run starts, which
#   ends a plain run at once) together with every kind of invalid sample: the secure run gets
#   none of them (its logs refuse nothing, it ends normally) and its history equals the normal
#   run's (every column but wall_time);
# - a packet capture of the secure run holds neither the run id nor the bytes of any moment,
#   angle or velocity sent, while the capture of the same run without security holds both.
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] || fail "needs root to create a network namespace"
command -v tcpdump > /dev/null || fail "needs tcpdump (scripts/setup installs it)"
command -v openssl > /dev/null || fail "needs openssl"
ns="fsi$$-sec"
cleanup() {
  ip netns pids "$ns" 2> /dev/null | xargs -r kill -9 2> /dev/null || true
  ip netns del "$ns" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
ip netns add "$ns"
ip -n "$ns" link set lo up
in_ns() { ip netns exec "$ns" "$@"; }
case_dir="$FSI_SOURCE/cases/lumped_bileaflet"
settings=(--set time.end=0.01)
loopback="file://$FSI_SOURCE/config/cyclonedds-loopback.xml"
invalid="loads-foreign-run,loads-later-step,loads-bodies,loads-nan,kinematics-nan,structure-nan,fluid-nan,fluid-out-of-order"

# The attack works without security: the forged failure ends the run. The run is long enough
# (2 s simulated, about 15 s unless the forgery ends it) for the injector to be discovered before
# it could end.
ip netns exec "$ns" "$FSI_BIN/fsi-test-inject" --run-id plain-attack --kind status-failed --seconds 30 > "$work/plain-inject.txt" 2>&1 &
injector=$!
sleep 1
set +e
in_ns "$FSI_BIN/fsi-run" "$case_dir" --out "$work/plain-attacked" --run-id plain-attack --set time.end=2 > "$work/plain-attacked.txt" 2>&1
code=$?
set -e
kill "$injector" 2> /dev/null || true
wait "$injector" 2> /dev/null || true
[ "$code" -ne 0 ] && grep -q "fsi-fluid failed: injected failure" "$work/plain-attacked.txt" \
  || { cat "$work/plain-attacked.txt"; fail "without security the forged failure was not accepted (the test could not fail)"; }
pass "without DDS Security a forged Status is accepted and ends the run"

# Normal and secure runs, each captured on lo.
capture_run() { # name, fsi-run arguments...
  local name=$1; shift
  ip netns exec "$ns" tcpdump -i lo -U -w "$work/$name.pcap" > "$work/$name-tcpdump.txt" 2>&1 &
  local dump=$!
  for _ in $(seq 1 100); do grep -q "listening on lo" "$work/$name-tcpdump.txt" && break; sleep 0.05; done
  in_ns "$FSI_BIN/fsi-run" "$case_dir" --out "$work/$name" --run-id "run-id-of-$name" "${settings[@]}" "$@" \
    > "$work/$name.txt" 2>&1 || { cat "$work/$name.txt"; kill "$dump"; fail "$name: the run failed"; }
  sleep 0.3
  kill "$dump" # tcpdump writes what it holds and ends on SIGTERM
  wait "$dump" || true
}
capture_run normal
"$FSI_SOURCE/scripts/dds-security" "$work/security" --unpermitted intruder > "$work/security.txt" 2>&1 \
  || { cat "$work/security.txt"; fail "scripts/dds-security failed"; }
[ ! -e "$work/security/ca.key" ] && ! ls "$work/security"/.ca.* > /dev/null 2>&1 || fail "the authority's key was kept"

# An intruder with a certificate of the run's authority and permissions it signed with its own.
evil="$work/evil"; mkdir -p "$evil"
openssl ecparam -name prime256v1 -genkey -noout -out "$evil/ca.key" 2> /dev/null
openssl req -x509 -new -key "$evil/ca.key" -sha256 -days 30 -subj "/O=fsi-valve/CN=fsi-run-ca" -out "$evil/ca.pem" 2> /dev/null
sed 's/CN=fsi-coupler,O=fsi-valve/CN=intruder,O=fsi-valve/' "$work/security/permissions.xml" > "$evil/permissions.xml"
for doc in governance permissions; do
  src="$work/security/$doc.xml"; [ "$doc" = permissions ] && src="$evil/permissions.xml"
  openssl smime -sign -in "$src" -text -out "$evil/$doc.p7s" -signer "$evil/ca.pem" -inkey "$evil/ca.key" 2> /dev/null
done
sed -e "s|<PermissionsCA>file:[^<]*|<PermissionsCA>file:$evil/ca.pem|" -e "s|<Governance>file:[^<]*|<Governance>file:$evil/governance.p7s|" \
    -e "s|<Permissions>file:[^<]*|<Permissions>file:$evil/permissions.p7s|" "$work/security/intruder.xml" > "$evil/intruder.xml"

id="run-id-of-secure"
intruders=("no-certificate|$loopback" "no-permission|$loopback,file://$work/security/intruder.xml"
           "own-permissions|$loopback,file://$evil/intruder.xml")
pids=()
for entry in "${intruders[@]}"; do
  IFS='|' read -r who uri <<< "$entry"
  CYCLONEDDS_URI="$uri" ip netns exec "$ns" "$FSI_BIN/fsi-test-inject" --run-id "$id" --kind "status-failed,$invalid" \
    --seconds 9 > "$work/$who.txt" 2>&1 &
  pids+=($!)
done
sleep 1
capture_run secure --security "$work/security"
for p in "${pids[@]}"; do wait "$p" 2> /dev/null || true; done
grep -q "matched 0" "$work/no-certificate.txt" || { cat "$work/no-certificate.txt"; fail "the participant without a certificate matched a reader"; }
grep -q "Not Allowed By Security" "$work/no-permission.txt" || { cat "$work/no-permission.txt"; fail "the participant without permission could publish"; }
grep -q "matched 0" "$work/own-permissions.txt" || { cat "$work/own-permissions.txt"; fail "the participant with its own permissions matched a reader"; }
! grep -q "rejected a" "$work/secure"/*.log || { grep "rejected a" "$work/secure"/*.log | head; fail "a forged sample reached the secure run"; }
grep -q "DDS Security with $work/security" "$work/secure.txt" || fail "the secure run did not use the material"
same_history "$work/normal/history.csv" "$work/secure/history.csv" "secure run" || fail "the secure run's history differs"
pass "secure run: no sample of the intruders (no certificate: matched 0; valid certificate, no permission: refused; own permissions: matched 0) reached it, history equals the normal run ($(rows "$work/secure/history.csv") windows)"

# What the captures hold.
$PY - "$work" <<'PYEOF' || fail "the packet captures"
import csv, struct, sys
work = sys.argv[1]
rows = list(csv.DictReader(open(f"{work}/secure/history.csv")))
values = set()
for r in rows:
    for k, v in r.items():
        if k.split("_")[0] in ("theta", "omega", "alpha", "moment") and float(v) != 0.0:
            values.add(struct.pack("<d", float(v)))
def count(name, needle):
    data = open(f"{work}/{name}.pcap", "rb").read()
    return data.count(needle), len(data)
for name, expect_clear in (("normal", True), ("secure", False)):
    ids, size = count(name, f"run-id-of-{name}".encode())
    data = open(f"{work}/{name}.pcap", "rb").read()
    found = sum(1 for v in values if v in data)
    print(f"{name}: {size} bytes captured, run id {ids} times, {found} of {len(values)} values sent")
    if expect_clear and (ids == 0 or found == 0):
        sys.exit(f"{name}: the capture lacks what the run sent in clear (the test could not fail)")
    if not expect_clear and (ids or found):
        sys.exit(f"{name}: the run id or a value is in the capture in clear")
PYEOF
pass "packet capture: the secure run's packets hold neither its run id nor any value sent; the normal run's hold both"
echo "$checks passed, 0 failed"
