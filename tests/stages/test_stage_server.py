"""stages/_stage_server.py: a stage handed to the server runs as its own process would, or runs locally."""

import os
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest

STAGES = Path(__file__).resolve().parents[2] / "stages"

SCRIPT = textwrap.dedent(f"""
    import sys
    sys.path.insert(0, {str(STAGES)!r})
    import _stage_server
    _stage_server.hand_over(__name__)
    import gc, os, time
    print("cwd", os.getcwd())
    print("frozen objects", gc.get_freeze_count())
    print("argv", sys.argv[1:])
    print("child", os.environ.get("EDPA_STAGE_SERVER_CHILD"), "var", os.environ.get("STAGE_TEST_VAR"))
    print("torch preloaded", "torch" in sys.modules)
    print("to stderr", file=sys.stderr)
    mode = sys.argv[1]
    if mode == "sleep":
        print("sleeping", flush=True)
        time.sleep(60)
    if mode == "raise":
        raise RuntimeError("boom")
    sys.exit(int(mode))
""")


@pytest.fixture(scope="module")
def server(tmp_path_factory):
    address = str(tmp_path_factory.mktemp("server") / "stages.sock")
    process = subprocess.Popen([sys.executable, str(STAGES / "_stage_server.py"), address],
                               stdout=subprocess.PIPE, text=True)
    line = process.stdout.readline()
    assert "ready" in line, line
    yield address
    process.terminate()
    process.wait(timeout=30)
    assert not os.path.exists(address), "the server left its socket behind"


def run_script(tmp_path, address, *args, env_extra=None, **kwargs):
    script = tmp_path / "script.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "EDPA_STAGE_SERVER": address, "STAGE_TEST_VAR": "x", **(env_extra or {})}
    env.pop("EDPA_STAGE_SERVER_CHILD", None)
    return subprocess.run([sys.executable, str(script), *args], cwd=tmp_path, env=env, capture_output=True,
                          text=True, timeout=60, **kwargs)


def test_served_stage_sees_its_own_cwd_argv_env_and_exit_status(server, tmp_path):
    result = run_script(tmp_path, server, "3", "more")
    assert result.returncode == 3, result.stderr
    assert f"cwd {tmp_path}" in result.stdout
    assert "argv ['3', 'more']" in result.stdout
    assert "child 1 var x" in result.stdout  # ran in the server's child, with the client's environment
    assert "torch preloaded True" in result.stdout
    assert "to stderr" in result.stderr
    # The preloaded objects are out of the collector's reach (a full collection would walk them all).
    assert int(result.stdout.split("frozen objects ")[1].split()[0]) > 100_000


def test_served_stage_exception_gives_traceback_and_status_1(server, tmp_path):
    result = run_script(tmp_path, server, "raise")
    assert result.returncode == 1
    assert "RuntimeError: boom" in result.stderr
    assert "child 1" in result.stdout


def test_different_import_time_environment_is_refused_and_runs_locally(server, tmp_path):
    result = run_script(tmp_path, server, "0", env_extra={"OMP_NUM_THREADS": "7"})
    assert result.returncode == 0
    assert "refused" in result.stderr and "OMP_NUM_THREADS" in result.stderr
    assert "child None" in result.stdout and "torch preloaded False" in result.stdout


def test_unreachable_server_runs_locally(tmp_path):
    result = run_script(tmp_path, str(tmp_path / "nothing.sock"), "0")
    assert result.returncode == 0
    assert "not reachable" in result.stderr and "child None" in result.stdout


def test_imported_stage_module_is_not_handed_over(tmp_path, monkeypatch):
    sys.path.insert(0, str(STAGES))
    try:
        import _stage_server

        monkeypatch.setenv("EDPA_STAGE_SERVER", str(tmp_path / "would-fail.sock"))
        _stage_server.hand_over("evaluate")  # an import by a test or a multiprocessing worker: a no-op
    finally:
        sys.path.remove(str(STAGES))


def test_signal_to_client_reaches_the_served_stage(server, tmp_path):
    script = tmp_path / "script.py"
    script.write_text(SCRIPT)
    env = {**os.environ, "EDPA_STAGE_SERVER": server}
    env.pop("EDPA_STAGE_SERVER_CHILD", None)
    client = subprocess.Popen([sys.executable, str(script), "sleep"], cwd=tmp_path, env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 30
    while "sleeping" not in client.stdout.readline():
        assert time.monotonic() < deadline
    client.send_signal(signal.SIGTERM)
    assert client.wait(timeout=30) == 128 + signal.SIGTERM


def test_simulator_is_preloaded_only_when_the_gl_backend_is_named(tmp_path):
    address = str(tmp_path / "gl.sock")
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    for extra, expected in (({}, "not the simulator"), ({"MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"},
                                                        "and the simulator")):
        process = subprocess.Popen([sys.executable, str(STAGES / "_stage_server.py"), address],
                                   env={**env, **extra}, stdout=subprocess.PIPE, text=True)
        try:
            assert expected in process.stdout.readline()
            # A client with another backend than the server's imported one runs locally.
            result = run_script(tmp_path, address, "0", env_extra={"MUJOCO_GL": "osmesa"})
            assert "refused" in result.stderr and "MUJOCO_GL" in result.stderr
        finally:
            process.terminate()
            process.wait(timeout=30)


def test_warm_numba_loads_a_robosuite_kernel_in_the_server_so_children_inherit_it():
    code = textwrap.dedent(f"""
        import sys
        sys.path.insert(0, {str(STAGES)!r})
        import _stage_server
        from robosuite.utils import transform_utils
        before = len(transform_utils.mat2quat.signatures)
        _stage_server.warm_numba()
        print(before, len(transform_utils.mat2quat.signatures))
    """)
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=300, check=True)
    assert out.stdout.split() == ["0", "1"]


SCENE_SCRIPT = textwrap.dedent(f"""
    import sys
    sys.path.insert(0, {str(STAGES)!r})
    import _stage_server
    _stage_server.hand_over(__name__)
    import hashlib
    import os
    import mujoco
    import numpy as np
    from edpa.envs import LiberoEnv
    env = LiberoEnv(("spatial", 0), image_size=32)
    obs = env.reset(init_state_index=0, seed=0)
    for _ in range(3):
        obs, _ = env.step(np.array([0.2, 0.0, -0.1, 0.0, 0.0, 0.0, -1.0]))
    digest = hashlib.sha256()
    for camera in sorted(obs.images):
        digest.update(np.ascontiguousarray(obs.images[camera]).tobytes())
    digest.update(env.raw.env.sim.data.qpos.tobytes())
    print("served", bool(os.environ.get("EDPA_STAGE_SERVER_CHILD")),
          "cached MB", round(mujoco.mj_getCacheSize(mujoco.mj_getCache()) / 1e6))
    print("digest", digest.hexdigest())
""")


@pytest.mark.slow
def test_warm_scene_cache_is_inherited_and_changes_no_frame_or_state(tmp_path):
    gl = {"MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    env = {**os.environ, **gl}
    env.pop("EDPA_STAGE_SERVER", None)
    script = tmp_path / "scene.py"
    script.write_text(SCENE_SCRIPT)
    plain = subprocess.run([sys.executable, str(script)], env=env, capture_output=True, text=True, timeout=300,
                           check=False)
    assert plain.returncode == 0, plain.stderr
    address = str(tmp_path / "warm.sock")
    process = subprocess.Popen([sys.executable, str(STAGES / "_stage_server.py"), address,
                                "--warm-scene", "libero_spatial:0"], env=env, stdout=subprocess.PIPE, text=True)
    try:
        assert "1 LIBERO scene(s)' assets cached" in process.stdout.readline()
        served = subprocess.run([sys.executable, str(script)], env={**env, "EDPA_STAGE_SERVER": address},
                                capture_output=True, text=True, timeout=300, check=False)
    finally:
        process.terminate()
        process.wait(timeout=30)
    assert served.returncode == 0, served.stderr
    plain_lines, served_lines = plain.stdout.splitlines(), served.stdout.splitlines()
    assert plain_lines[0].startswith("served False")
    # The child started with the server's cache (the scene's textures and meshes, hundreds of MB).
    assert served_lines[0].startswith("served True") and int(served_lines[0].split()[-1]) > 100
    assert served_lines[1] == plain_lines[1]


@pytest.mark.parametrize("scene, message", [("libero_spatal:0", "unknown LIBERO benchmark 'libero_spatal'"),
                                            ("libero_spatial:99", "libero_spatial has tasks 0..9"),
                                            ("libero_spatial", "expected BENCHMARK:TASK (e.g.")])
def test_bad_warm_scene_exits_with_one_line(tmp_path, scene, message):
    env = {**os.environ, "MUJOCO_GL": "egl", "PYOPENGL_PLATFORM": "egl"}
    result = subprocess.run([sys.executable, str(STAGES / "_stage_server.py"), str(tmp_path / "s.sock"),
                             "--warm-scene", scene], env=env, capture_output=True, text=True, timeout=300,
                            check=False)
    assert result.returncode != 0
    assert result.stderr.strip().splitlines()[-1].startswith(f"stage server: --warm-scene {scene!r}: ")
    assert message in result.stderr


def test_warm_scene_without_the_simulator_is_refused(tmp_path):
    env = {k: v for k, v in os.environ.items() if k not in ("MUJOCO_GL", "PYOPENGL_PLATFORM")}
    result = subprocess.run([sys.executable, str(STAGES / "_stage_server.py"), str(tmp_path / "s.sock"),
                             "--warm-scene", "libero_spatial:0"], env=env, capture_output=True, text=True,
                            timeout=300, check=False)
    assert result.returncode != 0 and "--warm-scene needs the simulator preloaded" in result.stderr
