"""``windtunnel export``: a design as a watertight mesh (.stl/.obj/.ply) or as a design file (.toml)."""
from __future__ import annotations

from pathlib import Path

import click

from ..errors import InputError
from ..meshing import write_mesh
from .common import MeshUnit, check_outputs, check_target, input_files
from ..judging.load import refused

MESH_SUFFIXES = (".stl", ".obj", ".ply")


@click.command("export")
@click.argument("design", type=click.Path(dir_okay=False))
@click.option("-o", "--output", "output", required=True, type=click.Path(dir_okay=False),
              help="Output file: .stl, .obj or .ply (a mesh) or .toml (a design file).")
@click.option("--units", "unit", type=MeshUnit(), default="mm", show_default=True,
              help="Length unit of the mesh coordinates (CAD tools usually write mm).")
@click.option("--config", "config", metavar="NAME|N", help="OpenRocket: the motor configuration written, by its "
              "number from 1 or its name [default: the file's default].")
def command(design, output, unit, config):
    """Write DESIGN as a watertight mesh (profiles revolved, fins as plates) or as a design file."""
    from ..inputs import load

    check_target("-o", output)   # an empty path or a folder said as such, not as "unknown output type ''"
    out = Path(output)
    suffix = out.suffix.lower()
    if suffix not in MESH_SUFFIXES + (".toml",):
        raise InputError(str(out), "-o", f"unknown output type {suffix!r} (expected .stl, .obj, .ply or .toml)")
    if suffix == ".toml" and unit != "mm":   # (it was dropped in silence: the file said mm, its user expected inches)
        raise InputError(str(out), "--units", f"is the unit of a mesh's coordinates (.stl, .obj, .ply); a design "
                                              f"file is written in mm and g, its [units] saying so: leave out --units "
                                              f"{unit}")
    rocket = load(design) if config is None else load(design, config=config)
    check_outputs(input_files(design, rocket), o=out)
    if suffix == ".toml":
        from ..refusals import no_design_file
        refused(design, no_design_file(rocket))
        try:
            from ..design_writer import file_stages, write, written_configuration
        except ImportError:
            raise InputError(str(out), "-o", "writing design files (.toml) is not available in this "
                                             "version; export a mesh (.stl) instead") from None
        write(rocket, out, file_stages(design, config))   # as [[stage]] groups; design_writer writes atomically
        which = written_configuration(rocket)   # a design file holds one of an .ork's configurations: say which
        click.echo(f"wrote {out} (design file)" + (f": {which}" if which else ""))
        return
    count = write_mesh(rocket, out, unit)
    click.echo(f"wrote {out}: {count} triangles, units {unit}")
