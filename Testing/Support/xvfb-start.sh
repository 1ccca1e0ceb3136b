#!/bin/sh
# CTest fixture: start one Xvfb for the whole test run and record its display
# in $1/display. Xvfb picks a free display itself (-displayfd), so runs in
# parallel build trees do not collide.
set -eu
state=$1
mkdir -p "$state"
if [ -f "$state/pid" ]; then
  kill "$(cat "$state/pid")" 2>/dev/null || true
fi
rm -f "$state/display" "$state/display.tmp" "$state/pid"
command -v Xvfb >/dev/null || { echo "Xvfb not found: apt-get install xvfb" >&2; exit 1; }
# Output goes to files, not to CTest's pipes, or CTest would wait for Xvfb.
Xvfb -displayfd 3 -screen 0 1920x1080x24 -nolisten tcp -noreset \
  3>"$state/display.tmp" >"$state/xvfb.log" 2>&1 </dev/null &
echo $! >"$state/pid"
i=0
while [ ! -s "$state/display.tmp" ]; do
  i=$((i + 1))
  if [ $i -gt 100 ] || ! kill -0 "$(cat "$state/pid")" 2>/dev/null; then
    echo "Xvfb did not start; its log:" >&2
    cat "$state/xvfb.log" >&2
    exit 1
  fi
  sleep 0.1
done
mv "$state/display.tmp" "$state/display"
echo "Xvfb running on :$(cat "$state/display") (pid $(cat "$state/pid"))"
