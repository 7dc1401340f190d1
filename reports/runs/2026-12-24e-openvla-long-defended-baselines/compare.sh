# Paired comparisons (exact McNemar) behind summary.md; run from the repository root.
R=reports/runs/2026-12-24e-openvla-long-defended-baselines
cmp() { echo "$1 vs $2: $(.venv/bin/edpa compare $1 $2 | tail -1)"; }
# openvla long, defended baselines (through DVC) against the undefended ones.
for m in uada upa; do cmp reports/eval/openvla-long-$m.episodes.json reports/eval/openvla-long-$m-defended.episodes.json; done
# openvla_oft spatial, EDPA at T = 3,000 against T = 300 and against the random patch.
for c in edpa random; do cmp reports/eval/openvla_oft-spatial-$c.episodes.json $R/oft-spatial-T3000/eval/openvla_oft-spatial-edpa-T3000.episodes.json; done
# openvla object / spatial, the defense with the projector trained too, against encoder only and against no defense.
for s in object spatial goal; do
  [ -d $R/$s-encoder-projector/eval ] || continue
  for c in clean-defended edpa-defended edpa-adaptive; do
    cmp reports/eval/openvla-$s-$c.episodes.json $R/$s-encoder-projector/eval/openvla-$s-$c.episodes.json
  done
  cmp reports/eval/openvla-$s-edpa.episodes.json $R/$s-encoder-projector/eval/openvla-$s-edpa-defended.episodes.json
  cmp reports/eval/openvla-$s-clean.episodes.json $R/$s-encoder-projector/eval/openvla-$s-clean-defended.episodes.json
done
