"""``symnurbs page``: the explorer for one fixed data set as one self-contained HTML
file (no server, no network), for a course website or a learning-management system.

Everything the page shows is computed here, by the same jobs as the server's
(:mod:`symnurbs.web.jobs`): the curve (the JSON of ``interpolate --format json``), the
exact panel of every span, and the ``explain`` derivation of every quantity the panel
names.  Hovering evaluates C(u) in the page by the JavaScript module of ``symnurbs
export --to js`` (doubles, correctly rounded coefficients).  KaTeX's script, style and
fonts (as ``data:`` URIs) are inlined.  The page's own script is the explorer's, in a
fixed mode: points are not moved (``symnurbs serve`` does that).
"""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path

from ..io.export.formats import export
from .jobs import _curve, run_job
from .sources import Source

__all__ = ["page_html", "write_page"]

STATIC = Path(__file__).parent / "static"


def _json(job: str, args: dict):
    return json.loads(run_job(job, args)[1])


def _inline_fonts(css: str) -> str:
    def font(match):
        name = match.group(1)
        data = base64.b64encode((STATIC / "katex" / "fonts" / name).read_bytes()).decode("ascii")
        return f"url(data:font/woff2;base64,{data}) format(\"woff2\")"
    css = re.sub(r"url\(fonts/([\w-]+\.woff2)\) format\(\"woff2\"\)", font, css)
    return re.sub(r",url\(fonts/[\w-]+\.(woff|ttf)\) format\(\"(woff|truetype)\"\)", "", css)


def _script(text: str) -> str:
    return text.replace("</script", "<\\/script")


def page_html(source: Source, degree: int = 3, parametrization: str = "uniform", knots="uniform",
              weights="centroid", *, digits: int = 6, progress=None) -> str:
    """The HTML text of the fixed page for ``source`` and the methods given."""
    args = {"points": source.points, "degree": degree, "parametrization": parametrization, "knots": knots,
            "weights": weights}
    curve = _curve(args)
    result = _json("curve", args)
    panels = [_json("panel", {**args, "span": s, "digits": digits, "symbolic": False})
              for s in range(len(result["coordinates"]))]
    ids = sorted({i for p in panels for q in (p["H"], p["U"], p["w"], *p["P"]) for i in q["ids"]},
                 key=lambda i: (i[0], [int(x) if x.isdigit() else x for x in re.split(r"(\d+)", i)]))
    ids += [p["x"]["ids"][0] for p in panels]
    explains = {}
    for qid in ids:
        if progress:
            progress(qid)
        explains[qid] = _json("explain", {**args, "id": qid})
    fixed = {"name": source.name, "title": source.title, "input": args, "result": result, "panels": panels,
             "explains": explains, "module": export(curve, "js"), "digits": digits}
    html = (STATIC / "index.html").read_text(encoding="utf-8")
    css = _inline_fonts((STATIC / "katex" / "katex.min.css").read_text(encoding="utf-8"))
    inline = {
        '<link rel="stylesheet" href="static/katex/katex.min.css">': f"<style>{css}</style>",
        '<link rel="stylesheet" href="static/explorer.css">': f"<style>{(STATIC / 'explorer.css').read_text()}</style>",
        '<script src="static/katex/katex.min.js" defer></script>':
            f"<script>{_script((STATIC / 'katex' / 'katex.min.js').read_text(encoding='utf-8'))}</script>",
        '<script src="static/geometry.js" defer></script>':
            f"<script>{_script((STATIC / 'geometry.js').read_text(encoding='utf-8'))}</script>"
            f"<script>window.SYMNURBS_FIXED = {_script(json.dumps(fixed, ensure_ascii=False))};</script>",
        '<script src="static/explorer.js" defer></script>':
            f"<script>{_script((STATIC / 'explorer.js').read_text(encoding='utf-8'))}</script>",
        '<script src="static/explorer-ui.js" defer></script>':
            f"<script>{_script((STATIC / 'explorer-ui.js').read_text(encoding='utf-8'))}</script>",
    }
    for old, new in inline.items():
        if old not in html:
            raise RuntimeError(f"the page template lost {old!r}")
        html = html.replace(old, new)
    return html.replace("<title>symnurbs explorer</title>", f"<title>symnurbs: {source.name}</title>")


def write_page(path: str, source: Source, **options) -> int:
    """Write :func:`page_html` to ``path``; its size in bytes."""
    from ..errors import InputError

    text = page_html(source, **options)
    try:
        Path(path).write_text(text, encoding="utf-8")
    except OSError as error:
        raise InputError(f"cannot write {path!r}: {error.strerror or error}") from None
    return len(text.encode("utf-8"))
