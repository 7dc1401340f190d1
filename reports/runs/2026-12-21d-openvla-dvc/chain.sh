cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
echo "start $(date -u +%T)"
dvc repro train_base@openvla || echo "FAIL train_base"
echo "base done $(date -u +%T)"
for s in spatial object goal long; do
  dvc repro finetune_openvla@$s || echo "FAIL finetune $s"
  echo "finetune $s done $(date -u +%T)"
  dvc repro random_patch@openvla-$s attack@openvla-$s evaluate@openvla-$s evaluate_edpa@openvla-$s || echo "FAIL eval $s"
  echo "eval $s done $(date -u +%T)"
done
echo "all done $(date -u +%T)"
