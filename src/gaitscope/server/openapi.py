"""Write the API's OpenAPI schema (the front end generates its types from it).

``python -m gaitscope.server.openapi web/openapi.json``; ``make test`` checks the committed
schema and the generated ``web/src/api/schema.d.ts`` are current.
"""

from __future__ import annotations

import json
import sys
import tempfile
from pathlib import Path
from typing import Any


def schema() -> dict[str, Any]:
    """The OpenAPI schema of :func:`~gaitscope.server.main.create_app`."""
    from gaitscope.server import Settings, create_app

    with tempfile.TemporaryDirectory() as folder:
        app = create_app(Settings(workspace_dir=Path(folder)))
        return app.openapi()


def main(argv: list[str] | None = None) -> int:
    """Write the schema to the path given (stdout when none)."""
    args = sys.argv[1:] if argv is None else argv
    text = json.dumps(schema(), indent=2, sort_keys=True) + "\n"
    if args:
        Path(args[0]).write_text(text, encoding="utf-8")
    else:
        sys.stdout.write(text)
    return 0


if __name__ == "__main__":
    sys.exit(main())
