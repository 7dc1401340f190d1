"""A stage server: runs stage scripts in processes forked from one that has already imported torch & co.

    python stages/_stage_server.py /tmp/edpa-stages.sock [--warm-scene libero_spatial:0 ...] &   # until SIGTERM
    EDPA_STAGE_SERVER=/tmp/edpa-stages.sock dvc repro

Why: every DVC stage is a new Python process, and importing torch and transformers costs ~5 s of it
(measured, `python -X importtime stages/evaluate.py --help`): most of a small stage's wall time, and ~7 of the
smoke pipeline's ~16 minutes (80 stages). A stage script's first statement, `_stage_server.hand_over(__name__)`,
sends its argv, working directory, environment and stdin/stdout/stderr to the server when
`EDPA_STAGE_SERVER` names one; the server forks, the child becomes the stage process (same cwd, environment,
`sys.path`, file descriptors) and runs the script as `__main__`; the exit status comes back and the client
exits with it. Signals the client gets (DVC's Ctrl-C) go to the child's process group; a client that dies
takes its child with it.

Only third-party packages are preloaded, never `edpa`: the child imports the project's code from its own
`sys.path`, so an edit to `edpa/` (or a `dvc exp run --temp` copy) is always what runs. A request whose
interpreter or import-time environment (thread counts, torch / Hugging Face settings, PYTHON* variables)
differs from the server's is refused and the stage runs in its own process, as it does when no server
answers. Opt-in: without `EDPA_STAGE_SERVER` nothing changes.
"""

from __future__ import annotations

import json
import os
import socket
import struct
import sys

from edpa.numeric_env import pin_openblas_kernel

# Every stage imports this module first, and so does the server: the kernels are pinned before numpy loads
# (stdlib only, the one piece of edpa a server holds).
pin_openblas_kernel()

SERVER_ENV = "EDPA_STAGE_SERVER"
CHILD_ENV = "EDPA_STAGE_SERVER_CHILD"
# Heavy third-party imports of the stages (not edpa's own code, see the module docstring).
PRELOAD = ("numpy", "yaml", "typer", "tqdm", "h5py", "safetensors.torch", "torch", "tokenizers",
           "transformers.modeling_utils", "transformers.models.llama.modeling_llama",
           "transformers.models.gemma.modeling_gemma", "transformers.models.dinov2.modeling_dinov2",
           "transformers.models.siglip.modeling_siglip", "transformers.tokenization_utils_fast")
# The simulator stack picks its GL backend when it is imported (robosuite reads MUJOCO_GL, PyOpenGL
# PYOPENGL_PLATFORM), and edpa.envs only sets its defaults when imported, in the child: so it is preloaded
# only when the server's environment names the backend, and a client must name the same one.
PRELOAD_SIMULATOR = ("mujoco", "robosuite", "libero.libero.envs", "libero.libero.benchmark")
SIMULATOR_ENV = ("MUJOCO_GL", "PYOPENGL_PLATFORM")
# Environment variables that the preloaded packages (or the interpreter) read when they are imported.
IMPORT_TIME_ENV_PREFIXES = ("OMP_", "MKL_", "KMP_", "OPENBLAS_", "TORCH", "PYTORCH_", "HF_", "TRANSFORMERS_",
                            "TOKENIZERS_", "CUDA_", "PYTHON", "MUJOCO_", "PYOPENGL_", "LIBERO_", "LP_")
IMPORT_TIME_ENV_EXEMPT = ("PYTHONPATH",)  # the child gets the client's sys.path; edpa is not preloaded
_HEADER = struct.Struct("!I")


def import_time_env(environ) -> dict[str, str]:
    return {k: v for k, v in environ.items()
            if k.startswith(IMPORT_TIME_ENV_PREFIXES) and k not in IMPORT_TIME_ENV_EXEMPT}


def warm_numba() -> None:
    """robosuite's controllers and transforms are numba kernels loaded from numba's disk cache on first call;
    the first call in a process also initialises numba itself (~0.5 s of every simulator stage). One call
    here does that once for every child."""
    import numpy as np
    from robosuite.utils import transform_utils

    transform_utils.mat2quat(np.eye(3))


def parse_scene(spec: str) -> tuple[str, int]:
    """`BENCHMARK:TASK` (LIBERO's names: `libero_spatial:0`, `libero_10:3`) -> (benchmark, task index); checked
    before anything is preloaded, so that a typo costs no seconds."""
    name, _, index = spec.partition(":")
    if not name or not index.isdigit():
        raise SystemExit(f"stage server: --warm-scene {spec!r}: expected BENCHMARK:TASK (e.g. libero_spatial:0)")
    return name, int(index)


def warm_scene_assets(scenes: list[tuple[str, int]]) -> None:
    """Build each LIBERO scene ((benchmark, task index), as `parse_scene` gives them) once, without a renderer,
    so that MuJoCo's asset cache holds its decoded textures and processed meshes and every child inherits the
    cache with the server's memory: a child's first build of such a scene then takes ~1 s instead of ~4 s, and
    its first reset ~1 s less (measured, spatial and object task 0: 4096 px textures decoded from PNG). The
    cache returns what a compile computes anyway: frames and rollouts do not change."""
    import contextlib
    import io

    import mujoco
    import numpy as np
    from libero.libero import benchmark
    from libero.libero.envs.env_wrapper import ControlEnv

    benchmarks = benchmark.get_benchmark_dict()
    bddl_files = []
    for name, index in scenes:
        spec = f"{name}:{index}"
        if name not in benchmarks:
            raise SystemExit(f"stage server: --warm-scene {spec!r}: unknown LIBERO benchmark {name!r}; allowed: "
                             f"{', '.join(sorted(benchmarks))}")
        with contextlib.redirect_stdout(io.StringIO()):  # the benchmark prints an [info] line
            suite = benchmarks[name]()
        if index >= suite.get_num_tasks():
            raise SystemExit(f"stage server: --warm-scene {spec!r}: {name} has tasks "
                             f"0..{suite.get_num_tasks() - 1}")
        bddl_files.append(suite.get_task_bddl_file_path(index))
    cache = mujoco.mj_getCache()
    # Room for every scene's assets (a LIBERO scene's are ~250 MB; MuJoCo's default capacity is 512 MiB).
    mujoco.mj_setCacheCapacity(cache, max(mujoco.mj_getCacheCapacity(cache), 300_000_000 * len(bddl_files)))
    state = np.random.get_state()  # LIBERO places the objects with numpy's global generator on construction
    for bddl in bddl_files:
        with contextlib.redirect_stdout(io.StringIO()):
            env = ControlEnv(bddl_file_name=bddl, has_offscreen_renderer=False, use_camera_obs=False)
        env.close()
    np.random.set_state(state)


def hand_over(module_name: str) -> None:
    """Called first by every stage script with its `__name__`: when a stage server answers at
    `$EDPA_STAGE_SERVER`, it runs this stage and this process exits with the stage's status. Returns (and the
    stage runs here) when no server is set or reachable, when the server refuses, inside the server's child,
    and when the script is imported (tests) or re-imported by a multiprocessing worker."""
    address = os.environ.get(SERVER_ENV)
    if module_name != "__main__" or not address or os.environ.get(CHILD_ENV):
        return
    connection = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
    try:
        connection.connect(address)
    except OSError as error:
        print(f"stage server {address} not reachable ({error.strerror}): running the stage in this process",
              file=sys.stderr)
        return
    request = json.dumps({"argv": sys.argv, "cwd": os.getcwd(), "env": dict(os.environ), "path": sys.path,
                          "executable": sys.executable}).encode()
    # A closed stdin (or stdout) is sent as /dev/null: the child gets three descriptors whatever the client had.
    fds = [fd if _is_open(fd) else os.open(os.devnull, os.O_RDWR) for fd in (0, 1, 2)]
    socket.send_fds(connection, [_HEADER.pack(len(request)) + request], fds)
    replies = connection.makefile("r")
    first = json.loads(replies.readline() or '{"refused": "the server closed the connection"}')
    if "refused" in first:
        print(f"stage server {address} refused ({first['refused']}): running the stage in this process",
              file=sys.stderr)
        return
    import signal

    child = first["pid"]

    def forward(signum, _frame):
        try:
            os.killpg(child, signum)
        except ProcessLookupError:
            pass

    for signum in (signal.SIGINT, signal.SIGTERM, signal.SIGHUP):
        signal.signal(signum, forward)
    last = replies.readline()
    if not last:
        print(f"stage server {address} went away while running the stage", file=sys.stderr)
        os._exit(1)
    code = json.loads(last)["returncode"]
    # A child killed by signal N exits like a shell reports it: 128 + N.
    os._exit(code if code >= 0 else 128 - code)


def _is_open(fd: int) -> bool:
    try:
        os.fstat(fd)
    except OSError:
        return False
    return True


class StageServer:
    """Accepts stage runs on a Unix socket and forks one child per run (single-threaded: forking a
    multi-threaded process is unsafe)."""

    def __init__(self, address: str, environment: dict[str, str]):
        self.address = address
        self.environment = environment  # import_time_env() before preloading (torch sets some variables itself)
        if len(os.fsencode(address)) > 107:  # sun_path holds 108 bytes with the terminating NUL
            raise SystemExit(f"stage server: socket path too long for a Unix socket "
                             f"({len(address)} > 107): {address}")
        self.listener = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
        if os.path.exists(address):
            os.unlink(address)
        self.listener.bind(address)
        self.listener.listen(16)
        self.running: dict[int, socket.socket] = {}  # child pid -> its client's connection

    def refusal(self, request: dict) -> str | None:
        if request["executable"] != sys.executable:
            return f"client interpreter {request['executable']} is not the server's {sys.executable}"
        theirs = import_time_env(request["env"])
        differing = sorted(k for k in theirs.keys() | self.environment.keys()
                           if theirs.get(k) != self.environment.get(k))
        if differing:
            return f"import-time environment differs from the server's: {', '.join(differing)}"
        return None

    def serve_forever(self) -> None:
        import selectors

        selector = selectors.DefaultSelector()
        selector.register(self.listener, selectors.EVENT_READ)
        while True:
            for key, _ in selector.select(timeout=0.1):
                if key.fileobj is self.listener:
                    connection, _ = self.listener.accept()
                    pid = self.start(connection)
                    if pid is not None:
                        self.running[pid] = connection
                        selector.register(connection, selectors.EVENT_READ, pid)
                else:  # a client's connection readable while its child runs: the client is gone
                    try:
                        os.killpg(key.data, 15)
                    except ProcessLookupError:
                        pass
                    selector.unregister(key.fileobj)
            self.reap(selector)

    def start(self, connection: socket.socket) -> int | None:
        head, fds, _, _ = socket.recv_fds(connection, _HEADER.size, 3)
        (length,) = _HEADER.unpack(head)
        payload = bytearray()
        while len(payload) < length:
            chunk = connection.recv(length - len(payload))
            if not chunk:
                break
            payload += chunk
        request = json.loads(payload)
        reason = self.refusal(request) if len(fds) == 3 else "no stdin / stdout / stderr received"
        if reason:
            connection.sendall((json.dumps({"refused": reason}) + "\n").encode())
            connection.close()
            for fd in fds:
                os.close(fd)
            return None
        sys.stdout.flush()
        sys.stderr.flush()
        pid = os.fork()
        if pid == 0:
            self.listener.close()
            connection.close()
            for other in self.running.values():
                other.close()
            run_child(request, fds)  # never returns
        for fd in fds:
            os.close(fd)
        connection.sendall((json.dumps({"pid": pid}) + "\n").encode())
        return pid

    def reap(self, selector) -> None:
        while self.running:
            pid, status = os.waitpid(-1, os.WNOHANG)
            if pid == 0:
                return
            connection = self.running.pop(pid, None)
            if connection is None:
                continue
            try:
                selector.unregister(connection)
            except KeyError:
                pass
            try:
                reply = {"returncode": os.waitstatus_to_exitcode(status)}
                connection.sendall((json.dumps(reply) + "\n").encode())
            except OSError:
                pass
            connection.close()

    def close(self) -> None:
        self.listener.close()
        if os.path.exists(self.address):
            os.unlink(self.address)


def run_child(request: dict, fds: list[int]) -> None:
    """In the forked child: become the client's stage process, run its script as `__main__`, exit like an
    interpreter does (atexit handlers, flushed streams, the script's exit status)."""
    import atexit
    import random
    import runpy
    import signal
    import traceback

    code = 1
    try:
        os.setpgid(0, 0)  # its own group, so that a forwarded signal reaches the stage's worker processes too
        for target, fd in enumerate(fds):
            if fd != target:
                os.dup2(fd, target)
                os.close(fd)
        # Buffered as a fresh interpreter would buffer these descriptors (line-wise on a terminal).
        sys.stdout.reconfigure(line_buffering=os.isatty(1))
        sys.stderr.reconfigure(line_buffering=True)
        for signum in (signal.SIGINT, signal.SIGTERM):
            signal.signal(signum, signal.SIG_DFL if signum == signal.SIGTERM else signal.default_int_handler)
        os.chdir(request["cwd"])
        os.environ.clear()
        os.environ.update(request["env"])
        os.environ[CHILD_ENV] = "1"
        sys.argv = list(request["argv"])
        sys.path[:] = request["path"]
        random.seed()  # a fresh interpreter seeds `random` from the OS; so does each child
        if "numpy" in sys.modules:  # and numpy's global generator (which the server's own numpy state would fix)
            sys.modules["numpy"].random.seed()
        runpy.run_path(sys.argv[0], run_name="__main__")
        code = 0
    except SystemExit as exit_request:
        if exit_request.code is None or isinstance(exit_request.code, int):
            code = exit_request.code or 0
        else:
            print(exit_request.code, file=sys.stderr)
            code = 1
    except KeyboardInterrupt:
        traceback.print_exc()
        code = 130
    except BaseException:  # noqa: BLE001  (the child must report any failure as its exit status)
        traceback.print_exc()
        code = 1
    finally:
        try:
            atexit._run_exitfuncs()
            sys.stdout.flush()
            sys.stderr.flush()
        finally:
            os._exit(code)


def main(address: str, warm_scenes: tuple[tuple[str, int], ...] = ()) -> None:
    import gc
    import importlib
    import signal
    import time

    started = time.perf_counter()
    # The kernel pin (done at import) is all the server keeps of edpa: children import every edpa module afresh.
    for name in [m for m in sys.modules if m == "edpa" or m.startswith("edpa.")]:
        del sys.modules[name]
    environment = import_time_env(os.environ)
    simulator = all(os.environ.get(name) for name in SIMULATOR_ENV)
    if warm_scenes and not simulator:
        raise SystemExit(f"stage server: --warm-scene needs the simulator preloaded "
                         f"({'/'.join(SIMULATOR_ENV)} set)")
    for name in PRELOAD + (PRELOAD_SIMULATOR if simulator else ()):
        importlib.import_module(name)
    if simulator:
        warm_numba()
        if warm_scenes:
            warm_scene_assets(list(warm_scenes))
    leaked = sorted(m for m in sys.modules if m == "edpa" or m.startswith("edpa."))
    if leaked:  # a preloaded package imported the project's code: a stage could then run stale code
        raise SystemExit(f"stage server: preloading imported {leaked}; refusing to serve")
    # Every full collection in a child would otherwise walk the ~450k objects preloaded here (0.18-0.25 s
    # each; robosuite's MjSim.free() runs one on every LIBERO reset and close) and write to their pages,
    # which the child then copies. Frozen after the warm-up's garbage (its scenes' models) is collected.
    gc.collect()
    gc.freeze()
    server = StageServer(address, environment)

    def stop(signum, _frame):
        raise SystemExit(0)

    signal.signal(signal.SIGTERM, stop)
    what = "torch, transformers" + (" and the simulator" if simulator
                                    else f" (not the simulator: {'/'.join(SIMULATOR_ENV)} unset)")
    if warm_scenes:
        what += f", {len(warm_scenes)} LIBERO scene(s)' assets cached"
    seconds = time.perf_counter() - started
    print(f"stage server ready at {address}: {what} preloaded in {seconds:.1f} s", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.close()


USAGE = "usage: python stages/_stage_server.py SOCKET_PATH [--warm-scene BENCHMARK:TASK ...]"

if __name__ == "__main__":
    arguments = sys.argv[1:]
    if not arguments or arguments[0].startswith("-"):
        raise SystemExit(USAGE)
    socket_path, rest = arguments[0], arguments[1:]
    scenes = []
    while rest:
        if rest[0] != "--warm-scene" or len(rest) < 2:
            raise SystemExit(USAGE)
        scenes.append(parse_scene(rest[1]))
        rest = rest[2:]
    main(socket_path, tuple(scenes))
