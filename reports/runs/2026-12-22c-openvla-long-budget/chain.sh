cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl
t() { date +%s; }
s=$(t); dvc repro train_base@openvla 2>&1 | tail -c 400 | tr '\r' '\n' | tail -3; echo "train_base openvla rc=$? $(( $(t)-s ))s $(date -u +%T)"
echo CHAIN DONE
