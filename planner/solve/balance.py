"""Choose every alternative by balancing the loads of the unary timelines (a first-plan heuristic).

Large batches are, in essence, flexible job shops: each pallet picks a process (which positions
it holds) and each shared task an agent. Taking the first alternative everywhere puts every
pallet on one position and every task on one agent, so the first plan is nearly serial. This
walks the candidate tree top-down (parents before children, the expansion's order) and picks,
for each choice, the alternative whose primitive tokens (its own and those of its sub-tree down
to the next choice) leave the smallest sum of squared loads on the timelines the choice touches.
The caller turns the choices into a decision strategy: a list schedule over them.
"""

from __future__ import annotations

from collections import defaultdict

from planner.domain.model import TimelineRole
from planner.domain.plan import TokenKind
from planner.solve.expansion import Alternative, Candidate


def balanced_choices(candidates: list[Candidate], least: list[int]) -> dict[int, int]:
    """Return candidate index → chosen alternative for every choice of a load-balanced plan.

    `least` is each candidate's least duration (time units). Unification is not considered:
    every chosen candidate is taken as a token of its own.
    """
    loads: defaultdict[str, int] = defaultdict(int)
    active = [c.kind is not TokenKind.REQUIRED for c in candidates]
    chosen: dict[int, int] = {}

    def content(alternative: Alternative, into: defaultdict[str, int], *, ahead: bool) -> None:
        """Add the primitive tokens the alternative brings, down to the next real choice; `ahead`
        also counts below such choices, each timeline at the least any of its alternatives adds."""
        for child in alternative.children.values():
            c = candidates[child]
            if c.role is TimelineRole.PRIMITIVE:
                into[c.component] += least[child]
            if len(c.alternatives) == 1:
                content(c.alternatives[0], into, ahead=ahead)
            elif c.alternatives and ahead:
                options = []
                for option in c.alternatives:
                    part: defaultdict[str, int] = defaultdict(int)
                    content(option, part, ahead=True)
                    options.append(part)
                for timeline in set(options[0]).intersection(*options[1:]):
                    into[timeline] += min(part[timeline] for part in options)

    counted = [False] * len(candidates)  # single-alternative sub-trees already in the loads

    def mark(alternative: Alternative) -> None:
        for child in alternative.children.values():
            if len(candidates[child].alternatives) == 1:
                counted[child] = True
                mark(candidates[child].alternatives[0])

    for c in candidates:
        if not active[c.index] or not c.alternatives:
            continue
        if len(c.alternatives) == 1:
            k = 0
        else:
            extras = []
            for alternative in c.alternatives:
                extra: defaultdict[str, int] = defaultdict(int)
                content(alternative, extra, ahead=True)
                extras.append(extra)
            touched = sorted({t for extra in extras for t in extra})
            # the sum of squared loads: spreads work where a peak alone would tie
            scores = [sum((loads[t] + extra.get(t, 0)) ** 2 for t in touched) for extra in extras]
            k = scores.index(min(scores))
        chosen[c.index] = k
        alternative = c.alternatives[k]
        for child in alternative.children.values():
            active[child] = True
        if not counted[c.index]:
            extra = defaultdict(int)
            content(alternative, extra, ahead=False)
            for timeline, load in extra.items():
                loads[timeline] += load
            mark(alternative)
    return chosen
