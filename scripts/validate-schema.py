#!/usr/bin/env python3
"""Validates JSON files against docs/duet.schema.json (needs the `jsonschema` module).

Usage: validate-schema.py SCHEMA FILE...   Exit 0 all valid, 1 some invalid,
77 when the jsonschema module is missing (ctest treats 77 as 'skipped').
"""
import json
import sys

try:
    import jsonschema
except ImportError:
    print("validate-schema: python module 'jsonschema' not available: skipped")
    sys.exit(77)

schema = json.load(open(sys.argv[1]))
validator = jsonschema.Draft202012Validator(schema)
bad = 0
for path in sys.argv[2:]:
    errors = list(validator.iter_errors(json.load(open(path))))
    if errors:
        bad += 1
        print(f"{path}: {errors[0].message}")
    else:
        print(f"{path}: valid")
sys.exit(1 if bad else 0)
