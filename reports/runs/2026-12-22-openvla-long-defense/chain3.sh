cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
t() { date +%s; }
# After goal's defense: instead of long's (its victim fails 29 / 30 clean episodes), try eq. 5's clean weight alpha2 = 0.8
# on spatial, where the default alpha2 = 0.5 raised the clean FR 13.3 -> 36.7%.
until grep -aq "defense goal done" /tmp/runs/s34/chain2.log; do sleep 5; done
pid=$(pgrep -f "bash /tmp/runs/s34/chain2.sh" | head -1)
[ -n "$pid" ] && kill -TERM -- -"$pid"; sleep 20; pkill -f "dvc repro evaluate_defended@openvla-long"; sleep 10
echo "chain2 stopped before long's defense $(date -u +%T)"
D=/tmp/runs/s34/a08
mkdir -p $D/models/victims && cp -r models/victims/openvla-spatial $D/models/victims/
s=$(t); python stages/defend.py openvla spatial --params $D/params.yaml --demos data/demos --models $D/models --plots-dir $D/plots/defense --metrics-dir $D/metrics/defense --patches $D/patches --attack-plots-dir $D/plots/attack --attack-metrics-dir $D/metrics/attack 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "a08 defend rc=$? $(( $(t)-s ))s"
ENC=$D/models/defended/openvla-spatial/encoder.safetensors
s=$(t); python stages/evaluate.py openvla spatial --cell def-clean:clean:encoder=$ENC --cell def-edpa:edpa:patch=patches/edpa-openvla-spatial.safetensors:encoder=$ENC --cell def-random:random:patch=patches/random-openvla-spatial.safetensors:encoder=$ENC --metrics-dir $D/metrics/eval --episodes-dir $D/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "a08 eval rc=$? $(( $(t)-s ))s"
echo CHAIN3 DONE; date
