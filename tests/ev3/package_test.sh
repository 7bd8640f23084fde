#!/usr/bin/env bash
# cpack: the armel .deb of forager-ev3 (for dpkg -i on ev3dev) holds the
# static ARM binary, stripped, and depends on nothing; the host .deb holds
# forager. Both are built into a temporary folder, not the build trees.
#   package_test.sh EV3_BUILD_DIR CAPTURED_NODES HOST_BUILD_DIR
source "$(dirname "$0")/common.sh"
host_dir=$3

cpack --config "$ev3_dir/CPackConfig.cmake" -B "$tmp/ev3" >"$tmp/out" 2>"$tmp/err" || fail "cpack (armel) failed"
deb=$(ls "$tmp"/ev3/forager-ev3_*_armel.deb 2>/dev/null | head -n 1)
[ -f "$deb" ] || fail "no forager-ev3_*_armel.deb: $(ls "$tmp/ev3")"
[ "$(dpkg-deb -f "$deb" Package)" = forager-ev3 ] || fail "package name"
[ "$(dpkg-deb -f "$deb" Architecture)" = armel ] || fail "architecture $(dpkg-deb -f "$deb" Architecture), want armel"
[ -z "$(dpkg-deb -f "$deb" Depends)" ] || fail "a static binary depends on $(dpkg-deb -f "$deb" Depends)"
dpkg-deb -c "$deb" | grep -q ' \./usr/bin/forager-ev3$' || fail "no /usr/bin/forager-ev3 in the package"
dpkg-deb -c "$deb" | grep -q ' \./usr/share/doc/forager-ev3/forager-ev3.conf.example$' || fail "no example config"
dpkg-deb -x "$deb" "$tmp/root"
info=$(file -b "$tmp/root/usr/bin/forager-ev3")
case "$info" in
  *"ARM, EABI5"*"statically linked"*stripped*) ;;
  *) fail "packaged binary: $info" ;;
esac
case "$info" in *"not stripped"*) fail "packaged binary not stripped" ;; esac
qemu-arm -cpu arm926 "$tmp/root/usr/bin/forager-ev3" --help >/dev/null || fail "packaged binary does not run"

cpack --config "$host_dir/CPackConfig.cmake" -B "$tmp/host" >"$tmp/out" 2>"$tmp/err" || fail "cpack (host) failed"
hdeb=$(ls "$tmp"/host/forager_*.deb 2>/dev/null | head -n 1)
[ -f "$hdeb" ] || fail "no host forager_*.deb: $(ls "$tmp/host")"
[ "$(dpkg-deb -f "$hdeb" Architecture)" = "$(dpkg --print-architecture)" ] || fail "host package architecture"
dpkg-deb -c "$hdeb" | grep -q ' \./usr/bin/forager$' || fail "no /usr/bin/forager in the host package"
echo "ok: $(basename "$deb") and $(basename "$hdeb")"
