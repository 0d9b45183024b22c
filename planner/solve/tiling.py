"""A first plan for long repetitive problems: plan one block of goals, repeat it, shifted.

A shift of many pallets is often a batch repeated (0218, 1121, 1122, 1121, 0218, …). The whole
problem is too large for CP-SAT to find a good plan quickly (a 20-pallet shift: a first plan 45 %
above the lower bound in 10 s), while one batch is planned well in seconds. When the goals are
a block repeated, the block is planned on its own, its plan is copied once per repetition, each
copy shifted by the least offset that keeps every unary timeline's tokens apart with legal gaps.
The caller has the whole problem's model check and complete the copies (`search.complete`) and
starts its search from them (`run_stage(start=…)`), which improves the plan and reports the
whole problem's bound; a plan the model refuses is not used.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, replace

import numpy as np

from planner.domain.model import Domain, Problem, ProblemToken, TimelineRole
from planner.domain.plan import TokenKind
from planner.solve.expansion import Expansion, expand
from planner.solve.gaps import TransitionGaps
from planner.solve.model import ObjectiveExpression, PlanningModel, build_model
from planner.solve.objectives import DurationMode, Objective
from planner.solve.search import (
    DETERMINISTIC_PER_SECOND,
    Assignment,
    SolveOptions,
    add_hint,
    run_stage,
    run_subsolver,
)

#: Below this many candidates the whole problem is searched directly (a 4-pallet batch is ≈ 700).
MIN_CANDIDATES = 1_000
#: Share of the tiling's time for planning the block alone; the rest makes it periodic.
BLOCK_SHARE = 0.3
#: The block's least deterministic work, up to `BLOCK_MAX_SHARE` of the tiling's: a compiled
#: 4-pallet block reaches its optimum (502) with about 1 unit and is 10-12 % longer with the 0.4
#: units 30 % of a 10 s limit gives, which no periodic step recovers in the time left (a 20-pallet
#: shift at 10 s: 2 772 with 30 %, 2 515 with 70 %).
BLOCK_MIN_WORK = 1.0
BLOCK_MAX_SHARE = 0.7

_Key = tuple[object, ...]


@dataclass(frozen=True, slots=True)
class Tiling:
    """A hint for the whole problem: the block's plan repeated `copies` times, `shift` apart."""

    assignment: Assignment
    block_goals: int
    copies: int
    shift: int
    block_makespan: int


def repeated_block(problem: Problem) -> int | None:
    """Return the length of the shortest block of goals the problem's goals repeat (at least
    twice), or None: goals with time windows, relations between problem tokens, or facts after
    the origin tie the copies to absolute times, so those problems are not tiled."""
    goals = problem.goals
    if problem.relations or any(_windowed(g) for g in goals):
        return None
    if any(f.start.upper is None or f.start.upper > 0 for f in problem.facts):
        return None
    signature = [(g.component, g.timeline, g.value, g.arguments) for g in goals]
    for size in range(1, len(goals) // 2 + 1):
        if len(goals) % size == 0 and all(
            signature[i] == signature[i % size] for i in range(len(goals))
        ):
            return size
    return None


def _windowed(goal: ProblemToken) -> bool:
    return goal.start.upper is not None or goal.end.upper is not None or goal.start.lower > 0


def tile(
    domain: Domain,
    problem: Problem,
    expansion: Expansion,
    *,
    durations: DurationMode,
    time_limit: float,
    options: SolveOptions,
) -> Tiling | None:
    """Return the tiled hint for `problem` (see the module docstring), or None when the problem
    is small, not a repeated block, or the block has no plan within `time_limit`."""
    begun = time.perf_counter()
    if len(expansion.candidates) < MIN_CANDIDATES:
        return None
    size = repeated_block(problem)
    if size is None:
        return None
    goals = problem.goals
    # the block's share of the horizon (a compiled horizon is the sum of its goals' serial worst
    # cases): a horizon fitted to the block keeps its variables' domains, and CP-SAT's search
    # as good as on the batch planned alone
    horizon = problem.horizon if problem.horizon is not None else domain.horizon
    block_horizon = domain.origin + -(-(horizon - domain.origin) * size // len(goals))
    block_problem = replace(problem, tokens=(*problem.facts, *goals[:size]), horizon=block_horizon)
    block_expansion = expand(
        domain,
        block_problem,
        max_recursion=options.max_recursion,
        max_candidates=options.max_candidates,
    )
    block = build_model(
        domain,
        block_problem,
        block_expansion,
        durations=durations,
        with_risk=False,
        with_loads=False,
    )
    # the tiling's share of the solve's deterministic budget, as of its time
    work = DETERMINISTIC_PER_SECOND * time_limit
    if options.deterministic_limit is not None:
        work = options.deterministic_limit * time_limit / max(options.time_limit, 1e-9)
    share = block_share(work)
    block_options = replace(
        options, time_limit=share * time_limit, deterministic_limit=share * work
    )
    result = run_stage(
        block,
        block.objective(Objective(durations=durations)),
        time_limit=share * time_limit,
        options=block_options,
        started=time.perf_counter(),
        stage="block",
        progress=None,
    )
    if result.assignment is None:
        return None
    solution = result.assignment
    copies = len(goals) // size
    shift = _least_shift(block_expansion, solution, block.gaps, copies)
    remaining = time_limit - (time.perf_counter() - begun)
    periodic = _periodic(
        block,
        solution,
        shift,
        copies,
        time_limit=remaining,
        options=replace(options, time_limit=remaining, deterministic_limit=(1 - share) * work),
    )
    if periodic is not None:
        again = _least_shift(block_expansion, periodic, block.gaps, copies)
        if periodic.makespan + (copies - 1) * again < solution.makespan + (copies - 1) * shift:
            solution, shift = periodic, again
    ids = [g.id for g in goals]
    block_keys = _keys(block_expansion, ids)
    where = {key: i for i, key in enumerate(block_keys)}
    full_keys = _keys(expansion, ids)
    full_where = {key: i for i, key in enumerate(full_keys)}
    values = []
    for key in full_keys:
        copy, local = _local(key, size)
        if local not in where:
            return None  # the whole expansion differs from the block's (bounded unrolling)
        value = solution.candidates[where[local]]
        merged = value.merged_into
        if merged is not None:
            merged = full_where.get(_global(block_keys[merged], copy, size))
        offset = copy * shift
        values.append(
            replace(value, start=value.start + offset, end=value.end + offset, merged_into=merged)
        )
    makespan = solution.makespan + (copies - 1) * shift
    return Tiling(Assignment(tuple(values), makespan), size, copies, shift, solution.makespan)


def block_share(work: float) -> float:
    """Return the share of the tiling's deterministic `work` (and time) the block is planned in."""
    return min(max(BLOCK_SHARE, BLOCK_MIN_WORK / max(work, 1e-9)), BLOCK_MAX_SHARE)


def _keys(expansion: Expansion, goal_ids: list[str]) -> list[_Key]:
    """Return each candidate's place in the structure: its root (a fact's id, a goal's position)
    and the path of (alternative, token variable) below it."""
    position = {goal_id: i for i, goal_id in enumerate(goal_ids)}
    keys: list[_Key] = []
    for c in expansion.candidates:
        if c.parent is None:
            token = c.problem_token
            assert token is not None
            keys.append(
                ("goal", position[token.id]) if c.kind is TokenKind.GOAL else ("fact", token.id)
            )
            continue
        parent = expansion.candidates[c.parent]
        assert c.alternative is not None
        children = parent.alternatives[c.alternative].children
        spec = next(name for name, index in children.items() if index == c.index)
        keys.append((*keys[c.parent], (c.alternative, spec)))
    return keys


def _local(key: _Key, size: int) -> tuple[int, _Key]:
    if key[0] != "goal":
        return 0, key
    copy, goal = divmod(int(key[1]), size)  # type: ignore[call-overload]
    return copy, ("goal", goal, *key[2:])


def _global(key: _Key, copy: int, size: int) -> _Key:
    if key[0] != "goal":
        return key
    return ("goal", int(key[1]) + copy * size, *key[2:])  # type: ignore[call-overload]


def _least_shift(
    expansion: Expansion,
    solution: Assignment,
    gaps: dict[str, TransitionGaps],
    copies: int,
) -> int:
    """Return the least offset between copies of the block's plan that keeps every unary
    timeline's planned tokens (facts aside) apart with legal gaps between them."""
    tokens: dict[str, list[tuple[int, int, str]]] = {}
    for c, value in zip(expansion.candidates, solution.candidates, strict=True):
        planned = value.active and value.fresh and c.kind is not TokenKind.FACT
        if planned and c.role is TimelineRole.PRIMITIVE:
            tokens.setdefault(c.component, []).append((value.start, value.end, c.value))
    longest = solution.makespan + 1

    def legal(component: str, before: str, after: str, gap: int) -> bool:
        table = gaps[component]
        allowed = table.gaps(before, after)
        if gap > table.span:  # beyond what the block's sets are clipped to: open-ended or not
            return bool(allowed.intervals) and allowed.intervals[-1][1] >= table.span
        return allowed.contains(gap)

    def fits(shift: int) -> bool:
        for component, own in tokens.items():
            for copy in range(1, copies):
                offset = copy * shift
                for s1, e1, v1 in own:
                    for t2, u2, v2 in own:
                        s2, e2 = t2 + offset, u2 + offset
                        if e1 <= s2:
                            if not legal(component, v1, v2, s2 - e1):
                                return False
                        elif e2 <= s1:
                            if not legal(component, v2, v1, s1 - e2):
                                return False
                        else:
                            return False
        return True

    # Shifts that make two tokens overlap (or sit closer than the timeline's least legal gap)
    # form an interval per pair of tokens: skip them all at once, check the rest exactly.
    blocked: list[tuple[int, int]] = []
    for component, own in tokens.items():
        least = _least_gap(gaps[component], {v for _, _, v in own})
        starts = np.array([t[0] for t in own])
        ends = np.array([t[1] for t in own])
        # copy 0's token i, copy 1's token j (shifted by d): apart when j ends before i starts
        # by `least`, or starts after i ends by `least`
        lower = (starts[:, None] - ends[None, :] - least + 1).ravel()
        upper = (ends[:, None] - starts[None, :] + least - 1).ravel()
        blocked.extend(zip(lower.tolist(), upper.tolist(), strict=True))
    blocked.sort()
    shift = 1
    while shift <= longest:
        for lo, hi in blocked:
            if lo <= shift <= hi:
                shift = hi + 1
            elif lo > shift:
                break
        if fits(shift):
            return shift
        shift += 1
    return longest + 1


def _least_gap(table: TransitionGaps, values: set[str]) -> int:
    """Return the smallest legal gap between two tokens of `values` on the timeline."""
    sets = (table.gaps(u, w) for u in values for w in values)
    return min((g.minimum for g in sets if not g.empty), default=0)


def _periodic(
    block: PlanningModel,
    solution: Assignment,
    shift: int,
    copies: int,
    *,
    time_limit: float,
    options: SolveOptions,
) -> Assignment | None:
    """Return a block plan whose copies, `period` apart, end the whole problem soonest.

    The block's own best plan packs its agents from its first to its last time unit, so its
    copies cannot overlap at all; a slightly longer block whose ends interleave with the next
    copy's start makes the repeated plan shorter (20 pallets: 502 every 502 gives 2 510, a 540
    block every 483 gives 2 472).
    The block's model gets a period variable P and, on every unary timeline, the intervals of a
    copy shifted by P in the same no-overlap as the block's own; it minimizes
    (copies − 1)·P + makespan from the plain tiling. Timelines whose legal gaps are not one plain
    interval (where a no-overlap is not exact) are left to the caller: None.
    """
    model = block.model
    period = model.new_int_var(1, block.horizon, "period")
    longest = 0
    timelines: dict[str, list[int]] = {}
    for c in block.expansion.candidates:
        if c.role is TimelineRole.PRIMITIVE and c.can_be_fresh and c.kind is not TokenKind.FACT:
            timelines.setdefault(c.component, []).append(c.index)
    span = block.horizon - block.origin
    for component, members in timelines.items():
        table = block.gaps[component]
        values = {block.expansion.candidates[i].value for i in members}
        stretch = _least_gap(table, values)
        if not all(table.gaps(u, w).is_interval(stretch, span) for u in values for w in values):
            return None
        longest = max(longest, stretch)
        intervals = []
        for i in members:
            v = block.vars[i]
            intervals.append(
                model.new_optional_interval_var(
                    v.start, v.duration + stretch, v.end + stretch, v.fresh, f"p{i}"
                )
            )
            start = model.new_int_var(0, 2 * block.horizon, f"ps{i}")
            end = model.new_int_var(0, 2 * block.horizon + stretch, f"pe{i}")
            model.add(start == v.start + period)
            model.add(end == v.end + period + stretch)
            intervals.append(
                model.new_optional_interval_var(start, v.duration + stretch, end, v.fresh, f"q{i}")
            )
        model.add_no_overlap(intervals)
    # copies two apart never meet: a block ends within two periods
    model.add(block.makespan - block.origin + longest <= 2 * period)
    total = (copies - 1) * period + block.makespan - block.origin
    add_hint(block, solution)
    model.add_hint(period, shift)
    # CP-SAT's LP-based search finds the interleaving where the single worker's phases, capped
    # by a small deterministic budget, found none
    assert options.deterministic_limit is not None
    return run_subsolver(
        block,
        ObjectiveExpression(total, 1),
        subsolver="default_lp",
        time_limit=time_limit,
        deterministic_limit=options.deterministic_limit,
        options=options,
    )
