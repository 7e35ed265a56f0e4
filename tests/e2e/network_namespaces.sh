#!/usr/bin/env bash
# A run spread over three "hosts": fsi-structure, fsi-fluid and fsi-coupler each in a network
# namespace of its own, joined by veth links to a bridge in a fourth namespace that this test
# creates (and removes). Each process gets a Cyclone configuration naming its own address and the
# other two as unicast peers. The history must equal the same run on loopback.
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] || fail "needs root to create network namespaces"
command -v ip > /dev/null || fail "needs iproute2 (ip)"
tag="fsi$$"
hub="$tag-hub"
cleanup() {
  for n in s f c hub; do ip netns del "$tag-$n" 2> /dev/null || true; done
  rm -rf "$work"
}
trap cleanup EXIT
ip netns add "$hub"
ip -n "$hub" link add br0 type bridge
ip -n "$hub" link set br0 up
for n in s f c; do
  ns="$tag-$n"
  ip netns add "$ns"
  ip -n "$ns" link set lo up
  ip link add "eth0" netns "$ns" type veth peer name "port-$n" netns "$hub"
  ip -n "$hub" link set "port-$n" master br0 up
done
# Addresses of the three test hosts (inside the namespaces only).
net="10.213.$(( $$ % 250 ))"
i=1
for n in s f c; do
  ns="$tag-$n"
  ip -n "$ns" addr flush dev eth0
  ip -n "$ns" addr add "$net.$i/24" dev eth0
  ip -n "$ns" link set eth0 up
  i=$((i + 1))
done
addr() { case $1 in s) echo "$net.1" ;; f) echo "$net.2" ;; c) echo "$net.3" ;; esac; }
for n in s f c; do
  peers=""
  for m in s f c; do [ "$m" = "$n" ] || peers="$peers<Peer address=\"$(addr $m)\"/>"; done
  cat > "$work/$n.xml" <<XML
<CycloneDDS xmlns="https://cdds.io/config"><Domain Id="any">
  <General><Interfaces><NetworkInterface address="$(addr $n)" multicast="false"/></Interfaces>
    <AllowMulticast>false</AllowMulticast></General>
  <Discovery><ParticipantIndex>auto</ParticipantIndex><Peers>$peers</Peers></Discovery>
</Domain></CycloneDDS>
XML
done

case_file="$FSI_SOURCE/cases/prescribed_opening/case.toml"
out="$work/netns"
mkdir -p "$out"
run_id="netns-$$"
common=(--case "$case_file" --run-id "$run_id" --out "$out" --set time.end=0.005)
CYCLONEDDS_URI="file://$work/s.xml" ip netns exec "$tag-s" "$FSI_BIN/fsi-structure" "${common[@]}" > "$out/structure.log" 2>&1 & ps=$!
CYCLONEDDS_URI="file://$work/f.xml" ip netns exec "$tag-f" "$FSI_BIN/fsi-fluid" "${common[@]}" > "$out/fluid.log" 2>&1 & pf=$!
CYCLONEDDS_URI="file://$work/c.xml" ip netns exec "$tag-c" "$FSI_BIN/fsi-coupler" "${common[@]}" > "$out/coupler.log" 2>&1 & pc=$!
for p in $pc $ps $pf; do wait $p || { tail -n 5 "$out"/*.log; fail "a process failed on the test network"; }; done
run "$FSI_SOURCE/cases/prescribed_opening" --out "$work/lo" --set time.end=0.005 > "$work/lo.txt" 2>&1 \
  || { cat "$work/lo.txt"; fail "loopback run failed"; }
[ "$(rows "$work/lo/history.csv")" -eq 50 ] || fail "the loopback run wrote $(rows "$work/lo/history.csv") windows, 50 expected"
same_history "$work/lo/history.csv" "$out/history.csv" "three hosts" || fail "the three-host run differs from the loopback run"
pass "three hosts in network namespaces: history equals the loopback run"
echo "$checks passed, 0 failed"
