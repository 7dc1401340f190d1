import time
from dvc.repo import Repo
r = Repo(".")
for i in range(3):
    t = time.perf_counter(); r.__dict__.pop("index", None); idx = r.index; n = len(idx.stages); print(f"index {time.perf_counter()-t:.2f}s stages={n}")
