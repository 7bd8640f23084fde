#!/usr/bin/env bash
# Issue 6's performance goals on the EV3's CPU: a controller tick far below
# 1% of the 20 ms period on a 300 MHz ARM9, under 4 MiB resident
# (bench/ev3/measure.sh --check; docs/ev3.md has the full figures).
source "$(dirname "$0")/common.sh"
"$here/../../bench/ev3/measure.sh" "$ev3_dir" "$captured" --check || fail "performance goals not met"
