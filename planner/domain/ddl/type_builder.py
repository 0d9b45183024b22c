"""COMP_TYPE → IR values: signatures, VALUE blocks, successors, and controllability.

Values exist only through their VALUE block (PLATINUm creates them while scanning the blocks);
the `_` prefix marks a contingent duration and is stripped from the IR name; the `@soho-cell`
block restores what the prefix cannot say (u versus pc, nominal durations).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

from planner.domain.ddl.context import BuildContext, constraints
from planner.domain.ddl.diagnostics import FormatWarningKind as W
from planner.domain.ddl.names import default_controllability, split_value_name
from planner.domain.ddl.syntax import CompTypeDecl, ParTypeDecl, ValueBlock
from planner.domain.model import (
    Controllability,
    ParameterConstraint,
    Successor,
    TimelineRole,
    Value,
)


@dataclass(frozen=True, slots=True)
class MappedType:
    """A COMP_TYPE mapped to IR values, with its DDL → IR value names."""

    values: tuple[Value, ...]
    names: dict[str, str]  # DDL name (`_x`) → IR name (`x`)
    dropped: frozenset[str]  # DDL names declared without a VALUE block


class TypeBuilder:
    """Maps the COMP_TYPEs of one file, applying the `@soho-cell` value entries."""

    def __init__(
        self,
        ctx: BuildContext,
        par_types: dict[str, ParTypeDecl],
        metadata_values: dict[str, dict[str, dict[str, Any]]],
        comment_offset: int,
        *,
        written_by_us: bool,
    ) -> None:
        # Files with an @soho-cell block record every value's controllability exactly, so the
        # warning about PLATINUm's per-timeline reading would only be noise for them.
        self.written_by_us = written_by_us
        self.ctx = ctx
        self.par_types = par_types
        self.metadata_values = metadata_values
        self.comment_offset = comment_offset
        self.used_metadata: set[tuple[str, str]] = set()

    def build(self, decl: CompTypeDecl, roles: set[TimelineRole]) -> MappedType:
        """Return the IR values of `decl`; `roles` are those of the components using it."""
        external = roles == {TimelineRole.EXTERNAL}
        if TimelineRole.EXTERNAL in roles and not external and not self.written_by_us:
            self.ctx.warn(
                W.SHARED_EXTERNAL_TYPE,
                decl.name,
                f"COMP_TYPE {decl.name} is used by external (uncontrollable) and other "
                "timelines; its values are read by their '_' prefix, not as uncontrollable",
                decl.offset,
            )
        signature: dict[str, tuple[str, ...]] = {}
        for entry in decl.signature:
            if entry.name in signature:
                self.ctx.warn(
                    W.DUPLICATE_VALUE,
                    f"{decl.name}.{entry.name}",
                    f"value {entry.name} is listed twice in the signature of {decl.name}; "
                    "collapsed into one",
                    entry.offset,
                )
            signature[entry.name] = entry.parameter_types
            for type_name in entry.parameter_types:
                if type_name not in self.par_types:
                    raise self.ctx.error(
                        entry.offset,
                        f"value {entry.name} of {decl.name} has parameter type {type_name}, "
                        "which no PAR_TYPE declares; declare it or fix the name",
                    )
        blocks: dict[str, ValueBlock] = {}
        for block in decl.blocks:
            name = block.decision.name
            if name in blocks:
                self.ctx.warn(
                    W.DUPLICATE_VALUE,
                    f"{decl.name}.{name}",
                    f"value {name} of {decl.name} has a second VALUE block; the last one wins",
                    block.offset,
                )
            elif name not in signature:
                self.ctx.warn(
                    W.UNDECLARED_VALUE,
                    f"{decl.name}.{name}",
                    f"VALUE {name} is not in the signature of {decl.name}; it is kept, as "
                    "PLATINUm creates values from VALUE blocks",
                    block.offset,
                )
            blocks[name] = block
        ordered = [n for n in signature if n in blocks] + [n for n in blocks if n not in signature]
        dropped = frozenset(n for n in signature if n not in blocks)
        for name in sorted(dropped, key=list(signature).index):
            offset = next(e.offset for e in decl.signature if e.name == name)
            self.ctx.warn(
                W.VALUE_WITHOUT_BLOCK,
                f"{decl.name}.{name}",
                f"value {name} of {decl.name} has no VALUE block, so it does not exist for "
                "PLATINUm; dropped",
                offset,
            )
        names: dict[str, str] = {}
        for ddl_name in ordered:
            ir_name, _ = split_value_name(ddl_name)
            clash = next((d for d, i in names.items() if i == ir_name), None)
            if clash is not None:
                raise self.ctx.error(
                    blocks[ddl_name].offset,
                    f"values {clash} and {ddl_name} of {decl.name} are the same value with and "
                    "without the contingency marker '_'; rename one",
                )
            names[ddl_name] = ir_name
        values = tuple(
            self._value(
                decl,
                block=blocks[n],
                parameter_types=signature.get(n, ()),
                names=names,
                dropped=dropped,
                external=external,
            )
            for n in ordered
        )
        return MappedType(values, names, dropped)

    def _value(
        self,
        decl: CompTypeDecl,
        *,
        block: ValueBlock,
        parameter_types: tuple[str, ...],
        names: dict[str, str],
        dropped: frozenset[str],
        external: bool,
    ) -> Value:
        head = block.decision
        self.ctx.reject_resource(head)
        ir_name, contingent = split_value_name(head.name)
        if head.markers:
            raise self.ctx.error(head.offset, f"VALUE {head.name}: markers are not allowed here")
        if any(a.binding is not None for a in head.arguments):
            raise self.ctx.error(
                head.offset,
                f"VALUE {head.name}: a value declaration names variables only (?x), not "
                "bindings; put the constraint in a rule",
            )
        variables = tuple(a.variable for a in head.arguments)
        if variables and len(variables) != len(parameter_types):
            raise self.ctx.error(
                head.offset,
                f"VALUE {head.name} names {len(variables)} parameter(s), but the signature of "
                f"{decl.name} gives it {len(parameter_types)} type(s)",
            )
        duration = self.ctx.bounds(block.duration, f"{head.name}'s duration")
        bindings: list[ParameterConstraint] = []
        successors: list[Successor] = []
        for entry in block.successors:
            self.ctx.reject_resource(entry)
            if entry.name in dropped:
                self.ctx.warn(
                    W.VALUE_WITHOUT_BLOCK,
                    f"{decl.name}.{entry.name}",
                    f"successor {entry.name} of {head.name} has no VALUE block; dropped",
                    entry.offset,
                )
                continue
            if entry.name not in names:
                raise self.ctx.error(
                    entry.offset,
                    f"successor {entry.name} of {head.name} is not a value of {decl.name}; "
                    f"use one of {', '.join(names)}",
                )
            successor = Successor(names[entry.name], self.ctx.arguments(entry, bindings))
            if successor in successors:
                self.ctx.warn(
                    W.DUPLICATE_SUCCESSOR,
                    f"{decl.name}.{head.name}",
                    f"successor {entry.name} of {head.name} is listed twice; collapsed",
                    entry.offset,
                )
                continue
            successors.append(successor)
        extra = self.metadata_values.get(decl.name, {}).get(ir_name, {})
        if extra:
            self.used_metadata.add((decl.name, ir_name))
        controllability = (
            Controllability(extra["controllability"])
            if "controllability" in extra
            else default_controllability(contingent=contingent, external=external)
        )
        if controllability.contingent != contingent:
            self.ctx.warn(
                W.STALE_METADATA,
                f"{decl.name}.{ir_name}",
                f"the @soho-cell block makes {head.name} {controllability.name.lower()}, "
                "which contradicts its '_' prefix; the prefix wins",
                head.offset,
            )
            controllability = default_controllability(contingent=contingent, external=external)
        nominal = extra.get("nominal")
        if nominal is not None and not duration.contains(nominal):
            self.ctx.warn(
                W.STALE_METADATA,
                f"{decl.name}.{ir_name}",
                f"the @soho-cell nominal duration {nominal} of {head.name} lies outside "
                f"{duration}; ignored",
                head.offset,
            )
            nominal = None
        return self.ctx.build(
            block.offset,
            lambda: Value(
                name=ir_name,
                duration=duration,
                controllability=controllability,
                successors=tuple(successors),
                nominal=nominal,
                parameter_types=parameter_types,
                parameter_variables=variables,
                transition_constraints=constraints(block.constraints) + tuple(bindings),
            ),
        )

    def report_stale_metadata(self) -> None:
        """Warn about `@soho-cell` value entries no COMP_TYPE used."""
        for type_name, entries in self.metadata_values.items():
            for value_name in entries:
                if (type_name, value_name) not in self.used_metadata:
                    self.ctx.warn(
                        W.STALE_METADATA,
                        f"{type_name}.{value_name}",
                        f"the @soho-cell block describes {type_name}.{value_name}, which the "
                        "file does not declare; ignored",
                        self.comment_offset,
                    )
