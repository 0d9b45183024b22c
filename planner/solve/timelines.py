"""Unary (primitive) timelines in CP-SAT: no overlap, and legal transitions in every gap.

Gaps are filled only by *fillers* (controllable values without rules, such as Idle or Free), so
the gaps legal between *consecutive* tokens, G_f(u, w), can be smaller than those legal between
any two tokens, G(u, w), which may pass through real tokens. Three cases:

* G_f = G for every pair of values of the timeline's non-fact tokens (the usual agent and
  position timelines): a no-overlap over intervals stretched by the smallest gap, plus pairwise
  gap constraints where G is not that plain interval. Pairwise constraints are exact here because
  G is closed under composition through real tokens.
* A fact at the origin (the initial state, e.g. `Idle AT [0, 0]`) whose G_f to some value is
  smaller than G: one literal per token says which token comes right after the fact, and only
  that one must respect G_f.
* Anything else: a circuit over the tokens (successor literals), each arc enforcing G_f.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

from ortools.sat.python import cp_model

from planner.domain.plan import TokenKind
from planner.solve.expansion import Candidate
from planner.solve.gaps import IntervalSet, TransitionGaps

Literal = cp_model.BoolVarT


@dataclass(frozen=True, slots=True)
class Member:
    """A candidate that may be a token of the timeline, with its solver variables."""

    candidate: Candidate
    start: cp_model.IntVar
    end: cp_model.IntVar
    duration: cp_model.IntVar | int
    lower: int
    fresh: Literal
    first: bool  # a fact that starts at the origin, so it precedes every other token
    free_end: bool = False  # a first fact nothing else constrains the end of (see _post_first)
    head: int = 0  # least time from the origin to its start in any plan (bounds.margins)
    tail: int = 0  # least time from its end to the makespan


class TimelineModel:
    """Posts the constraints of one primitive timeline."""

    def __init__(
        self,
        model: cp_model.CpModel,
        members: list[Member],
        fill: TransitionGaps,
        closure: TransitionGaps,
        *,
        origin: int,
        horizon: int,
        makespan: cp_model.LinearExpr,
    ) -> None:
        self.model = model
        self.members = members
        self.fill = fill
        self.closure = closure
        self.origin = origin
        self.horizon = horizon
        self.span = horizon - origin
        self.makespan = makespan
        self.used_circuit = False

    def _domain(self, gaps: IntervalSet) -> cp_model.Domain:
        return cp_model.Domain.from_flat_intervals(gaps.flat())

    def _require(self, gap: cp_model.LinearExpr, gaps: IntervalSet, guard: list[Literal]) -> None:
        """Post `gap ∈ gaps` under `guard` (or forbid the guard when `gaps` is empty)."""
        if gaps.empty:
            self.model.add_bool_or([g.negated() for g in guard])
        elif gaps.is_interval(0, self.span):
            self.model.add(gap >= 0).only_enforce_if(guard)
        else:
            self.model.add_linear_expression_in_domain(gap, self._domain(gaps)).only_enforce_if(
                guard
            )

    def post(self) -> None:
        """Post every constraint of the timeline."""
        firsts = [m for m in self.members if m.first]
        if len(firsts) > 1:
            firsts = []  # two facts claim the origin: the circuit decides (and fails)
        others = [m for m in self.members if m not in firsts]
        values = {m.candidate.value for m in others}
        closed = all(self.fill.agrees_with(self.closure, u, w) for u in values for w in values)
        if not closed or len([m for m in self.members if m.first]) > 1:
            self._post_circuit()
            self._post_no_overlap(others, self._stretch(others))
            return
        stretch = self._stretch(others)
        plain: dict[tuple[str, str], bool] = {}
        for u in values:
            for w in values:
                plain[(u, w)] = self.fill.gaps(u, w).is_interval(
                    stretch, self.span
                ) and self.fill.gaps(w, u).is_interval(stretch, self.span)
        # later facts (a replan's executed tasks, another batch's tokens) join the no-overlap
        # when every gap around them is the plain one: one interval each instead of a pair of
        # constraints with every other token
        joined = {
            m.candidate.index
            for m in others
            if m.candidate.kind is TokenKind.FACT
            and all(plain[(m.candidate.value, w)] for w in values)
        }
        self._post_no_overlap(
            others,
            stretch,
            self._offset(firsts, others),
            facts=[m for m in others if m.candidate.index in joined],
        )
        for first in firsts:
            self._post_first(first, others)
        for i, a in enumerate(others):
            for b in others[i + 1 :]:
                in_no_overlap = all(
                    m.candidate.kind is not TokenKind.FACT or m.candidate.index in joined
                    for m in (a, b)
                )
                if in_no_overlap and plain[(a.candidate.value, b.candidate.value)]:
                    continue  # the stretched no-overlap is exact for this pair
                if a.candidate.excludes(b.candidate):
                    continue
                forward = self.fill.gaps(a.candidate.value, b.candidate.value)
                backward = self.fill.gaps(b.candidate.value, a.candidate.value)
                order = self.model.new_bool_var(f"o{a.candidate.index}_{b.candidate.index}")
                self._require(b.start - a.end, forward, [order, a.fresh, b.fresh])
                self._require(a.start - b.end, backward, [order.negated(), a.fresh, b.fresh])

    def _stretch(self, others: list[Member]) -> int:
        """Return the smallest legal gap between two non-fact tokens of the timeline."""
        counts: dict[str, int] = {}
        for m in others:
            if m.candidate.kind is not TokenKind.FACT:
                counts[m.candidate.value] = counts.get(m.candidate.value, 0) + 1
        minima = [
            gaps.minimum
            for u in counts
            for w in counts
            if (u != w or counts[u] > 1) and not (gaps := self.fill.gaps(u, w)).empty
        ]
        return min(minima, default=0)

    def _offset(self, firsts: list[Member], others: list[Member]) -> int:
        """Return the least time from the origin to the first planned token (after the fact)."""
        if len(firsts) != 1:
            return 0
        first = firsts[0]
        legal = [
            g.minimum
            for m in others
            if not (g := self.fill.gaps(first.candidate.value, m.candidate.value)).empty
        ]
        return first.lower + min(legal, default=0)

    def _post_no_overlap(
        self,
        others: list[Member],
        stretch: int,
        offset: int = 0,
        *,
        facts: Sequence[Member] = (),
    ) -> None:
        scheduled = [m for m in others if m.candidate.kind is not TokenKind.FACT]
        if len(scheduled) + len(facts) < 2:
            return
        intervals = [
            self.model.new_optional_interval_var(
                m.start, m.duration + stretch, m.end + stretch, m.fresh, f"i{m.candidate.index}"
            )
            for m in [*scheduled, *facts]
        ]
        self.model.add_no_overlap(intervals)
        if not scheduled:
            return
        # redundant load bound: the tokens and their smallest gaps fit between the earliest a
        # first one can start (after the initial fact, after what must precede it) and the
        # least time the last one leaves before the makespan
        load = cp_model.LinearExpr.weighted_sum(
            [m.fresh for m in scheduled], [m.lower + stretch for m in scheduled]
        )
        lead = min(max(m.head, offset) for m in scheduled)
        trail = min(m.tail for m in scheduled)
        if lead + trail <= stretch:
            self.model.add(load - stretch + lead + trail <= self.makespan)
        else:  # the margins only count when some token is on the timeline
            some = self.model.new_bool_var(f"busy_{scheduled[0].candidate.component}")
            for m in scheduled:
                self.model.add_implication(m.fresh, some)
            self.model.add_bool_or([some.negated(), *(m.fresh for m in scheduled)])
            self.model.add(load - stretch + lead + trail <= self.makespan).only_enforce_if(some)
            self.model.add(load - stretch <= self.makespan)

    def _post_first(self, first: Member, others: list[Member]) -> None:
        """Make the tokens follow the initial fact, the one right after it with a filler gap."""
        exact = all(
            self.fill.agrees_with(self.closure, first.candidate.value, m.candidate.value)
            for m in others
        )
        for m in others:
            if exact:
                gaps = self.fill.gaps(first.candidate.value, m.candidate.value)
                self._require(m.start - first.end, gaps, [m.fresh])
            else:
                # the token right after the fact obeys the filler gaps (below); the others are
                # then separated from the fact by legal gaps through it, so order suffices
                self.model.add(m.start >= first.end).only_enforce_if(m.fresh)
        if exact or not others or first.free_end:
            # A fact whose end nothing else constrains can always be stretched to the next
            # token's start, so order alone is exact; the plan's structure reader does the
            # stretching (planner.solve.structure).
            return
        model = self.model
        some = model.new_bool_var(f"some{first.candidate.index}")
        heads = []
        earliest = model.new_int_var(self.origin, self.horizon, f"head{first.candidate.index}")
        for m in others:
            head = model.new_bool_var(f"h{first.candidate.index}_{m.candidate.index}")
            heads.append(head)
            model.add_implication(head, m.fresh)
            model.add_implication(m.fresh, some)
            model.add(m.start >= earliest).only_enforce_if(m.fresh)
            model.add(m.start == earliest).only_enforce_if(head)
            self._require(
                m.start - first.end,
                self.fill.gaps(first.candidate.value, m.candidate.value),
                [head],
            )
        model.add(cp_model.LinearExpr.sum(heads) == some)

    def _post_circuit(self) -> None:
        """Order the tokens with successor literals; each arc enforces its filler gap."""
        self.used_circuit = True
        model = self.model
        arcs: list[tuple[int, int, Literal]] = []
        some = model.new_bool_var("route")
        arcs.append((0, 0, some.negated()))
        for i, m in enumerate(self.members, start=1):
            model.add_implication(m.fresh, some)
            arcs.append((i, i, m.fresh.negated()))
            head = model.new_bool_var(f"start{m.candidate.index}")
            tail = model.new_bool_var(f"stop{m.candidate.index}")
            if m.first:
                model.add(head == m.fresh)
            arcs += [(0, i, head), (i, 0, tail)]
            for j, n in enumerate(self.members, start=1):
                if i == j or m.candidate.excludes(n.candidate) or n.first:
                    continue
                gaps = self.fill.gaps(m.candidate.value, n.candidate.value)
                if gaps.empty:
                    continue
                arc = model.new_bool_var(f"a{m.candidate.index}_{n.candidate.index}")
                arcs.append((i, j, arc))
                self._require(n.start - m.end, gaps, [arc])
        model.add_circuit(arcs)
