"""The Markdown of the reproduction reports as HTML: the subset those reports use.

Headings, paragraphs, bullet lists, pipe tables, fenced code, and inline code, bold,
emphasis, links and images. Not a general Markdown renderer: the reports are generated
by ``mrdamper reproduce`` and stay inside this subset. An image is shown when
``image(src)`` gives its place in the site; a relative link that the site does not hold
is shown as text.
"""

from __future__ import annotations

import re
from collections.abc import Callable, Iterator
from html import escape

ImageResolver = Callable[[str], str | None]

_HEADING = re.compile(r"^(#{1,6})\s+(.*)$")
_TABLE_RULE = re.compile(r"^\|?\s*:?-{3,}:?\s*(\|\s*:?-{3,}:?\s*)*\|?\s*$")
_REFERENCE = re.compile(r"(!?)\[([^\]]*)\]\(([^)\s]+)\)")  # ![alt](src) or [text](href)
_BOLD = re.compile(r"\*\*(.+?)\*\*")
_EMPHASIS = re.compile(r"(?<![\w*])\*(?!\s)(.+?)(?<!\s)\*(?![\w*])")


def _picture(alt: str, src: str, image: ImageResolver) -> str:
    found = image(src)
    if found is None:
        return f'<span class="muted">[figure not found: {escape(src)}]</span>'
    return (f'<figure><img src="{escape(found)}" alt="{escape(alt)}">'
            f"<figcaption>{escape(alt)}</figcaption></figure>")


def _link(label: str, href: str) -> str:
    if re.match(r"^https?://", href):
        return f'<a href="{escape(href)}">{escape(label)}</a>'
    return f"{escape(label)} (<code>{escape(href)}</code>)" if label != href else f"<code>{escape(href)}</code>"


def _inline_text(text: str, image: ImageResolver) -> str:
    pieces: list[str] = []
    last = 0
    for match in _REFERENCE.finditer(text):
        bang, label, target = match.groups()
        pieces.append(_emphasis(escape(text[last:match.start()])))
        pieces.append(_picture(label, target, image) if bang else _link(label, target))
        last = match.end()
    pieces.append(_emphasis(escape(text[last:])))
    return "".join(pieces)


def _emphasis(html: str) -> str:
    return _EMPHASIS.sub(r"<em>\1</em>", _BOLD.sub(r"<strong>\1</strong>", html))


def inline(text: str, image: ImageResolver) -> str:
    """One line of Markdown as HTML: code spans first (kept verbatim), then the rest."""
    parts = text.split("`")
    if len(parts) % 2 == 0:  # an unmatched backtick is text
        parts = [*parts[:-2], parts[-2] + "`" + parts[-1]]
    return "".join(f"<code>{escape(p)}</code>" if i % 2 else _inline_text(p, image) for i, p in enumerate(parts))


def _cells(line: str) -> list[str]:
    return [c.strip() for c in line.strip().strip("|").split("|")]


def _table(lines: list[str], image: ImageResolver) -> str:
    head, rows = _cells(lines[0]), [_cells(line) for line in lines[2:]]
    th = "".join(f"<th>{inline(c, image)}</th>" for c in head)
    body = "".join("<tr>" + "".join(f"<td>{inline(c, image)}</td>" for c in row) + "</tr>" for row in rows)
    return f'<div class="wide-table"><table><thead><tr>{th}</tr></thead><tbody>{body}</tbody></table></div>'


def _blocks(text: str) -> Iterator[tuple[str, list[str]]]:
    """(kind, lines) of each block: heading, table, list, code or paragraph."""
    lines = text.splitlines()
    i = 0
    while i < len(lines):
        line = lines[i]
        if not line.strip():
            i += 1
        elif line.startswith("```"):
            end = next((j for j in range(i + 1, len(lines)) if lines[j].startswith("```")), len(lines))
            yield "code", lines[i + 1:end]
            i = end + 1
        elif _HEADING.match(line):
            yield "heading", [line]
            i += 1
        else:
            kind = ("table" if line.lstrip().startswith("|") and i + 1 < len(lines) and _TABLE_RULE.match(lines[i + 1])
                    else "list" if re.match(r"^\s*[-*] ", line) else "paragraph")
            j = i + 1
            while (j < len(lines) and lines[j].strip() and not lines[j].startswith("```")
                   and not _HEADING.match(lines[j])):
                if kind == "paragraph" and (lines[j].lstrip().startswith("|") or re.match(r"^\s*[-*] ", lines[j])):
                    break
                j += 1
            yield kind, lines[i:j]
            i = j


def to_html(text: str, image: ImageResolver, heading_offset: int = 1) -> str:
    """The HTML of a Markdown text; headings move down ``heading_offset`` levels (a page has its own h1)."""
    out: list[str] = []
    for kind, lines in _blocks(text):
        if kind == "heading":
            match = _HEADING.match(lines[0])
            level = min(6, len(match.group(1)) + heading_offset)  # type: ignore[union-attr]
            out.append(f"<h{level}>{inline(match.group(2), image)}</h{level}>")  # type: ignore[union-attr]
        elif kind == "table":
            out.append(_table(lines, image))
        elif kind == "list":
            items: list[str] = []
            for line in lines:  # a line without a bullet continues the item before it
                if re.match(r"^\s*[-*] ", line) or not items:
                    items.append(re.sub(r"^\s*[-*] ", "", line))
                else:
                    items[-1] += " " + line.strip()
            out.append("<ul>" + "".join(f"<li>{inline(item, image)}</li>" for item in items) + "</ul>")
        elif kind == "code":
            out.append("<pre>" + escape("\n".join(lines)) + "</pre>")
        else:
            html = inline(" ".join(line.strip() for line in lines), image)
            alone = html.startswith("<figure>") and html.endswith("</figure>")  # a figure may not sit in a <p>
            out.append(html if alone else f"<p>{html}</p>")
    return "\n".join(out)
