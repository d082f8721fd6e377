"""Write ``openapi.yaml`` from the app: ``python -m lscnn.service.openapi``."""

from __future__ import annotations

import argparse
from pathlib import Path


def render() -> str:
    import yaml

    from lscnn.service.app import create_app
    from lscnn.service.settings import Settings

    app = create_app(Settings(cache_dir=None))
    return yaml.safe_dump(app.openapi(), sort_keys=False, allow_unicode=True)


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--out", type=Path, default=Path("openapi.yaml"))
    parser.parse_args(argv).out.write_text(render())


if __name__ == "__main__":
    main()
