"""What the executive needs to know about a plan: which tokens are agent tasks, for whom, with
which instructions, and how tokens decompose into one another."""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass

from planner.domain.model import AgentKind, AgentTimeline, Domain, TimelineRole, Value
from planner.domain.plan import Plan, PlanToken, TokenKind

#: Prefix of the domain notes that give a worker value's instruction key (its function IRI).
INSTRUCTION_NOTE = "instruction:"

#: Maps an agent value (component, value) to the function IRI it performs, or None.
FunctionOf = Callable[[str, str], "str | None"]


@dataclass(frozen=True, slots=True)
class DerivedValue:
    """A value the executive added to a replanning domain, and the value it stands for.

    `REMAINDER` values model what is left of a running task; `RETRY` values are functional values
    with some alternatives removed (the agent that failed or cannot do the work).
    """

    component: str
    name: str
    original: str
    purpose: str  # "remainder" | "retry"


class PlanIndex:
    """Lookups over one plan and the domain it was made for."""

    def __init__(
        self,
        plan: Plan,
        domain: Domain,
        *,
        derived: Mapping[tuple[str, str], DerivedValue] | None = None,
        function_of: FunctionOf | None = None,
    ) -> None:
        self.plan = plan
        self.domain = domain
        self._derived = dict(derived or {})
        self._function_of = function_of
        self.agents: dict[str, AgentTimeline] = {a.component: a for a in domain.annotations.agents}
        self.tokens: dict[str, PlanToken] = {t.id: t for t in plan.tokens()}
        points = set(plan.network.timepoints) if plan.network is not None else set()
        self.points = frozenset(points)
        self.children: dict[str, list[str]] = {}
        self.parents: dict[str, list[str]] = {}
        for token in self.tokens.values():
            for requirement in token.requirements:
                self.children.setdefault(requirement.parent, []).append(token.id)
                self.parents.setdefault(token.id, []).append(requirement.parent)
        self.roles = {sv.component: sv.role for sv in domain.state_variables}
        self._instructions = {
            note.key[len(INSTRUCTION_NOTE) :]: note.text
            for note in domain.annotations.notes
            if note.key.startswith(INSTRUCTION_NOTE)
        }
        self.point_of_token: dict[str, str] = {}
        for token in self.tokens.values():
            for point in (token.start_point, token.end_point):
                self.point_of_token[point] = token.id

    def has_points(self, token: PlanToken) -> bool:
        """Return whether the token's start and end are time points of the network (not a fill)."""
        return token.start_point in self.points and token.end_point in self.points

    def is_task(self, token: PlanToken) -> bool:
        """Return whether the token is work for an agent port (not a fact, a fill or Idle)."""
        return (
            token.component in self.agents
            and token.kind in (TokenKind.REQUIRED, TokenKind.GOAL)
            and self.has_points(token)
        )

    def agent_kind(self, token: PlanToken) -> AgentKind | None:
        """Return HUMAN or ROBOT for tokens on an agent timeline, else None."""
        agent = self.agents.get(token.component)
        return None if agent is None else agent.kind

    def is_primitive(self, token: PlanToken) -> bool:
        """Return whether the token lies on a unary (primitive) timeline."""
        return self.roles.get(token.component) is TimelineRole.PRIMITIVE

    def original_value(self, component: str, value: str) -> str:
        """Return the domain value a (possibly derived) value stands for."""
        derived = self._derived.get((component, value))
        return value if derived is None else derived.original

    def instruction_key(self, component: str, value: str) -> str | None:
        """Return the function IRI of an agent value: the domain's instruction notes (worker
        values), else `function_of` (the compiler's trace, for robot values too)."""
        original = self.original_value(component, value)
        key = self._instructions.get(original)
        if key is None and self._function_of is not None:
            key = self._function_of(component, original)
        return key

    def value(self, token: PlanToken) -> Value:
        """Return the domain value of a token."""
        return self.domain.state_variable(token.component).value(token.value)

    def timeline_tokens(self, component: str) -> tuple[PlanToken, ...]:
        """Return a timeline's tokens in plan order (fills included)."""
        try:
            return self.plan.timeline(component).tokens
        except KeyError:
            return ()
