#!/usr/bin/env bash
# The replay page of the recorded real-kernel game in headless Chromium, and rcrs-replay's refusal of a
# damaged log. Usage: run_browser_test.sh RCRS_REPLAY DATA_DIR WORK_DIR. Exit 77 = skipped (says why).
set -euo pipefail
replay=$1 data=$2 work=$3
here=$(cd "$(dirname "$0")" && pwd)
chromium=${CHROMIUM:-/usr/bin/chromium}
if ! command -v node >/dev/null; then echo "SKIP: node is not installed"; exit 77; fi
if [[ ! -x $chromium ]]; then echo "SKIP: no Chromium at $chromium (scripts/setup installs it; or set CHROMIUM)"; exit 77; fi
if [[ ! -d $here/node_modules/puppeteer-core ]]; then
  echo "SKIP: puppeteer-core is not installed: run 'npm ci' in $here"; exit 77
fi
game=$data/test-map-fires
mkdir -p "$work"
step=50
"$replay" --kernel-log "$game/rescue.log.7z" --decisions "$game/decisions.jsonl" --out "$work/game.html" \
  --print-burning $step | tee "$work/replay.out"
expected=$(sed -n "s/^burning at step $step://p" "$work/replay.out")
node "$here/page_test.js" "$work/game.html" "$chromium" $step "$expected" "$work/screenshot.png"

# A truncated log: exit 2, the file named, and no page.
head -c 60000 "$game/rescue.log.7z" > "$work/truncated.log.7z"
rm -f "$work/truncated.html"
set +e
"$replay" --kernel-log "$work/truncated.log.7z" --out "$work/truncated.html" 2> "$work/truncated.err"
code=$?
set -e
cat "$work/truncated.err"
if [[ $code -ne 2 ]] || ! grep -q "truncated.log.7z" "$work/truncated.err" || [[ -e $work/truncated.html ]]; then
  echo "FAIL a truncated log must give exit 2 naming the file and no page (exit $code)"; exit 1
fi
echo "ok   a truncated log gives exit 2 naming the file, and no page"
