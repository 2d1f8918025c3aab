"""Literals checked at the door: every typed literal an import brings is of its datatype's lexical
form and within what the brain can read later (a year 1-9999, a text of at most `MAX_LITERAL`
bytes), or the import is refused with one line naming it. So no later read of an imported brain
meets an ill-typed value (a chat reading ``"abc"^^xsd:decimal`` as a confidence would end).
"""

from __future__ import annotations

import re
from collections.abc import Iterable
from datetime import date, datetime

from pyoxigraph import Literal, Quad

from brain_store.errors import FormatError
from brain_store.namespaces import XSD

MAX_LITERAL = 1024 * 1024  # bytes: more than any utterance or label, less than a flood

_INTEGER = re.compile(r"[+-]?\d+")
_DECIMAL = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)")
_DOUBLE = re.compile(r"[+-]?(\d+(\.\d*)?|\.\d+)([eE][+-]?\d+)?|[+-]?INF|NaN")
_BOOLEAN = re.compile(r"true|false|1|0")
_DATETIME = re.compile(r"\d{4}-\d\d-\d\dT\d\d:\d\d:\d\d(\.\d+)?(Z|[+-]\d\d:\d\d)?")
_DATE = re.compile(r"\d{4}-\d\d-\d\d(Z|[+-]\d\d:\d\d)?")

_INTEGER_TYPES = ("integer", "int", "long", "short", "byte", "nonNegativeInteger", "positiveInteger",
                  "nonPositiveInteger", "negativeInteger", "unsignedInt", "unsignedLong", "unsignedShort", "unsignedByte")
_FORMS = {
    **{XSD + t: _INTEGER for t in _INTEGER_TYPES},
    XSD + "decimal": _DECIMAL,
    XSD + "double": _DOUBLE,
    XSD + "float": _DOUBLE,
    XSD + "boolean": _BOOLEAN,
}


def _readable_time(kind: str, text: str) -> bool:
    value = text.strip()
    try:
        if kind == "dateTime":
            if not _DATETIME.fullmatch(value):
                return False
            datetime.fromisoformat(value.replace("Z", "+00:00"))
        else:
            if not _DATE.fullmatch(value):
                return False
            date.fromisoformat(value[:10])
    except ValueError:  # the 31st of February, hour 25, year 0 or past 9999
        return False
    return True


def problem(literal: Literal) -> str | None:
    """What is wrong with a literal, or None."""
    size = len(literal.value.encode("utf-8", "surrogatepass"))
    if size > MAX_LITERAL:
        return f"a literal of {size / 1024 / 1024:.1f} MB is longer than the {MAX_LITERAL // 1024 // 1024} MB a brain takes"
    datatype = literal.datatype.value
    form = _FORMS.get(datatype)
    text = literal.value.strip()
    if form is not None and not form.fullmatch(text):
        return f"{_shown(literal)} is not an xsd:{datatype[len(XSD):]}"
    if datatype in (XSD + "dateTime", XSD + "date") and not _readable_time(datatype[len(XSD):], literal.value):
        return f"{_shown(literal)} is not an xsd:{datatype[len(XSD):]} of a year 1-9999"
    return None


def check_literals(quads: Iterable[Quad]) -> None:
    """Raises FormatError, with one line, at the first literal `problem` finds."""
    for q in quads:
        if isinstance(q.object, Literal):
            found = problem(q.object)
            if found is not None:
                raise FormatError(f"refused: {found} (object of <{q.subject.value[:80]}> <{q.predicate.value[:80]}>); nothing was imported")


def _shown(literal: Literal) -> str:
    text = literal.value if len(literal.value) <= 40 else literal.value[:40] + "…"
    return repr(text)
