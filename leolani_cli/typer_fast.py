"""Text and flag parameters without pydantic, to keep it out of a command's start.

Typer (0.29) builds a pydantic ``TypeAdapter`` for every parameter of the command being run, so
each start imports pydantic and builds its schemas: about 0.07 s on a quiet machine and 0.17 s on
a busy one, a quarter of ``leolani query``. A text argument or a flag needs no coercion: the
command line gives a ``str`` or a ``bool`` already. `install` has Typer take such values as they
are and hands any other value, and every other type, to Typer's own coercion (built when first
needed). When Typer's internals differ from those this was written for, nothing is changed.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Optional


def install() -> None:
    """Lets text and flag parameters skip pydantic (a no-op on a Typer this does not know)."""
    try:
        from typer import _coercion as coercion
        from typer import core
    except ImportError:
        return
    original = getattr(coercion, "build_runtime_param", None)
    base = getattr(coercion, "RuntimeParam", None)
    if original is None or base is None or getattr(core, "build_runtime_param", None) is not original \
            or getattr(original, "leolani_fast", False):
        return
    plain = {str: str, Optional[str]: str, str | None: str, bool: bool, Optional[bool]: bool, bool | None: bool}

    @dataclass(frozen=True)
    class PlainParam(base):  # type: ignore[misc, valid-type]
        descriptor: Any = None
        expected: type = str
        built: list = field(default_factory=list)

        def _coerce_value(self, value: Any, param: Any, ctx: Any) -> Any:
            if type(value) is self.expected:
                return value
            if not self.built:  # anything else: Typer's own coercion, as without this module
                self.built.append(original(self.descriptor))
            return self.built[0]._coerce_value(value, param, ctx)

    def build_runtime_param(descriptor: Any) -> Any:
        info = descriptor.parameter_info
        expected = plain.get(descriptor.annotation) if _hashable(descriptor.annotation) else None
        if expected is None or descriptor.file_annotation is not None or getattr(info, "parser", None) is not None \
                or getattr(info, "click_type", None) is not None:
            return original(descriptor)
        return PlainParam(parameter_info=info, annotation=descriptor.annotation, descriptor=descriptor, expected=expected)

    build_runtime_param.leolani_fast = True  # type: ignore[attr-defined]
    # Typer's parameters call it by the name typer.core imported; its module calls it for parts.
    coercion.build_runtime_param = build_runtime_param
    core.build_runtime_param = build_runtime_param


def _hashable(value: Any) -> bool:
    try:
        hash(value)
    except TypeError:
        return False
    return True
