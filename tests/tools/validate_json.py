"""Validates JSON documents against one of apart's JSON Schemas (schemas/*.schema.json), after
checking the schema itself. usage: validate_json.py SCHEMA FILE...  (exit 1 on the first invalid)"""
import json, sys
import jsonschema

schema = json.load(open(sys.argv[1]))
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)
for path in sys.argv[2:]:
    document = json.load(open(path))
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.path))
    if errors:
        for e in errors[:5]:
            print("%s: %s at /%s" % (path, e.message, "/".join(str(p) for p in e.path)))
        sys.exit(1)
print("%d documents valid against %s" % (len(sys.argv) - 2, sys.argv[1]))
