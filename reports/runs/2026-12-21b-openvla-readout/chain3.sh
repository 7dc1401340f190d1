cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
R=/tmp/runs/s31; t() { date +%s; }
V=/tmp/runs/s30/exp4; P3=/tmp/runs/s30/exp3/params.yaml; E=$R/wb
for m in uada upa; do
s=$(t); python stages/baseline.py $m spatial --name $m-openvla-spatial --params $P3 --models $V/models --patches $E/patches --plots-dir $E/plots/attack --metrics-dir $E/metrics/attack 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "$m attack rc=$? $(( $(t)-s ))s"
done
s=$(t); python stages/evaluate.py openvla spatial --cell openvla-spatial-uada:uada:patch=$E/patches/uada-openvla-spatial.safetensors --cell openvla-spatial-upa:upa:patch=$E/patches/upa-openvla-spatial.safetensors --params $P3 --models $V/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -2; echo "wb eval rc=$? $(( $(t)-s ))s"
echo CHAIN3 DONE; date
