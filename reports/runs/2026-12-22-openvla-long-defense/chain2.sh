cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
# long's victim solves 1 of 30 clean episodes, so its defense cell says little: run goal's defense before long's.
until grep -aq "defense object done" /tmp/runs/s34/chain.log; do sleep 5; done
pid=$(pgrep -f "bash /tmp/runs/s34/chain.sh" | head -1)
[ -n "$pid" ] && kill -TERM -- -"$pid"; sleep 20; pkill -f "dvc repro evaluate_defended@openvla-long"; sleep 10
echo "chain stopped before long's defense $(date -u +%T)"
for s in goal long; do
  dvc repro evaluate_defended@openvla-$s || echo "FAIL defense $s"
  echo "defense $s done $(date -u +%T)"
done
echo "all done $(date -u +%T)"
