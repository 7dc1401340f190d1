# Paired comparisons (exact McNemar on the same 30 seeded episodes) of chain8's cells; writes paired.txt.
cd "$(dirname "$0")/results"
EDPA=/work/main/.venv/bin/edpa
cmp() { echo "$1 vs $2: $($EDPA compare $1.episodes.json $2.episodes.json)"; }
{
for k in k1 k4; do
  cmp $k/openvla-long-clean-defended undefended/openvla-long-clean
  cmp $k/openvla-long-random-defended undefended/openvla-long-random
  cmp $k/openvla-long-edpa-defended undefended/openvla-long-edpa
  cmp $k/openvla-long-edpa-adaptive undefended/openvla-long-edpa
  cmp $k/openvla-long-edpa-defended $k/openvla-long-clean-defended
done
for c in clean-defended random-defended edpa-defended edpa-adaptive; do
  cmp k4/openvla-long-$c k1/openvla-long-$c
done
cmp undefended/openvla-long-edpa undefended/openvla-long-random
cmp undefended/openvla-long-edpa undefended/openvla-long-clean
} | sed "s#$PWD/##g" | tee ../paired.txt
