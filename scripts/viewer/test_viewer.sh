#!/usr/bin/env bash
# Issue 13: the replay page works in a real browser.
#   scripts/viewer/test_viewer.sh M2M_BINARY
# Records a small run (tests/viewer/tiny.yaml), writes its page with `m2m replay`, opens
# PAGE.html#t=TICK in headless Chromium twice (a screenshot, and --dump-dom with the page's test
# record), and checks with check_pixels.py: robot colours at the cells the replay holds for that
# tick, station and storage colours and item colours where the map has them, the same decoded cells
# as the C++ reader's, no script errors (the page's error sink and Chromium's console log), and
# that playback started from the URL (#play=1) moves on.
# Exit: 0 pass, 1 fail, 77 Chromium unavailable (ctest's SKIP_RETURN_CODE).
set -euo pipefail

root="$(cd "$(dirname "$(realpath "${BASH_SOURCE[0]}")")/../.." && pwd)"
m2m="$(realpath "${1:?usage: test_viewer.sh M2M_BINARY}")"
tick="${M2M_VIEWER_TEST_TICK:-97}"
say() { echo "test_viewer: $*" >&2; }
skip() { say "SKIP: $*"; exit 77; }
fail() { say "FAIL: $*"; exit 1; }

browser=""
find_browser() {
  local b
  for b in chromium chromium-browser; do
    if command -v "$b" >/dev/null; then browser="$b"; return 0; fi
  done
  return 1
}
if ! find_browser; then
  [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null || skip "no chromium and cannot install it"
  say "installing chromium"
  apt_install() {
    timeout 600 env DEBIAN_FRONTEND=noninteractive \
      apt-get install -y -qq --no-install-recommends chromium >/dev/null
  }
  apt_install || { timeout 300 apt-get update -qq && apt_install; } || skip "apt-get install chromium failed"
  find_browser || skip "chromium installed but not on PATH"
fi
command -v python3 >/dev/null || skip "python3 missing"

tmp="$(mktemp -d "${TMPDIR:-/tmp}/m2m-viewer.XXXXXX")"
trap '[[ -n "${M2M_VIEWER_KEEP:-}" ]] || rm -rf "$tmp"' EXIT
cd "$tmp"

"$m2m" run "$root/tests/viewer/tiny.yaml" -o run.json --record rec --quiet >run.log 2>&1 ||
  fail "m2m run --record failed: $(tail -n 3 run.log)"
replay="$(ls rec/*.m2mr)"
"$m2m" replay "$replay" -o page.html 2>/dev/null || fail "m2m replay failed"
"$m2m" replay "$replay" --at "$tick" >state.json || fail "m2m replay --at failed"
"$m2m" map restricted --grid >grid.txt

chrome() {
  timeout 120 "$browser" --headless --no-sandbox --disable-gpu --disable-quic --no-first-run \
    --disable-background-networking --disable-component-update --disable-sync \
    --force-device-scale-factor=1 --window-size=1200,800 --hide-scrollbars \
    --user-data-dir="$(mktemp -d "$tmp/profile.XXXXXX")" "$@"
}
chrome --enable-logging=stderr --v=0 --screenshot="$tmp/shot.png" \
  "file://$tmp/page.html#t=$tick&test=1" \
  2>console.log >/dev/null || fail "chromium --screenshot failed: $(tail -n 3 console.log)"
[[ -s shot.png ]] || fail "chromium wrote no screenshot"
chrome --enable-logging=stderr --v=0 --dump-dom "file://$tmp/page.html#t=$tick&test=1" \
  >dom.html 2>>console.log || fail "chromium --dump-dom failed: $(tail -n 3 console.log)"
# Playback: started from the URL, it must have moved on within a few seconds of virtual time.
# Headless Chromium does not always run animation frames within a short virtual-time budget on a
# loaded machine (seen once in a clean-clone run), so the budget doubles, up to three tries.
played=""
for budget in 3000 6000 12000; do
  chrome --enable-logging=stderr --v=0 --virtual-time-budget="$budget" --dump-dom \
    "file://$tmp/page.html#t=0&test=1&play=1&speed=100" >played.html 2>>console.log ||
    fail "chromium --dump-dom (playing) failed: $(tail -n 3 console.log)"
  played="$(sed -n 's/.*<pre id="m2m-played">\([0-9]*\)<.*/\1/p' played.html)"
  [[ -n "$played" && "$played" -gt 0 ]] && break
done
[[ -n "$played" && "$played" -gt 0 ]] || fail "the page did not play (shown tick '${played}')"
say "played from tick 0 to tick $played"
# Chromium logs the page's console messages and uncaught exceptions as CONSOLE lines.
if grep -E 'CONSOLE.*(Uncaught|[Ee]rror)|Uncaught ' console.log; then
  fail "JavaScript errors on the console"
fi
python3 "$root/scripts/viewer/check_pixels.py" shot.png dom.html state.json grid.txt ||
  fail "the screenshot does not show the replay's tick $tick"
say "pass ($("$browser" --version 2>/dev/null | head -n 1))"
