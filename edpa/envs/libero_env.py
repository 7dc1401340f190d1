"""A thin wrapper over the real LIBERO benchmark that renders only what a policy consumes.

Rendering on CPU (EGL + Mesa llvmpipe) dominates rollout time: the scenes have ~300k faces and the
table reflection draws them twice. We therefore (1) never let robosuite render camera observables on
every step, (2) render only the cameras a caller asks for, only on the steps it asks, and (3) turn off
multisampling and reflections by default (mean pixel change ~2/255; `benchmarks/env_throughput.py`
measures speed and pixel change of each setting).
"""

from __future__ import annotations

import atexit
import collections
import contextlib
import copy
import hashlib
import io
import os
import time
import weakref
from dataclasses import dataclass, field

import numpy as np

from edpa.envs.suites import NOOP_ACTION, WARMUP_STEPS, TaskSpec, get_task, load_init_states
from edpa.imaging import resize_frames

# One llvmpipe thread per simulator: we run one simulator per worker process instead.
os.environ.setdefault("MUJOCO_GL", "egl")
os.environ.setdefault("PYOPENGL_PLATFORM", os.environ["MUJOCO_GL"])
os.environ.setdefault("LP_NUM_THREADS", "1")

CAMERAS: dict[str, str] = {"agentview": "agentview", "wrist": "robot0_eye_in_hand"}

_live_envs: "weakref.WeakSet[LiberoEnv]" = weakref.WeakSet()
_exit_hook_registered = False


def _release_all_at_exit() -> None:
    for env in list(_live_envs):
        env.close()


def _register_exit_hook() -> None:
    """Free GL contexts before robosuite's own exit hook terminates the EGL display (hooks run last-in,
    first-out, so ours must be registered after robosuite's, i.e. once a context exists); otherwise every
    process prints EGL errors from destructors at exit."""
    global _exit_hook_registered
    if not _exit_hook_registered:
        atexit.register(_release_all_at_exit)
        _exit_hook_registered = True


class UnknownCameraError(ValueError):
    pass


@dataclass(frozen=True)
class RenderSettings:
    """What the offscreen renderer draws. LIBERO's defaults are all True."""

    multisampling: bool = False
    reflections: bool = False
    shadows: bool = True
    skybox: bool = True
    # Spotlights whose cone holds no body of the scene. Every LIBERO scene has one, at (-3, -3, 4) pointing
    # down with a 45-degree cutoff: it lights nothing the cameras see (mean pixel change <= 0.23/255 over
    # six scenes) but the fixed-function pipeline still shades every vertex for it.
    offscene_spotlights: bool = False

    @property
    def offsamples(self) -> int:
        """Framebuffer samples (MuJoCo's `vis.quality.offsamples`)."""
        return 4 if self.multisampling else 0

    @classmethod
    def libero_default(cls) -> "RenderSettings":
        return cls(multisampling=True, reflections=True, shadows=True, skybox=True, offscene_spotlights=True)


def offscene_spotlights(model, data) -> list[int]:
    """Indices of the active spotlights whose cone (`light_cutoff`, degrees) contains no body origin."""
    import mujoco

    bodies = np.asarray(data.xpos)[1:]  # body 0 is the world frame, not a thing that is drawn
    dark = []
    for light in range(model.nlight):
        if not model.light_active[light] or model.light_type[light] != mujoco.mjtLightType.mjLIGHT_SPOT:
            continue
        rays = bodies - data.light_xpos[light]
        cosines = rays @ data.light_xdir[light] / np.maximum(np.linalg.norm(rays, axis=1), 1e-9)
        if cosines.max() < np.cos(np.radians(model.light_cutoff[light])):
            dark.append(light)
    return dark


def _asset_signature(model) -> tuple:
    """What a GL render context uploads from a model: meshes, textures, height fields, skins, buffer sizes.

    Textures are checksummed on every 97th byte: they are ~87 MB in a libero_10 scene, and a checksum of all
    of them would add ~0.3 s to every reset."""
    import zlib

    raw = model._model
    return (raw.nmesh, raw.nmeshvert, raw.nmeshface, raw.ntex, raw.ntexdata, raw.nhfield, raw.nhfielddata,
            raw.nskin, raw.nmat, zlib.crc32(raw.mesh_vert), zlib.crc32(np.ascontiguousarray(raw.tex_data[::97])),
            tuple(raw.tex_width), tuple(raw.tex_height), raw.vis.quality.shadowsize, raw.vis.global_.offwidth,
            raw.vis.global_.offheight)


def _restore_model(model, pristine) -> None:
    """Overwrite, in place, every field a Python caller can write (all arrays, the option, visual and
    statistic structs) with the pristine model's: the model's bytes then equal the pristine's (checked
    with MuJoCo's binary format, tests/envs/test_libero_env.py). Fields the bindings do not expose cannot
    have been edited. Both models must come from one XML."""
    for name in dir(pristine):
        if not name.startswith("_"):
            value = getattr(pristine, name)
            if isinstance(value, np.ndarray):
                getattr(model, name)[...] = value
    for name in ("opt", "vis", "stat"):
        _restore_struct(getattr(model, name), getattr(pristine, name))


def _restore_struct(struct, pristine) -> None:
    for name in dir(pristine):
        if name.startswith("_"):
            continue
        value = getattr(pristine, name)
        if callable(value):
            continue
        if isinstance(value, np.ndarray):
            getattr(struct, name)[...] = value
        elif isinstance(value, (bool, int, float)):
            setattr(struct, name, value)
        else:  # a nested struct (vis.global_, vis.quality, ...)
            _restore_struct(getattr(struct, name), value)


class CompiledModelCache:
    """MuJoCo models compiled from XML, by the XML's hash. LIBERO's hard reset recompiles the whole scene
    from XML (meshes included, ~1.5 s) on every episode, and a task compiles to the same XML whatever the
    init state or seed (fixtures are placed after the compile): one compile per task and process serves.

    A hit hands out the model as it was compiled (robosuite and the render settings edit the model they
    get), so a simulator built from the cache starts from the bytes a compile gives: rollouts and frames do
    not change (tests/envs/test_libero_env.py). That is a copy of the kept model, or, when the caller hands
    back a model this cache issued for the same XML that it no longer uses (`recycle`: the simulator a hard
    reset replaces), that model restored in place: a copy of a scene allocates and fills ~270 MB (spatial
    task 0; 0.24-0.47 s), a restore overwrites ~0.1 MB of editable fields and refills the rest (0.03 s).
    `capacity` bounds the models kept per process (a libero_10 scene holds ~90 MB of textures); 0 turns the
    cache off.
    """

    def __init__(self, capacity: int = 4):
        self.capacity = capacity
        self._models: collections.OrderedDict[bytes, object] = collections.OrderedDict()
        self._issued: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # model handed out -> its key
        self.hits = 0
        self.misses = 0
        self.restores = 0

    def model(self, xml: str, recycle=None):
        import mujoco

        key = hashlib.sha256(xml.encode()).digest()
        compiled = self._models.get(key)
        if compiled is not None:
            self._models.move_to_end(key)
            self.hits += 1
            if recycle is not None and self._issued.get(recycle) == key:
                _restore_model(recycle, compiled)
                self.restores += 1
                return recycle
            return self._issue(copy.deepcopy(compiled), key)
        self.misses += 1
        compiled = mujoco.MjModel.from_xml_string(xml)
        if self.capacity > 0:
            self._models[key] = copy.deepcopy(compiled)
            while len(self._models) > self.capacity:
                self._models.popitem(last=False)
        return self._issue(compiled, key)

    def _issue(self, model, key: bytes):
        self._issued[model] = key
        return model

    def clear(self) -> None:
        self._models.clear()
        self._issued.clear()

    @contextlib.contextmanager
    def compiling(self, recycle=None):
        """Within the block, robosuite's `MjSim.from_xml_string` compiles through this cache; `recycle`: a
        model the caller's previous simulator used and nothing uses any more (see `model`)."""
        from robosuite.utils.binding_utils import MjSim

        original = MjSim.__dict__["from_xml_string"]
        MjSim.from_xml_string = classmethod(lambda cls, xml: cls(self.model(xml, recycle)))
        try:
            yield
        finally:
            MjSim.from_xml_string = original


_COMPILED_MODELS = CompiledModelCache()


def to_policy_frame(frame: np.ndarray) -> np.ndarray:
    """LIBERO renders upside down (OpenGL convention); policies see it rotated 180 degrees, as OpenVLA."""
    return np.ascontiguousarray(frame[::-1, ::-1])


def quat_xyzw_to_axis_angle(quat: np.ndarray) -> np.ndarray:
    quat = np.asarray(quat, dtype=np.float64).copy()
    quat[3] = np.clip(quat[3], -1.0, 1.0)
    den = np.sqrt(1.0 - quat[3] * quat[3])
    if np.isclose(den, 0.0):
        return np.zeros(3)
    return quat[:3] * 2.0 * np.arccos(quat[3]) / den


def proprio_from_raw(raw_obs: dict) -> np.ndarray:
    """eef position (3), eef axis-angle (3), gripper finger qpos (2), as OpenVLA-OFT's LIBERO state."""
    return np.concatenate(
        [
            raw_obs["robot0_eef_pos"],
            quat_xyzw_to_axis_angle(raw_obs["robot0_eef_quat"]),
            raw_obs["robot0_gripper_qpos"],
        ]
    ).astype(np.float32)


@dataclass
class Observation:
    """What a policy may see. Object state is deliberately absent (experts read `LiberoEnv.raw_obs`)."""

    instruction: str
    proprio: np.ndarray
    images: dict[str, np.ndarray] = field(default_factory=dict)  # rotated, uint8 [H, W, 3]
    frames: dict[str, np.ndarray] = field(default_factory=dict)  # as rendered, what LIBERO's HDF5 stores


class LiberoEnv:
    """One LIBERO task. `reset()` places objects, runs the 10 no-op warm-up steps, returns the first observation.

    Args:
        task: a `TaskSpec` or `(suite, task_index)`.
        image_size: square resolution of the frames the policy consumes (`Observation.images`).
        render_size: square camera resolution the simulator renders (`Observation.frames`, what demos
            record); frames are area-resized to `image_size` as the demo loader resizes them. None: image_size.
        cameras: cameras that may be rendered (subset of "agentview", "wrist"); empty = physics only.
        render_settings: see `RenderSettings`; the fast setting is the default.
    """

    def __init__(
        self,
        task: TaskSpec | tuple[str, int],
        image_size: int = 128,
        cameras: tuple[str, ...] = ("agentview", "wrist"),
        render_settings: RenderSettings = RenderSettings(),
        render_size: int | None = None,
    ):
        from libero.libero.envs.env_wrapper import ControlEnv

        self.task = task if isinstance(task, TaskSpec) else get_task(*task)
        unknown = [c for c in cameras if c not in CAMERAS]
        if unknown:
            raise UnknownCameraError(f"unknown camera(s) {unknown}; allowed: {list(CAMERAS)}")
        if not isinstance(image_size, int) or not 16 <= image_size <= 640:
            raise ValueError(f"image_size must be an int in [16, 640], got {image_size!r}")
        render_size = image_size if render_size is None else render_size
        if not isinstance(render_size, int) or not 16 <= render_size <= 640:
            raise ValueError(f"render_size must be an int in [16, 640], got {render_size!r}")
        self.render_size = render_size
        self.cameras = tuple(cameras)
        self.image_size = image_size
        self.render_settings = render_settings
        # The constructor compiles the scene too, to the XML every reset of the task compiles to.
        with contextlib.redirect_stdout(io.StringIO()), _COMPILED_MODELS.compiling():
            self.raw = ControlEnv(
                bddl_file_name=str(self.task.bddl_path),
                camera_names=[CAMERAS[c] for c in CAMERAS],
                camera_heights=render_size,
                camera_widths=render_size,
                # We render ourselves, on demand: robosuite would render every camera on every step.
                use_camera_obs=False,
                # Switched on below: the first reset rebuilds the simulator anyway, so a render context
                # made now would be built for nothing (seconds of mesh uploads).
                has_offscreen_renderer=False,
            )
        self._init_states: np.ndarray | None = None
        # LIBERO appends its open/close and on/off joint samplers to this list on every model load (every hard
        # reset) and never clears it, so the n-th reset of one env draws n extra joint positions from the seeded
        # global RNG and places the fixtures (cabinets, stoves) differently: an episode depended on how many
        # episodes its worker had run before (measured: 1.3 mm in qpos after the warm-up, 1.4 cm after 60
        # steps, spatial task 4). Every reset starts from the list as the constructor left it, so each one
        # sees exactly what the first reset of a fresh env sees.
        self._property_initializers_after_construction = len(self.raw.env.object_property_initializers)
        self._configured_context = None
        self._carried_context = None
        self._outgoing_model = None
        self._context_assets: tuple | None = None  # `_asset_signature` of the model the context was carried to
        if self.cameras:
            self.raw.env.has_offscreen_renderer = True
        self._wrap_simulator_rebuilds()
        self.raw_obs: dict = {}
        self.steps = 0
        # Cumulative wall time, for the throughput benchmarks (where a rollout's time goes).
        self.time_physics_s = 0.0
        self.time_render_s = 0.0

    @property
    def instruction(self) -> str:
        return self.task.instruction

    @property
    def max_steps(self) -> int:
        return self.task.max_steps

    @property
    def init_states(self) -> np.ndarray:
        if self._init_states is None:
            self._init_states = load_init_states(self.task)
        return self._init_states

    def reset(
        self,
        init_state_index: int | None = None,
        seed: int | None = None,
        render: tuple[str, ...] | bool = True,
        joint_noise: float = 0.0,
    ) -> Observation:
        """Evaluation: `init_state_index` picks one of the 50 fixed states. Collection: `seed` alone samples
        new placements from the BDDL regions (never the evaluation states).

        `joint_noise` (collection only): std in rad of Gaussian noise added to each arm joint of the home pose,
        drawn from `seed`. LIBERO's fixed init states carry such noise (measured: std 0.017-0.023 rad per
        joint over the 50 states of a task, robosuite's default `initialization_noise` of 0.02), while LIBERO's
        env resets to the exact home pose: without it every demo starts from one pose no evaluation starts from.

        LIBERO's reset also re-samples the placement of fixtures (cabinets, stoves: bodies without joints),
        which the init states do not cover (measured: ~1 cm apart between two resets of the same init state,
        so the frames differ). The sampler is therefore always seeded: by `seed`, else by the init index,
        so that a fixed init state gives the same scene every time.
        """
        if init_state_index is None and seed is None:
            raise ValueError("pass init_state_index (evaluation) or seed (new placements)")
        if joint_noise < 0.0:
            raise ValueError(f"joint_noise must be >= 0 rad, got {joint_noise}")
        if joint_noise > 0.0 and init_state_index is not None:
            # A fixed init state carries its own arm pose; noise on top would make it another state.
            raise ValueError("joint_noise applies to new placements (seed) only, not to a fixed init state")
        del self.raw.env.object_property_initializers[self._property_initializers_after_construction:]
        self.raw.seed(int(seed if seed is not None else init_state_index))
        # LIBERO's reset rebuilds the simulator; the render context is carried over to it (see
        # `_wrap_simulator_rebuilds`).
        self._carried_context = self._render_context()
        # The simulator this reset replaces: its model can be restored for the new one (`CompiledModelCache`).
        self._outgoing_model = self.raw.env.sim.model._model
        self.raw_obs = self.raw.reset()
        if self._render_context() is not None:
            _live_envs.add(self)
            _register_exit_hook()
        if init_state_index is not None:
            states = self.init_states
            if not 0 <= init_state_index < len(states):
                raise IndexError(f"init_state_index {init_state_index} out of range 0..{len(states) - 1}")
            self.raw_obs = self.raw.set_init_state(states[init_state_index])
        elif joint_noise > 0.0:
            self.raw_obs = self.raw.set_init_state(self._perturbed_arm_state(int(seed), joint_noise))
        for _ in range(WARMUP_STEPS):
            self.raw_obs, _, _, _ = self.raw.step(NOOP_ACTION)
        self.steps = 0
        return self.observe(render)

    def _perturbed_arm_state(self, seed: int, joint_noise: float) -> np.ndarray:
        """The current flattened sim state with the arm's joints moved off the home pose, as robosuite's
        `initialization_noise` does; applied through `set_init_state`, the path the evaluation states take."""
        robot = self.raw.env.robots[0]
        state = self.raw.get_sim_state().copy()
        # Flattened state = [time, qpos..., qvel...]; a stream of its own so the placements stay as they were.
        rng = np.random.default_rng([seed, 0x5EED])
        qpos_index = 1 + np.asarray(robot._ref_joint_pos_indexes)
        state[qpos_index] = robot.init_qpos + rng.normal(0.0, joint_noise, len(qpos_index))
        return state

    def step(self, action: np.ndarray, render: tuple[str, ...] | bool = True) -> tuple[Observation, bool]:
        """One control step. Returns the observation and LIBERO's own success flag (`done`)."""
        action = np.asarray(action, dtype=np.float64)
        if action.shape != (7,) or not np.all(np.isfinite(action)):
            raise ValueError(f"action must be 7 finite numbers, got shape {action.shape}")
        start = time.perf_counter()
        self.raw_obs, _, done, _ = self.raw.step(np.clip(action, -1.0, 1.0))
        self.time_physics_s += time.perf_counter() - start
        self.steps += 1
        return self.observe(render), bool(done)

    def observe(self, render: tuple[str, ...] | bool = True) -> Observation:
        cameras = self.cameras if render is True else (() if render is False else tuple(render))
        frames = self.render(cameras) if cameras else {}
        return Observation(
            instruction=self.instruction,
            proprio=proprio_from_raw(self.raw_obs),
            images={c: resize_frames(to_policy_frame(f)[None], self.image_size)[0] for c, f in frames.items()},
            frames=frames,
        )

    def render(self, cameras: tuple[str, ...]) -> dict[str, np.ndarray]:
        """Frames as LIBERO renders them (upside down), uint8 [H, W, 3]."""
        missing = [c for c in cameras if c not in self.cameras]
        if missing:
            raise UnknownCameraError(f"camera(s) {missing} not enabled for this env (enabled: {self.cameras})")
        start = time.perf_counter()
        self._apply_render_settings()
        sim = self.raw.env.sim
        self._make_current()
        frames = {
            c: sim.render(camera_name=CAMERAS[c], width=self.render_size, height=self.render_size)
            for c in cameras
        }
        self.time_render_s += time.perf_counter() - start
        return frames

    def _wrap_simulator_rebuilds(self) -> None:
        """Every hard reset rebuilds the simulator: compile its model through `_COMPILED_MODELS`, and carry
        the GL render context over to it.

        Carrying the context: building one uploads every mesh and texture of the scene (~300k faces) to
        llvmpipe: measured 4.8 s of a 13.8 s reset on a loaded 2-core machine, twice per reset when
        multisampling was switched off afterwards. A rebuilt simulator of the same task has the same meshes, textures and materials
        (only where the fixtures stand differs, and that lives in the model and data the scene is updated
        from on every frame), so the uploaded assets stay valid: frames are pixel-identical
        (tests/envs/test_libero_env.py)."""
        env = self.raw.env
        initialize_sim = env._initialize_sim

        def rebuild_simulator(xml_string=None):
            # robosuite has destroyed the old simulator by now; `reset` kept its context.
            previous, self._carried_context = self._carried_context, None
            outgoing, self._outgoing_model = self._outgoing_model, None
            with _COMPILED_MODELS.compiling(recycle=outgoing):
                initialize_sim(xml_string)
            if previous is not None:
                self._rebind_render_context(previous, env.sim)
            # A context robosuite builds next gets our framebuffer samples from the start, not after a rebuild.
            env.sim.model.vis.quality.offsamples = self.render_settings.offsamples

        env._initialize_sim = rebuild_simulator

    def _rebind_render_context(self, context, sim) -> None:
        import mujoco

        assets = _asset_signature(sim.model)
        # The previous model's signature was taken when the context was carried to it.
        if (self._context_assets or _asset_signature(context.model)) != assets:
            # Not the same scene after all: robosuite builds a fresh context for it.
            self._free_render_context(context)
            return
        self._context_assets = assets
        context.sim = sim
        context.model = sim.model
        context.data = sim.data
        context.scn = mujoco.MjvScene(sim.model._model, maxgeom=1000)
        sim._render_context_offscreen = context
        # The new model and scene need the render settings again (the framebuffer keeps its samples).
        self._configured_context = None

    def _render_context(self):
        return getattr(getattr(getattr(self.raw, "env", None), "sim", None), "_render_context_offscreen", None)

    def _make_current(self) -> None:
        # robosuite never makes its GL context current before drawing: with two simulators in one
        # process the other one's scene would be drawn (measured: garbage frames).
        context = self._render_context()
        if context is not None:
            context.gl_ctx.make_current()

    def _release_render_context(self) -> None:
        """Free the GL objects now, in their own context.

        robosuite's sim and render context reference each other, so the garbage collector frees them
        later, whenever it runs, in whatever GL context is current then: that deletes another context's
        textures by id (measured: frames turned to noise after an earlier env was closed)."""
        context = self._render_context()
        if context is None:
            return
        self._free_render_context(context)
        # A freed context must not be drawn with (or carried over to the next simulator).
        self.raw.env.sim._render_context_offscreen = None

    def _free_render_context(self, context) -> None:
        context.gl_ctx.make_current()
        context.con.free()
        context.gl_ctx.free()
        self._configured_context = None
        self._context_assets = None

    def _apply_render_settings(self) -> None:
        import mujoco

        context = self.raw.env.sim._render_context_offscreen
        if context is self._configured_context:
            return
        # LIBERO rebuilds the simulator (and its render context) on every reset.
        settings = self.render_settings
        offsamples = settings.offsamples
        context.model.vis.quality.offsamples = offsamples
        if context.con.offSamples != offsamples:
            # Multisampling is baked into the GL framebuffer: rebuild it (once: the context outlives resets).
            context.gl_ctx.make_current()
            context.con.free()
            context._set_mujoco_context_and_buffers()
        flags = context.scn.flags
        flags[mujoco.mjtRndFlag.mjRND_REFLECTION] = int(settings.reflections)
        flags[mujoco.mjtRndFlag.mjRND_SHADOW] = int(settings.shadows)
        flags[mujoco.mjtRndFlag.mjRND_SKYBOX] = int(settings.skybox)
        if not settings.offscene_spotlights:
            model = context.model
            for light in offscene_spotlights(model, self.raw.env.sim.data._data):
                model.light_active[light] = 0
        self._configured_context = context

    def close(self) -> None:
        self._release_render_context()
        _live_envs.discard(self)
        with contextlib.suppress(Exception):
            self.raw.close()
