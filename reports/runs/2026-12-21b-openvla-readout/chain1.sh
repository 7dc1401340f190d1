cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE
R=/tmp/runs/s31
t() { date +%s; }
E=$R/one
common="--params $E/params.yaml --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots/train"
s=$(t); python stages/train.py base openvla $common 2>&1 | tail -c 400 | tr '\r' '\n' | tail -3; echo "base rc=$? $(( $(t)-s ))s"
mkdir -p $R/one-n1/models/base && cp -r $E/models/base/openvla $R/one-n1/models/base/
python - <<PY
import json; p="$R/one-n1/models/base/openvla/config.json"; c=json.load(open(p)); c["config"]["previous_token_noise"]=1.0; json.dump(c,open(p,"w"),indent=2)
PY
for v in one-n1 one; do
E=$R/$v
common="--params $E/params.yaml --models $E/models --metrics-dir $E/metrics/train --plots-dir $E/plots/train"
s=$(t); python stages/train.py finetune openvla spatial $common 2>&1 | tail -c 400 | tr '\r' '\n' | tail -3; echo "$v ft rc=$? $(( $(t)-s ))s"
python stages/baseline.py random spatial --family openvla --name random-openvla-spatial --params $E/params.yaml --models $E/models --patches $E/patches --plots-dir $E/plots/attack --metrics-dir $E/metrics/attack 2>&1 | tail -c 200
done
for v in one-n1 one; do
E=$R/$v
# the expected readout is inference-only: a second model dir sharing the weights, config given the field
mkdir -p $R/$v-exp/models/victims && cp -r $E/models/victims/openvla-spatial $R/$v-exp/models/victims/
python - <<PY
import json; p="$R/$v-exp/models/victims/openvla-spatial/config.json"; c=json.load(open(p)); c["config"]["action_decoding"]="expected"; json.dump(c,open(p,"w"),indent=2)
PY
X=$R/$v-exp
s=$(t); python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --cell openvla-spatial-random:random:patch=$E/patches/random-openvla-spatial.safetensors --params $E/params.yaml --models $X/models --metrics-dir $X/metrics/eval --episodes-dir $X/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -3; echo "$v expected eval rc=$? $(( $(t)-s ))s"
done
for v in one-n1 one; do
E=$R/$v
s=$(t); python stages/evaluate.py openvla spatial --cell openvla-spatial-clean:clean --params $E/params.yaml --models $E/models --metrics-dir $E/metrics/eval --episodes-dir $E/eval 2>&1 | tail -c 300 | tr '\r' '\n' | tail -3; echo "$v argmax eval rc=$? $(( $(t)-s ))s"
done
echo CHAIN DONE; date
