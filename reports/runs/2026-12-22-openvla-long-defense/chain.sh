cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
dvc repro finetune_openvla@long || echo "FAIL finetune long"
echo "finetune long done $(date -u +%T)"
dvc repro random_patch@openvla-long attack@openvla-long evaluate@openvla-long evaluate_edpa@openvla-long || echo "FAIL long"
echo "long core done $(date -u +%T)"
for s in spatial object long goal; do
  dvc repro evaluate_defended@openvla-$s || echo "FAIL defense $s"
  echo "defense $s done $(date -u +%T)"
done
dvc repro evaluate_transfer_data@openvla-long evaluate_baseline@uada-long evaluate_baseline@upa-long evaluate_baseline@uada-goal evaluate_baseline@upa-goal || echo "FAIL baselines"
echo "baselines done $(date -u +%T)"
echo "all done $(date -u +%T)"
