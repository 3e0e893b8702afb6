#!/usr/bin/env bash
# `failurespot-cli experiment` past one process: --jobs gives the one-job results, --shard
# splits the cells, `experiment merge` rebuilds results.json byte for byte, and bad shard
# specs, missing, corrupt and mismatched cells are named. Usage: tst_cliexperimentshards.sh CLI
set -euo pipefail
cli="$1"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$cli" simulate --policy pi0 --rollouts 6 --feature-dim 16 --no-frames -o "$tmp/pi0.h5" >/dev/null 2>&1
args=(--data "$tmp/pi0.h5" --methods MLP,STAC,FailureSpot-MLP --seeds 2 --epochs 0.2 --no-figures)

for bad in 3/2 0/0 x/4; do
  if "$cli" experiment "${args[@]}" --shard "$bad" -o "$tmp/bad" 2>"$tmp/err"; then fail "--shard $bad was accepted"; fi
  grep -q "'$bad' is not a shard" "$tmp/err" || fail "--shard $bad: $(cat "$tmp/err")"
done
[ ! -e "$tmp/bad/experiment.json" ] || fail "a bad shard spec wrote into the output folder"

"$cli" experiment "${args[@]}" --jobs 1 -o "$tmp/single" >/dev/null 2>&1
"$cli" experiment "${args[@]}" --jobs 2 -o "$tmp/two" >/dev/null 2>&1
cmp "$tmp/single/results.json" "$tmp/two/results.json" || fail "--jobs 2 changed results.json"

"$cli" experiment "${args[@]}" --shard 1/2 -o "$tmp/s1" >"$tmp/out1" 2>&1
"$cli" experiment "${args[@]}" --shard 2/2 -o "$tmp/s2" >"$tmp/out2" 2>&1
grep -q "experiment merge" "$tmp/out1" || fail "a shard did not say how to build the results: $(cat "$tmp/out1")"
[ ! -e "$tmp/s1/results.json" ] || fail "a shard of two wrote results.json"

if "$cli" experiment merge "$tmp/s1" -o "$tmp/partial" 2>"$tmp/err"; then fail "merging one shard of two succeeded"; fi
grep -q "cells are missing" "$tmp/err" && grep -q "pi0/" "$tmp/err" || fail "missing cells not named: $(cat "$tmp/err")"

"$cli" experiment merge "$tmp/s1" "$tmp/s2" -o "$tmp/merged" --no-figures >"$tmp/out" 2>&1 || fail "merge: $(cat "$tmp/out")"
grep -q "merged 6 cells" "$tmp/out" || fail "merge output: $(cat "$tmp/out")"
cmp "$tmp/single/results.json" "$tmp/merged/results.json" || fail "the merged results.json differs from the single run's"

echo '{"applicable": tr' >"$tmp/merged/cells/pi0/stac/seed1.json"
if "$cli" experiment merge "$tmp/merged" -o "$tmp/merged" 2>"$tmp/err"; then fail "merge with a corrupt cell succeeded"; fi
grep -q "skipped corrupt cell .*pi0/stac/seed1.json" "$tmp/err" || fail "corrupt cell not named: $(cat "$tmp/err")"
"$cli" experiment "${args[@]}" -o "$tmp/merged" >/dev/null 2>"$tmp/err" || fail "rerun: $(cat "$tmp/err")"
grep -q "recomputed .*pi0/stac/seed1.json" "$tmp/err" || fail "the rerun did not name the recomputed cell: $(cat "$tmp/err")"
cmp "$tmp/single/results.json" "$tmp/merged/results.json" || fail "the recomputed cell changed results.json"

"$cli" experiment --data "$tmp/pi0.h5" --methods MLP,STAC,FailureSpot-MLP --seeds 1 --epochs 0.2 --no-figures -o "$tmp/one-seed" >/dev/null 2>&1
if "$cli" experiment merge "$tmp/single" "$tmp/one-seed" -o "$tmp/mixed" 2>"$tmp/err"; then fail "merged two configurations"; fi
grep -q "different configurations: seeds: 2 in .*single, 1 in .*one-seed" "$tmp/err" || fail "difference not named: $(cat "$tmp/err")"
if "$cli" experiment "${args[@]}" --epochs 0.4 -o "$tmp/single" 2>"$tmp/err"; then fail "reran another configuration into a folder"; fi
grep -q "another configuration (.*options.mlp_epochs: 6 in the folder, 12 now" "$tmp/err" || fail "rerun refusal: $(cat "$tmp/err")"
echo "PASS"
