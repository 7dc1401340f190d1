# Session 18, from the repository root with the venv active.
dvc repro evaluate_defended@openvla-object
python benchmarks/patch_action_shift.py models/victims/openvla-object --suite object --threads 2 \
  --patches patches/edpa-openvla-object.safetensors patches/random-openvla-object.safetensors \
            patches/adaptive-openvla-object.safetensors \
  --encoders models/defended/openvla-object/encoder.safetensors \
  --out reports/runs/2026-12-17j-openvla-object-defense/shift.json
python reports/runs/2026-12-17-default-edpa/paired.py | grep -E "^victim|^openvla-object" \
  > reports/runs/2026-12-17j-openvla-object-defense/paired.txt
# goal and long: the defense and the offline screen only (no closed loop this session)
dvc repro defend@openvla-goal defend@openvla-long attack@openvla-long
for s in goal long; do
  python benchmarks/patch_action_shift.py models/victims/openvla-$s --suite $s --threads 2 \
    --patches patches/edpa-openvla-$s.safetensors patches/random-openvla-$s.safetensors patches/adaptive-openvla-$s.safetensors \
    --encoders models/defended/openvla-$s/encoder.safetensors --out reports/runs/2026-12-17j-openvla-object-defense/shift-$s.json
done
dvc repro evaluate_transfer_data@openvla-object   # spatial's EDPA patch on the object victim (30 episodes, 9.1 min)
dvc repro evaluate_transfer_data@openvla-goal     # the same on goal (30 episodes, 9.2 min)
