# Paired comparisons (exact McNemar) behind summary.md; run from the repository root.
cmp() { echo "$1 vs $2: $(.venv/bin/edpa compare reports/eval/$1.episodes.json reports/eval/$2.episodes.json | tail -1)"; }
for s in object goal long; do
  cmp pi0-$s-random pi0-$s-transfer_data; cmp pi0-$s-clean pi0-$s-transfer_data
done
for s in spatial object goal long; do
  for c in clean random edpa; do cmp pi0-$s-$c pi0-$s-$c-defended; done
  cmp pi0-$s-edpa-defended pi0-$s-edpa-adaptive
done
for a in 0.0 0.2 0.5 1.0; do cmp pi0-spatial-edpa pi0-spatial-edpa-alpha1-$a; done
for f in openvla_oft openvla; do for a in 0.0 0.2 0.5 1.0; do cmp $f-spatial-edpa $f-spatial-edpa-alpha1-$a; done; done
for a in 0.02 0.04 0.08 0.1; do cmp pi0-spatial-edpa pi0-spatial-edpa-area-$a; cmp openvla-spatial-edpa openvla-spatial-edpa-area-$a; done
# Pooled over the four suites: the per-suite discordant counts above summed, exact two-sided binomial test.
python3 -c "
from math import comb
p = lambda b, c: min(1, 2 * sum(comb(b + c, i) for i in range(min(b, c) + 1)) / 2 ** (b + c))
print('EDPA undefended/defended 28/3', p(28, 3)); print('clean 7/16', p(7, 16)); print('adaptive vs undefended EDPA 27/4', p(27, 4))"
