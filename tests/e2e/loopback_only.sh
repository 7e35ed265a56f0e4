#!/usr/bin/env bash
# With the project's Cyclone configuration a run sends nothing on any interface but lo: the
# whole run happens in a network namespace that also has a second, addressed interface (a veth
# link to a peer namespace), whose transmit counter must not move.
source "$(dirname "$0")/lib.sh"
[ "$(id -u)" -eq 0 ] || fail "needs root to create network namespaces"
ns="fsi$$-host"
peer="fsi$$-peer"
cleanup() {
  ip netns del "$ns" 2> /dev/null || true
  ip netns del "$peer" 2> /dev/null || true
  rm -rf "$work"
}
trap cleanup EXIT
ip netns add "$ns"
ip netns add "$peer"
for n in "$ns" "$peer"; do
  ip netns exec "$n" sysctl -qw net.ipv6.conf.all.disable_ipv6=1 net.ipv6.conf.default.disable_ipv6=1
  ip -n "$n" link set lo up
done
net="10.214.$(( $$ % 250 ))"
ip link add eth0 netns "$ns" type veth peer name eth0 netns "$peer"
ip -n "$ns" addr add "$net.1/24" dev eth0
ip -n "$peer" addr add "$net.2/24" dev eth0
ip -n "$ns" link set eth0 up
ip -n "$peer" link set eth0 up
sleep 0.5
tx() { ip netns exec "$ns" cat /sys/class/net/eth0/statistics/tx_packets; }
before=$(tx)
ip netns exec "$ns" env -u CYCLONEDDS_URI "$FSI_BIN/fsi-run" "$FSI_SOURCE/cases/prescribed_opening" \
  --out "$work/out" --set time.end=0.01 > "$work/run.txt" 2>&1 || { cat "$work/run.txt"; fail "the run failed"; }
after=$(tx)
[ "$after" -eq "$before" ] || fail "$((after - before)) packets left through eth0 ($net.1) during the run"
[ "$(($(wc -l < "$work/out/history.csv") - 1))" -eq 100 ] || fail "the run did not complete"
pass "100 windows over DDS, 0 packets on the non-loopback interface"
echo "$checks passed, 0 failed"
