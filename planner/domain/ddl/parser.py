"""Recursive-descent parser for PLATINUm DDL v3 and PDL (the grammar of DDL.md §1.2).

It builds the syntax tree of `syntax.py` and checks only syntax, plus the relation arities the
grammar fixes; meaning (names, references, resources) is the builder's job. Errors say what was
expected and what was found, with the file, line and column.
"""

from __future__ import annotations

import math
from pathlib import Path

from planner.domain.ddl.lexer import TokenKind, Tokens, tokenize
from planner.domain.ddl.syntax import (
    ComponentDecl,
    CompTypeDecl,
    CompTypeKind,
    Constraint,
    Decision,
    DomainDecl,
    DomainElement,
    Number,
    ParTypeDecl,
    ParTypeKind,
    ParValue,
    ProblemDecl,
    Range,
    Relation,
    RuleBlock,
    SourceFile,
    SynchronizeDecl,
    TimelineDecl,
    TokenVar,
    ValueBlock,
    ValueSignature,
)
from planner.domain.errors import DomainFormatError
from planner.domain.model import RelationKind

#: Relation keywords (matched case-insensitively, as PLATINUm's compiler does) → kind.
RELATIONS = {kind.value: kind for kind in RelationKind}
TIMELINE_KEYWORDS = ("FLEXIBLE", "BOUNDED", "ESTA_LIGHT", "ESTA_LIGHT_MAX_CONSUMPTION")
RESOURCE_DECISIONS = ("REQUIREMENT", "PRODUCTION", "CONSUMPTION")
OPERATORS = ("=", "!=", "<", ">", "<=", ">=")


def parse(text: str, *, source: Path | str | None = None) -> SourceFile:
    """Parse a DDL or PDL text; raise DomainFormatError at the first syntax error."""
    return parse_tokens(tokenize(text, source=source))


def parse_tokens(tokens: Tokens) -> SourceFile:
    """Parse a token stream; raise DomainFormatError at the first syntax error."""
    return _Parser(tokens).source_file()


def parse_expression(text: str, *, left: bool) -> str:
    """Return the normal form of one side of a parameter constraint; raise DomainFormatError.

    `left` sides are a variable or a product (`?x`, `2*?x`); right sides are sums of terms, or
    one enumeration value.
    """
    parser = _Parser(tokenize(text))
    normal = parser.left_term() if left else parser.sum()
    parser.expect_kind(TokenKind.EOF, "the end of the expression")
    return normal


def format_number(value: Number) -> str:
    """Return a number in normal form: `3`, `-3`, `+INF`, `-INF`."""
    if isinstance(value, float):
        return "+INF" if value > 0 else "-INF"
    return str(value)


class _Parser:
    def __init__(self, tokens: Tokens) -> None:
        self.tokens = tokens
        self.kinds = tokens.kinds
        self.texts = tokens.texts
        self.offsets = tokens.offsets
        self.i = 0

    # -- primitives ---------------------------------------------------------------------------

    def found(self) -> str:
        kind = self.kinds[self.i]
        if kind is TokenKind.EOF:
            return "the end of the file"
        return f"{kind.value} {self.texts[self.i]!r}"

    def fail(self, expected: str) -> DomainFormatError:
        return self.tokens.error(self.offsets[self.i], f"expected {expected}, found {self.found()}")

    def at(self, text: str) -> bool:
        return self.texts[self.i] == text  # never true at EOF, whose text is ""

    def expect(self, text: str, expected: str | None = None) -> int:
        if not self.at(text):
            raise self.fail(expected or repr(text))
        self.i += 1
        return self.offsets[self.i - 1]

    def accept(self, text: str) -> bool:
        if self.at(text):
            self.i += 1
            return True
        return False

    def expect_kind(self, kind: TokenKind, expected: str) -> str:
        if self.kinds[self.i] is not kind:
            raise self.fail(expected)
        self.i += 1
        return self.texts[self.i - 1]

    def identifier(self, expected: str) -> str:
        return self.expect_kind(TokenKind.ID, expected)

    def relation_at(self, index: int) -> bool:
        return self.kinds[index] is TokenKind.ID and self.texts[index].upper() in RELATIONS

    # -- numbers and ranges -------------------------------------------------------------------

    def number(self, *, signed: bool) -> Number:
        sign = self.texts[self.i] if self.at("+") or (signed and self.at("-")) else ""
        if sign:
            self.i += 1
        if self.kinds[self.i] is TokenKind.INT:
            value: Number = int(self.texts[self.i])
        elif self.at("INF"):
            value = math.inf
        else:
            raise self.fail("a number or INF" if signed else "a number ≥ 0 or +INF")
        self.i += 1
        return -value if sign == "-" else value

    def range(self) -> Range:
        offset = self.expect("[", "'[' opening a range [lower, upper]")
        lower = self.number(signed=False)
        self.expect(",", "',' between the bounds of a range")
        upper = self.number(signed=False)
        self.expect("]", "']' closing the range")
        return Range(lower, upper, offset)

    # -- file ---------------------------------------------------------------------------------

    def source_file(self) -> SourceFile:
        domain = self.domain() if self.at("DOMAIN") else None
        problem = self.problem() if self.at("PROBLEM") else None
        if domain is None and problem is None:
            raise self.fail("DOMAIN or PROBLEM")
        self.expect_kind(TokenKind.EOF, "the end of the file after the closing '}'")
        return SourceFile(domain, problem)

    def domain(self) -> DomainDecl:
        offset = self.expect("DOMAIN")
        name = self.identifier("the domain's name")
        self.expect("{", "'{' opening the domain")
        self.expect("TEMPORAL_MODULE", "TEMPORAL_MODULE name = [origin, horizon], 100;")
        self.identifier("the temporal module's name")
        self.expect("=", "'=' after the temporal module's name")
        temporal = self.range()
        self.expect(",", "', 100' after the temporal module's range")
        self.expect_kind(TokenKind.INT, "an integer after the temporal module's range")
        self.expect(";", "';' ending the TEMPORAL_MODULE declaration")
        elements: list[DomainElement] = []
        while not self.at("}"):
            if self.at("PAR_TYPE"):
                elements.append(self.par_type())
            elif self.at("COMP_TYPE"):
                elements.append(self.comp_type())
            elif self.at("COMPONENT"):
                elements.append(self.component())
            elif self.at("SYNCHRONIZE"):
                elements.append(self.synchronize())
            else:
                raise self.fail(
                    "PAR_TYPE, COMP_TYPE, COMPONENT, SYNCHRONIZE or '}' closing the domain"
                )
        self.expect("}")
        return DomainDecl(name, temporal, tuple(elements), offset)

    # -- declarations -------------------------------------------------------------------------

    def par_type(self) -> ParTypeDecl:
        offset = self.expect("PAR_TYPE")
        if self.accept("NumericParameterType"):
            name = self.identifier("the parameter type's name")
            self.expect("=", "'=' after the parameter type's name")
            self.expect("[", "'[' opening the numeric interval")
            lower = self.number(signed=True)
            self.expect(",", "',' between the interval's bounds")
            upper = self.number(signed=True)
            self.expect("]", "']' closing the interval")
            self.expect(";", "';' ending the PAR_TYPE declaration")
            return ParTypeDecl(ParTypeKind.NUMERIC, name, lower, upper, (), offset)
        if self.accept("EnumerationParameterType"):
            name = self.identifier("the parameter type's name")
            self.expect("=", "'=' after the parameter type's name")
            self.expect("{", "'{' opening the enumeration")
            values = [self.identifier("an enumeration value")]
            while self.accept(","):
                if self.at("}"):  # a trailing comma, as in cybernetics_3x3.ddl
                    break
                values.append(self.identifier("an enumeration value"))
            self.expect("}", "',' or '}' closing the enumeration")
            self.expect(";", "';' ending the PAR_TYPE declaration")
            return ParTypeDecl(ParTypeKind.ENUMERATION, name, None, None, tuple(values), offset)
        raise self.fail("NumericParameterType or EnumerationParameterType")

    def comp_type(self) -> CompTypeDecl:
        offset = self.expect("COMP_TYPE")
        kinds = {kind.value: kind for kind in CompTypeKind}
        text = self.texts[self.i]
        if text not in kinds or self.kinds[self.i] is not TokenKind.ID:
            raise self.fail(
                "SingletonStateVariable, SimpleGroundStateVariable, RenewableResource or "
                "ConsumableResource"
            )
        kind = kinds[text]
        self.i += 1
        name = self.identifier("the component type's name")
        self.expect("(", f"'(' opening {name}'s {'capacity' if kind.resource else 'values'}")
        if kind.resource:
            capacities = [self.number(signed=False)]
            while self.accept(","):
                capacities.append(self.number(signed=False))
            self.expect(")", "')' closing the capacities")
            count = 1 if kind is CompTypeKind.RENEWABLE else 3
            if len(capacities) != count:
                raise self.tokens.error(
                    offset, f"{kind.value} takes {count} capacity numbers, got {len(capacities)}"
                )
            return CompTypeDecl(kind, name, (), (), tuple(capacities), offset)
        signature = [self.value_signature(ground=kind is CompTypeKind.GROUND)]
        while self.accept(","):
            if self.at(")"):  # tolerated trailing comma
                break
            signature.append(self.value_signature(ground=kind is CompTypeKind.GROUND))
        self.expect(")", "',' or ')' closing the value signature")
        self.expect("{", f"'{{' opening {name}'s VALUE blocks")
        blocks = []
        while self.at("VALUE"):
            blocks.append(self.value_block(meets_required=kind is CompTypeKind.SINGLETON))
        self.expect("}", f"VALUE or '}}' closing {name}")
        return CompTypeDecl(kind, name, tuple(signature), tuple(blocks), (), offset)

    def value_signature(self, *, ground: bool) -> ValueSignature:
        offset = self.offsets[self.i]
        name = self.identifier("a value name")
        self.expect("(", f"'(' after value {name}")
        types: list[str] = []
        if not ground and not self.at(")"):
            types.append(self.identifier("a parameter type name"))
            while self.accept(","):
                types.append(self.identifier("a parameter type name"))
        self.expect(")", f"')' closing {name}'s parameter types")
        return ValueSignature(name, tuple(types), offset)

    def value_block(self, *, meets_required: bool) -> ValueBlock:
        offset = self.expect("VALUE")
        decision = self.decision()
        duration = self.range()
        successors: list[Decision] = []
        constraints: list[Constraint] = []
        if self.accept("MEETS"):
            self.expect("{", "'{' after MEETS")
            while not self.accept("}"):
                if (self.kinds[self.i] is TokenKind.ID and not self.at("INF")) or self.at("<"):
                    successors.append(self.decision())
                else:
                    constraints.append(self.constraint())
                self.expect(";", "';' after the successor or constraint")
        elif meets_required:
            raise self.fail(f"MEETS {{ successors }} after {decision.name}'s duration")
        return ValueBlock(decision, duration, tuple(successors), tuple(constraints), offset)

    def markers(self) -> tuple[str, ...]:
        if not self.accept("<"):
            return ()
        markers = [self.marker()]
        while self.accept(","):
            markers.append(self.marker())
        self.expect(">", "',' or '>' closing the markers")
        return tuple(markers)

    def marker(self) -> str:
        if self.at("!") or self.at("?") or self.kinds[self.i] is TokenKind.ID:
            self.i += 1
            return self.texts[self.i - 1]
        raise self.fail("a marker (!, ?, fact, goal)")

    def decision(self) -> Decision:
        offset = self.offsets[self.i]
        markers = self.markers()
        name = self.identifier("a value name")
        self.expect("(", f"'(' after {name}")
        resource = name in RESOURCE_DECISIONS
        arguments: list[ParValue] = []
        if not self.at(")"):
            arguments.append(self.par_value())
            while self.accept(","):
                arguments.append(self.par_value())
        self.expect(")", f"',' or ')' closing {name}'s arguments")
        return Decision(name, markers, tuple(arguments), resource, offset)

    def par_value(self) -> ParValue:
        offset = self.offsets[self.i]
        variable = self.expect_kind(TokenKind.VAR, "a parameter variable such as ?x")
        binding = None
        if self.accept("="):
            if self.kinds[self.i] is TokenKind.ID and not self.at("INF"):
                binding = self.identifier("a value")
            else:
                binding = format_number(self.number(signed=True))
        return ParValue(variable, binding, offset)

    def component(self) -> ComponentDecl:
        offset = self.expect("COMPONENT")
        name = self.identifier("the component's name")
        self.expect("{", f"'{{' opening {name}'s timelines")
        timelines = []
        while not self.accept("}"):
            timelines.append(self.timeline())
        self.expect(":", f"':' and the component type after {name}'s timelines")
        type_offset = self.offsets[self.i]
        type_name = self.identifier("the component type's name")
        self.expect(";", "';' ending the COMPONENT declaration")
        return ComponentDecl(name, tuple(timelines), type_name, type_offset, offset)

    def timeline(self) -> TimelineDecl:
        offset = self.offsets[self.i]
        keyword = self.texts[self.i]
        if keyword not in TIMELINE_KEYWORDS or self.kinds[self.i] is not TokenKind.ID:
            raise self.fail("a timeline (FLEXIBLE name(primitive)) or '}'")
        self.i += 1
        name = self.identifier("the timeline's name")
        self.expect("(", f"'(' after timeline {name}")
        parameters: list[str] = []
        if not self.at(")"):
            parameters.append(self.marker())
            while self.accept(","):
                parameters.append(self.marker())
        self.expect(")", f"')' closing timeline {name}'s parameters")
        return TimelineDecl(keyword, name, tuple(parameters), offset)

    def synchronize(self) -> SynchronizeDecl:
        offset = self.expect("SYNCHRONIZE")
        component = self.identifier("Component.timeline after SYNCHRONIZE")
        self.expect(".", "'.' between component and timeline")
        timeline = self.identifier("the timeline's name")
        self.expect("{", "'{' opening the synchronizations")
        rules = [self.rule()]
        while self.at("VALUE"):
            rules.append(self.rule())
        self.expect("}", "VALUE or '}' closing the synchronizations")
        return SynchronizeDecl(component, timeline, tuple(rules), offset)

    def rule(self) -> RuleBlock:
        offset = self.expect("VALUE", "VALUE trigger() { … }")
        trigger = self.decision()
        self.expect("{", "'{' opening the rule")
        tokens: list[TokenVar] = []
        relations: list[Relation] = []
        constraints: list[Constraint] = []
        while not self.accept("}"):
            self.element(tokens, relations, constraints, in_rule=True)
        return RuleBlock(trigger, tuple(tokens), tuple(relations), tuple(constraints), offset)

    def element(
        self,
        tokens: list[TokenVar],
        relations: list[Relation],
        constraints: list[Constraint],
        *,
        in_rule: bool,
    ) -> None:
        i = self.i
        if self.kinds[i] is not TokenKind.ID or self.at("INF"):
            constraints.append(self.constraint())
        elif self.texts[i + 1] == "<" or (
            self.kinds[i + 1] is TokenKind.ID and self.texts[i + 2] == "."
        ):
            tokens.append(self.token_var())
        elif (
            in_rule
            and self.relation_at(i)
            and (self.texts[i + 1] == "[" or self.texts[i + 2] == ";")
        ):
            relations.append(self.relation(None, self.offsets[i]))
        elif self.relation_at(i + 1):
            self.i += 1
            relations.append(self.relation(self.texts[i], self.offsets[i]))
        else:
            expected = "a token (id Component.timeline.value()), a relation (id KIND … id)"
            if in_rule:
                expected += ", a trigger relation (KIND … id)"
            raise self.fail(expected + " or a parameter constraint")
        self.expect(";", "';' ending the statement")

    def token_var(self) -> TokenVar:
        offset = self.offsets[self.i]
        token_id = self.identifier("a token id")
        markers = self.markers()
        component = self.identifier("Component.timeline.value()")
        self.expect(".", "'.' between component and timeline")
        timeline = self.identifier("the timeline's name")
        self.expect(".", "'.' between timeline and value")
        decision = self.decision()
        at = None
        if self.accept("AT"):
            at = (self.range(), self.range(), self.range())
        return TokenVar(
            token_id,
            markers + decision.markers,
            component,
            timeline,
            decision,
            at,
            offset,
        )

    def relation(self, source: str | None, offset: int) -> Relation:
        name = self.texts[self.i]
        kind = RELATIONS[name.upper()]
        self.i += 1
        ranges = []
        while self.at("["):
            ranges.append(self.range())
        if len(ranges) != kind.arity:
            raise self.tokens.error(
                offset,
                f"{kind.value} takes {kind.arity} distance range(s) [lower, upper], "
                f"found {len(ranges)}",
            )
        target_offset = self.offsets[self.i]
        target = self.identifier(f"the id of the token {kind.value} relates to")
        return Relation(name, source, target, tuple(ranges), offset, target_offset)

    # -- parameter constraints ----------------------------------------------------------------

    def constraint(self) -> Constraint:
        offset = self.offsets[self.i]
        left = self.left_term()
        operator = self.texts[self.i]
        if operator not in OPERATORS or self.kinds[self.i] is not TokenKind.PUNCT:
            raise self.fail("a comparison (=, !=, <, >, <=, >=)")
        self.i += 1
        return Constraint(left, operator, self.sum(), offset)

    def left_term(self) -> str:
        """Return a constraint's left side in normal form: `?x` or `2*?x`."""
        if self.kinds[self.i] is TokenKind.VAR:
            self.i += 1
            return self.texts[self.i - 1]
        if self.kinds[self.i] is TokenKind.INT or self.at("INF") or self.at("+") or self.at("-"):
            number = format_number(self.number(signed=True))
            self.expect("*", "'*' and a variable (a constraint's left side is ?x or n*?x)")
            return f"{number}*{self.expect_kind(TokenKind.VAR, 'a variable after *')}"
        raise self.fail("a parameter constraint (?x = …)")

    def term(self, *, first: bool) -> str:
        """Return one term in normal form: `?x`, `h1`, `3`, `-3`, `2*?x`, `+INF`."""
        kind = self.kinds[self.i]
        if kind is TokenKind.VAR:
            self.i += 1
            return self.texts[self.i - 1]
        if kind is TokenKind.ID and not self.at("INF"):
            self.i += 1
            return self.texts[self.i - 1]
        if kind is TokenKind.INT or self.at("INF") or (first and (self.at("+") or self.at("-"))):
            number = format_number(self.number(signed=first))
            if self.accept("*"):
                return f"{number}*{self.expect_kind(TokenKind.VAR, 'a variable after *')}"
            return number
        raise self.fail("a variable (?x), a number or a value name")

    def sum(self) -> str:
        terms = [self.term(first=True)]
        while self.at("+") or self.at("-"):
            operator = self.texts[self.i]
            self.i += 1
            terms.append(f"{operator} {self.term(first=False)}")
        return " ".join(terms)

    # -- problems -----------------------------------------------------------------------------

    def problem(self) -> ProblemDecl:
        offset = self.expect("PROBLEM")
        name = self.identifier("the problem's name")
        self.expect("(", "'(DOMAIN name)' after the problem's name")
        self.expect("DOMAIN", "DOMAIN name")
        domain = self.identifier("the domain's name")
        self.expect(")", "')' after the domain's name")
        self.expect("{", "'{' opening the problem")
        tokens: list[TokenVar] = []
        relations: list[Relation] = []
        constraints: list[Constraint] = []
        while not self.accept("}"):
            self.element(tokens, relations, constraints, in_rule=False)
        return ProblemDecl(
            name, domain, tuple(tokens), tuple(relations), tuple(constraints), offset
        )
