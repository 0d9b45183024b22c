"""A small greedy planner for the executive's tests (the real one is `planner.solve`).

It expands goals with one alternative per token (the one that loads its agent least), orders the
tokens of each primitive timeline by earliest start (list scheduling), fills gaps with a legal
transition value and returns a `Plan` with its real temporal network (contingent links for
contingent values) and the guarantee checked by `planner.temporal`. No search, no optimality:
enough for replanning to be exercised with plans of the same shape as the solver's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from planner.domain.model import (
    Bounds,
    Domain,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    SynchronizationRule,
    TimelineRole,
)
from planner.domain.plan import (
    ORIGIN,
    ContingentLink,
    Guarantee,
    NetworkConstraint,
    Plan,
    PlanMetrics,
    PlanNetwork,
    PlanRelation,
    PlanStatus,
    PlanTimeline,
    PlanToken,
    Requirement,
    TokenKind,
)
from planner.executive.relations import End, point_constraints
from planner.temporal import TemporalNetwork, check_dynamic_controllability


@dataclass
class _Tok:
    id: str
    component: str
    timeline: str
    value: str
    kind: TokenKind
    problem: ProblemToken | None = None
    origin: Requirement | None = None
    rule: str | None = None


@dataclass
class _Builder:
    domain: Domain
    problem: Problem
    origin: int
    horizon: int
    tokens: list[_Tok] = field(default_factory=list)
    relations: list[PlanRelation] = field(default_factory=list)
    load: dict[str, int] = field(default_factory=dict)
    counter: int = 0

    @property
    def span(self) -> int:
        return self.horizon - self.origin

    def fresh(self) -> str:
        taken = {t.id for t in self.problem.tokens}
        while True:
            self.counter += 1
            name = f"t{self.counter}"
            if name not in taken:
                return name

    def rule_cost(self, rule: SynchronizationRule) -> int:
        agents = {a.component for a in self.domain.annotations.agents}
        cost = 0
        for spec in rule.tokens:
            if spec.component in agents:
                value = self.domain.state_variable(spec.component).value(spec.value)
                cost = max(cost, self.load.get(spec.component, 0) + value.expected_duration)
        return cost

    def expand(self, tok: _Tok, depth: int = 0) -> None:
        if depth > 20 or tok.kind is TokenKind.FACT:
            return
        options = [
            (rule_id, rule)
            for rule_id, rule in self.domain.rule_ids()
            if rule.component == tok.component and rule.value == tok.value
        ]
        if not options:
            return
        rule_id, rule = min(options, key=lambda o: self.rule_cost(o[1]))
        tok.rule = rule_id
        ids: dict[str, str] = {}
        children = []
        for spec in rule.tokens:
            child = _Tok(
                self.fresh(),
                spec.component,
                spec.timeline,
                spec.value,
                TokenKind.REQUIRED,
                origin=Requirement(tok.id, rule_id, spec.id),
            )
            ids[spec.id] = child.id
            self.tokens.append(child)
            children.append(child)
            value = self.domain.state_variable(spec.component).value(spec.value)
            self.load[spec.component] = self.load.get(spec.component, 0) + value.expected_duration
        for relation in rule.relations:
            source = tok.id if relation.source is None else ids[relation.source]
            self.relations.append(
                PlanRelation(relation.kind, source, ids[relation.target], relation.bounds, rule_id)
            )
        for child in children:
            self.expand(child, depth + 1)

    def duration(self, tok: _Tok) -> tuple[int, int]:
        value = self.domain.state_variable(tok.component).value(tok.value)
        bounds = value.duration.clamp_upper(self.span)
        lower, upper = bounds.lower, bounds.upper
        assert upper is not None
        if tok.problem is not None:
            extra = tok.problem.duration.clamp_upper(self.span)
            lower, upper = max(lower, extra.lower), min(upper, extra.upper or upper)
        return lower, upper

    def window(self, bounds: Bounds) -> tuple[int, int]:
        upper = self.horizon if bounds.upper is None else min(bounds.upper, self.horizon)
        return max(bounds.lower, self.origin) - self.origin, upper - self.origin


def _gap(
    domain: Domain, component: str, before: str, after: str, span: int
) -> tuple[int, int, str | None]:
    sv = domain.state_variable(component)
    direct = after in sv.value(before).successor_names
    for name in sv.value(before).successor_names:
        fill = sv.value(name)
        if after in fill.successor_names:
            upper = span if fill.duration.upper is None else fill.duration.upper
            return (0 if direct else fill.duration.lower), (span if direct else upper), name
    if direct:
        return 0, 0, None
    raise ValueError(f"{component}: no transition from {before} to {after}")


def greedy_plan(domain: Domain, problem: Problem, *, time_limit: float = 10.0) -> Plan:
    """Return a plan for `problem` (FEASIBLE, or INFEASIBLE when list scheduling fails)."""
    del time_limit
    horizon = problem.horizon if problem.horizon is not None else domain.horizon
    b = _Builder(domain, problem, domain.origin, horizon)
    for token in (*problem.facts, *problem.goals):
        kind = TokenKind.FACT if token.kind is ProblemTokenKind.FACT else TokenKind.GOAL
        b.tokens.append(
            _Tok(token.id, token.component, token.timeline, token.value, kind, problem=token)
        )
    for tok in list(b.tokens):
        b.expand(tok)
    for relation in problem.relations:
        assert relation.source is not None
        b.relations.append(
            PlanRelation(relation.kind, relation.source, relation.target, relation.bounds)
        )
    constraints: list[NetworkConstraint] = []
    contingent: list[ContingentLink] = []
    for tok in b.tokens:
        start, end = f"{tok.id}.start", f"{tok.id}.end"
        windows = (
            (b.window(tok.problem.start), b.window(tok.problem.end))
            if tok.problem is not None
            else ((0, b.span), (0, b.span))
        )
        constraints.append(NetworkConstraint(ORIGIN, start, *windows[0], "window"))
        constraints.append(NetworkConstraint(ORIGIN, end, *windows[1], "window"))
        lower, upper = b.duration(tok)
        value = domain.state_variable(tok.component).value(tok.value)
        if value.controllability.contingent:
            contingent.append(ContingentLink(start, end, lower, upper, tok.id))
        else:
            constraints.append(NetworkConstraint(start, end, lower, upper, "duration"))
    for relation in b.relations:
        for pc in point_constraints(relation.kind, relation.bounds):
            ends = {"A": relation.source, "B": relation.target}
            frm = f"{ends[pc.frm[0]]}.{pc.frm[1].value}"
            to = f"{ends[pc.to[0]]}.{pc.to[1].value}"
            upper = b.span if math.isinf(pc.upper) else int(pc.upper)
            constraints.append(NetworkConstraint(frm, to, int(pc.lower), upper, "relation"))
    points = [ORIGIN] + [f"{t.id}.{e.value}" for t in b.tokens for e in (End.START, End.END)]
    nominal = {
        t.id: domain.state_variable(t.component).value(t.value).expected_duration for t in b.tokens
    }

    def network(with_nominal: bool, cs: list[NetworkConstraint]) -> TemporalNetwork:
        net = TemporalNetwork(points)
        for c in cs:
            net.add_constraint(c.source, c.target, c.lower, c.upper)
        for link in contingent:
            if with_nominal:
                d = min(max(nominal[link.token], link.lower), link.upper)
                net.add_constraint(link.source, link.target, d, d)
            else:
                net.add_contingent(link.source, link.target, link.lower, link.upper)
        return net

    primitive = {sv.component for sv in domain.state_variables if sv.role is TimelineRole.PRIMITIVE}
    pending = [t for t in b.tokens if t.component in primitive]
    agents = {a.component for a in domain.annotations.agents}
    order: list[NetworkConstraint] = []
    fills: list[tuple[_Tok, _Tok, str | None]] = []
    budget = [3000]

    def search(pending: list[_Tok], last: dict[str, _Tok]) -> bool:
        """Order the pending tokens depth first, earliest start first (list scheduling)."""
        if not pending:
            return True
        current = network(True, constraints + order)
        if not current.is_consistent():
            return False
        bounds = current.bounds(ORIGIN)
        # Facts first, then locations (they span whole pallets), then agents, each by
        # earliest start: list scheduling that rarely needs to backtrack.
        candidates = sorted(
            pending,
            key=lambda t: (
                t.kind is not TokenKind.FACT,
                t.component in agents,
                bounds[f"{t.id}.start"][0],
                t.id,
            ),
        )
        for tok in candidates:
            budget[0] -= 1
            if budget[0] < 0:
                return False
            prev = last.get(tok.component)
            step: list[NetworkConstraint] = []
            fill: str | None = None
            if prev is not None:
                lo, hi, fill = _gap(domain, tok.component, prev.value, tok.value, b.span)
                step = [NetworkConstraint(f"{prev.id}.end", f"{tok.id}.start", lo, hi, "order")]
            if not network(True, constraints + order + step).is_consistent():
                continue
            order.extend(step)
            if prev is not None:
                fills.append((prev, tok, fill))
            if search([t for t in pending if t is not tok], {**last, tok.component: tok}):
                return True
            del order[len(order) - len(step) :]
            if prev is not None:
                fills.pop()
        return False

    status = PlanStatus.FEASIBLE if search(pending, {}) else PlanStatus.INFEASIBLE
    all_constraints = constraints + order
    if status is PlanStatus.INFEASIBLE or not network(True, all_constraints).is_consistent():
        return Plan(domain.name, problem.name, PlanStatus.INFEASIBLE, "greedy", b.origin, horizon)
    schedule = network(True, all_constraints).earliest_schedule(ORIGIN)
    envelope = network(False, all_constraints)
    windows = envelope.bounds(ORIGIN) if envelope.is_consistent() else {}
    dc = check_dynamic_controllability(envelope)
    guarantee = Guarantee.DYNAMIC if dc.controllable else Guarantee.NONE
    if not dc.controllable:
        status = PlanStatus.NOT_CONTROLLABLE

    def at(point: str) -> int:
        return b.origin + round(schedule[point])

    def window(point: str) -> Bounds:
        lo, hi = windows.get(point, (schedule[point], schedule[point]))
        return Bounds(b.origin + math.ceil(lo - 1e-9), b.origin + math.floor(hi + 1e-9))

    plan_tokens: dict[str, list[PlanToken]] = {}
    for tok in b.tokens:
        value = domain.state_variable(tok.component).value(tok.value)
        lower, upper = b.duration(tok)
        plan_tokens.setdefault(tok.component, []).append(
            PlanToken(
                id=tok.id,
                component=tok.component,
                timeline=tok.timeline,
                value=tok.value,
                kind=tok.kind,
                start=window(f"{tok.id}.start"),
                end=window(f"{tok.id}.end"),
                duration=Bounds(lower, upper),
                controllability=value.controllability,
                scheduled_start=at(f"{tok.id}.start"),
                scheduled_end=at(f"{tok.id}.end"),
                rule=tok.rule,
                origin=tok.origin,
            )
        )
    for k, (prev, nxt, fill) in enumerate(fills):
        s, e = at(f"{prev.id}.end"), at(f"{nxt.id}.start")
        if fill is None or e == s:
            continue
        sv = domain.state_variable(prev.component)
        plan_tokens[prev.component].append(
            PlanToken(
                id=f"{prev.component}.fill{k}",
                component=prev.component,
                timeline=prev.timeline,
                value=fill,
                kind=TokenKind.FILL,
                start=Bounds(s, s),
                end=Bounds(e, e),
                duration=sv.value(fill).duration.clamp_upper(b.span),
                controllability=sv.value(fill).controllability,
                scheduled_start=s,
                scheduled_end=e,
            )
        )
    timelines = tuple(
        PlanTimeline(
            sv.component,
            sv.timeline,
            sv.role,
            tuple(
                sorted(
                    plan_tokens.get(sv.component, ()),
                    key=lambda t: (t.scheduled_start, t.scheduled_end, t.id),
                )
            ),
        )
        for sv in domain.state_variables
    )
    ends = [
        t.scheduled_end
        for c in agents
        for t in plan_tokens.get(c, ())
        if t.kind is not TokenKind.FACT
    ]
    return Plan(
        domain=domain.name,
        problem=problem.name,
        status=status,
        objective="greedy",
        origin=b.origin,
        horizon=horizon,
        guarantee=guarantee,
        timelines=timelines,
        relations=tuple(b.relations),
        network=PlanNetwork(tuple(points), tuple(all_constraints), tuple(contingent)),
        metrics=PlanMetrics(makespan=(max(ends) - b.origin) if ends else 0),
    )
