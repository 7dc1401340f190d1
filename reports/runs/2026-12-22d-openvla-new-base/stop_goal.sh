#!/usr/bin/env bash
# Session budget: stop the chain before goal's fine-tune (it would not finish before the session ends).
until grep -q "START evaluate@openvla-goal" /tmp/runs/s38/chain.log; do sleep 10; done
pg=$(ps -o pgid= -p $(pgrep -f "bash chain.sh" | head -1) | tr -d ' ')
kill -- -$pg
echo "$(date -u +%T) stopped the chain (pgid $pg) before goal"
