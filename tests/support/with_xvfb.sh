#!/usr/bin/env bash
# Runs a command on an X server of its own (Xvfb; Mesa's llvmpipe draws the GL): the viewer's
# window tests, one server a test. The server chooses a free display itself and reports it on
# -displayfd, so tests can run side by side; xvfb-run -a picks the number before the server
# starts and two of them started at once can race for it.
set -euo pipefail
dir=$(mktemp -d "${TMPDIR:-/tmp}/fb76-xvfb.XXXXXX")
Xvfb -displayfd 3 -screen 0 1280x1024x24 -nolisten tcp 3>"$dir/display" 2>"$dir/log" &
server=$!
trap 'kill "$server" 2>/dev/null; wait "$server" 2>/dev/null; rm -rf "$dir"' EXIT
# The server writes the display's number once it accepts clients.
for _ in $(seq 400); do
  [ -s "$dir/display" ] && break
  kill -0 "$server" 2>/dev/null || { echo "with_xvfb.sh: Xvfb did not start:" >&2; cat "$dir/log" >&2; exit 1; }
  sleep 0.05
done
[ -s "$dir/display" ] || { echo "with_xvfb.sh: Xvfb gave no display in 20 s" >&2; exit 1; }
DISPLAY=":$(head -n 1 "$dir/display")"
export DISPLAY
"$@"
