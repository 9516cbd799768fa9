#!/usr/bin/env bash
# Loads a page of the demo in headless Chromium: it must load with no console message
# (errors, uncaught exceptions) and give a screenshot of the map. Skips (exit 77) when
# Chromium is not installed.
set -u
page=$1
shot=$2
command -v chromium >/dev/null 2>&1 || { echo "chromium is not installed: skipped"; exit 77; }
[ -f "$page" ] || { echo "no page at $page"; exit 1; }
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
log="$profile/log.txt"
timeout 120 chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile/profile" --enable-logging=stderr --v=0 \
  --virtual-time-budget=3000 --window-size=1280,1000 --screenshot="$shot" \
  "file://$(realpath "$page")" 2>"$log"
if grep -q ":CONSOLE" "$log"; then
  echo "console messages while loading $page:"; grep ":CONSOLE" "$log"; exit 1
fi
size=$(stat -c %s "$shot" 2>/dev/null || echo 0)
if [ "$size" -lt 10000 ]; then echo "screenshot $shot missing or blank ($size bytes)"; exit 1; fi
echo "page loaded with no console message; screenshot $shot ($size bytes)"
