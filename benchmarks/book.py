"""Build time of the HTML book, printed (not a timed test).

    python benchmarks/book.py

Target (the 2-core machine): a full build from scratch (staging the notebooks, Sphinx with MyST-NB,
copying MathJax and the figures) <= 60 s. Also printed: a rebuild with nothing changed, and the
size of the site. Each build runs in its own process, as `bash workbook.sh book` does.
"""

import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def cpu() -> float:
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    return usage.ru_utime + usage.ru_stime


def timed_build(out: Path, fresh: bool) -> tuple[float, float]:
    """Wall-clock and CPU seconds of one build (the wall clock includes waiting for a busy machine)."""
    cmd = [sys.executable, str(ROOT / "book" / "build.py"), "--out", str(out)] + (["--fresh"] if fresh else [])
    t0, c0 = time.perf_counter(), cpu()
    subprocess.run(cmd, check=True, capture_output=True)
    return time.perf_counter() - t0, cpu() - c0


def main():
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp)
        fresh = [timed_build(out, fresh=True) for _ in range(2)]
        again = timed_build(out, fresh=False)
        html = out / "html"
        size = sum(f.stat().st_size for f in html.rglob("*") if f.is_file())
        mathjax = sum(f.stat().st_size for f in (html / "_static" / "mathjax").rglob("*") if f.is_file())
        n_pages = sum(1 for _ in html.glob("*.html"))
    n_notebooks = len(list((ROOT / "notebooks").glob("*.ipynb")))
    print(f"notebooks: {n_notebooks}, pages: {n_pages}, "
          f"site: {size / 1e6:.0f} MB, of which MathJax {mathjax / 1e6:.0f} MB")
    wall, used = min(fresh)
    print(f"full build from scratch: {wall:.1f} s wall clock, {used:.1f} s CPU (best of 2; target <= 60 s)")
    print(f"rebuild, nothing changed: {again[0]:.1f} s wall clock, {again[1]:.1f} s CPU")


if __name__ == "__main__":
    main()
