"""eldyn.view: the page of `eldyn view` (docs/view.md) for a model and, optionally, a run: one
self-contained HTML file (three.js, its meshes and the run embedded; it loads nothing), every
pose in it from eldyn's forward kinematics."""
import html as _html
import os as _os

from . import _eldyn


class View:
    """A written page: `html` is its text; shown inline by Jupyter (_repr_html_)."""

    def __init__(self, page):
        self.html = page

    def save(self, path):
        """Writes the page to `path`; returns the path."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self.html)
        return path

    def _repr_html_(self):
        # the page in an iframe of its own, so that its script and style stay out of the notebook
        return ('<iframe style="width: 100%; height: 560px; border: 0" srcdoc="'
                + _html.escape(self.html, quote=True) + '"></iframe>')


def view(model, run=None, path=None, packages=None, meshes=True):
    """The page showing `model` (an eldyn.Model) and, with `run`, the run of that CSV file (a
    `t` column and a `q_<joint>` column for every joint, as `eldyn simulate --out` writes).

    packages: {NAME: DIR} for the URDF's package://NAME/... meshes (default: an enclosing
    directory named NAME); meshes=False leaves the mesh visuals out. With `path`, the page is
    written there and the path returned; without, a View (shown inline by Jupyter).
    Raises ValueError naming the file and the problem (a missing mesh, an unknown package, a
    run whose columns do not match the model), RuntimeError when this build has no viewer."""
    if not hasattr(_eldyn, "_view_page") or not _eldyn._view_available():
        reason = (_eldyn._view_unavailable_reason() if hasattr(_eldyn, "_view_unavailable_reason")
                  else "this eldyn was built without the command-line tool, which the viewer needs")
        raise RuntimeError(reason)
    page = View(_eldyn._view_page(model, None if run is None else _os.fspath(run),
                                  dict(packages or {}), meshes))
    return page.save(_os.fspath(path)) if path is not None else page
