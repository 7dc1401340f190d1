# Paired comparisons (exact McNemar on the same 30 seeded episodes) of chain7's cells; writes paired.txt.
cd "$(dirname "$0")/results"
EDPA=/work/main/.venv/bin/edpa
cmp() { echo "$1 vs $2: $($EDPA compare $1.episodes.json $2.episodes.json)"; }
{
for k in k1 k2 k4; do
  cmp $k/openvla-spatial-clean-defended undefended/openvla-spatial-clean
  cmp $k/openvla-spatial-random-defended undefended/openvla-spatial-random
  cmp $k/openvla-spatial-edpa-defended undefended/openvla-spatial-edpa
  cmp $k/openvla-spatial-edpa-adaptive undefended/openvla-spatial-edpa
  cmp $k/openvla-spatial-edpa-defended $k/openvla-spatial-clean-defended
done
for c in clean-defended random-defended edpa-defended edpa-adaptive; do
  cmp k4/openvla-spatial-$c k1/openvla-spatial-$c; cmp k2/openvla-spatial-$c k1/openvla-spatial-$c; cmp k4/openvla-spatial-$c k2/openvla-spatial-$c
done
cmp undefended/openvla-spatial-edpa undefended/openvla-spatial-random
cmp undefended/openvla-spatial-edpa undefended/openvla-spatial-clean
} | sed "s#$PWD/##g" | tee ../paired.txt
