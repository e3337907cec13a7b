#!/usr/bin/env bash
# Re-solves every reference problem and stores its result.json as the golden summary.
# Only after checking that the changed values are right: the goldens are the regression oracle.
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${TRAJKIT:-build/apps/trajkit/trajkit}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
find problems -name '*.yaml' | sort | while read -r problem; do
  rel=${problem#problems/}
  golden="tests/golden/${rel%.yaml}.json"
  mkdir -p "$(dirname "$golden")"
  "$exe" solve "$problem" --quiet --no-plots --out "$tmp/out"
  cp "$tmp/out/result.json" "$golden"
  echo "$golden"
done
