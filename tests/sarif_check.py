"""The SARIF 2.1.0 schema (OASIS, vendored in tests/sarif/) applied without a JSON-schema
library: the keywords the schema uses on the objects smtbt writes (``$ref``, ``type``,
``required``, ``properties``, ``additionalProperties``, ``enum``, ``items``, ``minItems``,
``minimum``, ``maximum``, ``pattern``, ``anyOf``, ``uniqueItems``). ``jsonschema`` is not a dependency; where it is installed,
tests/reference/test_sarif_schema.py validates with it too.
"""

from __future__ import annotations

import json
import re
from pathlib import Path

SCHEMA_PATH = Path(__file__).parent / "sarif" / "sarif-schema-2.1.0.json"
_TYPES = {"object": dict, "array": list, "string": str, "boolean": bool, "null": type(None)}


def schema() -> dict:
    return json.loads(SCHEMA_PATH.read_text(encoding="utf-8"))


def _type_ok(value: object, name: str) -> bool:
    if name == "integer":
        return isinstance(value, int) and not isinstance(value, bool)
    if name == "number":
        return isinstance(value, (int, float)) and not isinstance(value, bool)
    return isinstance(value, _TYPES[name])


def problems(doc: object, root: dict | None = None) -> list[str]:
    """Every place where ``doc`` breaks the schema, as ``path: reason`` (empty: valid)."""
    root = root or schema()
    out: list[str] = []

    def _alt(value: object, rule: dict) -> list[str]:
        mark = len(out)
        walk(value, rule, "")
        found = out[mark:]
        del out[mark:]
        return found

    def walk(value: object, rule: dict, path: str) -> None:
        if "$ref" in rule:
            name = rule["$ref"].rsplit("/", 1)[-1]
            walk(value, root["definitions"][name], path)
            return
        types = rule.get("type")
        if types is not None:
            names = types if isinstance(types, list) else [types]
            if not any(_type_ok(value, t) for t in names):
                out.append(f"{path}: {type(value).__name__} is not {types}")
                return
        if "enum" in rule and value not in rule["enum"]:
            out.append(f"{path}: {value!r} not in {rule['enum']}")
        if "anyOf" in rule and not any(not _alt(value, alt) for alt in rule["anyOf"]):
            out.append(f"{path}: matches none of {rule['anyOf']}")
        if "pattern" in rule and isinstance(value, str) and not re.search(rule["pattern"], value):
            out.append(f"{path}: {value!r} does not match {rule['pattern']!r}")
        if "maximum" in rule and isinstance(value, (int, float)) and value > rule["maximum"]:
            out.append(f"{path}: {value} > {rule['maximum']}")
        if "minimum" in rule and isinstance(value, (int, float)) and value < rule["minimum"]:
            out.append(f"{path}: {value} < {rule['minimum']}")
        if isinstance(value, dict):
            for key in rule.get("required", ()):
                if key not in value:
                    out.append(f"{path}: required property {key!r} missing")
            props = rule.get("properties", {})
            for key, v in value.items():
                if key in props:
                    walk(v, props[key], f"{path}.{key}")
                elif rule.get("additionalProperties") is False:
                    out.append(f"{path}: property {key!r} not allowed")
                elif isinstance(rule.get("additionalProperties"), dict):
                    walk(v, rule["additionalProperties"], f"{path}.{key}")
        if isinstance(value, list):
            if len(value) < rule.get("minItems", 0):
                out.append(f"{path}: fewer than {rule['minItems']} items")
            if rule.get("uniqueItems"):
                seen = [json.dumps(v, sort_keys=True) for v in value]
                if len(seen) != len(set(seen)):
                    out.append(f"{path}: items not unique")
            if "items" in rule:
                for i, v in enumerate(value):
                    walk(v, rule["items"], f"{path}[{i}]")

    walk(doc, root, "$")
    return out
