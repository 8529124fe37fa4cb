"""Validates JSON documents against one of apart's JSON Schemas (schemas/*.schema.json), after
checking every schema of that folder (they share definitions through common.schema.json).
usage: validate_json.py SCHEMA FILE...  (exit 1 on the first invalid document)
       validate_json.py SCHEMA --lines FILE...  (each line of each FILE is a document: runs.jsonl)"""
import glob, json, os, sys
import jsonschema

folder = os.path.dirname(os.path.abspath(sys.argv[1]))
store = {}
for path in glob.glob(os.path.join(folder, "*.schema.json")):
    s = json.load(open(path))
    jsonschema.Draft202012Validator.check_schema(s)
    store[s["$id"]] = s
schema = json.load(open(sys.argv[1]))
resolver = jsonschema.RefResolver(base_uri=schema["$id"], referrer=schema, store=store)
validator = jsonschema.Draft202012Validator(schema, resolver=resolver)
files = sys.argv[2:]
lines = files[:1] == ["--lines"]
documents = []
for path in files[1:] if lines else files:
    if lines:
        documents += [("%s:%d" % (path, n + 1), json.loads(l)) for n, l in enumerate(open(path)) if l.strip()]
    else:
        documents.append((path, json.load(open(path))))
for where, document in documents:
    errors = sorted(validator.iter_errors(document), key=lambda e: list(e.path))
    if errors:
        for e in errors[:5]:
            print("%s: %s at /%s" % (where, e.message, "/".join(str(p) for p in e.path)))
        sys.exit(1)
print("%d documents valid against %s" % (len(documents), sys.argv[1]))
