"""Check a plan against its domain and problem, from the IR alone (no synthesis code).

Checks: goals and facts present within their windows; every token within the horizon and its
duration bounds; every token of a value with rules satisfying exactly one alternative (its
token variables present, of the right value, with the right markers, every relation holding);
unary timelines without overlap and with legal transitions in every gap. Each timing check is
made twice: at the plan's earliest-start schedule, and as a guarantee of the plan's temporal
network (the network must *entail* it, for every execution it allows; a contingent duration the
network squeezes is a violation).
"""

from __future__ import annotations

from collections.abc import Iterable
from itertools import pairwise

from planner.domain.model import (
    Bounds,
    Domain,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    StateVariable,
    TemporalRelation,
    TimelineRole,
    TokenMarker,
)
from planner.domain.plan import Plan, PlanToken, Requirement, TokenKind
from planner.validate.distances import NetworkDistances, relation_distances
from planner.validate.report import ValidationReport, Violation, ViolationKind
from planner.validate.transitions import fillable


def validate_plan(
    domain: Domain, problem: Problem, plan: Plan, *, observed: bool = False
) -> ValidationReport:
    """Return every way `plan` breaks the semantics of `domain` and `problem`.

    `observed`: the plan's times happened (an executed timeline, e.g. the executive's
    `ExecutionResult.executed_plan()`): contingent durations were observed, so they are checked
    against their bounds like any other instead of as contingent links of the network.
    """
    return _Validator(domain, problem, plan, observed=observed).run()


class _Validator:
    def __init__(self, domain: Domain, problem: Problem, plan: Plan, *, observed: bool) -> None:
        self.observed = observed
        self.domain = domain
        self.problem = problem
        self.plan = plan
        self.horizon = problem.horizon if problem.horizon is not None else domain.horizon
        self.origin = domain.origin
        self.span = self.horizon - self.origin
        self.violations: list[Violation] = []
        self.tokens: dict[str, PlanToken] = {}
        self.relations_checked = 0
        self.rule_ids = {id(rule): rule_id for rule_id, rule in domain.rule_ids()}
        self.rules_by_id = {rule_id: rule for rule_id, rule in domain.rule_ids()}
        self.network: NetworkDistances | None = None

    def add(
        self,
        kind: ViolationKind,
        message: str,
        *,
        token: str | None = None,
        rule: str | None = None,
        relation: str | None = None,
    ) -> None:
        self.violations.append(Violation(kind, message, token, rule, relation))

    def run(self) -> ValidationReport:
        if not self.plan.status.has_plan:
            self.add(ViolationKind.NO_PLAN, f"the plan has status {self.plan.status.value}")
            return self.report()
        self.index_tokens()
        self.read_network()
        self.check_problem_tokens()
        for token in self.tokens.values():
            self.check_bounds(token)
        self.check_requirements()
        for token in self.tokens.values():
            self.check_rule(token)
        self.check_problem_relations()
        for sv in self.domain.state_variables:
            if sv.role is TimelineRole.PRIMITIVE:
                self.check_unary(sv)
        self.check_schedule_in_network()
        return self.report()

    def report(self) -> ValidationReport:
        return ValidationReport(tuple(self.violations), len(self.tokens), self.relations_checked)

    # -- tokens and network ----------------------------------------------------------------

    def index_tokens(self) -> None:
        components = {sv.component: sv for sv in self.domain.state_variables}
        for token in self.plan.tokens():
            if token.id in self.tokens:
                self.add(ViolationKind.DUPLICATE_TOKEN, f"token id {token.id} is used twice")
                continue
            sv = components.get(token.component)
            if sv is None or not sv.has_value(token.value) or sv.timeline != token.timeline:
                self.add(
                    ViolationKind.UNKNOWN_ELEMENT,
                    f"token {token.id} names {token.component}.{token.timeline}.{token.value}, "
                    f"which domain {self.domain.name} does not declare",
                    token=token.id,
                )
                continue
            self.tokens[token.id] = token

    def read_network(self) -> None:
        if self.plan.network is None:
            self.add(ViolationKind.INCONSISTENT, "the plan has no temporal network")
            return
        network = NetworkDistances(self.plan.network)
        for point in dict.fromkeys(network.unknown):
            self.add(
                ViolationKind.INCONSISTENT, f"a network constraint names unknown point {point}"
            )
        if not network.consistent:
            self.add(ViolationKind.INCONSISTENT, "the plan's temporal network has no solution")
            return
        if not network.has(self.plan.network.origin):
            self.add(ViolationKind.INCONSISTENT, "the network has no origin time point")
            return
        self.network = network
        for token in self.tokens.values():
            if token.kind is TokenKind.FILL:
                continue
            for point in (token.start_point, token.end_point):
                if not network.has(point):
                    self.add(
                        ViolationKind.NOT_ENFORCED,
                        f"token {token.id} ({token.value}) has no time point {point} in the "
                        "network",
                        token=token.id,
                    )

    def _in_network(self, *tokens: PlanToken) -> bool:
        return self.network is not None and all(
            t.kind is not TokenKind.FILL
            and self.network.has(t.start_point)
            and self.network.has(t.end_point)
            for t in tokens
        )

    def _entails(self, x: str, y: str, lower: int, upper: int | None) -> tuple[bool, float, float]:
        """Return whether the network entails lower ≤ t[y] − t[x] ≤ upper, and its range."""
        assert self.network is not None
        low, high = self.network.earliest(x, y), self.network.latest(x, y)
        ok = low >= lower and (upper is None or upper >= self.span or high <= upper)
        return ok, low, high

    def _origin(self) -> str:
        assert self.plan.network is not None
        return self.plan.network.origin

    # -- goals, facts, horizon, durations --------------------------------------------------

    def check_problem_tokens(self) -> None:
        for problem_token in self.problem.tokens:
            token = self.tokens.get(problem_token.id)
            kind = TokenKind.GOAL if problem_token.kind is ProblemTokenKind.GOAL else TokenKind.FACT
            missing = (
                ViolationKind.MISSING_GOAL if kind is TokenKind.GOAL else ViolationKind.MISSING_FACT
            )
            what = (
                f"{problem_token.kind.value} {problem_token.id} "
                f"({problem_token.component}.{problem_token.value})"
            )
            if token is None:
                self.add(missing, f"{what} is not in the plan", token=problem_token.id)
                continue
            if (token.component, token.value, token.kind) != (
                problem_token.component,
                problem_token.value,
                kind,
            ):
                self.add(
                    missing,
                    f"{what}: the plan's token {token.id} is a {token.kind.value} of "
                    f"{token.component}.{token.value}",
                    token=token.id,
                )
                continue
            self._check_window(
                problem_token,
                token,
                "start",
                window=problem_token.start,
                time=token.scheduled_start,
                point=token.start_point,
            )
            self._check_window(
                problem_token,
                token,
                "end",
                window=problem_token.end,
                time=token.scheduled_end,
                point=token.end_point,
            )

    def _check_window(
        self,
        problem_token: ProblemToken,
        token: PlanToken,
        which: str,
        *,
        window: Bounds,
        time: int,
        point: str,
    ) -> None:
        what = f"{problem_token.kind.value} {problem_token.id}"
        upper = self.horizon if window.upper is None else min(window.upper, self.horizon)
        if not window.lower <= time <= upper:
            self.add(
                ViolationKind.WINDOW,
                f"{what} {which}s at {time}, outside its window [{window.lower}, {upper}]",
                token=token.id,
            )
        if self._in_network(token):
            ok, low, high = self._entails(
                self._origin(), point, window.lower - self.origin, upper - self.origin
            )
            if not ok:
                self.add(
                    ViolationKind.NOT_ENFORCED,
                    f"{what}: the network lets its {which} range over "
                    f"[{low + self.origin:g}, {high + self.origin:g}], beyond its window "
                    f"[{window.lower}, {upper}]",
                    token=token.id,
                )

    def _duration_bounds(self, token: PlanToken) -> tuple[int, int]:
        value = self.domain.state_variable(token.component).value(token.value)
        lower, upper = value.duration.lower, value.duration.upper
        upper = self.span if upper is None else min(upper, self.span)
        problem_token = next((t for t in self.problem.tokens if t.id == token.id), None)
        if problem_token is not None and token.kind is not TokenKind.FILL:
            lower = max(lower, problem_token.duration.lower)
            if problem_token.duration.upper is not None:
                upper = min(upper, problem_token.duration.upper)
        return min(lower, upper), upper

    def check_bounds(self, token: PlanToken) -> None:
        if token.scheduled_start < self.origin or token.scheduled_end > self.horizon:
            self.add(
                ViolationKind.HORIZON,
                f"token {token.id} ({token.value}) is scheduled over [{token.scheduled_start}, "
                f"{token.scheduled_end}], outside [{self.origin}, {self.horizon}]",
                token=token.id,
            )
        lower, upper = self._duration_bounds(token)
        duration = token.scheduled_end - token.scheduled_start
        if not lower <= duration <= upper:
            self.add(
                ViolationKind.DURATION,
                f"token {token.id} ({token.component}.{token.value}) lasts {duration}, outside "
                f"its value's bounds [{lower}, {upper}]",
                token=token.id,
            )
        if not self._in_network(token):
            return
        origin = self._origin()
        for point, which in ((token.start_point, "start"), (token.end_point, "end")):
            ok, low, high = self._entails(origin, point, 0, self.span)
            if not ok:
                self.add(
                    ViolationKind.HORIZON,
                    f"the network lets token {token.id}'s {which} range over "
                    f"[{low + self.origin:g}, {high + self.origin:g}], beyond "
                    f"[{self.origin}, {self.horizon}]",
                    token=token.id,
                )
        value = self.domain.state_variable(token.component).value(token.value)
        assert self.plan.network is not None and self.network is not None
        links = [c for c in self.plan.network.contingent if c.source == token.start_point]
        if value.controllability.contingent and not self.observed:
            link = next((c for c in links if c.target == token.end_point), None)
            if link is None:
                self.add(
                    ViolationKind.CONTINGENT,
                    f"token {token.id} ({token.value}) has a contingent duration but no "
                    "contingent link in the network",
                    token=token.id,
                )
                return
            if (link.lower, link.upper) != (lower, upper):
                self.add(
                    ViolationKind.CONTINGENT,
                    f"token {token.id} ({token.value}): the contingent link is "
                    f"[{link.lower}, {link.upper}], the value's bounds are [{lower}, {upper}]",
                    token=token.id,
                )
            latest = self.network.latest(token.start_point, token.end_point)
            earliest = self.network.earliest(token.start_point, token.end_point)
            if latest < upper or earliest > lower:
                self.add(
                    ViolationKind.CONTINGENT,
                    f"token {token.id} ({token.value}): the network squeezes its contingent "
                    f"duration [{lower}, {upper}] to [{earliest:g}, {latest:g}]",
                    token=token.id,
                )
            return
        ok, low, high = self._entails(token.start_point, token.end_point, lower, upper)
        if not ok:
            self.add(
                ViolationKind.NOT_ENFORCED,
                f"the network lets token {token.id} ({token.value}) last "
                f"[{low:g}, {high:g}], beyond its bounds [{lower}, {upper}]",
                token=token.id,
            )

    # -- rules -----------------------------------------------------------------------------

    def check_requirements(self) -> None:
        """Check each claimed requirement names a real rule variable of a real trigger."""
        self.satisfiers: dict[tuple[str, str, str], list[PlanToken]] = {}
        for token in self.tokens.values():
            if token.kind is TokenKind.REQUIRED and token.origin is None:
                self.add(
                    ViolationKind.ORPHAN,
                    f"token {token.id} ({token.value}) is marked required but no rule requires it",
                    token=token.id,
                )
            for requirement in token.requirements:
                if self._requirement_ok(token, requirement):
                    key = (requirement.parent, requirement.rule, requirement.spec)
                    self.satisfiers.setdefault(key, []).append(token)

    def _requirement_ok(self, token: PlanToken, requirement: Requirement) -> bool:
        parent = self.tokens.get(requirement.parent)
        rule = self.rules_by_id.get(requirement.rule)
        problem = None
        if parent is None:
            problem = f"names parent {requirement.parent}, which is not in the plan"
        elif rule is None:
            problem = f"names rule {requirement.rule}, which the domain does not have"
        elif parent.rule != requirement.rule:
            problem = (
                f"names rule {requirement.rule}, but its parent {parent.id} satisfies "
                f"{parent.rule or 'no rule'}"
            )
        elif not any(spec.id == requirement.spec for spec in rule.tokens):
            problem = f"names variable {requirement.spec}, which rule {requirement.rule} lacks"
        if problem is None:
            return True
        self.add(
            ViolationKind.BAD_REQUIREMENT,
            f"token {token.id} ({token.value}) {problem}",
            token=token.id,
            rule=requirement.rule,
        )
        return False

    def check_rule(self, token: PlanToken) -> None:
        if token.kind is TokenKind.FACT:
            return  # facts are given, their rules are not applied (as in PLATINUm)
        alternatives = [
            self.rule_ids[id(rule)] for rule in self.domain.rules_for(token.component, token.value)
        ]
        if not alternatives:
            if token.rule is not None:
                self.add(
                    ViolationKind.BAD_REQUIREMENT,
                    f"token {token.id} ({token.value}) claims rule {token.rule}, but its value "
                    "has no rules",
                    token=token.id,
                    rule=token.rule,
                )
            return
        if token.rule not in alternatives:
            self.add(
                ViolationKind.MISSING_RULE,
                f"token {token.id} ({token.component}.{token.value}) must satisfy one of "
                f"{', '.join(alternatives)}; it names {token.rule or 'none'}",
                token=token.id,
                rule=token.rule,
            )
            return
        rule = self.rules_by_id[token.rule]
        chosen: dict[str, PlanToken] = {}
        for spec in rule.tokens:
            found = self.satisfiers.get((token.id, token.rule, spec.id), [])
            where = f"rule {token.rule} of token {token.id}"
            if not found:
                self.add(
                    ViolationKind.MISSING_TOKEN,
                    f"{where} needs token {spec.id} ({spec.component}.{spec.value}); "
                    "no token of the plan satisfies it",
                    token=token.id,
                    rule=token.rule,
                )
                continue
            if len(found) > 1:
                self.add(
                    ViolationKind.MISSING_TOKEN,
                    f"{where}: variable {spec.id} is claimed by several tokens "
                    f"({', '.join(t.id for t in found)})",
                    token=token.id,
                    rule=token.rule,
                )
            satisfier = found[0]
            if (satisfier.component, satisfier.value) != (spec.component, spec.value):
                self.add(
                    ViolationKind.WRONG_TOKEN,
                    f"{where} needs {spec.id} = {spec.component}.{spec.value}; token "
                    f"{satisfier.id} is {satisfier.component}.{satisfier.value}",
                    token=satisfier.id,
                    rule=token.rule,
                )
                continue
            created = satisfier.origin == Requirement(token.id, token.rule, spec.id)
            if TokenMarker.FORCE_EXPANSION in spec.markers and not created:
                self.add(
                    ViolationKind.MARKER,
                    f"{where}: {spec.id} is marked <!> (never unify), but token {satisfier.id} "
                    "was unified with it",
                    token=satisfier.id,
                    rule=token.rule,
                )
            if TokenMarker.FORCE_UNIFICATION in spec.markers and created:
                self.add(
                    ViolationKind.MARKER,
                    f"{where}: {spec.id} is marked <?> (must unify), but token {satisfier.id} "
                    "was created for it",
                    token=satisfier.id,
                    rule=token.rule,
                )
            chosen[spec.id] = satisfier
        for relation in rule.relations:
            source = token if relation.source is None else chosen.get(relation.source)
            target = chosen.get(relation.target)
            if source is not None and target is not None:
                self.check_relation(relation, source, target, rule=token.rule)

    def check_relation(
        self, relation: TemporalRelation, a: PlanToken, b: PlanToken, *, rule: str | None
    ) -> None:
        self.relations_checked += 1
        text = f"{a.id} {relation.kind.value}{''.join(f' {x}' for x in relation.bounds)} {b.id}"
        where = f"rule {rule}" if rule else "the problem"
        if not relation.kind.planner_supported:
            self.add(
                ViolationKind.RELATION,
                f"{where}: relation {text} has no meaning in PLATINUm's semantics",
                token=a.id,
                rule=rule,
                relation=text,
            )
            return
        ends = {"A": a, "B": b}
        for d in relation_distances(relation.kind, relation.bounds):
            x_token, y_token = ends[d.frm[0]], ends[d.to[0]]
            x_time = x_token.scheduled_start if d.frm[1] == "s" else x_token.scheduled_end
            y_time = y_token.scheduled_start if d.to[1] == "s" else y_token.scheduled_end
            distance = y_time - x_time
            x_name = f"{x_token.id}.{'start' if d.frm[1] == 's' else 'end'}"
            label = f"{x_name} → {y_token.id}.{'start' if d.to[1] == 's' else 'end'}"
            upper = "+INF" if d.upper is None else d.upper
            if distance < d.lower or (d.upper is not None and distance > d.upper):
                self.add(
                    ViolationKind.RELATION,
                    f"{where}: {text} fails at the schedule: {label} is {distance}, "
                    f"not in [{d.lower}, {upper}]",
                    token=a.id,
                    rule=rule,
                    relation=text,
                )
            if self._in_network(x_token, y_token):
                x = x_token.start_point if d.frm[1] == "s" else x_token.end_point
                y = y_token.start_point if d.to[1] == "s" else y_token.end_point
                ok, low, high = self._entails(x, y, d.lower, d.upper)
                if not ok:
                    self.add(
                        ViolationKind.NOT_ENFORCED,
                        f"{where}: the network does not guarantee {text}: {label} may range "
                        f"over [{low:g}, {high:g}], not within [{d.lower}, {upper}]",
                        token=a.id,
                        rule=rule,
                        relation=text,
                    )

    def check_problem_relations(self) -> None:
        for relation in self.problem.relations:
            a = self.tokens.get(relation.source or "")
            b = self.tokens.get(relation.target)
            if a is not None and b is not None:
                self.check_relation(relation, a, b, rule=None)

    # -- unary timelines -------------------------------------------------------------------

    def check_unary(self, sv: StateVariable) -> None:
        tokens = sorted(
            (t for t in self.tokens.values() if t.component == sv.component),
            key=lambda t: (t.scheduled_start, t.scheduled_end, t.id),
        )
        for a, b in pairwise(tokens):
            if b.scheduled_start < a.scheduled_end:
                self.add(
                    ViolationKind.OVERLAP,
                    f"{sv.component} is unary, but {a.id} ({a.value}) over [{a.scheduled_start}, "
                    f"{a.scheduled_end}] overlaps {b.id} ({b.value}) over [{b.scheduled_start}, "
                    f"{b.scheduled_end}]",
                    token=a.id,
                )
                continue
            gap = b.scheduled_start - a.scheduled_end
            if gap == 0:
                if b.value not in sv.value(a.value).successor_names:
                    self.add(
                        ViolationKind.TRANSITION,
                        f"{sv.component}: {b.id} ({b.value}) follows {a.id} ({a.value}) at "
                        f"{a.scheduled_end}, but {b.value} is not a successor of {a.value}",
                        token=b.id,
                    )
            elif not fillable(sv, a.value, b.value, gap, self.span):
                self.add(
                    ViolationKind.TRANSITION,
                    f"{sv.component}: the gap of {gap} between {a.id} ({a.value}) and {b.id} "
                    f"({b.value}) cannot be filled by legal transitions",
                    token=b.id,
                )
        self._check_orders(sv, [t for t in tokens if t.kind is not TokenKind.FILL])

    def _check_orders(self, sv: StateVariable, tokens: Iterable[PlanToken]) -> None:
        """The network must keep consecutive tokens of a unary timeline apart."""
        ordered = list(tokens)
        for a, b in pairwise(ordered):
            if not self._in_network(a, b):
                continue
            ok, low, _ = self._entails(a.end_point, b.start_point, 0, None)
            if not ok:
                self.add(
                    ViolationKind.NOT_ENFORCED,
                    f"{sv.component} is unary, but the network lets {b.id} ({b.value}) start "
                    f"{-low:g} before {a.id} ({a.value}) ends",
                    token=b.id,
                )

    def check_schedule_in_network(self) -> None:
        if self.plan.network is None or self.network is None:
            return
        times: dict[str, int] = {self.plan.network.origin: self.origin}
        for token in self.tokens.values():
            times[token.start_point] = token.scheduled_start
            times[token.end_point] = token.scheduled_end
        for c in self.plan.network.constraints:
            if c.source in times and c.target in times:
                distance = times[c.target] - times[c.source]
                if not c.lower <= distance <= c.upper:
                    self.add(
                        ViolationKind.SCHEDULE,
                        f"the schedule breaks network constraint '{c.reason}': "
                        f"{c.target} − {c.source} = {distance}, not in [{c.lower}, {c.upper}]",
                    )
