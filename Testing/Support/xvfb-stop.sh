#!/bin/sh
# CTest fixture cleanup: stop the Xvfb that xvfb-start.sh started.
state=$1
if [ -f "$state/pid" ]; then
  kill "$(cat "$state/pid")" 2>/dev/null || true
fi
rm -f "$state/pid" "$state/display"
