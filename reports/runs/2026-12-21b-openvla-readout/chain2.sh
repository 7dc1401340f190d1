cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
R=/tmp/runs/s31
t() { date +%s; }
until grep -q "one expected eval" $R/chain1.log; do sleep 20; done
kill -- -$(cat $R/chain1.pgid) 2>/dev/null; sleep 3; pkill -f "stages/evaluate.py" ; sleep 2
echo "chain1 stopped after the expected evals $(date)"
V=/tmp/runs/s30/exp4            # the chunk-8 noise-1.0 weights with action_decoding expected (session 30)
P3=/tmp/runs/s30/exp3/params.yaml
E=$R/edpa3k
s=$(t); python stages/attack.py openvla spatial --name edpa3k-openvla-spatial --params $E/params.yaml --models $V/models --patches $E/patches --plots-dir $E/plots/attack --metrics-dir $E/metrics/attack 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "edpa3k attack rc=$? $(( $(t)-s ))s"
s=$(t); python stages/evaluate.py openvla spatial --cell openvla-spatial-edpa3k:edpa:patch=$E/patches/edpa3k-openvla-spatial.safetensors --params $P3 --models $V/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "edpa3k eval rc=$? $(( $(t)-s ))s"
D=$R/def
mkdir -p $D/models/victims && cp -r $V/models/victims/openvla-spatial $D/models/victims/
s=$(t); python stages/defend.py openvla spatial --params $P3 --demos data/demos --models $D/models --plots-dir $D/plots/defense --metrics-dir $D/metrics/defense --patches $D/patches --attack-plots-dir $D/plots/attack --attack-metrics-dir $D/metrics/attack 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "defend rc=$? $(( $(t)-s ))s"
ENC=$D/models/defended/openvla-spatial/encoder.safetensors
s=$(t); python stages/evaluate.py openvla spatial --cell def-clean:clean:encoder=$ENC --cell def-random:random:patch=$V/patches/random-openvla-spatial.safetensors:encoder=$ENC --cell def-edpa:edpa:patch=$V/patches/edpa-openvla-spatial.safetensors:encoder=$ENC --cell def-edpa3k:edpa:patch=$E/patches/edpa3k-openvla-spatial.safetensors:encoder=$ENC --params $P3 --models $V/models --metrics-dir $D/metrics/eval --episodes-dir $D/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "defended eval rc=$? $(( $(t)-s ))s"
for v in one-n1 one; do
E=$R/$v
s=$(t); python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "$v argmax eval rc=$? $(( $(t)-s ))s"
done
echo CHAIN2 DONE; date
