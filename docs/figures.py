"""Remake the README's pictures that are not one command's output: docs/demo-frame.png (a frame of
`windtunnel demo -o pivot.gif`) and docs/worksheet-pages.png (pages 2, 4 and 6 of `windtunnel worksheet
examples/alpha.toml -o sheet.pdf`, side by side), and docs/flight-wind.png (the README's `fly --wind "5 m/s"
--wind-from 270 --turbulence 10% --plot flight.png`, written there), and docs/sweep_map.png and
docs/dispersion.png (the README's Studies commands with a `--plot`, written there: the README's own write to the
working directory, which a user's checkout does not track), and docs/pivot-plot.png (the README's `pivot ... --plot
pivot.png`, written there). Run from the checkout: python docs/figures.py"""
import shlex
import subprocess
import sys
import tempfile
from pathlib import Path

DOCS = Path(__file__).resolve().parent
FRAME = 32          # 2.1 s in: (a) back near 0°, (b) holding, (c) half way round to point downstream
PAGES = (1, 3, 5)   # 0-based: the cutout, the hand trajectory with blanks, the answers
HEIGHT = 585        # px of a portrait A4 page; the landscape cutout is as wide
GAP, GREY = 10, (136, 136, 136)


def windtunnel(*args: str) -> None:
    subprocess.run([sys.executable, "-m", "windtunnel", *args], check=True, cwd=DOCS.parent)


def demo_frame(out: Path) -> None:
    from PIL import Image
    windtunnel("demo", "-o", str(out / "pivot.gif"))
    with Image.open(out / "pivot.gif") as gif:
        gif.seek(FRAME)
        gif.convert("RGB").save(DOCS / "demo-frame.png", optimize=True)


def worksheet_pages(out: Path) -> None:
    import pypdfium2 as pdfium
    from PIL import Image
    windtunnel("worksheet", "examples/alpha.toml", "-o", str(out / "sheet.pdf"))
    pdf = pdfium.PdfDocument(out / "sheet.pdf")
    scale = HEIGHT / max(pdf[PAGES[-1]].get_size())   # px per point, of a portrait page's height
    pages = [pdf[i].render(scale=scale).to_pil().convert("RGB") for i in PAGES]
    sheet = Image.new("RGB", (sum(p.width for p in pages) + GAP * (len(pages) - 1), HEIGHT), GREY)
    x = 0
    for page in pages:
        sheet.paste(page, (x, 0))
        x += page.width + GAP
    pdf.close()
    sheet.save(DOCS / "worksheet-pages.png", optimize=True)


def flight_wind() -> None:
    windtunnel("fly", "examples/alpha.toml", "--wind", "5 m/s", "--wind-from", "270", "--turbulence", "10%",
               "--plot", str(DOCS / "flight-wind.png"))


def study_commands(out: Path) -> list[list[str]]:
    """The README's Studies commands that draw a picture (``--plot NAME``), as arguments to ``windtunnel``: the
    picture written to docs/NAME (where the README shows it), any other output (``-o``) into ``out``."""
    text = (DOCS.parent / "README.md").read_text(encoding="utf-8")
    block = text.split("## Studies", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    commands = []
    for line in block.replace("\\\n", " ").splitlines():
        args = shlex.split(line)[1:]   # (after "windtunnel")
        if "--plot" not in args:
            continue
        args[args.index("--plot") + 1] = str(DOCS / Path(args[args.index("--plot") + 1]).name)
        if "-o" in args:
            args[args.index("-o") + 1] = str(out / Path(args[args.index("-o") + 1]).name)
        commands.append(args)
    return commands


def pivot_command() -> list[str]:
    """The README's pivot command with a ``--plot`` (its pivot test section's), as arguments to ``windtunnel``: the
    picture written to docs/pivot-plot.png, where the README shows it."""
    text = (DOCS.parent / "README.md").read_text(encoding="utf-8")
    block = text.split("## The wind-tunnel pivot test", 1)[1].split("```sh", 1)[1].split("```", 1)[0]
    args = next(shlex.split(line)[1:] for line in block.splitlines()
                if line.startswith("windtunnel pivot ") and "--plot" in line)
    args[args.index("--plot") + 1] = str(DOCS / "pivot-plot.png")
    return args


def studies(out: Path) -> None:
    for args in study_commands(out):
        windtunnel(*args)


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as tmp:
        demo_frame(Path(tmp))
        worksheet_pages(Path(tmp))
        studies(Path(tmp))
    flight_wind()
    windtunnel(*pivot_command())
