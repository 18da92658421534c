"""Checks the Python package's API reference that pdoc wrote (`python -m pdoc --docformat
numpy -o DIR roadchaos`): every public function of `roadchaos.__all__` and `roadchaos.melnikov`
has its entry, with the sections of its NumPy-style docstring rendered.

    python scripts/check_api_reference.py DIR
"""
import pathlib
import sys

import roadchaos as rc

SECTIONS = ("parameters", "returns", "raises", "examples", "references")


def entries(page: str, names: list) -> list:
    """The names without an entry in `page`, or whose entry lacks a section."""
    missing = []
    for i, name in enumerate(names):
        start = page.find(f'id="{name}"')
        if start < 0:
            missing.append(name)
            continue
        after = [page.find(f'id="{n}"') for n in names[i + 1:]]
        end = min([a for a in after if a > start], default=len(page))
        missing += [f"{name}: {s}" for s in SECTIONS if f'id="{s}' not in page[start:end]]
    return missing


def main() -> None:
    out = pathlib.Path(sys.argv[1])
    functions = [n for n in rc.__all__ if callable(getattr(rc, n))]
    missing = entries((out / "roadchaos.html").read_text(), functions)
    missing += entries((out / "roadchaos" / "melnikov.html").read_text(), ["critical"])
    if missing:
        sys.exit(f"the API reference in {out} lacks: {', '.join(missing)}")
    print(f"API reference: {out}/index.html, {len(functions) + 1} functions with every section")


if __name__ == "__main__":
    main()
