"""Small HTML builders with escaping (the stdlib `html.escape`; no template engine needed)."""

from __future__ import annotations

from html import escape

from reports.tables import Table


def tag(name: str, content: str = "", **attrs: str | None) -> str:
    """<name attrs>content</name>; `content` is HTML already, attribute values are escaped."""
    text = "".join(
        f' {k.rstrip("_").replace("_", "-")}="{escape(v)}"' for k, v in attrs.items() if v
    )
    return f"<{name}{text}>{content}</{name}>"


def text(name: str, words: str, **attrs: str | None) -> str:
    """An element holding plain text (escaped)."""
    return tag(name, escape(words), **attrs)


def table(t: Table) -> str:
    head = tag("thead", tag("tr", "".join(text("th", h) for h in t.head)))
    rows = "".join(
        tag(
            "tr",
            "".join(text("td", cell) for cell in row),
            class_="flagged" if i in t.flagged else None,
        )
        for i, row in enumerate(t.rows)
    )
    if not t.rows:
        rows = tag("tr", text("td", "none", colspan=str(len(t.head))))
    return tag("table", text("caption", t.caption) + head + tag("tbody", rows), id=t.id)


def figure(fig_id: str, svg: str, caption: str) -> str:
    """A <figure> with its inline SVG and caption (the SVG is labelled by the caption)."""
    return tag("figure", svg + text("figcaption", caption, id=f"{fig_id}-caption"), id=fig_id)


def missing_figure(fig_id: str, caption: str, reason: str) -> str:
    """The place of a figure the document has no data for, saying why."""
    body = text("p", f"Not available: {reason}")
    return tag(
        "figure",
        body + text("figcaption", caption, id=f"{fig_id}-caption"),
        id=fig_id,
        class_="missing",
    )


def section(sec_id: str, title: str, body: list[str], chapter: bool = True) -> str:
    """A <section> with its <h2> title; a chapter starts a new PDF page."""
    heading = text("h2", title)
    return tag("section", heading + "".join(body), id=sec_id, class_="chapter" if chapter else None)
