cd /work/main
export PATH=/work/main/.venv/bin:$PATH OMP_WAIT_POLICY=PASSIVE MUJOCO_GL=egl
t() { date +%s; }
s=$(t); dvc repro evaluate_edpa@openvla-long 2>&1 | tail -c 600 | tr '\r' '\n' | tail -4; echo "evaluate_edpa@openvla-long rc=$? $(( $(t)-s ))s $(date -u +%T)"
echo CHAIN3 DONE
