"""Exit 1 if a stage's outputs in the working dvc.lock differ from HEAD's (prints both)."""
import subprocess, sys, yaml

stage = sys.argv[1]
head = yaml.safe_load(subprocess.run(["git", "show", "HEAD:dvc.lock"], capture_output=True, text=True, check=True).stdout)
work = yaml.safe_load(open("dvc.lock"))
outs = lambda d: {o["path"]: o.get("md5") for o in d["stages"][stage].get("outs", [])}
a, b = outs(head), outs(work)
same = True
for path in a:
    flag = "same" if a[path] == b.get(path) else "DIFF"
    same &= a[path] == b.get(path)
    print(f"  {flag} {path} lock={a[path]} here={b.get(path)}")
sys.exit(0 if same else 1)
