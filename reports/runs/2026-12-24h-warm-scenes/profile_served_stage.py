import sys; sys.path.insert(0, "stages")
import _stage_server; _stage_server.hand_over(__name__)
import cProfile, pstats, runpy, time
t = time.perf_counter()
sys.argv = sys.argv[1:]
prof = cProfile.Profile()
try:
    prof.runcall(runpy.run_path, sys.argv[0], run_name="__main__")
except SystemExit:
    pass
print(f"stage took {time.perf_counter() - t:.2f}", file=sys.stderr)
pstats.Stats(prof, stream=sys.stderr).sort_stats("cumtime").print_stats(45)
