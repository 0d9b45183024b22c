"""A small, hand-written HRC cell domain and problem used across the format tests."""

from __future__ import annotations

from planner.domain import (
    ANY_DISTANCE,
    AgentKind,
    AgentTimeline,
    Annotation,
    Annotations,
    Bounds,
    Controllability,
    Domain,
    EnumerationParameterType,
    ParameterConstraint,
    ParameterOperator,
    Problem,
    ProblemToken,
    ProblemTokenKind,
    RelationKind,
    RiskEntry,
    StateVariable,
    Successor,
    SynchronizationRule,
    TemporalRelation,
    TimelineRole,
    TokenSpec,
    Value,
    ValueRef,
    WorkerAnnotation,
)

U = Controllability.UNCONTROLLABLE
PC = Controllability.PARTIALLY_CONTROLLABLE
INF = Bounds(1, None)
CONTAINS = (ANY_DISTANCE, ANY_DISTANCE)


def _alternating(
    names: list[str], duration: Bounds, controllability: Controllability
) -> tuple[Value, ...]:
    idle = Value("Idle", INF, successors=tuple(Successor(n) for n in names))
    tasks = tuple(
        Value(n, duration, controllability, (Successor("Idle"),), nominal=duration.lower + 2)
        for n in names
    )
    return (idle, *tasks)


def small_cell_domain() -> Domain:
    """Return a goal split into a worker pick-place and a robot screwing, on one position."""
    goal = StateVariable(
        "Goal",
        "goals",
        TimelineRole.FUNCTIONAL,
        (
            Value("Idle", INF, successors=(Successor("assemble"),)),
            Value("assemble", INF, successors=(Successor("Idle"),)),
        ),
        "GoalType",
    )
    worker = StateVariable(
        "Worker",
        "operations",
        TimelineRole.PRIMITIVE,
        _alternating(["pickplace-p0-p1"], Bounds(10, 20), U),
        "WorkerType",
    )
    cobot = StateVariable(
        "Cobot",
        "tasks",
        TimelineRole.PRIMITIVE,
        (
            Value("Idle", INF, successors=(Successor("screw", ("?h",)),)),
            Value(
                "screw",
                Bounds(20, 26),
                PC,
                (Successor("Idle"),),
                parameter_types=("holes",),
                parameter_variables=("?h",),
            ),
        ),
        "CobotType",
    )
    position = StateVariable(
        "p1",
        "p1_state",
        TimelineRole.PRIMITIVE,
        (
            Value("Free", INF, successors=(Successor("Busy"),)),
            Value("Busy", INF, successors=(Successor("Free"),)),
        ),
        "PositionType",
    )
    rule = SynchronizationRule(
        "Goal",
        "goals",
        "assemble",
        tokens=(
            TokenSpec("d0", "Worker", "operations", "pickplace-p0-p1"),
            TokenSpec("d1", "Cobot", "tasks", "screw", ("?hole",)),
            TokenSpec("d2", "p1", "p1_state", "Busy"),
        ),
        relations=(
            TemporalRelation(RelationKind.CONTAINS, None, "d0", CONTAINS),
            TemporalRelation(RelationKind.CONTAINS, None, "d1", CONTAINS),
            TemporalRelation(RelationKind.BEFORE, "d0", "d1", (ANY_DISTANCE,)),
            TemporalRelation(RelationKind.DURING, "d0", "d2", CONTAINS),
        ),
        parameter_constraints=(ParameterConstraint("?hole", ParameterOperator.EQ, "h1"),),
    )
    return Domain(
        name="small-cell",
        horizon=1000,
        state_variables=(goal, worker, cobot, position),
        rules=(rule,),
        parameter_types=(EnumerationParameterType("holes", ("h1", "h2")),),
        annotations=Annotations(
            agents=(
                AgentTimeline("Worker", AgentKind.HUMAN, "http://example.org/cell#worker"),
                AgentTimeline("Cobot", AgentKind.ROBOT, "http://example.org/cell#ur10e"),
            ),
            risks=(
                RiskEntry(ValueRef("Worker", "pickplace-p0-p1"), ValueRef("Cobot", "screw"), 0.5),
            ),
            worker=WorkerAnnotation("http://example.org/cell#anna", "Anna", "novice", 0.8),
            notes=(
                Annotation("instruction:pickplace-p0-p1", "Move the part from p0 to p1 — gently."),
            ),
        ),
        time_unit_seconds=0.5,
    )


def small_cell_problem() -> Problem:
    """Return initial facts for every primitive timeline and the assembly goal."""
    return Problem(
        name="assemble-once",
        domain="small-cell",
        tokens=(
            ProblemToken(
                "f0", ProblemTokenKind.FACT, "Worker", "operations", "Idle", start=Bounds(0, 0)
            ),
            ProblemToken("f1", ProblemTokenKind.FACT, "Cobot", "tasks", "Idle", start=Bounds(0, 0)),
            ProblemToken("f2", ProblemTokenKind.FACT, "p1", "p1_state", "Free", start=Bounds(0, 0)),
            ProblemToken("g0", ProblemTokenKind.GOAL, "Goal", "goals", "assemble"),
        ),
        horizon=600,
    )
