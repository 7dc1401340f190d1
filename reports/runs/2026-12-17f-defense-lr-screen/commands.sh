cd /work/main
for lr in 1.0e-4 3.0e-4 1.0e-3; do
  d=/work/exp_def/lr$lr; mkdir -p $d/m; ln -sfn /work/main/models/victims $d/m/victims
  .venv/bin/python stages/defend.py openvla spatial --params /work/exp_def/params-lr$lr.yaml --models $d/m \
     --plots-dir $d/plots --metrics-dir $d/metrics --patches $d/patches --attack-plots-dir $d/aplots --attack-metrics-dir $d/ametrics > $d/log 2>&1
done
# params-lr<LR>.yaml = params.yaml (commit 7890b12) with defense.lr: <LR>; nothing else changed.
# Then, from the repository root:
python benchmarks/patch_action_shift.py models/victims/openvla-spatial --suite spatial --threads 1 \
  --patches patches/edpa-openvla-spatial.safetensors patches/random-openvla-spatial.safetensors \
            patches/adaptive-openvla-spatial.safetensors \
  --encoders models/defended/openvla-spatial/encoder.safetensors \
             /work/exp_def/lr1.0e-4/m/defended/openvla-spatial/encoder.safetensors \
             /work/exp_def/lr3.0e-4/m/defended/openvla-spatial/encoder.safetensors \
             /work/exp_def/lr1.0e-3/m/defended/openvla-spatial/encoder.safetensors \
  --out reports/runs/2026-12-17f-defense-lr-screen/shift.json
