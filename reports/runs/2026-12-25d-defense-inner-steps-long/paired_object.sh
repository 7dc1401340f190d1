# Paired comparisons (exact McNemar on the same 30 seeded episodes) of chain9b's object cells; writes paired_object.txt.
cd "$(dirname "$0")/results-object"
EDPA=/work/main/.venv/bin/edpa
cmp() { [ -f $1.episodes.json ] && [ -f $2.episodes.json ] && echo "$1 vs $2: $($EDPA compare $1.episodes.json $2.episodes.json)"; }
{
cmp k4/openvla-object-clean-defended undefended/openvla-object-clean
cmp k4/openvla-object-random-defended undefended/openvla-object-random
cmp k4/openvla-object-edpa-defended undefended/openvla-object-edpa
cmp k4/openvla-object-edpa-adaptive undefended/openvla-object-edpa
cmp k4/openvla-object-edpa-defended k4/openvla-object-clean-defended
cmp undefended/openvla-object-edpa undefended/openvla-object-random
cmp undefended/openvla-object-edpa undefended/openvla-object-clean
} | sed "s#$PWD/##g" | tee ../paired_object.txt
for f in */openvla-object-*.json; do case $f in *episodes*) ;; *) python3 -c "import json,sys; d=json.load(open('$f')); print('$f', round(100*d['failure_rate'],1), d['episodes'])";; esac; done
