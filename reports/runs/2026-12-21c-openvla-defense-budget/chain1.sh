cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
R=/tmp/runs/s32; t() { date +%s; }
V=/tmp/runs/s30/exp4; P3=/tmp/runs/s30/exp3/params.yaml
for d in dA dB; do
D=$R/$d
mkdir -p $D/models/victims && cp -r $V/models/victims/openvla-spatial $D/models/victims/
s=$(t); python stages/defend.py openvla spatial --params $D/params.yaml --demos data/demos --models $D/models --plots-dir $D/plots/defense --metrics-dir $D/metrics/defense --patches $D/patches --attack-plots-dir $D/plots/attack --attack-metrics-dir $D/metrics/attack 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "$d defend rc=$? $(( $(t)-s ))s"
ENC=$D/models/defended/openvla-spatial/encoder.safetensors
s=$(t); python stages/evaluate.py openvla spatial --cell def-clean:clean:encoder=$ENC --cell def-random:random:patch=$V/patches/random-openvla-spatial.safetensors:encoder=$ENC --cell def-edpa:edpa:patch=$V/patches/edpa-openvla-spatial.safetensors:encoder=$ENC --params $P3 --models $V/models --metrics-dir $D/metrics/eval --episodes-dir $D/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "$d eval rc=$? $(( $(t)-s ))s"
done
echo CHAIN1 DONE; date
