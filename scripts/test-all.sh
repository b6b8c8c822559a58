#!/usr/bin/env bash
# `npm test`: every suite in order — type check, lint, the package's build, unit/
# property/CLI tests (Vitest), the package as installed, the API reference, browser
# tests (Playwright) — after setting up what a clean clone lacks.
# A failing suite does not stop the others. Exits non-zero if anything failed, and
# prints as its last line one total over all suites, `N passed, N failed[, N skipped]`:
# Vitest's and Playwright's tests are counted from their JSON reports, the type
# check and lint count as one test each, and a runner that dies without a report
# counts as one failure.
set -uo pipefail
cd "$(dirname "$0")/.."

REPORTS=test-results
VITEST_REPORT="$REPORTS/vitest.json"
CONSUMER_REPORT="$REPORTS/consumer.json"
# Where playwright.config.ts has its JSON reporter write.
PLAYWRIGHT_REPORT="$REPORTS/playwright.json"
CHROMIUM="${CHROMIUM_PATH:-/usr/bin/chromium}"

TOTAL_PASSED=0
TOTAL_FAILED=0
TOTAL_SKIPPED=0
SUMMARY=()

trap 'echo; echo "Interrupted."; exit 130' INT TERM

if [ -t 1 ]; then BOLD=$'\033[1m' PLAIN=$'\033[0m'; else BOLD='' PLAIN=''; fi
banner() {
  printf '\n%s=== %s ===%s\n' "$BOLD" "$1" "$PLAIN"
}

# record NAME PASSED FAILED SKIPPED SECONDS
record() {
  TOTAL_PASSED=$((TOTAL_PASSED + $2))
  TOTAL_FAILED=$((TOTAL_FAILED + $3))
  TOTAL_SKIPPED=$((TOTAL_SKIPPED + $4))
  local verdict=ok
  [ "$3" -gt 0 ] && verdict=FAILED
  SUMMARY+=("$(printf '  %-22s %-7s %4d passed, %d failed, %d skipped  (%ss)' "$1" "$verdict" "$2" "$3" "$4" "$5")")
}

closing_line() {
  banner "Summary"
  local line
  for line in "${SUMMARY[@]}"; do echo "$line"; done
  echo
  if [ "$TOTAL_SKIPPED" -gt 0 ]; then
    echo "$TOTAL_PASSED passed, $TOTAL_FAILED failed, $TOTAL_SKIPPED skipped"
  else
    echo "$TOTAL_PASSED passed, $TOTAL_FAILED failed"
  fi
}

# --- set-up ---------------------------------------------------------------

# npm ci when node_modules is missing or older than the lock file.
needs_install() {
  [ -f node_modules/.package-lock.json ] || return 0
  [ -d node_modules/.bin ] || return 0
  [ package-lock.json -nt node_modules/.package-lock.json ] && return 0
  return 1
}

if needs_install; then
  banner "Set-up: npm ci"
  start=$SECONDS
  # The lock lists every platform's optional packages, so npm ci installs cleanly.
  # Should a registry mirror still refuse it, its usage text stays out of sight and
  # npm install, which honours the lock for everything it can, does the job.
  log=$(mktemp)
  if npm ci --no-audit --no-fund >"$log" 2>&1; then
    grep -m1 '^added' "$log" || true
  else
    echo "npm ci refused the lock ($(grep -m1 -o 'Missing: [^ ]*' "$log" || echo "see $log")); trying npm install."
    npm install --no-audit --no-fund || install_failed=1
  fi
  rm -f "$log"
  if [ -n "${install_failed:-}" ]; then
    record "npm install" 0 1 0 $((SECONDS - start))
    closing_line
    exit 1
  fi
fi

if [ ! -x "$CHROMIUM" ]; then
  banner "Set-up: Debian chromium for the browser tests"
  SUDO=""
  if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null 2>&1; then SUDO="sudo"; fi
  # Failure here is not fatal: the browser suite then fails and is counted.
  $SUDO env DEBIAN_FRONTEND=noninteractive apt-get update -q &&
    $SUDO env DEBIAN_FRONTEND=noninteractive apt-get install -y -q chromium ||
    echo "Could not install chromium; the browser tests will fail."
fi

mkdir -p "$REPORTS"

# --- suites ---------------------------------------------------------------

# A suite that is one test: passed if the command exits 0.
run_single() {
  local name=$1
  shift
  banner "$name: $*"
  local start=$SECONDS
  if "$@"; then
    record "$name" 1 0 0 $((SECONDS - start))
  else
    record "$name" 0 1 0 $((SECONDS - start))
  fi
}

# Prints "PASSED FAILED SKIPPED" from a Vitest JSON report.
count_vitest() {
  node -e '
    const r = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8"));
    let failed = r.numFailedTests ?? 0;
    // A file that failed to load has no tests; it is a failure all the same.
    for (const f of r.testResults ?? []) {
      if (f.status === "failed" && (f.assertionResults ?? []).length === 0) failed++;
    }
    const skipped = (r.numPendingTests ?? 0) + (r.numTodoTests ?? 0);
    console.log(`${r.numPassedTests ?? 0} ${failed} ${skipped}`);
  ' "$1"
}

# Prints "PASSED FAILED SKIPPED" from a Playwright JSON report (flaky = passed on retry).
count_playwright() {
  node -e '
    const s = JSON.parse(require("fs").readFileSync(process.argv[1], "utf8")).stats ?? {};
    console.log(`${(s.expected ?? 0) + (s.flaky ?? 0)} ${s.unexpected ?? 0} ${s.skipped ?? 0}`);
  ' "$1"
}

# run_counted NAME REPORT COUNTER COMMAND...: tests counted from the report. A
# missing or unreadable report, or a failing exit with no failed test in it (an
# unhandled error, a crashed server), counts as one failure.
run_counted() {
  local name=$1 report=$2 counter=$3
  shift 3
  banner "$name: $*"
  rm -f "$report"
  local start=$SECONDS rc=0
  "$@" || rc=$?
  local elapsed=$((SECONDS - start)) counts passed=0 failed=0 skipped=0
  if [ -s "$report" ] && counts=$($counter "$report" 2>/dev/null); then
    read -r passed failed skipped <<<"$counts"
  else
    echo "$name: no report at $report (the runner exited with $rc); counted as 1 failed."
    failed=1
  fi
  if [ "$rc" -ne 0 ] && [ "$failed" -eq 0 ]; then
    echo "$name: the runner exited with $rc but reported no failed test; counted as 1 failed."
    failed=1
  fi
  record "$name" "$passed" "$failed" "$skipped" "$elapsed"
}

run_single "Type check" npm run --silent typecheck
run_single "Lint" npm run --silent lint
# lib/ and dist-player/, what the package ships: the CLI tests then run the built
# command, as users do (bin/energy-brushes.mjs runs the sources only when lib/ is stale).
run_single "Package build" npm run --silent build:lib
run_counted "Unit tests (Vitest)" "$VITEST_REPORT" count_vitest \
  npx vitest run --reporter=default --reporter=json --outputFile.json="$VITEST_REPORT"
# Packed, installed into a fresh project and used from there (test/consumer/).
run_counted "Installed package" "$CONSUMER_REPORT" count_vitest \
  npx vitest run -c vitest.consumer.config.ts --reporter=default --reporter=json \
  --outputFile.json="$CONSUMER_REPORT"
run_single "API reference" npm run --silent docs
run_counted "Browser tests" "$PLAYWRIGHT_REPORT" count_playwright \
  npx playwright test

closing_line
[ "$TOTAL_FAILED" -eq 0 ]
