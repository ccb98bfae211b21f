"""`optbench schema` prints a draft 2020-12 JSON Schema of suite files that
accepts every suite in suites/ and rejects a suite with an unknown optimiser
parameter or an out-of-range value; and the schema and the suite validator
(`optbench check`, what `run` checks) agree, accept or reject, on a corpus:
tests/fuzz/corpus/suite_file and each suites/*.json with one field removed,
retyped, out of range or an unknown key added. Where the validator rejects
what a schema cannot express (BEYOND_SCHEMA: unique labels, a readable model
file), the case is listed, not failed. Usage: schema_check.py OPTBENCH
SUITES_DIR (skipped, exit 0 with a note, when the jsonschema module is missing)."""
import copy
import json
import pathlib
import subprocess
import sys
import tempfile

binary, suites_dir = sys.argv[1], pathlib.Path(sys.argv[2])
schema = json.loads(subprocess.run([binary, "schema"], check=True, capture_output=True,
                                   text=True).stdout)
assert schema["$schema"] == "https://json-schema.org/draft/2020-12/schema", schema["$schema"]
optimizers = {v["properties"]["name"]["const"]: v
              for v in schema["properties"]["optimizers"]["items"]["oneOf"]}
assert "F" in optimizers["de"]["properties"]["parameters"]["properties"], "de has no F"
try:
    import jsonschema
except ImportError:
    print("jsonschema not installed: only the structure was checked")
    sys.exit(0)
validator = jsonschema.Draft202012Validator(schema)
jsonschema.Draft202012Validator.check_schema(schema)
failures = 0
for path in sorted(suites_dir.glob("*.json")):
    errors = list(validator.iter_errors(json.loads(path.read_text())))
    if errors:
        failures += 1
        print(f"FAIL: {path.name} rejected: {errors[0].message[:200]}")
    else:
        print(f"ok: {path.name} valid")
bad = {"name": "t", "master_seed": 1, "runs": 1, "budget": {"evaluations": 10},
       "problems": [{"name": "sphere"}],
       "optimizers": [{"name": "de", "parameters": {"F": 5.0}}]}
if validator.is_valid(bad):
    failures += 1
    print("FAIL: F = 5 (range [0, 2]) accepted")
bad["optimizers"][0]["parameters"] = {"nosuch": 1}
if validator.is_valid(bad):
    failures += 1
    print("FAIL: unknown parameter accepted")
bad["optimizers"][0]["parameters"] = {}
bad["$schema"] = "x"
bad["_comment"] = "note"
if not validator.is_valid(bad):
    failures += 1
    print("FAIL: $schema/_comment rejected")

# Checks of harness/suite.cpp that a JSON Schema cannot state (they compare
# values with each other or need the problem built), by a phrase of their
# message: a case the validator rejects for one of these is not a disagreement.
BEYOND_SCHEMA = {
    "is used twice": "labels unique across entries",
    "contains a repeated value": "targets without repeats",
    "has no known optimum": "target_precisions need the problem's optimum",
    "expands into more than": "the grid's size",
    "is given both in options and in grid": "an option in both options and grid",
    # JSON Schema counts 1.0 as an integer; the validator wants 1 as written.
    "must be an integer, got number": "an integer written as 1.0",
    # The label of one grid point: "suite.problems[i] {point}.label = ...".
    "] {": "a label made from a grid point's values",
}


def variants(suite):
    """(description, document) for each one-field change of `suite`."""
    objects = [("", suite), ("budget", suite.get("budget"))]
    for key in ("problems", "optimizers"):
        if isinstance(suite.get(key), list) and suite[key]:
            entry = suite[key][0]
            objects.append((f"{key}[0]", entry))
            for sub in ("options", "parameters", "grid"):
                if isinstance(entry, dict) and isinstance(entry.get(sub), dict):
                    objects.append((f"{key}[0].{sub}", entry[sub]))
    for where, obj in objects:
        if not isinstance(obj, dict):
            continue
        for key, value in list(obj.items()):
            for change, new in mutations(value):
                doc = copy.deepcopy(suite)
                target = locate(doc, where)
                if change == "removed":
                    del target[key]
                else:
                    target[key] = new
                yield f"{where}.{key} {change}".lstrip("."), doc
        doc = copy.deepcopy(suite)
        locate(doc, where)["no_such_key"] = 1
        yield f"{where}.no_such_key added".lstrip("."), doc


def locate(doc, where):
    for part in filter(None, where.replace("[0]", ".0").split(".")):
        doc = doc[int(part)] if part.isdigit() else doc[part]
    return doc


def mutations(value):
    yield "removed", None
    retyped = "text" if not isinstance(value, str) else 7
    yield "retyped", retyped
    if isinstance(value, bool):
        return
    if isinstance(value, int):
        yield "out of range (-1)", -1
        yield "out of range (0)", 0
        yield "out of range (2^62)", 2**62
        yield "as a float", float(value) + 0.5
    elif isinstance(value, float):
        yield "out of range (-1e9)", -1e9
        yield "out of range (1e9)", 1e9
    elif isinstance(value, str):
        yield "emptied", ""
        yield "a path", "../x"
    elif isinstance(value, list):
        yield "emptied", []


def validator_verdict(path):
    """(accepted, message) of `optbench check FILE`: exit 0 or 2, never else."""
    done = subprocess.run([binary, "check", str(path)], capture_output=True, text=True,
                          cwd=suites_dir.parent, timeout=120)
    assert done.returncode in (0, 2), f"{path}: exit {done.returncode}: {done.stderr[-300:]}"
    return done.returncode == 0, done.stderr.strip()


corpus = []
for path in sorted((pathlib.Path(__file__).parent.parent / "fuzz/corpus/suite_file").iterdir()):
    try:
        corpus.append((f"corpus {path.name}", json.loads(path.read_text())))
    except ValueError:
        pass  # not JSON: no schema verdict to compare
for path in sorted(suites_dir.glob("*.json")):
    for change, doc in variants(json.loads(path.read_text())):
        corpus.append((f"{path.name}: {change}", doc))
seen, disagreements, beyond = set(), 0, 0
with tempfile.TemporaryDirectory() as tmp:
    for i, (name, doc) in enumerate(corpus):
        text = json.dumps(doc, sort_keys=True)
        if text in seen:
            continue
        seen.add(text)
        file = pathlib.Path(tmp) / f"case-{i}.json"
        file.write_text(text)
        schema_ok = validator.is_valid(doc)
        check_ok, message = validator_verdict(file)
        if schema_ok == check_ok:
            continue
        reason = next((r for phrase, r in BEYOND_SCHEMA.items() if phrase in message), None)
        if schema_ok and reason:
            beyond += 1
            print(f"beyond a schema ({reason}): {name}")
            continue
        disagreements += 1
        print(f"FAIL: {name}: schema {'accepts' if schema_ok else 'rejects'}, validator "
              f"{'accepts' if check_ok else 'rejects: ' + message[:300]}")
print(f"schema and validator: {len(seen)} cases, {disagreements} disagreements, "
      f"{beyond} beyond a schema")
failures += disagreements
sys.exit(1 if failures else 0)
