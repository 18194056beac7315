"""How long a full stability report takes, against a bare one-page matplotlib PDF in the same process.

    python benchmarks/bench_report.py [DESIGN]

Target (issue 5): a full report renders in under 5 s. Also times the whole command in a fresh
process (imports included), which is what a user waits for.
"""
from __future__ import annotations

import subprocess
import sys
import tempfile
import time
from pathlib import Path
from timing import ROOT, best_of  # noqa: E402  (benchmarks/timing.py: puts src/ on the path)

TARGET_S = 5.0



def baseline_pdf(path: Path) -> None:
    """A bare one-page matplotlib PDF: one figure of A4 with one line of text and one small plot."""
    import matplotlib as mpl
    from matplotlib.backends.backend_pdf import PdfPages
    from matplotlib.figure import Figure
    with mpl.rc_context({"pdf.fonttype": 42}):
        fig = Figure(figsize=(8.27, 11.69))
        fig.text(0.1, 0.9, "baseline page")
        fig.add_axes([0.1, 0.5, 0.8, 0.3]).plot([0, 1], [0, 1])
        with PdfPages(path) as pdf:
            pdf.savefig(fig)


def main() -> None:
    import windtunnel
    from windtunnel.present import report

    design = Path(sys.argv[1]) if len(sys.argv) > 1 else ROOT / "examples" / "alpha.toml"
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        rocket = windtunnel.load(design)
        baseline_pdf(tmp / "warm.pdf")                         # imports and font caches out of the way
        report.write(windtunnel.analyze(rocket), tmp / "warm-report.pdf")

        t_base = best_of(lambda: baseline_pdf(tmp / "base.pdf"))
        t_analysis = best_of(lambda: windtunnel.analyze(rocket))
        a = windtunnel.analyze(rocket)
        t_build = best_of(lambda: report.build(a))
        t_pdf = best_of(lambda: report.write(a, tmp / "r.pdf"))
        t_png = best_of(lambda: report.write(a, tmp / "r.pdf", png=tmp / "r.png")) - t_pdf
        pages = report.write(a, tmp / "r.pdf")
        size = (tmp / "r.pdf").stat().st_size

        cmd = [sys.executable, str(ROOT / "cli.py"), "report", str(design), "-o", str(tmp / "cli.pdf"),
               "--png", str(tmp / "cli.png")]
        t0 = time.perf_counter()
        subprocess.run(cmd, check=True, capture_output=True)
        t_cli = time.perf_counter() - t0

    print(f"design: {design.name}  ({pages} pages, {size / 1024:.0f} KiB)")
    print(f"  baseline: bare one-page matplotlib PDF   {t_base * 1000:8.1f} ms")
    print(f"  analysis (analyze())                     {t_analysis * 1000:8.1f} ms")
    print(f"  report pages built (no file)             {t_build * 1000:8.1f} ms")
    print(f"  report written (build + PDF)             {t_pdf * 1000:8.1f} ms   {t_pdf / t_base:5.1f} × baseline")
    print(f"  summary PNG on top (150 dpi)             {t_png * 1000:8.1f} ms")
    print(f"  whole command in a fresh process, PDF + PNG, imports included: {t_cli:.2f} s")
    verdict = "OK" if max(t_pdf + t_analysis, t_cli) < TARGET_S else "TOO SLOW"
    print(f"  target: a full report under {TARGET_S:g} s -> {verdict}")


if __name__ == "__main__":
    main()
