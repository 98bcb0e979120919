"""A matplotlib figure as an inline SVG element: text kept as text, reproducible bytes.

The SVG backend is called directly (no pyplot). `svg.fonttype = "none"` keeps labels as
<text>; a fixed `svg.hashsalt` and no metadata make the output the same byte for byte.
The XML prolog, the namespace declarations (HTML gives inline <svg> its namespace) and
`xlink:` are dropped, so the element carries no URL at all, and every id is prefixed with
the figure's id so that several figures can share one HTML document.
"""

from __future__ import annotations

import io
import re
from collections.abc import Callable

import matplotlib
from matplotlib.backends.backend_svg import FigureCanvasSVG
from matplotlib.figure import Figure

RC = {
    "svg.fonttype": "none",
    "svg.image_inline": True,
    "path.simplify": True,
    "path.simplify_threshold": 0.5,
    "font.family": "sans-serif",
    "font.sans-serif": ["DejaVu Sans"],
}
NO_METADATA = {"Date": None, "Creator": None, "Format": None, "Type": None}

_TAG = re.compile(r"<(/?)([a-zA-Z]+)([^>]*)>")
_BARE_GROUP = re.compile(r'\s*(id="[^"]*")?\s*')
_ID = re.compile(r'\bid="([^"]+)"')
_REF = re.compile(r'(href="#|url\(#)([^")]+)')
_DROPPED = re.compile(r'\s+xmlns(?::xlink)?="[^"]*"')


def _flatten(text: str) -> str:
    """Drop the <g> wrappers that only carry an id or nothing (most of matplotlib's groups).

    They neither style nor transform, and nothing refers to them; without them the element
    has about half the nodes, which is what an HTML parser and WeasyPrint pay for.
    """
    out, stack, pos = [], [], 0
    for m in _TAG.finditer(text):
        closing, name, attrs = m.group(1), m.group(2), m.group(3)
        if name != "g" or attrs.endswith("/"):
            continue
        if closing:
            if stack.pop():
                out.append(text[pos : m.start()])
                pos = m.end()
            continue
        bare = _BARE_GROUP.fullmatch(attrs) is not None
        stack.append(bare)
        if bare:
            out.append(text[pos : m.start()])
            pos = m.end()
    out.append(text[pos:])
    return "".join(out)


def figure_svg(make: Callable[[], Figure], fig_id: str) -> str:
    """The figure `make()` builds as one <svg> element (text), its ids prefixed with `fig_id`.

    The figure is built inside the SVG settings, since artists take fonts when created.
    """
    with matplotlib.rc_context({**RC, "svg.hashsalt": fig_id}):
        fig = make()
        buffer = io.StringIO()
        FigureCanvasSVG(fig).print_svg(buffer, metadata=NO_METADATA)
    text = buffer.getvalue()
    text = text[text.index("<svg") :]
    text = _DROPPED.sub("", text).replace("xlink:href=", "href=")
    text = re.sub(r">\s+<", "><", text).replace(" \n", " ").replace("\n", " ")
    text = _flatten(text)
    text = _ID.sub(lambda m: f'id="{fig_id}-{m.group(1)}"', text)
    text = _REF.sub(lambda m: f"{m.group(1)}{fig_id}-{m.group(2)}", text)
    text = text.replace("<svg ", f'<svg role="img" aria-labelledby="{fig_id}-caption" ', 1)
    return text.strip()
