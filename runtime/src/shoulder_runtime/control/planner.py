"""MPC of the elbow tips by rollouts, in the manner of MuJoCo MPC's sampling and gradient planners.

The plan is a control spline: `knots` values per actuator at fixed offsets
over the horizon, held (zero-order) or linearly interpolated between them.
Each planning step shifts the nominal spline to the current time (the warm
start), makes candidate splines from it (noisy copies, clipped to the
control range, or finite-difference perturbations), rolls all of them out
from the current state with `mujoco.rollout` on a reused thread pool and
scores them with the paper's cost

    J = mean over the horizon of  w1 * sum_sides ||p_target - p_tip|| + w2 * ||u||^2.

Four update rules share that machinery:
  predictive  keep the lowest-cost candidate (the shifted nominal is one of them),
  mppi        cost-weighted average of the candidates (softmax with a temperature
              relative to the spread of the costs),
  cem         mean of the elite candidates, whose spread becomes the next noise,
  gradient    no noise: a finite-difference gradient of J over the knots (one
              rollout per knot and muscle), then a line search along it, as
              MJPC's gradient-descent planner. With independent arms one
              rollout perturbs the same muscle of every side at once, since
              each side's share of J sees only its own muscles.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from pathlib import Path
from typing import NamedTuple

import mujoco
import mujoco.rollout
import numpy as np

from shoulder_runtime.control.tangent_planes import TangentPlanes, add_tangent_planes
from shoulder_runtime.control.trajectories import Targets, targets_at
from shoulder_runtime.model.report import Report
from shoulder_runtime.model.skeleton import Skeleton

METHODS = ("predictive", "mppi", "cem", "gradient")
INTERPOLATIONS = ("zero", "linear")
STATE = mujoco.mjtState.mjSTATE_FULLPHYSICS


@dataclass(frozen=True)
class PlannerConfig:
    """Defaults tuned on out/shoulder.xml for the semicircle raise within a realtime budget on
    2 cores (see `shoulder-mpc --bench`): the gradient planner over a short horizon with one held
    knot, i.e. one activation per muscle over the next 0.12 s (10 rollout steps of 12 ms),
    improved every 8 physics steps (the nominal, one finite-difference rollout per actuator of a side
    (25 since session 11's subscapularis strands, 23 with session 6's deltoid strands) and 4
    line-search rollouts: 18,750 rollout steps per simulated second (17,500 with 23); with session
    5's 22 and every 9 steps 15,000, against 16,200 for session 4's
    default, 23,500 for session 3's and 50,000 for the MPPI default of main 364a6cf, 16 samples over
    0.25 s), the rollouts colliding the bones with the rib hull's tangent planes
    (`rollout_tangent_planes`).

    Session 6, after the deltoid strands and cylinder wraps, the anterior IGHL band's origin on the
    3 o'clock rim and the re-digitised costoclavicular ligament (main e719bbe): RMS (side r, lockstep,
    cm) of the semicircle over 2 / 3 / 4 s and the static target over 3 s, every 8 steps against every 9:
    default model 1.8 / 1.7 / 1.7 / 0.6 against 3.1 / 3.6 / 4.1 / 0.5 (every 7: 1.8 / 1.8 / 1.9 / 0.6;
    every 10: 2.5 / 2.7 / 3.4 / 0.5); averaged 2.3 / 2.1 / 2.0 / 2.1 against 3.0 / 2.8 / 2.7 / 1.1; no
    ligaments 1.6 / 1.3 / 1.1 / 0.4 against 2.3 / 2.0 / 1.8 / 0.5. On session 5's model the two were
    alike (1.7 / 1.8 / 1.9 / 0.6 against 1.8 / 1.6 / 1.4 / 0.8), so 8 is the default again: it
    costs 9/8 of the planning.

    Session 5, after the acromion-humeral shaft and inferior-angle contacts (main 4d810db): semicircle
    / static RMS (side r, 3 s, lockstep), every 9 steps against every 8: default model 1.6 / 0.8 cm
    against 1.8 / 0.6; averaged 1.8 / 1.0 against 1.5 / 0.7; no ligaments 1.6 / 0.5 against 1.4 / 0.5.
    Neither wins throughout, so the cheaper 9 stays. (Every 9 had first measured 2.5 cm: the rollouts'
    tangent planes were then looked up by the spec's pair index, which the compiler reorders once a
    pair without a mesh is among them, and the acromion pair got a misplaced plane.)

    Session 5 (main 3883061, undamped ligaments): with the tangent planes a rollout step costs 53 us
    instead of 146 us against the hull (one thread), so the budget went to replanning more often
    and the horizon came down. 3 s semicircle / static RMS (side r, lockstep), tangent planes, by
    replan_every x horizon: 10 x 0.15 s: 1.24 / 2.33 cm; 9 x 0.15: 1.03 / 0.86; 8 x 0.15: 1.11 /
    0.71; 9 x 0.132: 1.05 / 1.24; 9 x 0.12: 0.89 / 1.09 (the default; averaged model 1.05 / 0.61,
    no ligaments 0.89 / 0.49; both sides 0.9 and 1.1 cm, side l 1.1 cm); 10 x 0.12: 1.13 / 7.18;
    9 x 0.108: 0.98 / 7.76 (the static target gets out of the short horizon's sight). Against the
    hull, capped (session 4's default, 10 x 0.15): 1.37 / 4.25 cm (averaged 1.13 / 6.89, no
    ligaments 1.45 / 1.61). The plant's bone meshes stayed within 2.8 mm of the rib hull in all of
    these. Euler rollouts (tangent planes, 0.15 s horizon) lose the static target (4.6-6.0 cm).

    Retuned in session 4 after the deltoid, supraspinatus and teres minor paths changed: session
    3's default (every 8 steps, 10 ms rollout steps, line-search steps from max_step 0.3) then
    tracked the 3 s semicircle at 2.41 cm RMS. A longer line-search step is what helps. 3 s
    semicircle RMS, lockstep, by replan_every x max_step, 10 ms rollout steps: 8 x 0.7: 1.29 cm;
    9 x 0.6: 1.29; 9 x 0.7: 1.20; 10 x 0.6: 1.26; 10 x 0.7: 1.08; 11 x 0.7: 1.59; 12 x 0.6: 1.59;
    but x 0.5 at 9, 10 or 12: 2.6-2.7 cm and 10 x 0.8 or 0.9: 2.2 cm. 12 ms rollout steps: 9 x
    0.7: 1.03; 10 x 0.6: 1.38; 10 x 0.7: 1.44 (the default: 1.44 cm for either side and both,
    1.20 averaged, 0.82 without ligaments, 1.44 one-sided; 1.82 cm over 2 s); 11 x 0.7: 1.11;
    12 x 0.7: 1.46; 11 x 0.65 or 0.75: 2.1-2.2; 10 x 0.8: 2.7. 14 ms steps: 2.85 cm; 20 ms: 3.4-5.5.
    Replanning every 2 steps with max_step 0.3 (4 x the rollouts) gave 1.61 cm. Longer horizons
    track the raise worse (0.2 s: 2.1-3.3 cm; one held knot cannot follow it). Held overhead
    after the raise, the tip stays within 0.1 cm for 5 s more.

    With the bone contacts (main 64c27e4: scapula, humeral shaft and head against a rib-cage
    ellipsoid per side) a step costs 2.2-2.4 times more, half of it collision. Rollouts keep the
    contacts, their collider capped at 15 iterations (`rollout_ccd_iterations`): 3 s semicircle RMS
    1.29 cm (1.13 with the plant's collider; 1.50 / 1.45 / 1.66 capped at 10 / 12 / 20), both sides
    1.36 and 1.24 cm (1.42, 1.28), the static target 1.64 cm (1.91), for 1.3 times less CPU per
    simulated second. Without rollout contacts: 8.6 cm (semicircle), 16.7 cm (static). Euler rollouts
    (capped collider) track about as well but push the bone meshes 7.5-17.8 mm into the rib hull
    (none with implicitfast on the semicircle); replanning every 11 or 12 steps costs RMS or deeper
    contact (both sides 1.65 or 2.33 cm; contact overlap to 9.5 mm, against 5-6 mm).

    Known limit (before the bone contacts, which brought it to 1.6-1.9 cm RMS over 3 s, above): the
    static target of the CLI (the arm raised 90 degrees forward) is reached slowly: 14 cm off at
    0.5 s, 10 cm at 1.5 s, 1.4 cm at 2 s, 0.6 cm from 2.5 s (8.7 cm RMS over 3 s; session 3's
    default stopped 8.9 cm off). The short horizon sees little of the way
    there; a 0.2 s horizon gets there sooner (1.5 cm RMS) but tracks the semicircle worse for
    twice the rollouts."""

    method: str = "gradient"
    horizon_s: float = 0.12
    samples: int = 16  # sampling methods: candidates per planning step, the shifted nominal included
    noise: float = 0.15  # standard deviation of the knot noise, control units
    knots: int = 1  # few knots: every one is a dimension per muscle to explore or differentiate
    interpolation: str = "zero"
    replan_every: int = 8  # physics steps between planning steps
    # Rollouts step this many times the model's timestep: fewer steps per
    # horizon buy more rollouts for the same wall time (the plant keeps its
    # own). 6 x 2 ms (12 steps over the horizon) still plans as well as 5 x 2 ms
    # on the semicircle; 7 x 2 ms does not (class docstring).
    timestep_factor: int = 6
    # The rollouts' bone contacts (the spec's `contacts:` pairs: scapula spheres, humeral capsule and spheres
    # against the rib hull, a mesh). Without them (--no-rollout-contacts) the planner does not see the scapula
    # resting on the ribs (3 s semicircle 6.7 cm RMS in session 5). Against the hull itself
    # (--no-rollout-tangent-planes) they go through MuJoCo's general convex collider, 60 % of a rollout step
    # (60-90 us of 116-146 us); the default puts in the hull's place, in each pair, its tangent plane at the
    # pair's nearest points in the plan's start state (tangent_planes.py), against which the sphere and
    # capsule colliders are analytic: a rollout step of 53 us instead of 146 (mj_step, main 3883061).
    # Against the hull the collider iterates towards the model's ccd_tolerance (1e-6 m), its time growing
    # with the iteration cap (35), so penetrating pairs run to it: capped at 15 in hull rollouts, the contact
    # distances along a semicircle run stay within 0.07 mm of the plant's and a step costs 1.4 times less.
    # 0 keeps the model's cap (the plant's collider). Planes need no collider iterations.
    rollout_contacts: bool = True
    rollout_ccd_iterations: int = 15
    rollout_tangent_planes: bool = True
    w_position: float = 1.0  # per metre of tip distance, summed over sides
    w_control: float = 0.001  # per unit of ||u||^2 over all muscles
    temperature: float = 0.1  # mppi: softmax temperature, in units of the cost spread
    elite: int = 4  # cem: candidates averaged
    fd_step: float = 0.02  # gradient: knot perturbation of the finite differences, control units
    # gradient: line search steps max_step, max_step/3, ... (largest change of any knot, control units)
    max_step: float = 0.7
    line_search: int = 4
    explore: int = 0  # gradient: noisy copies of the nominal tried beside the line search
    # Choose each side's muscles by that side's share of J when the arms share
    # no dynamics (thorax fixed, no tendon across): N samples then explore
    # both sides independently, instead of one joint pick trading them off.
    split_sides: bool = True
    seed: int = 0
    nthread: int = 2

    def __post_init__(self) -> None:
        if self.method not in METHODS:
            raise ValueError(f"method must be one of {METHODS}, got {self.method!r}")
        if self.interpolation not in INTERPOLATIONS:
            raise ValueError(f"interpolation must be one of {INTERPOLATIONS}, got {self.interpolation!r}")
        if (self.knots < 1 or self.samples < 2 or self.replan_every < 1 or self.horizon_s <= 0
                or self.timestep_factor < 1 or self.line_search < 1 or self.fd_step <= 0
                or self.rollout_ccd_iterations < 0):
            raise ValueError("need knots >= 1, samples >= 2, replan_every >= 1, horizon_s > 0, "
                             "timestep_factor >= 1, line_search >= 1, fd_step > 0, rollout_ccd_iterations >= 0")


class Nominal(NamedTuple):
    """The plan the controller follows: knot values (K, nu) whose first knot sits at plan_time.

    Replaced whole, never edited in place, so a controller on another thread
    always reads a consistent plan.
    """

    knots: np.ndarray
    plan_time: float


def interpolation_weights(times: np.ndarray, knot_times: np.ndarray, kind: str) -> np.ndarray:
    """(T, K) matrix W with W @ knot_values = spline values at `times`; constant beyond the ends."""
    times = np.asarray(times, dtype=float)
    weights = np.zeros((len(times), len(knot_times)))
    rows = np.arange(len(times))
    if kind == "zero" or len(knot_times) == 1:
        index = np.clip(np.searchsorted(knot_times, times, side="right") - 1, 0, len(knot_times) - 1)
        weights[rows, index] = 1.0
        return weights
    clamped = np.clip(times, knot_times[0], knot_times[-1])
    upper = np.clip(np.searchsorted(knot_times, clamped, side="right"), 1, len(knot_times) - 1)
    lower = upper - 1
    fraction = (clamped - knot_times[lower]) / (knot_times[upper] - knot_times[lower])
    weights[rows, lower] = 1.0 - fraction
    weights[rows, upper] += fraction
    return weights


def rollout_contacts(config: PlannerConfig) -> str:
    """The rollouts' bone contacts in a word: the hull's tangent planes (tangent), as the plant's (plant), capped at
    N collider iterations (ccd N), or off."""
    if not config.rollout_contacts:
        return "off"
    if config.rollout_tangent_planes:
        return "tangent"
    return f"ccd {config.rollout_ccd_iterations}" if config.rollout_ccd_iterations else "plant"


def tip_sensor_name(side: str) -> str:
    return f"mpc_tip_{side}"


def gh_centre_name(side: str) -> str:
    """The site at the side's glenohumeral joint anchor and its framepos sensor (rollouts return its path)."""
    return f"mpc_gh_centre_{side}"


def target_marker_name(side: str) -> str:
    return f"mpc_target_{side}"


# A target marker: a small sphere that neither collides nor weighs anything.
MARKER_RADIUS_M = 0.015


def load_model(path: str | Path, report: Report, target_markers: bool = False) -> mujoco.MjModel:
    """A compiled shoulder model with a framepos sensor per end effector of its report and one per
    glenohumeral centre (a site at that joint's anchor, `gh_centre_name`), so rollouts return tip paths and
    the paths of the GH centres that shoulder-relative targets move with (trajectories.ShoulderRelative).

    target_markers: also a mocap body per side (`target_marker_name`) for a viewer's user to drag.
    And a plane per hull contact pair for the rollouts (tangent_planes), which nothing collides in the plant.
    Sensors, sites, mocap markers and those planes do not change the dynamics: the plant and the planner share this model.
    """
    spec = mujoco.MjSpec.from_file(str(path))
    for side in report.sides:
        if side.end_effector is None:
            continue
        spec.add_sensor(name=tip_sensor_name(side.label), type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=side.end_effector)
        glenohumeral = spec.joint(side.joint("glenohumeral"))
        glenohumeral.parent.add_site(name=gh_centre_name(side.label), pos=glenohumeral.pos)
        spec.add_sensor(name=gh_centre_name(side.label), type=mujoco.mjtSensor.mjSENS_FRAMEPOS,
                        objtype=mujoco.mjtObj.mjOBJ_SITE, objname=gh_centre_name(side.label))
        if target_markers:
            marker = spec.worldbody.add_body(name=target_marker_name(side.label), mocap=True)
            marker.add_geom(type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[MARKER_RADIUS_M, 0, 0], contype=0,
                            conaffinity=0, density=0, rgba=[0.9, 0.2, 0.2, 0.6])
    add_tangent_planes(spec)
    return spec.compile()


class Planner:
    """One planner bound to a model, a target trajectory and a seed."""

    def __init__(self, model: mujoco.MjModel, skeleton: Skeleton, config: PlannerConfig, targets: Targets) -> None:
        self.skeleton, self.config, self.targets = skeleton, config, targets
        self.model, self.tangent_planes = self.rollout_model(model, config)
        self.dt = self.model.opt.timestep
        self.nstep = self.horizon_steps(self.model, config)
        horizon = self.nstep * self.dt
        # Zero-order knots start equal segments, so every knot acts inside the horizon;
        # linear knots span it end to end.
        self.knot_offsets = (np.arange(config.knots) * horizon / config.knots if config.interpolation == "zero"
                             else np.linspace(0.0, horizon, config.knots))
        step_offsets = np.arange(self.nstep) * self.dt
        self.step_weights = interpolation_weights(step_offsets, self.knot_offsets, config.interpolation)
        self.low = np.where(model.actuator_ctrllimited, model.actuator_ctrlrange[:, 0], 0.0)
        self.high = np.where(model.actuator_ctrllimited, model.actuator_ctrlrange[:, 1], 1.0)
        self.nominal = Nominal(np.tile(self.low, (config.knots, 1)), 0.0)  # every muscle relaxed
        self.sigma = np.full_like(self.nominal.knots, config.noise)
        self.rng = np.random.default_rng(config.seed)
        self.tip_adr, self.centre_adr = (np.concatenate([
            model.sensor_adr[model.sensor(name(side)).id] + np.arange(3) for side in skeleton.sides
        ]) for name in (tip_sensor_name, gh_centre_name))
        self.pool = mujoco.rollout.Rollout(nthread=config.nthread)
        self.datas = [mujoco.MjData(self.model) for _ in range(max(config.nthread, 1))]
        self.state0 = np.empty(mujoco.mj_stateSize(model, STATE))
        self._outputs: dict[int, tuple[np.ndarray, np.ndarray]] = {}  # rollout count -> (states, sensors)
        self.last_cost = np.nan
        self.plans = 0
        self.rollout_steps = 0
        # Blocks of (actuator ids, side indices) whose cost terms are chosen together.
        if config.split_sides and skeleton.independent_arms(model):
            self.blocks = [(arm.muscles, [k]) for k, arm in enumerate(skeleton.arms.values())]
        else:
            self.blocks = [(np.arange(model.nu), list(range(len(skeleton.sides))))]

    @staticmethod
    def rollout_model(model: mujoco.MjModel, config: PlannerConfig) -> tuple[mujoco.MjModel, TangentPlanes | None]:
        """The model the rollouts step: the plant's, but for a timestep `timestep_factor` times longer and
        the contact settings of the config (the plant keeps the model's own); with the tangent planes that
        place its hull contacts (to be placed from each plan's start state), if the config has them."""
        rollout = copy.copy(model)
        rollout.opt.timestep = model.opt.timestep * config.timestep_factor
        if not config.rollout_contacts:
            rollout.opt.disableflags |= mujoco.mjtDisableBit.mjDSBL_CONTACT
        if config.rollout_ccd_iterations:
            rollout.opt.ccd_iterations = config.rollout_ccd_iterations
        planes = TangentPlanes(model, rollout) if config.rollout_contacts and config.rollout_tangent_planes else None
        return rollout, planes

    @staticmethod
    def horizon_steps(rollout_model: mujoco.MjModel, config: PlannerConfig) -> int:
        return max(1, round(config.horizon_s / rollout_model.opt.timestep))

    @property
    def batch_size(self) -> int:
        """Rollouts per `mujoco.rollout` call: the samples, or the gradient's nominal and perturbations."""
        if self.config.method != "gradient":
            return self.config.samples
        return 1 + self.config.knots * max(len(actuators) for actuators, _ in self.blocks)

    def close(self) -> None:
        self.pool.close()

    def control(self, time: float) -> np.ndarray:
        """The nominal spline's controls at `time` (held at its last knot past the horizon)."""
        knots, plan_time = self.nominal
        weights = interpolation_weights(np.array([time - plan_time]), self.knot_offsets, self.config.interpolation)
        return (weights @ knots)[0]

    def _shifted_nominal(self, time: float) -> np.ndarray:
        knots, plan_time = self.nominal
        weights = interpolation_weights(time - plan_time + self.knot_offsets, self.knot_offsets,
                                        self.config.interpolation)
        return weights @ knots

    def _noisy(self, nominal: np.ndarray, count: int) -> np.ndarray:
        """(count, K, nu) noisy copies of the nominal knots, clipped to the control range."""
        noise = self.rng.standard_normal((count, *nominal.shape)) * self.sigma
        return np.clip(nominal + noise, self.low, self.high)

    def _candidates(self, nominal: np.ndarray) -> np.ndarray:
        """(samples, K, nu) knot sets: the nominal itself first, then noisy copies."""
        noisy = self._noisy(nominal, self.config.samples - 1)
        return np.concatenate([nominal[None], noisy])

    def costs(self, controls: np.ndarray, sensors: np.ndarray, time: float) -> np.ndarray:
        """(samples, blocks) cost J of each block, averaged over the horizon; diverged rollouts cost inf.

        Summed over blocks this is the paper's J for the whole body.
        """
        tips = sensors[:, :, self.tip_adr].reshape(len(sensors), self.nstep, -1, 3)
        centres = sensors[:, :, self.centre_adr].reshape(tips.shape)
        target = targets_at(self.targets, time + self.dt * np.arange(1, self.nstep + 1), centres)  # (N, T, sides, 3)
        distance = np.linalg.norm(tips - target, axis=-1)  # (N, T, sides)
        effort = np.square(controls)  # (N, T, nu)
        costs = np.stack([
            (self.config.w_position * distance[:, :, sides].sum(axis=-1)
             + self.config.w_control * effort[:, :, actuators].sum(axis=-1)).mean(axis=1)
            for actuators, sides in self.blocks
        ], axis=1)
        return np.where(np.isfinite(costs), costs, np.inf)

    def _update(self, candidates: np.ndarray, costs: np.ndarray, actuators: np.ndarray) -> np.ndarray:
        """New nominal knots (K, len(actuators)) of one block from its candidates and costs."""
        method = self.config.method
        if method == "predictive":
            return candidates[int(np.argmin(costs))]
        if method == "mppi":
            finite = costs[np.isfinite(costs)]
            spread = np.median(finite) - finite.min()
            weights = np.exp(-(costs - finite.min()) / (self.config.temperature * spread + 1e-12))
            return np.tensordot(weights / weights.sum(), candidates, axes=1)
        elite = candidates[np.argsort(costs)[: self.config.elite]]
        # The elite spread is the next noise; the floor keeps exploring once it collapses.
        self.sigma[:, actuators] = np.maximum(elite.std(axis=0), 0.25 * self.config.noise)
        return elite.mean(axis=0)

    def _evaluate(self, candidates: np.ndarray, data: mujoco.MjData) -> np.ndarray:
        """(N, blocks) costs of N knot sets (N, K, nu) rolled out from the state in `data`."""
        controls = np.einsum("tk,nku->ntu", self.step_weights, candidates)
        if len(candidates) not in self._outputs:
            self._outputs[len(candidates)] = (np.empty((len(candidates), self.nstep, len(self.state0))),
                                              np.empty((len(candidates), self.nstep, self.model.nsensordata)))
        states, sensors = self._outputs[len(candidates)]
        # An explicit warm start makes every rollout independent of which pool thread ran before.
        self.pool.rollout(self.model, self.datas, self.state0[None], controls,
                          initial_warmstart=data.qacc_warmstart[None], state=states, sensordata=sensors)
        self.rollout_steps += len(candidates) * self.nstep
        return self.costs(controls, sensors, data.time)

    def _sampling_step(self, nominal: np.ndarray, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        candidates = self._candidates(nominal)
        costs = self._evaluate(candidates, data)
        knots = nominal.copy()
        for b, (actuators, _) in enumerate(self.blocks):
            knots[:, actuators] = self._update(candidates[:, :, actuators], costs[:, b], actuators)
        return knots, costs.min(axis=0)

    def _gradient_step(self, nominal: np.ndarray, data: mujoco.MjData) -> tuple[np.ndarray, np.ndarray]:
        """Projected finite-difference gradient descent on each block's J, step length by line search."""
        config = self.config
        width = max(len(actuators) for actuators, _ in self.blocks)
        knots = len(nominal)
        # Row 0 is the nominal; row 1 + k * width + j perturbs knot k of the j-th muscle of every block.
        perturbed = np.repeat(nominal[None], self.batch_size, axis=0)
        deltas = np.zeros((len(perturbed), len(self.blocks)))
        for b, (actuators, _) in enumerate(self.blocks):
            for k in range(knots):
                rows = 1 + k * width + np.arange(len(actuators))
                # Forward differences, backward at the upper bound of the control range.
                step = np.where(nominal[k, actuators] + config.fd_step <= self.high[actuators],
                                config.fd_step, -config.fd_step)
                perturbed[rows, k, actuators] += step
                deltas[rows, b] = step
        costs = self._evaluate(perturbed, data)
        directions = np.zeros_like(nominal)
        for b, (actuators, _) in enumerate(self.blocks):
            rows = 1 + np.arange(knots)[:, None] * width + np.arange(len(actuators))[None]
            gradient = (costs[rows, b] - costs[0, b]) / deltas[rows, b]  # (K, len(actuators))
            direction = -np.where(np.isfinite(gradient), gradient, 0.0)
            # Projected: no push past a bound the knot already sits on.
            at_low = nominal[:, actuators] <= self.low[actuators]
            at_high = nominal[:, actuators] >= self.high[actuators]
            direction[(at_low & (direction < 0)) | (at_high & (direction > 0))] = 0.0
            largest = np.abs(direction).max(initial=0.0)
            directions[:, actuators] = direction / largest if largest > 0 else 0.0
        lengths = config.max_step / 3.0 ** np.arange(config.line_search)
        trials = np.clip(nominal[None] + lengths[:, None, None] * directions[None], self.low, self.high)
        trials = np.concatenate([trials, self._noisy(nominal, config.explore)])
        trial_costs = self._evaluate(trials, data)
        new = nominal.copy()
        best = costs[0].copy()
        for b, (actuators, _) in enumerate(self.blocks):
            i = int(np.argmin(trial_costs[:, b]))
            if trial_costs[i, b] < best[b]:
                new[:, actuators], best[b] = trials[i][:, actuators], trial_costs[i, b]
        return new, best

    def plan(self, data: mujoco.MjData) -> float:
        """One planning step from the state in `data`; returns the sum of the blocks' lowest costs."""
        nominal = self._shifted_nominal(data.time)
        mujoco.mj_getState(self.model, data, self.state0, STATE)
        if self.tangent_planes is not None:
            self.tangent_planes.place(self.state0, STATE)
        step = self._gradient_step if self.config.method == "gradient" else self._sampling_step
        knots, best = step(nominal, data)
        self.nominal = Nominal(knots, data.time)
        self.plans += 1
        self.last_cost = float(best.sum())
        return self.last_cost
