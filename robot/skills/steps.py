"""Task decomposition: each robot function kind becomes a sequence of skill steps.

A `Reach` is the paper's pair "move to the approach pose" (planned, around the worker) and
"approach" (a short straight move to the work pose); `Retreat` is the straight move back out.
The other steps change the auxiliaries or the pieces. Before any motion the sequence is dry-run
on the symbolic state (`check_preconditions`): gripper empty before a grasp, holding before a
place, a free pallet to place on, a piece to grasp, the tool fitted.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum

from robot.errors import LayoutError
from robot.scene.layout import ContainerRole, Position, RobotTask, StationLayout, TaskKind

#: How a hold step's description begins (the station shows an until-released task holding there).
HOLD_STEP = "hold the piece"


class Tool(StrEnum):
    """The end effector's auxiliaries."""

    GRIPPER = "gripper"
    SCREWDRIVER = "screwdriver"


class Purpose(StrEnum):
    """What a reach goes to."""

    GRASP = "grasp"
    PLACE = "place"
    NUT = "nut"
    BRACKET = "bracket"
    SEAT = "seat"  # the closed gripper just above the piece's top, to press it into its seat


class Stroke(StrEnum):
    """What a straight push does."""

    BRACKET = "bracket"  # the closed gripper pushes the locking bracket
    PRESS = "press"  # the closed gripper presses the piece into its seat
    LIFT = "lift"  # the held piece is lifted off its seat
    LOWER = "lower"  # and set back down


@dataclass(frozen=True, slots=True)
class Reach:
    """Planned move to the approach pose of `location` for `purpose`, then straight in.

    `rest`: a grasp or place on the rest of the pallet at `location`, not on its seat.
    """

    purpose: Purpose
    location: str
    workpiece: str
    rest: bool = False

    @property
    def tool(self) -> Tool:
        """Return the tool whose tool point goes to the target."""
        return Tool.SCREWDRIVER if self.purpose is Purpose.NUT else Tool.GRIPPER


@dataclass(frozen=True, slots=True)
class Retreat:
    """Straight back out by the reach's approach distance."""

    location: str
    purpose: Purpose
    rest: bool = False


@dataclass(frozen=True, slots=True)
class Push:
    """A short straight stroke at the pallet (see `Stroke`)."""

    location: str
    workpiece: str
    stroke: Stroke = Stroke.BRACKET


@dataclass(frozen=True, slots=True)
class Grasp:
    """Close the gripper on the piece at `location` (on its rest if `rest`) and hold it."""

    location: str
    workpiece: str
    rest: bool = False


@dataclass(frozen=True, slots=True)
class Release:
    """Open the gripper: the held piece stays at `location` (on its rest if `rest`)."""

    location: str
    rest: bool = False


@dataclass(frozen=True, slots=True)
class Hold:
    """Keep the gripper closed on the piece at `location` for `seconds` (it stays in place)."""

    location: str
    seconds: float | None  # None: the executor's default


@dataclass(frozen=True, slots=True)
class Fasten:
    """Run the screwdriver on the nut: tighten or loosen."""

    location: str
    tighten: bool


Step = Reach | Retreat | Push | Grasp | Hold | Release | Fasten


def describe(step: Step) -> str:
    """Return a readable name of a step (used in progress events and results)."""
    where = _where(getattr(step, "location", ""), rest=getattr(step, "rest", False))
    match step:
        case Reach(purpose=purpose):
            return f"reach {purpose.value} at {where}"
        case Retreat():
            return f"retreat from {where}"
        case Push(location=location, stroke=stroke):
            return {
                Stroke.BRACKET: f"push the bracket at {location}",
                Stroke.PRESS: f"press the piece into its seat at {location}",
                Stroke.LIFT: f"lift the piece off its seat at {location}",
                Stroke.LOWER: f"set the piece down loose at {location}",
            }[stroke]
        case Grasp():
            return f"close gripper on the piece at {where}"
        case Release():
            return f"open gripper at {where}"
        case Hold(location=location):
            return f"{HOLD_STEP} at {location}"
        case Fasten(location=location, tighten=tighten):
            return f"{'tighten' if tighten else 'loosen'} the nut at {location} (tool on)"


def _where(location: str, *, rest: bool) -> str:
    return f"the rest of {location}" if rest else location


@dataclass(frozen=True, slots=True)
class SymbolicState:
    """What the preconditions look at: pieces per location, the held piece, tight nuts, tools.

    `pieces` are on their seats (or in a box), `resting` on their pallet's rest, so a pallet with
    a rest can hold a new piece on its seat while the unmounted one waits to be released.
    """

    pieces: dict[str, str] = field(default_factory=dict)  # location name → workpiece
    held: str | None = None
    tight: frozenset[str] = frozenset()
    tools: frozenset[Tool] = frozenset({Tool.GRIPPER, Tool.SCREWDRIVER})
    resting: dict[str, str] = field(default_factory=dict)  # position name → workpiece on its rest


class PreconditionFailed(Exception):  # noqa: N818 (a result reason, raised only inside this module)
    """A step's precondition does not hold (internal: turned into a PRECONDITION_FAILED result)."""


def decompose(task: RobotTask, layout: StationLayout, state: SymbolicState) -> tuple[Step, ...]:
    """Return the skill steps of `task`; raise `PreconditionFailed` if the kind and places clash.

    Unknown place names raise `LayoutError` (the request does not fit this station).
    """
    kind = task.kind
    piece = task.workpiece
    layout.workpiece(piece)  # unknown workpiece types are a mapping error: raise now
    picking = layout.container(ContainerRole.PICKING).name
    placing = layout.container(ContainerRole.PLACING).name
    if kind is TaskKind.PICK_PLACE:
        start = _name(layout, _required(task.start_location, task, "start_location"))
        end = _name(layout, _required(task.end_location, task, "end_location"))
        return (*_transfer(start, end, piece),)
    location = _name(layout, _required(task.location, task, "location"))
    if kind is TaskKind.PLACE:
        return _place(location, piece)
    pallet = _pallet(layout, location, task)
    if kind is TaskKind.PICK:
        return _transfer(picking, pallet, piece)
    if kind is TaskKind.RELEASE:
        # From the rest when the unmounted piece waits there, else from the seat.
        return _transfer(pallet, placing, piece, from_rest=pallet in state.resting)
    if kind is TaskKind.SCREW:
        return _fasten(pallet, piece, tighten=True)
    if kind is TaskKind.UNSCREW:
        return _fasten(pallet, piece, tighten=False)
    has_bracket = layout.workpiece(piece).bracket_point is not None
    has_rest = layout.workpiece(piece).rest_offset is not None
    if kind is TaskKind.MOUNT:
        steps: tuple[Step, ...] = ()
        if pallet not in state.pieces:
            steps += _transfer(picking, pallet, piece)
        return steps + (_push(pallet, piece) if has_bracket else _press(pallet, piece))
    if kind is TaskKind.UNMOUNT:
        steps = _fasten(pallet, piece, tighten=False) if pallet in state.tight else ()
        if has_rest:
            # Free the piece, then lay it on the rest: the seat is free for the next piece.
            steps += _push(pallet, piece) if has_bracket else ()
            return steps + _transfer(pallet, pallet, piece, to_rest=True)
        return steps + (_push(pallet, piece) if has_bracket else _unseat(pallet, piece))
    if kind is TaskKind.STABILIZE:
        return (
            Reach(Purpose.GRASP, pallet, piece),
            Grasp(pallet, piece),
            Hold(pallet, task.hold_s),
            Release(pallet),
            Retreat(pallet, Purpose.PLACE),
        )
    raise PreconditionFailed(f"task kind {kind!r} is not supported")  # pragma: no cover


def check_preconditions(
    steps: tuple[Step, ...], layout: StationLayout, state: SymbolicState
) -> SymbolicState:
    """Dry-run `steps` from `state`; return the end state or raise `PreconditionFailed`."""
    pieces = dict(state.pieces)
    resting = dict(state.resting)
    held = state.held
    tight = set(state.tight)
    supply = layout.container(ContainerRole.PICKING).name
    sinks = {c.name for c in layout.containers}
    for step in steps:
        name = describe(step)
        match step:
            case Reach(purpose=Purpose.GRASP, location=location, workpiece=workpiece, rest=rest):
                _need_tool(Tool.GRIPPER, state, name)
                if held is not None:
                    raise PreconditionFailed(f"{name}: the gripper already holds a {held}")
                spot = resting if rest else pieces
                present = spot.get(location)
                if location == supply and not rest:
                    pieces[location] = present = workpiece  # the picking box supplies any type
                where = _where(location, rest=rest)
                if present is None:
                    raise PreconditionFailed(f"{name}: there is no piece at {where}")
                if present != workpiece:
                    raise PreconditionFailed(
                        f"{name}: the piece at {where} is a {present}, not a {workpiece}"
                    )
            case Reach(purpose=Purpose.PLACE, location=location, workpiece=workpiece, rest=rest):
                if held is None:
                    raise PreconditionFailed(f"{name}: the gripper holds nothing to place")
                if rest:
                    if layout.workpiece(workpiece).rest_offset is None:
                        raise PreconditionFailed(f"{name}: a {workpiece} pallet has no rest")
                    if location in resting:
                        raise PreconditionFailed(
                            f"{name}: the rest of {location} already holds a {resting[location]}"
                        )
                elif location not in sinks and location in pieces:
                    raise PreconditionFailed(
                        f"{name}: {location} is occupied by a {pieces[location]}"
                    )
            case Reach(purpose=Purpose.NUT, location=location) | Fasten(location=location):
                _need_tool(Tool.SCREWDRIVER, state, name)
                if location not in pieces:
                    raise PreconditionFailed(f"{name}: no piece is mounted at {location}")
                if isinstance(step, Fasten):
                    tight.add(location) if step.tighten else tight.discard(location)
            case Push(stroke=Stroke.LIFT | Stroke.LOWER):
                if held is None:
                    raise PreconditionFailed(f"{name}: the gripper holds no piece")
            case (
                Reach(purpose=Purpose.BRACKET | Purpose.SEAT, location=location)
                | Push(location=location)
            ):
                _need_tool(Tool.GRIPPER, state, name)
                if held is not None:
                    raise PreconditionFailed(f"{name}: the gripper must be empty to push")
                if location not in pieces:
                    raise PreconditionFailed(f"{name}: no piece on the pallet at {location}")
            case Grasp(location=location, workpiece=workpiece, rest=rest):
                held = (resting if rest else pieces).pop(location, None) or workpiece
            case Release(location=location, rest=rest):
                if held is None:
                    raise PreconditionFailed(f"{name}: nothing to release")
                if rest:
                    resting[location] = held
                elif location not in sinks:
                    pieces[location] = held
                held = None
            case Retreat() | Hold():
                pass
    return SymbolicState(
        pieces=pieces, held=held, tight=frozenset(tight), tools=state.tools, resting=resting
    )


def _transfer(
    start: str, end: str, piece: str, *, from_rest: bool = False, to_rest: bool = False
) -> tuple[Step, ...]:
    return (
        Reach(Purpose.GRASP, start, piece, rest=from_rest),
        Grasp(start, piece, rest=from_rest),
        Retreat(start, Purpose.GRASP, rest=from_rest),
        *_place(end, piece, rest=to_rest),
    )


def _place(location: str, piece: str, *, rest: bool = False) -> tuple[Step, ...]:
    return (
        Reach(Purpose.PLACE, location, piece, rest=rest),
        Release(location, rest=rest),
        Retreat(location, Purpose.PLACE, rest=rest),
    )


def _fasten(pallet: str, piece: str, *, tighten: bool) -> tuple[Step, ...]:
    return (
        Reach(Purpose.NUT, pallet, piece),
        Fasten(pallet, tighten),
        Retreat(pallet, Purpose.NUT),
    )


def _push(pallet: str, piece: str) -> tuple[Step, ...]:
    return (
        Reach(Purpose.BRACKET, pallet, piece),
        Push(pallet, piece, Stroke.BRACKET),
        Retreat(pallet, Purpose.BRACKET),
    )


def _press(pallet: str, piece: str) -> tuple[Step, ...]:
    """Seat the piece (for pallet types without a bracket): press its top with closed jaws."""
    return (
        Reach(Purpose.SEAT, pallet, piece),
        Push(pallet, piece, Stroke.PRESS),
        Retreat(pallet, Purpose.SEAT),
    )


def _unseat(pallet: str, piece: str) -> tuple[Step, ...]:
    """Free the piece (no bracket): grasp it, lift it off its seat, set it down loose."""
    return (
        Reach(Purpose.GRASP, pallet, piece),
        Grasp(pallet, piece),
        Push(pallet, piece, Stroke.LIFT),
        Push(pallet, piece, Stroke.LOWER),
        Release(pallet),
        Retreat(pallet, Purpose.PLACE),
    )


def _need_tool(tool: Tool, state: SymbolicState, name: str) -> None:
    if tool not in state.tools:
        raise PreconditionFailed(f"{name}: the {tool.value} is not fitted to the robot")


def _required(value: str | None, task: RobotTask, attribute: str) -> str:
    if value is None:
        raise PreconditionFailed(
            f"{task.kind.value} task {task.function!r} needs a {attribute}; the request has none"
        )
    return value


def _name(layout: StationLayout, key: str) -> str:
    return layout.place(key).name


def _pallet(layout: StationLayout, location: str, task: RobotTask) -> str:
    try:
        place = layout.position(location)
    except LayoutError:
        raise PreconditionFailed(
            f"{task.kind.value} task {task.function!r} works on a pallet position, "
            f"but {location!r} is a box"
        ) from None
    assert isinstance(place, Position)
    return place.name
