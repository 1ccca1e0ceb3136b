#!/bin/sh
# with-display.sh STATE_DIR COMMAND...: run COMMAND with DISPLAY set to the
# Xvfb of the CTest fixture (see xvfb-start.sh). Without a running fixture
# (as during test discovery, which opens no window) DISPLAY is left as it is.
state=$1
shift
if [ -s "$state/display" ]; then
  DISPLAY=":$(cat "$state/display")"
  export DISPLAY
fi
exec "$@"
