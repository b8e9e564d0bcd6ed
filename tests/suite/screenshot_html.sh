#!/usr/bin/env bash
# Opens an HTML page from disk in headless Chromium, screenshots it, and checks the picture shows
# something: more than MIN_COLOURS colours (default 10; ImageMagick counts them), not a blank or
# one-colour page. Usage: screenshot_html.sh PAGE.html[#FRAGMENT] OUT.png [MIN_COLOURS]
# (a fragment such as #outcome=Fail sets the page's filters).
# Exits 0 when it does, 1 with one line saying why when not.
set -uo pipefail
if [ $# -lt 2 ] || [ $# -gt 3 ]; then
  echo "usage: screenshot_html.sh PAGE.html OUT.png [MIN_COLOURS]" >&2
  exit 2
fi
page=${1%%#*} out=$2 least=${3:-10}
fragment=""
[ "$page" != "$1" ] && fragment="#${1#*#}"
if ! command -v chromium >/dev/null; then
  echo "screenshot_html.sh: chromium is not installed (scripts/setup.sh installs it)"
  exit 1
fi
if [ ! -f "$page" ]; then
  echo "screenshot_html.sh: $page: no such page"
  exit 1
fi
profile=$(mktemp -d)
trap 'rm -rf "$profile"' EXIT
rm -f "$out"
# A fresh profile and no background traffic: the page must render from disk alone.
timeout 90 chromium --headless --no-sandbox --disable-gpu --no-first-run \
  --disable-background-networking --disable-component-update --disable-sync \
  --user-data-dir="$profile" --window-size=1200,900 --screenshot="$out" \
  "file://$(realpath "$page")$fragment" >"$profile/log" 2>&1
rc=$?
if [ ! -s "$out" ]; then
  echo "screenshot_html.sh: chromium wrote no screenshot (exit $rc): $(tail -c 300 "$profile/log")"
  exit 1
fi
colours=$(identify -format %k "$out" 2>/dev/null)
if [ -z "$colours" ] || [ "$colours" -le "$least" ]; then
  echo "screenshot_html.sh: $out has ${colours:-no} colours, not more than $least: the page shows nothing"
  exit 1
fi
echo "screenshot_html.sh: $out: $colours colours"
