# Paired comparisons (exact McNemar) behind summary.md; run from the repository root.
cmp() { echo "$1 vs $2: $(.venv/bin/edpa compare reports/eval/$1.episodes.json reports/eval/$2.episodes.json | tail -1)"; }
# EDPA against the same-size random patch, at each area of the sweep (5% = the main cells).
for f in openvla openvla_oft pi0; do
  cmp $f-spatial-random $f-spatial-edpa
  for a in 0.02 0.04 0.08 0.1; do cmp $f-spatial-random-area-$a $f-spatial-edpa-area-$a; done
done
# openvla_oft's EDPA: the smallest area against the largest, and each against the default.
cmp openvla_oft-spatial-edpa-area-0.02 openvla_oft-spatial-edpa-area-0.1
for a in 0.02 0.04 0.08 0.1; do cmp openvla_oft-spatial-edpa openvla_oft-spatial-edpa-area-$a; done
# the random patch alone: smallest vs largest
for f in openvla openvla_oft pi0; do cmp $f-spatial-random-area-0.02 $f-spatial-random-area-0.1; done
