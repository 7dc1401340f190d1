set -e
cd /work/spatial
export PYTHONPATH=/work/main
P=/work/pi030/params.yaml; R=/work/pi030/reports
for m in random edpa; do
/work/main/.venv/bin/python /work/main/stages/evaluate.py pi0 spatial --condition $m --patch patches/$m-pi0-spatial.safetensors --name pi0-spatial-$m-30-episodes --params $P --models models --metrics-dir $R/metrics/eval --episodes-dir $R/eval
done
