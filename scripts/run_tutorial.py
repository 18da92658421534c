"""Executes the Python tutorial (docs/tutorial/tutorial.ipynb) with nbclient in the current
environment's kernel and renders it with its figures to HTML (nbconvert, the images inline);
fails on any cell's error or on a figure missing from the page.

    python scripts/run_tutorial.py OUT_DIR
"""
import pathlib
import sys
import time

import nbformat
from nbclient import NotebookClient
from nbconvert import HTMLExporter

NOTEBOOK = pathlib.Path(__file__).resolve().parent.parent / "docs" / "tutorial" / "tutorial.ipynb"
#: the figures the tutorial draws: points '1' and '2', the escape, the map, the branch, the
#: recurrence plot, the windowed measures
FIGURES = 6


def main() -> None:
    out = pathlib.Path(sys.argv[1])
    out.mkdir(parents=True, exist_ok=True)
    nb = nbformat.read(NOTEBOOK, as_version=4)
    start = time.time()
    NotebookClient(nb, timeout=600, kernel_name="python3", resources={"metadata": {"path": str(out)}}).execute()
    images = [
        o["data"]["image/png"].replace("\n", "")
        for cell in nb.cells
        if cell.cell_type == "code"
        for o in cell.get("outputs", [])
        if "image/png" in o.get("data", {})
    ]
    html, _ = HTMLExporter().from_notebook_node(nb)
    page = out / "tutorial.html"
    page.write_text(html, encoding="utf-8")
    inline = sum(f"data:image/png;base64,{png}" in html for png in images)
    if len(images) < FIGURES or inline < len(images):
        sys.exit(f"the tutorial drew {len(images)} figures ({inline} of them in {page}), {FIGURES} expected")
    print(f"tutorial: executed in {time.time() - start:.0f} s, {len(images)} figures, {page}")


if __name__ == "__main__":
    main()
