"""Typed, frozen ARS configuration: defaults, YAML loading and validation in one place.

A config file is a flat YAML mapping whose keys spell out the paper's symbols; it sets any
subset of the fields below and the rest keep their defaults. Unknown keys, wrong types and
out-of-range values raise :class:`ConfigError` with a message that names the field.
"""

from __future__ import annotations

import dataclasses
import json
import math
import typing
from collections.abc import Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from ars_dist.update import FITNESS_CHOICES, WINSOR_K
from rlcore.config import ConfigError, ConfigKind, check_type, option, require
from rlcore.envs import HULL_ANGLES, MIRRORS, hull_angle, is_bipedal_walker, mirror, reward_threshold

if TYPE_CHECKING:
    from rlcore.evaluation import EvalSummary

SIGMA_CHOICES = ("all", "top", "none")
# What starts a training phase: a fixed iteration, the cheap evaluation reaching a mean, or a full
# check (solve_episodes fresh episodes, run once the cheap evaluation reaches the same mean)
# reaching it with at most check_max_falls falls.
PHASE_TRIGGERS = ("from_iteration", "when_eval_above", "when_check_above")
EVAL_TRIGGERS = ("when_eval_above", "when_check_above")
# What a phase may do as it begins, besides changing keys: from_answer: true starts it as a new
# run from the answer so far (see ARSConfig.phases).
PHASE_ACTIONS = ("from_answer",)
# Keys a training phase may change: they act per iteration, so a phase boundary is just an iteration.
PHASE_KEYS = (
    "num_directions",
    "orthogonal_directions",
    "step_size",
    "noise_std",
    "top_directions",
    "sigma_rewards",
    "fitness",
    "winsor_k",
    "step_size_decay",
    "noise_std_decay",
    "momentum",
    "max_episode_steps",
    "fall_penalty",
    "reward_clip",
    "reward_shift",
    "action_cost",
    "hull_angle_cost",
    "rollouts_per_direction",
    "replay_falls",
    "action_noise",
    "terrain_roughness",
)


@dataclass(frozen=True)
class ARSConfig:
    """Every knob of an ARS run. The field help strings are the documentation."""

    env_id: str = option("BipedalWalker-v3", "gymnasium environment id (continuous Box action space)")
    num_directions: int = option(16, "h: noise directions sampled per iteration (2h rollouts)")
    top_directions: int | None = option(
        None, "b (the study's m): best directions used in the update, by max(r+, r-); null: all h"
    )
    orthogonal_directions: bool = option(
        False,
        "make an iteration's h directions orthogonal (Gram-Schmidt, each keeping its Gaussian norm; "
        "in blocks of theta's size when h exceeds it): Choromanski et al. 2018's orthogonal "
        "exploration (no gain measured on BipedalWalker: docs/calibration.md, OD); false: independent "
        "Gaussians (the paper)",
    )
    step_size: float = option(0.02, "alpha: learning rate of the update")
    noise_std: float = option(0.03, "v: scale of the exploration noise, theta +/- v * delta")
    iterations: int = option(1500, "total training iterations of the run (resume continues up to it)")
    max_env_steps: int | None = option(
        None, "training budget: stop after the iteration that reaches this many env steps; null: no budget"
    )
    seed: int = option(0, "master seed; every direction and env seed derives from it and the iteration")
    init: str | None = option(
        None,
        "a new run starts from this checkpoint's theta and observation statistics (a .npz, a run dir or "
        "'pretrained[:NAME]', a shipped policy); null: the zero policy",
    )
    normalize_observations: bool = option(
        True, "V2 (true) or V1 (false) of Mania et al.: state normalization"
    )
    obs_std_floor: float = option(
        0.0,
        "V2: a feature whose observed std is below this is divided by it instead (BipedalWalker's lidar "
        "features have std 0.01-0.1); 0: only a zero std is replaced, by 1",
    )
    policy_bias: bool = option(
        False,
        "give the linear policy a bias: theta gets one more column, an offset added to each action "
        "(a = theta[:, :n] (s - mean) / std + theta[:, n]), searched like every weight; false: the "
        "paper's policy, whose action at the mean observation is 0",
    )
    mirror: bool = option(
        False,
        "search only policies symmetric under swapping the legs (BipedalWalker; rlcore.envs.MIRRORS): "
        "every noise direction is made symmetric and the observation statistics count each "
        "observation's mirror image too, so a run from the zero policy keeps a symmetric theta (half "
        "the free weights); from an init, theta keeps the init's asymmetric part",
    )
    sigma_rewards: str = option(
        "all",
        "rewards whose std normalizes the step: 'all' 2h (the study), 'top' the 2b selected "
        "(Mania et al.), 'none' (basic random search, no normalization)",
    )
    fitness: str = option(
        "returns",
        "what the update weighs directions by: 'returns' (the paper); 'ranks', the centered ranks of "
        "the iteration's 2h returns (Salimans et al.'s fitness shaping: a fall's -100 counts as one "
        "worst return, not as a hundred points); or 'winsorized', the returns with those below the "
        "median less winsor_k robust stds (1.4826 MAD) raised to that floor (a fall counts as a bad "
        "episode)",
    )
    winsor_k: float = option(
        WINSOR_K,
        "fitness 'winsorized': the floor's distance below the median in robust stds; a larger one "
        "leaves a fall more of its weight",
    )
    step_size_decay: float = option(1.0, "alpha at iteration i is step_size * step_size_decay**i")
    noise_std_decay: float = option(1.0, "v at iteration i is noise_std * noise_std_decay**i")
    momentum: float = option(
        0.0,
        "beta: theta moves by an exponential average of the ARS steps, velocity <- beta * velocity + "
        "(1 - beta) * step, so each step is as long as alpha makes it and its noise is averaged over "
        "about (1 + beta) / (1 - beta) iterations; the velocity is saved and goes back to zero on a "
        "restart; 0: the paper's step",
    )
    max_episode_steps: int | None = option(
        None, "training episode cap; null uses the env's own limit (evaluation always does)"
    )
    rollouts_per_direction: int = option(
        1,
        "training episodes of theta + v delta (and, on the same env seeds, of theta - v delta) per "
        "direction, whose mean returns are r+ and r-: more than 1 lowers the noise of a direction's "
        "returns from the env (a rare fall) at k times the env steps; the first uses the direction's "
        "env seed, the others seeds derived from it (rlcore.seeds.REPEAT)",
    )
    fall_penalty: float | None = option(
        None,
        "training only: reward given instead of the env's on the step of a fall (BipedalWalker's -100, "
        "unclipped; elsewhere a termination before the time limit); null: the env's",
    )
    reward_clip: float | None = option(
        None, "training only: clip each step's reward to [-c, c]; null: no clip"
    )
    reward_shift: float = option(0.0, "training only: added to every step's reward (after clipping)")
    action_cost: float = option(
        0.0,
        "training only: subtracted from every step's reward per unit of the action's L1 norm (after "
        "clipping), on top of the env's own charge (BipedalWalker's: 0.028 per unit of torque)",
    )
    hull_angle_cost: float = option(
        0.0,
        "training only: subtracted from every step's reward times the square of the hull's angle "
        "(radians) the step ends in (BipedalWalker's observation 0): the env charges a lean only "
        "by its change, so a gait that leans 0.6 rad all the way pays nothing for it",
    )
    replay_falls: int = option(
        0,
        "training only: up to N of an iteration's directions (the first ones) run on the env seeds "
        "of the previous iteration's directions that had an episode end in a fall, in direction "
        "order, so the terrains the policy trips on are tried again; 0: every env seed fresh",
    )
    action_noise: float = option(
        0.0,
        "training only: std of a Gaussian push added to every action of a training episode (then "
        "clipped to the action bounds), drawn from the episode's env seed, so theta + v delta and "
        "theta - v delta meet the same pushes; 0: none",
    )
    terrain_roughness: float = option(
        1.0,
        "training only (BipedalWalker, fast_env): the grass of the training episodes' terrains is "
        "this many times as rough as gymnasium's (its random slope steps scaled), so falls, rare on "
        "the real course, come often enough for a step to see them; evaluation and checks run the "
        "real course; 1: gymnasium's terrain",
    )
    eval_every: int = option(10, "cheap evaluation of the current policy every N iterations (0: never)")
    eval_episodes: int = option(10, "episodes of the cheap evaluation (unmodified reward)")
    solve_threshold: float | None = option(
        None,
        "mean return over 100 episodes that counts as solved; null: the env's gymnasium "
        "reward_threshold (BipedalWalker-v3: 300, gymnasium's verdict)",
    )
    solve_episodes: int = option(
        100, "episodes of the full check, run when the cheap evaluation reaches check_mean"
    )
    check_mean: float | None = option(
        None,
        "the full check passes at this mean (>= solve_threshold: a margin for new episodes); null: the same",
    )
    check_max_falls: float = option(
        1.0, "the full check passes only if at most this fraction of its episodes fall"
    )
    confirm_episodes: int = option(
        0,
        "when the full check passes, a second check on this many other fresh episodes must pass "
        "too (the same bar), so that a run is not solved by one lucky draw among many checks; "
        "0: no second check",
    )
    stop_when_solved: bool = option(True, "stop training once the full check passes")
    restart_env_steps: int | None = option(
        None,
        "restart a run whose phase restart_phase has not begun within this many env steps of its "
        "(re)start: theta, statistics and phases back to iteration 0's (the zero policy or init); the "
        "iteration count, and so every seed, goes on; null: never",
    )
    restart_phase: int = option(
        1,
        "the phase (1: the first of phases) a run must have begun within restart_env_steps; a later "
        "one restarts an attempt that walks but plateaus below that phase's trigger",
    )
    max_restarts: int = option(3, "restarts a run may make (see restart_env_steps)")
    fast_env: bool = option(
        True,
        "training rollouts of BipedalWalker step rlcore.fastwalker's class: gymnasium's floats bit for "
        "bit, ~1.7x faster (tests/test_fastwalker.py); evaluation always runs gymnasium's own class",
    )
    directions_per_task: int = option(1, "directions a worker runs per task (dynamic dispatch granularity)")
    tensorboard: bool = option(True, "also write TensorBoard scalars into the run dir")
    phases: tuple[dict[str, Any], ...] = option(
        (),
        "training schedule: a list of phases begun in order, each {TRIGGER, key: value, ...} with TRIGGER "
        "from_iteration: N (0-based), when_eval_above: X (from the iteration after the first cheap "
        "evaluation with mean >= X) or when_check_above: X (after the first full check, run when the "
        "cheap evaluation reaches X, with mean >= X and falls <= check_max_falls); its keys replace the "
        "values above, later phases on top of earlier ones; decays restart at a phase's first iteration; "
        "from_answer: true begins a phase as a new run from the best cheap evaluation's policy so far "
        "(docs/configs.md)",
    )

    def to_dict(self) -> dict[str, Any]:
        values = dataclasses.asdict(self)
        values["phases"] = [dict(p) for p in self.phases]
        return values

    def at(self, begun: Sequence[int]) -> tuple[ARSConfig, int]:
        """The config in force once the phases whose start iterations are begun have begun.

        Args:
            begun: the (0-based) iteration at which each of the first len(begun) phases began.

        Returns:
            The config with those phases laid over it in order (and no phases), and the
            iteration at which the last of them began (0 if none has).
        """
        changes: dict[str, Any] = {}
        for phase in self.phases[: len(begun)]:
            changes.update({k: v for k, v in phase.items() if k in PHASE_KEYS})
        return dataclasses.replace(self, phases=(), **changes), (begun[-1] if begun else 0)

    def advance(
        self,
        begun: tuple[int, ...],
        iteration: int,
        eval_mean: float | None = None,
        check: tuple[float, float] | None = None,
    ) -> tuple[int, ...]:
        """The phases begun by iteration: begun plus every next phase whose trigger has fired.

        Phases begin in list order, each at the earliest iteration at which its predecessor has
        begun and its own trigger holds: ``from_iteration: N`` once iteration >= N,
        ``when_eval_above: X`` when a cheap evaluation of the policy reached mean >= X (pass its
        mean as eval_mean; the phase then begins with the next iteration, numbered iteration),
        ``when_check_above: X`` when a full check of the policy, check = (mean, fall fraction),
        reached mean >= X with falls <= check_max_falls. A pure function of its arguments, so a
        run that stores begun resumes exactly.
        """
        begun = tuple(begun)
        while len(begun) < len(self.phases):
            phase = self.phases[len(begun)]
            start = phase.get("from_iteration")
            threshold = phase.get("when_eval_above")
            check_bar = phase.get("when_check_above")
            if start is not None and start <= iteration:
                begun += (iteration,)
            elif threshold is not None and eval_mean is not None and eval_mean >= threshold:
                begun += (iteration,)
            elif (
                check_bar is not None
                and check is not None
                and check[0] >= check_bar
                and check[1] <= self.check_max_falls
            ):
                begun += (iteration,)
            else:
                break
        return begun

    def check_due(self, begun: tuple[int, ...], eval_mean: float) -> bool:
        """Whether the next phase waits on a full check that a cheap evaluation of eval_mean calls for."""
        if len(begun) >= len(self.phases):
            return False
        bar = self.phases[len(begun)].get("when_check_above")
        return bar is not None and eval_mean >= bar

    def fork_conflict(
        self, other: ARSConfig, begun: tuple[int, ...], iteration: int, best_eval: float
    ) -> str | None:
        """What of other differs from this run's config in a way that could have changed the run
        by iteration (with phases begun at begun, best_eval its best cheap evaluation so far), or
        None: then other, run from zero, would have reached the very same state there, and
        continuing that state under other is other's run.

        Equal must be every key but the budget (iterations, max_env_steps) and tensorboard, every
        phase that has had an iteration run under it, and the trigger of each phase begun at
        iteration (by the evaluation just before it) and of the next one (it has not fired, so it
        must not have under other either). The next one may differ where it cannot have fired
        under other either: a from_iteration trigger at iteration or later, or, where both are
        when_eval_above, a bar above every evaluation so far (best_eval).
        """
        mine, theirs = self.to_dict(), other.to_dict()
        free = ("iterations", "max_env_steps", "tensorboard", "phases")
        for key in mine:
            if key not in free and mine[key] != theirs[key]:
                return f"{key} is {theirs[key]!r}, the run's is {mine[key]!r}"
        ran = sum(start < iteration for start in begun)
        if list(self.phases[:ran]) != list(other.phases[:ran]):
            k = next(k for k in range(ran) if k >= len(other.phases) or self.phases[k] != other.phases[k])
            return f"phase {k + 1}, which the run has trained in, differs"
        for k in range(ran, len(begun) + 1):
            here = _trigger(self.phases[k]) if k < len(self.phases) else None
            there = _trigger(other.phases[k]) if k < len(other.phases) else None
            if k < len(begun) and there is None:
                return f"phase {k + 1} has begun in the run, and the config has no phase {k + 1}"
            late = there is not None and there.get("from_iteration", -1) >= iteration
            unreached = (
                here is not None
                and there is not None
                and {"when_eval_above"} == set(here) == set(there)
                and there["when_eval_above"] > best_eval
            )
            if k == len(begun) and (there is None or late or unreached):
                continue
            if here != there:
                return f"phase {k + 1}'s trigger is {there}, the run's is {here}"
        return None

    def scheduled_starts(self, iteration: int) -> tuple[int, ...]:
        """begun for a run that has done iteration iterations under from_iteration phases only."""
        starts = []
        for phase in self.phases:
            if "from_iteration" not in phase or phase["from_iteration"] > iteration:
                break
            starts.append(phase["from_iteration"])
        return tuple(starts)

    def to_json(self) -> str:
        return json.dumps(self.to_dict(), sort_keys=True)

    @property
    def top(self) -> int:
        """b, with null meaning all h directions."""
        return self.num_directions if self.top_directions is None else self.top_directions

    @property
    def pass_mean(self) -> float:
        """The mean at which the cheap evaluation calls the full check, and the check passes."""
        return self.threshold if self.check_mean is None else self.check_mean

    def check_passes(self, check: EvalSummary) -> bool:
        """Whether a full check (or its confirmation) passes: mean >= pass_mean, falls <= check_max_falls."""
        return check.mean >= self.pass_mean and check.fall_fraction <= self.check_max_falls

    @property
    def threshold(self) -> float:
        """solve_threshold, which validation resolves from the env when it is null."""
        assert self.solve_threshold is not None, "an ARSConfig not built by from_mapping"
        return self.solve_threshold

    @property
    def shaped(self) -> bool:
        """Whether training rewards differ from the environment's."""
        return (
            self.fall_penalty is not None
            or self.reward_clip is not None
            or self.reward_shift != 0.0
            or self.action_cost != 0.0
            or self.hull_angle_cost != 0.0
        )


FIELDS = {f.name: f for f in dataclasses.fields(ARSConfig)}
_TYPES = typing.get_type_hints(ARSConfig)


def validate(cfg: ARSConfig) -> ARSConfig:
    """Checks every range, of the config and of each phase; returns cfg (with solve_threshold
    resolved from the env when null) or raises ConfigError."""
    if cfg.solve_threshold is None:
        cfg = dataclasses.replace(cfg, solve_threshold=reward_threshold(cfg.env_id))
    _check_values(cfg)
    require(
        not cfg.mirror or mirror(cfg.env_id) is not None,
        f"mirror: {cfg.env_id} has no known left-right mirror (rlcore.envs.MIRRORS has "
        f"{', '.join(sorted(MIRRORS))})",
    )
    orthogonal = cfg.orthogonal_directions or any(p.get("orthogonal_directions") for p in cfg.phases)
    require(
        not (cfg.mirror and orthogonal),
        "orthogonal_directions: not with mirror (a symmetric direction has half the free weights)",
    )
    require(
        not (cfg.mirror and cfg.policy_bias),
        "policy_bias: not with mirror (rlcore.envs.MIRRORS maps observations, not a bias)",
    )
    starts = [p["from_iteration"] for p in cfg.phases if "from_iteration" in p]
    require(starts == sorted(set(starts)), f"phases: from_iteration must increase, got {starts}")
    for trigger in (*EVAL_TRIGGERS, *PHASE_ACTIONS):
        require(
            cfg.eval_every >= 1 or all(trigger not in p for p in cfg.phases),
            f"phases: {trigger} needs the cheap evaluation (eval_every >= 1)",
        )
    require(
        cfg.restart_env_steps is None or bool(cfg.phases),
        "restart_env_steps: needs phases (a run restarts when its first phase has not begun)",
    )
    require(
        1 <= cfg.restart_phase <= max(1, len(cfg.phases)),
        f"restart_phase: must be in [1, {max(1, len(cfg.phases))}] (the phases), got {cfg.restart_phase}",
    )
    for k in range(len(cfg.phases)):
        try:
            _check_values(cfg.at((0,) * (k + 1))[0])
        except ConfigError as exc:
            raise ConfigError(f"phases[{k}]: {exc}") from None
    return cfg


def _check_values(cfg: ARSConfig) -> None:
    """The range of every key (phases aside), naming the field that is out of range."""
    require(cfg.num_directions >= 1, f"num_directions: must be >= 1, got {cfg.num_directions}")
    require(
        cfg.top_directions is None or 1 <= cfg.top_directions <= cfg.num_directions,
        f"top_directions: must be in [1, num_directions={cfg.num_directions}], got {cfg.top_directions}",
    )
    require(cfg.step_size > 0, f"step_size: must be > 0, got {cfg.step_size}")
    require(cfg.noise_std > 0, f"noise_std: must be > 0, got {cfg.noise_std}")
    require(cfg.iterations >= 1, f"iterations: must be >= 1, got {cfg.iterations}")
    require(
        cfg.max_env_steps is None or cfg.max_env_steps >= 1,
        f"max_env_steps: must be >= 1 or null, got {cfg.max_env_steps}",
    )
    require(cfg.obs_std_floor >= 0, f"obs_std_floor: must be >= 0, got {cfg.obs_std_floor}")
    require(0 <= cfg.seed < 2**63, f"seed: must be in [0, 2**63), got {cfg.seed}")
    require(
        cfg.sigma_rewards in SIGMA_CHOICES,
        f"sigma_rewards: must be one of {', '.join(SIGMA_CHOICES)}, got {cfg.sigma_rewards!r}",
    )
    require(
        cfg.fitness in FITNESS_CHOICES,
        f"fitness: must be one of {', '.join(FITNESS_CHOICES)}, got {cfg.fitness!r}",
    )
    require(cfg.winsor_k > 0, f"winsor_k: must be > 0, got {cfg.winsor_k}")
    require(0 <= cfg.momentum < 1, f"momentum: must be in [0, 1), got {cfg.momentum}")
    for name in ("step_size_decay", "noise_std_decay"):
        value = getattr(cfg, name)
        require(0 < value <= 1, f"{name}: must be in (0, 1], got {value}")
    require(
        cfg.max_episode_steps is None or cfg.max_episode_steps >= 1,
        f"max_episode_steps: must be >= 1 or null, got {cfg.max_episode_steps}",
    )
    require(
        cfg.reward_clip is None or cfg.reward_clip > 0,
        f"reward_clip: must be > 0 or null, got {cfg.reward_clip}",
    )
    require(cfg.action_cost >= 0, f"action_cost: must be >= 0, got {cfg.action_cost}")
    require(cfg.action_noise >= 0, f"action_noise: must be >= 0, got {cfg.action_noise}")
    require(cfg.terrain_roughness > 0, f"terrain_roughness: must be > 0, got {cfg.terrain_roughness}")
    require(
        cfg.terrain_roughness == 1 or (cfg.fast_env and is_bipedal_walker(cfg.env_id)),
        f"terrain_roughness: needs fast_env and a BipedalWalker env, got fast_env={cfg.fast_env} "
        f"and {cfg.env_id}",
    )
    require(cfg.hull_angle_cost >= 0, f"hull_angle_cost: must be >= 0, got {cfg.hull_angle_cost}")
    require(
        cfg.hull_angle_cost == 0 or hull_angle(cfg.env_id) is not None,
        f"hull_angle_cost: {cfg.env_id} has no known hull angle (rlcore.envs.HULL_ANGLES has "
        f"{', '.join(sorted(HULL_ANGLES))})",
    )
    require(cfg.eval_every >= 0, f"eval_every: must be >= 0, got {cfg.eval_every}")
    require(cfg.eval_episodes >= 1, f"eval_episodes: must be >= 1, got {cfg.eval_episodes}")
    require(
        cfg.check_mean is None or cfg.check_mean >= cfg.threshold,
        f"check_mean: must be >= solve_threshold={cfg.threshold} or null, got {cfg.check_mean}",
    )
    require(0 <= cfg.check_max_falls <= 1, f"check_max_falls: must be in [0, 1], got {cfg.check_max_falls}")
    require(cfg.solve_episodes >= 1, f"solve_episodes: must be >= 1, got {cfg.solve_episodes}")
    require(cfg.confirm_episodes >= 0, f"confirm_episodes: must be >= 0, got {cfg.confirm_episodes}")
    require(
        cfg.restart_env_steps is None or cfg.restart_env_steps >= 1,
        f"restart_env_steps: must be >= 1 or null, got {cfg.restart_env_steps}",
    )
    require(cfg.max_restarts >= 0, f"max_restarts: must be >= 0, got {cfg.max_restarts}")
    require(
        cfg.rollouts_per_direction >= 1,
        f"rollouts_per_direction: must be >= 1, got {cfg.rollouts_per_direction}",
    )
    require(
        0 <= cfg.replay_falls <= cfg.num_directions,
        f"replay_falls: must be in [0, num_directions={cfg.num_directions}], got {cfg.replay_falls}",
    )
    require(cfg.directions_per_task >= 1, f"directions_per_task: must be >= 1, got {cfg.directions_per_task}")


def _trigger(phase: dict[str, Any]) -> dict[str, Any]:
    return {k: v for k, v in phase.items() if k in PHASE_TRIGGERS}


def _check_phases(raw: Any) -> tuple[dict[str, Any], ...]:
    """Type-checks the phases list: mappings with one trigger (PHASE_TRIGGERS) and PHASE_KEYS only."""
    if not isinstance(raw, list | tuple):
        raise ConfigError(f"phases: expected a list of mappings, got {type(raw).__name__}")
    phases = []
    for k, phase in enumerate(raw):
        if not isinstance(phase, dict):
            raise ConfigError(f"phases[{k}]: expected a mapping, got {type(phase).__name__}")
        triggers = [t for t in PHASE_TRIGGERS if t in phase]
        if len(triggers) != 1:
            raise ConfigError(f"phases[{k}]: needs exactly one of {', '.join(PHASE_TRIGGERS)}")
        start = phase.get("from_iteration", 1)
        if not isinstance(start, int) or isinstance(start, bool) or start < 1:
            raise ConfigError(f"phases[{k}]: from_iteration must be an int >= 1, got {start!r}")
        threshold = phase.get(triggers[0], 0.0) if triggers[0] in EVAL_TRIGGERS else 0.0
        if (
            not isinstance(threshold, int | float)
            or isinstance(threshold, bool)
            or not math.isfinite(threshold)
        ):
            raise ConfigError(f"phases[{k}]: {triggers[0]} must be a number, got {threshold!r}")
        unknown = sorted(set(phase) - {*PHASE_TRIGGERS, *PHASE_KEYS, *PHASE_ACTIONS})
        if unknown:
            raise ConfigError(
                f"phases[{k}]: {unknown[0]!r} cannot change in a phase (phase keys: "
                f"{', '.join((*PHASE_KEYS, *PHASE_ACTIONS))})"
            )
        for action in PHASE_ACTIONS:
            if action in phase and not isinstance(phase[action], bool):
                raise ConfigError(f"phases[{k}]: {action} must be true or false, got {phase[action]!r}")
        try:
            checked = {
                name: check_type(name, value, _TYPES) if name in PHASE_KEYS else value
                for name, value in phase.items()
                if name not in PHASE_TRIGGERS
            }
        except ConfigError as exc:
            raise ConfigError(f"phases[{k}]: {exc}") from None
        trigger = {"from_iteration": start} if "from_iteration" in phase else {triggers[0]: float(threshold)}
        phases.append({**trigger, **checked})
    return tuple(phases)


ARS = ConfigKind(ARSConfig, validate, "ars_dist", "default", {"phases": _check_phases})
# from_mapping(values, base=None, source="config"), load_config(name_or_path=None, overrides=None),
# from_json(text) (the config a checkpoint stores) and bundled_names(): see ConfigKind.
from_mapping = ARS.from_mapping
load_config = ARS.load
from_json = ARS.from_json
bundled_names = ARS.bundled_names
