#!/usr/bin/python3
"""Checks configs/case.schema.json and configs/study.schema.json with an independent validator
(python3-jsonschema, draft 2020-12): the schemas are themselves valid, every preset and every
study of configs/ conforms, and documents that break their rules are rejected. The C++ reader is the authority on cases; this guards the schema that editors
and API clients use against drifting from it."""

import copy
import json
import pathlib
import sys

import jsonschema

root = pathlib.Path(sys.argv[1])
schema = json.loads((root / "configs" / "case.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(schema)
validator = jsonschema.Draft202012Validator(schema)

failures = []
# Every case file of configs/ (configs/studies/ holds studies, which tests/unit/study reads).
presets = sorted(p for p in (root / "configs").glob("*/*.json") if p.parent.name != "studies")
if len(presets) < 16:
    failures.append(f"expected at least 16 presets, found {len(presets)}")
for path in presets:
    for error in validator.iter_errors(json.loads(path.read_text())):
        failures.append(f"{path.relative_to(root)}: {error.json_path}: {error.message}")

reference = json.loads((root / "configs" / "paper" / "inelastic.json").read_text())


def variant(edit):
    document = copy.deepcopy(reference)
    edit(document)
    return document


bad_documents = {
    "restitution above 1": variant(lambda d: d["collisions"]["particle_particle"].update(restitution=1.5)),
    "unknown top-level key": variant(lambda d: d.update(gravity=[0, -9.81])),
    "unknown boundary kind": variant(lambda d: d["boundaries"]["bottom"].update(kind="inlet")),
    "member of another kind": variant(lambda d: d["boundaries"]["top"].update(tangential_velocity_m_s=1.0)),
    "inlet with two profiles": variant(lambda d: d["boundaries"]["bottom"].update(
        inflow_profile=[{"position_m": 0, "inflow_velocity_m_s": 1}, {"position_m": 0.07, "inflow_velocity_m_s": 1}])),
    "feed with two rates": variant(lambda d: d["feed"].update(mass_rate_kg_s_per_m=0.1)),
    "fractional cell count": variant(lambda d: d["gas"]["grid"].update(nx=22.5)),
    "missing end time": variant(lambda d: d["time"].pop("end_s")),
    "gravity of one component": variant(lambda d: d.update(gravity_m_s2=[0])),
    "species name not a name": variant(lambda d: d["species"][0].update(name="Sand!")),
    "remedy parameter of another kind": variant(
        lambda d: d["collisions"]["collapse_remedy"].update(normal_velocity_m_s=0.01)),
}
for label, document in bad_documents.items():
    if validator.is_valid(document):
        failures.append(f"the schema accepts a bad document: {label}")

# The study files of configs/studies/ against configs/study.schema.json.
study_schema = json.loads((root / "configs" / "study.schema.json").read_text())
jsonschema.Draft202012Validator.check_schema(study_schema)
study_validator = jsonschema.Draft202012Validator(study_schema)
studies = sorted((root / "configs" / "studies").glob("*.json"))
if len(studies) < 6:
    failures.append(f"expected at least 6 studies, found {len(studies)}")
for path in studies:
    for error in study_validator.iter_errors(json.loads(path.read_text())):
        failures.append(f"{path.relative_to(root)}: {error.json_path}: {error.message}")
study = json.loads(studies[0].read_text())
bad_studies = {
    "no base": {k: v for k, v in study.items() if k != "base"},
    "a base of both kinds": {**study, "base": {"preset": "inelastic", "case": {}}},
    "no seeds": {**study, "seeds": 0},
    "an unknown member": {**study, "colour": "red"},
    "an axis without values": {**study, "axes": [{"pointer": "/seed", "values": []}]},
}
for label, document in bad_studies.items():
    if study_validator.is_valid(document):
        failures.append(f"the study schema accepts a bad study: {label}")

if failures:
    print("\n".join(failures))
    sys.exit(1)
print(f"schema valid; {len(presets)} presets conform; {len(bad_documents)} bad documents rejected; "
      f"{len(studies)} studies conform; {len(bad_studies)} bad studies rejected")
