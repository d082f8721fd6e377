"""Write ``openapi.yaml`` from the app: ``python -m service.openapi``."""

from __future__ import annotations

from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def render() -> str:
    import yaml

    from service.app import create_app
    from service.settings import Settings

    app = create_app(Settings(cache_dir=None))
    return yaml.safe_dump(app.openapi(), sort_keys=False, allow_unicode=True)


def main() -> None:
    (ROOT / "openapi.yaml").write_text(render())


if __name__ == "__main__":
    main()
