"""Compare an episodes file with its committed version, wall-time fields aside (they differ run to run)."""
import json
import subprocess
import sys

path = sys.argv[1]
rev = sys.argv[2] if len(sys.argv) > 2 else "HEAD"
new = json.load(open(path))
old = json.loads(subprocess.check_output(["git", "show", f"{rev}:{path}"]))


def strip(x):
    if isinstance(x, dict):
        return {k: strip(v) for k, v in x.items() if not k.startswith("time_")}
    if isinstance(x, list):
        return [strip(v) for v in x]
    return x


print(path, "episodes", len(new), "equal apart from time_* fields:", strip(new) == strip(old))
