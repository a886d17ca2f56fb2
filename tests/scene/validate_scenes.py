"""Validates every scenes/*.json against the scene schema (Draft 2020-12) with python3-jsonschema."""
import json
import pathlib
import sys

import jsonschema

schema_path, scenes_dir = pathlib.Path(sys.argv[1]), pathlib.Path(sys.argv[2])
schema = json.loads(schema_path.read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
failed = 0
scenes = sorted(p for p in scenes_dir.glob("*.json") if p.name != schema_path.name)
for path in scenes:
    errors = sorted(validator.iter_errors(json.loads(path.read_text())), key=lambda e: list(e.path))
    for e in errors:
        where = "".join(f"[{p}]" if isinstance(p, int) else f".{p}" for p in e.path).lstrip(".")
        print(f"{path}: {where or '(root)'}: {e.message}")
    failed += bool(errors)
print(f"{len(scenes) - failed} passed, {failed} failed")
sys.exit(1 if failed or not scenes else 0)
