"""A griffe extension that adapts ilrl's docstrings to mkdocstrings' Markdown rendering.

ilrl's docstrings follow the Google style, with a few reStructuredText habits that Markdown does
not read. This extension rewrites each docstring as griffe loads it (the source files are not
touched):

- a line ``Example:`` starts griffe's ``Examples`` section (griffe only knows the plural), so the
  doctests render as code;
- a ``Returns:`` or ``Yields:`` section is one item, written as prose over several lines: its
  continuation lines are indented one more level, as griffe's Google parser expects;
- reStructuredText simple tables (columns framed by ``=====  =====`` lines) become Markdown tables;
- Sphinx roles (``:class:`~ilrl.objectives.DiscriminatorLoss```, ``:func:``, ``:meth:``,
  ``:mod:``, ``:data:``, ...) become code spans that link to the object when the API reference
  renders it, and stay plain code otherwise (an optional cross-reference never fails the build).
"""

from __future__ import annotations

import html
import re
from typing import Any

import griffe

EXAMPLE_HEADING = re.compile(r"^(\s*)Example:\s*$", re.MULTILINE)
TABLE_BORDER = re.compile(r"^(\s*)=+(?: +=+)+\s*$")
RETURNS_HEADING = re.compile(r"^(\s*)(Returns|Yields):\s*$")
ROLE = re.compile(r":(?:py:)?(class|func|meth|mod|data|attr|exc|obj|const):`(~?)([^`]+)`")


def _columns(border: str) -> list[int]:
    """Start offsets of the ``=`` runs of a table border."""
    return [match.start() for match in re.finditer(r"=+", border)]


def _cells(line: str, starts: list[int]) -> list[str]:
    ends = [*starts[1:], None]
    return [line[start:end].strip().replace("|", "\\|") for start, end in zip(starts, ends)]


def _row(cells: list[str], indent: str) -> str:
    return f"{indent}| " + " | ".join(cells) + " |"


def rst_tables_to_markdown(text: str) -> str:
    """Rewrite reStructuredText simple tables as Markdown tables (other lines unchanged).

    >>> print(rst_tables_to_markdown("==  ===\\na   b\\n==  ===\\nx   y z\\n==  ===\\n"))
    | a | b |
    | --- | --- |
    | x | y z |
    <BLANKLINE>
    """
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        first = TABLE_BORDER.match(lines[i])
        if not first:
            out.append(lines[i])
            i += 1
            continue
        borders = [i]
        j = i + 1
        while j < len(lines) and lines[j].strip():
            if TABLE_BORDER.match(lines[j]):
                borders.append(j)
            j += 1
        if len(borders) < 2 or borders[-1] != j - 1:  # not a closed table: leave it alone
            out.append(lines[i])
            i += 1
            continue
        indent = first.group(1)
        starts = _columns(lines[i])
        if len(borders) >= 3:  # a header between the first two borders
            header = [_cells(line, starts) for line in lines[borders[0] + 1 : borders[1]]]
            head = [" ".join(part for part in column if part) for column in zip(*header)]
            body_start = borders[1] + 1
        else:
            head = [""] * len(starts)
            body_start = borders[0] + 1
        if out and out[-1].strip():
            out.append("")
        out.append(_row(head, indent))
        out.append(_row(["---"] * len(starts), indent))
        for line in lines[body_start : borders[-1]]:
            if not TABLE_BORDER.match(line):
                out.append(_row(_cells(line, starts), indent))
        i = j
    return "\n".join(out)


def indent_returns(text: str) -> str:
    """Indent the continuation lines of each ``Returns:``/``Yields:`` section's single item.

    >>> print(indent_returns("Returns:\\n    a buffer\\n    of rows.\\n\\nMore."))
    Returns:
        a buffer
            of rows.
    <BLANKLINE>
    More.
    """
    lines = text.split("\n")
    out: list[str] = []
    i = 0
    while i < len(lines):
        out.append(lines[i])
        heading = RETURNS_HEADING.match(lines[i])
        i += 1
        if not heading or i >= len(lines):
            continue
        item_indent = len(lines[i]) - len(lines[i].lstrip())
        if not lines[i].strip() or item_indent <= len(heading.group(1)):
            continue
        out.append(lines[i])
        i += 1
        while i < len(lines) and lines[i].strip() and len(lines[i]) - len(lines[i].lstrip()) == item_indent:
            out.append("    " + lines[i])
            i += 1
    return "\n".join(out)


def _identifier(target: str, kind: str, obj: griffe.Object) -> str:
    """The full dotted path a role names, qualified with the object's class or module if it is bare."""
    target = target.strip().lstrip(".").removesuffix("()")
    if "." in target or kind == "mod":
        return target
    if kind in ("meth", "attr"):
        owner = obj if obj.is_class else obj.parent
        if owner is not None and owner.is_class:
            return f"{owner.path}.{target}"
    imported = obj.module.imports.get(target)  # a name the module imports: where it comes from
    return imported or f"{obj.module.path}.{target}"


def sphinx_roles_to_refs(text: str, obj: griffe.Object) -> str:
    """Replace Sphinx roles with optional cross-references rendered as code."""

    def replace(match: re.Match) -> str:
        kind, short, target = match.groups()
        shown = target.strip().split(".")[-1] if short else target.strip()
        identifier = _identifier(target, kind, obj)
        return (f'<autoref identifier="{html.escape(identifier)}" optional>'
                f"<code>{html.escape(shown)}</code></autoref>")

    return ROLE.sub(replace, text)


def rewrite(text: str, obj: griffe.Object) -> str:
    text = EXAMPLE_HEADING.sub(r"\1Examples:", text)
    text = indent_returns(text)
    text = rst_tables_to_markdown(text)
    return sphinx_roles_to_refs(text, obj)


class IlrlDocstrings(griffe.Extension):
    """Rewrite each docstring (see the module docstring) when griffe creates its object."""

    def on_instance(self, *, obj: griffe.Object, **kwargs: Any) -> None:
        if obj.docstring is not None:
            obj.docstring.value = rewrite(obj.docstring.value, obj)
