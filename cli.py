"""Run the windtunnel CLI from a checkout: ``python cli.py analyze examples/alpha.toml``."""
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent / "src"))

from windtunnel.cli import main  # noqa: E402

if __name__ == "__main__":
    main()
