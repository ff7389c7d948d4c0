"""The exploration notebook: committed without outputs, renders inline, and run headless (nbclient)
it draws its figures and prints det ⁶J₆ at its configuration as ref_impl computes it here, both with
the static fallback and with the ipywidgets sliders (whose first drawing lands in the widget state)."""
from __future__ import annotations

import ast
import math
import os
import re
import time
from pathlib import Path
from queue import Empty

import nbformat
import numpy as np
import pytest
from nbclient import NotebookClient

import ref_impl as ri
from ref_impl.tolerances import det_rounding_bound, jacobian_atol, jacobian_det_atol

ROOT = Path(__file__).resolve().parent.parent
NOTEBOOK = ROOT / "notebooks" / "explore.ipynb"
#: Per-cell limit of the headless run [s]: the slowest cell imports Pinocchio and torch.
CELL_TIMEOUT_S = 300
#: Longest wait on a kernel channel before its socket is polled again [s]: a wakeup that asyncio misses
#: (jupyter/nbclient#312, seen here with ipywidgets under xdist) then delays a reply by at most this.
POLL_SLICE_S = 0.5
WIDGET_VIEW = "application/vnd.jupyter.widget-view+json"
WIDGET_STATE = "application/vnd.jupyter.widget-state+json"


def _poll_in_slices(channel) -> None:
    """Make `channel.get_msg(timeout)` wait in slices of POLL_SLICE_S, re-polling the socket each time.

    nbclient waits for the execute reply with one `get_msg(timeout=CELL_TIMEOUT_S)`; when the event
    loop misses the socket's wakeup, the reply, already there, is read only as that timeout runs out.
    """
    get_msg = channel.get_msg

    async def sliced(timeout=None):
        deadline = None if timeout is None else time.monotonic() + timeout
        while True:
            left = POLL_SLICE_S if deadline is None else min(POLL_SLICE_S, deadline - time.monotonic())
            try:
                return await get_msg(timeout=max(left, 0.0))
            except Empty:
                if deadline is not None and time.monotonic() >= deadline:
                    raise

    channel.get_msg = sliced


class _SlicedPollClient(NotebookClient):
    """nbclient's client whose shell and IOPub waits cannot sleep through a missed wakeup."""

    async def async_start_new_kernel_client(self):
        kc = await super().async_start_new_kernel_client()
        _poll_in_slices(kc.shell_channel)
        _poll_in_slices(kc.iopub_channel)
        return kc


def _execute(static: bool) -> nbformat.NotebookNode:
    """Run the notebook in a fresh kernel that imports this repository's code."""
    nb = nbformat.read(NOTEBOOK, as_version=4)
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("PYTHONPATH", str(ROOT) + os.pathsep + os.environ.get("PYTHONPATH", ""))
        if static:
            mp.setenv("EXPLORE_STATIC", "1")
        else:
            mp.delenv("EXPLORE_STATIC", raising=False)
        _SlicedPollClient(nb, timeout=CELL_TIMEOUT_S, kernel_name="python3",
                       resources={"metadata": {"path": str(NOTEBOOK.parent)}}).execute()
    return nb


def _outputs(nb) -> list:
    return [o for c in nb.cells if c.cell_type == "code" for o in c.outputs]


def _widget_outputs(nb) -> list:
    """Outputs captured by the notebook's Output widgets (ipywidgets.interact draws into one)."""
    state = nb.metadata.get("widgets", {}).get(WIDGET_STATE, {}).get("state", {})
    return [o for m in state.values() if m["model_name"] == "OutputModel" for o in m["state"].get("outputs", [])]


def _text(outputs) -> str:
    return "".join(o.get("text", "") for o in outputs if o.get("output_type") == "stream")


def _pngs(outputs) -> int:
    return sum("image/png" in o.get("data", {}) for o in outputs)


@pytest.fixture(scope="module")
def static_run():
    return _execute(static=True)


@pytest.fixture(scope="module")
def widget_run():
    pytest.importorskip("ipywidgets")       # the sliders are optional; the static run covers their absence
    return _execute(static=False)


def _check_printed_determinant(text: str) -> None:
    """The printed θ' is the documented default and the printed det is ref_impl's there."""
    q = np.array(ast.literal_eval(re.search(r"θ' = (\[[^\]]*\]) rad", text).group(1)))   # float reprs: exact
    det_41 = float(re.search(r"det ⁶J₆ \(4\.1\) = (\S+) mm³", text).group(1))
    det_lu = float(re.search(r"det of ⁶J₆ \(3\.15\) by LU = (\S+) mm³", text).group(1))
    robot = ri.IRB1400
    # the default: θ'2 = 45°, θ'3 half a degree beside Θ'3(1)**(θ'2), θ'5 = 90° (rounding of the degree → rad map)
    assert np.allclose(np.degrees(q[[0, 1, 3, 4, 5]]), [10.0, 45.0, 0.0, 90.0, 0.0], rtol=0, atol=1e-12)
    beside = math.degrees(q[2] - ri.singular_theta3_double_star(robot, q[1])[0])
    assert beside == pytest.approx(0.5, abs=1e-9)
    expected = float(ri.jacobian_det(robot, q))
    assert abs(det_41 - expected) <= jacobian_det_atol(robot, ri.singular_factors(robot, q))
    # an independent witness: LU of the closed-form Jacobian, within its rounding bound and (4.1)'s
    J = ri.jacobian(robot, q)
    bound = det_rounding_bound(J, jacobian_atol(robot)) + jacobian_det_atol(robot, ri.singular_factors(robot, q))
    assert abs(det_lu - np.linalg.det(J)) <= bound
    assert abs(det_41 - det_lu) <= bound
    assert abs(det_41) > bound                      # beside the locus det is resolved, not zero


def test_notebook_is_committed_without_outputs_and_renders_inline():
    nb = nbformat.read(NOTEBOOK, as_version=4)
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert code and all(not c.outputs and c.execution_count is None for c in code)
    assert "widgets" not in nb.metadata
    sources = "\n".join(c.source for c in code)
    assert code[0].source.startswith("%matplotlib inline")
    assert "matplotlib.use(" not in sources                      # no backend forced: plots show inline


@pytest.mark.slow
def test_notebook_runs_headless_with_the_static_fallback(static_run):
    outputs = _outputs(static_run)
    assert not [o for o in outputs if o.output_type == "error"]
    text = _text(outputs)
    assert f"ref_impl from {ROOT / 'ref_impl'}" in text          # the kernel ran this repository's code
    assert _pngs(outputs) >= 3                       # the arm and det along θ'3, Figs. 4–6, the sign map
    assert not any(WIDGET_VIEW in o.get("data", {}) for o in outputs)
    _check_printed_determinant(text)
    assert "URDF_PATH is not set" in text
    for title in ("Pinocchio", "pytorch-kinematics"):
        assert re.search(rf"{title}\s+\S+\s+max \|J − ⁶J₆\|", text), title


@pytest.mark.slow
def test_notebook_runs_headless_with_the_sliders(widget_run):
    outputs = _outputs(widget_run)
    assert not [o for o in outputs if o.output_type == "error"]
    assert any(WIDGET_VIEW in o.get("data", {}) for o in outputs)
    drawn = _widget_outputs(widget_run)
    assert _pngs(drawn) >= 1                         # interact's first drawing, at the sliders' start values
    _check_printed_determinant(_text(drawn))
    assert _pngs(outputs) >= 2                       # the report figures below the sliders
