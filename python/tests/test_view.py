"""eldyn.view: the page of `eldyn view` from Python (docs/view.md); the page itself is tested by
tests/test_cli_view.cpp and in a browser by viewer/test/browser.mjs."""
import json
import os

import pytest

import eldyn
from conftest import path

UR5_MESHES = path("tests/data/example-robot-data/robots/ur_description/urdf/ur5_robot.urdf")


def page_data(html):
    start = html.index('id="eldyn-data">') + len('id="eldyn-data">')
    return json.loads(html[start:html.index("</script>", start)])


def available():
    return hasattr(eldyn._eldyn, "_view_page") and eldyn._eldyn._view_available()


needs_viewer = pytest.mark.skipif(not available(), reason="this build has no viewer")


@needs_viewer
def test_view_writes_the_page_with_meshes(tmp_path):
    out = eldyn.view(eldyn.load(UR5_MESHES), path=tmp_path / "ur5.html")
    data = page_data(open(out).read())
    assert len(data["meshes"]) == 7 and data["joints"][0] == "shoulder_pan_joint"


@needs_viewer
def test_view_returns_a_notebook_object_with_a_run(tmp_path):
    model = eldyn.load(path("models/two_link.urdf"))
    csv = tmp_path / "run.csv"
    csv.write_text("t,q_joint1,q_joint2\n0,0.1,0.2\n0.01,0.11,0.21\n")
    v = eldyn.view(model, run=csv)
    assert page_data(v.html)["run"]["samples"] == 2
    assert v._repr_html_().startswith("<iframe")


@needs_viewer
def test_view_names_the_file_of_a_mismatched_run(tmp_path):
    csv = tmp_path / "other.csv"
    csv.write_text("t,q_a\n0,0\n")
    with pytest.raises(ValueError, match="other.csv: no column q_joint1"):
        eldyn.view(eldyn.load(path("models/two_link.urdf")), run=csv)
