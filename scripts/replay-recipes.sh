#!/usr/bin/env bash
# Replays every shipped recipe with two builds of wiremesh-cli and byte-compares
# the projects they write: a refactoring must leave every design identical.
# Usage: scripts/replay-recipes.sh OLD_CLI NEW_CLI   (e.g. a worktree's build and ours)
set -euo pipefail
cd "$(dirname "$0")/.."
old="$1" new="$2"
out="$(mktemp -d)"
trap 'rm -rf "$out"' EXIT
status=0
for recipe in data/recipes/*.json; do
  name="$(basename "$recipe" .json)"
  "$old" run "$recipe" -o "$out/$name.old.wmd" >/dev/null
  "$new" run "$recipe" -o "$out/$name.new.wmd" >/dev/null
  if cmp -s "$out/$name.old.wmd" "$out/$name.new.wmd"; then
    echo "identical  $name"
  else
    echo "DIFFERENT  $name"
    status=1
  fi
done
exit $status
