cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
# Wait for chain.sh to finish goal, then stop it before it starts long (long runs last, after the cheap cells).
until grep -aq "eval goal done" /tmp/runs/s33/chain.log; do sleep 5; done
pid=$(pgrep -f "bash /tmp/runs/s33/chain.sh" | head -1)
[ -n "$pid" ] && kill -TERM -- -"$pid"; sleep 20; pkill -f "dvc repro finetune_openvla@long"; sleep 5
echo "chain stopped before long $(date -u +%T)"
dvc repro evaluate_transfer_data@openvla-object evaluate_transfer_data@openvla-goal || echo "FAIL transfer"
echo "transfer done $(date -u +%T)"
for s in spatial object goal; do
  dvc repro evaluate_baseline@uada-$s evaluate_baseline@upa-$s || echo "FAIL baselines $s"
  echo "baselines $s done $(date -u +%T)"
done
dvc repro finetune_openvla@long || echo "FAIL finetune long"
echo "finetune long done $(date -u +%T)"
dvc repro random_patch@openvla-long attack@openvla-long evaluate@openvla-long evaluate_edpa@openvla-long evaluate_transfer_data@openvla-long evaluate_baseline@uada-long evaluate_baseline@upa-long || echo "FAIL long"
echo "long done $(date -u +%T)"
for s in spatial object goal long; do
  dvc repro evaluate_defended@openvla-$s evaluate_defended_baseline@uada-$s evaluate_defended_baseline@upa-$s || echo "FAIL defense $s"
  echo "defense $s done $(date -u +%T)"
done
echo "all done $(date -u +%T)"
