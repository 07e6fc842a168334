// web/js/case_schema.js on the checked-in configs/case.schema.json (what GET /api/v1/schema
// serves): the fields the case form draws, with their units, ranges, defaults, choices and
// vector components, read from the schema's keywords.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import {
  branchDefault, branchOf, defaultValue, rangeText, readSchema, unitText,
} from "../../../web/js/case_schema.js";

const schemaFile = new URL("../../../configs/case.schema.json", import.meta.url);
const schema = JSON.parse(readFileSync(schemaFile, "utf8"));
const root = readSchema(schema);

// The field at a path of member keys, stepping into nullable objects and list items; "key=kind"
// takes the member from the branch of that kind.
function fieldAt(...path) {
  let field = root;
  for (const step of path) {
    if (field.kind === "nullable") field = field.inner;
    if (field.kind === "list") field = field.item;
    const [key, kind] = step.split("=");
    const members = kind ? branchOf(field, kind).members : field.members;
    const member = members.find((m) => m.key === key);
    assert.ok(member, `no member ${step} in ${path.join("/")}`);
    field = member.field;
  }
  return field;
}

const valuesOf = (field) => field.choices.map((c) => c.value);

function* allFields(field) {
  yield field;
  const children = [
    ...(field.members ?? []).map((m) => m.field),
    ...(field.tagged?.branches ?? []).flatMap((b) => b.members.map((m) => m.field)),
    field.tagged?.choice, field.inner, field.item, field.value,
  ];
  for (const child of children) if (child?.kind) yield* allFields(child);
}

test("the case is an object of the documented sections", () => {
  assert.equal(root.kind, "object");
  assert.equal(root.tagged, null);
  assert.deepEqual(root.members.map((m) => m.key).filter((k) => !k.startsWith("$")),
                   ["schema_version", "name", "description", "seed", "domain", "boundaries", "gas",
                    "gravity_m_s2", "species", "collisions", "coupling", "initial_particles", "feed",
                    "solids_return", "time", "output", "diagnostics", "schedule"]);
  assert.ok(root.members.find((m) => m.key === "time").required);
  assert.ok(!root.members.find((m) => m.key === "seed").required);
});

test("a number has its unit, its range and its default", () => {
  const dt = fieldAt("time", "dt_s");
  assert.equal(dt.kind, "number");
  assert.equal(dt.integer, false);
  assert.equal(dt.unit, "s");
  assert.equal(dt.default, 5e-5);
  assert.deepEqual(dt.minimum, { value: 0, exclusive: true });
  assert.deepEqual(dt.maximum, { value: 1, exclusive: false });
  assert.equal(rangeText(dt), "(0, 1] s");
  const end = fieldAt("time", "end_s");
  assert.equal(end.default, undefined);
  assert.equal(rangeText(end), "(0, 1e6] s");
  assert.equal(end.description, "simulated time at which the run ends [s]");
});

test("an integer is a number field that says so", () => {
  const nx = fieldAt("gas", "grid", "nx");
  assert.equal(nx.kind, "number");
  assert.equal(nx.integer, true);
  assert.deepEqual(nx.minimum, { value: 1, exclusive: false });
});

test("a choice lists its values, each with its own description, and its default", () => {
  const kind = fieldAt("boundaries", "bottom").tagged.choice;
  assert.equal(kind.kind, "choice");
  assert.deepEqual(valuesOf(kind), ["wall", "velocity_inlet", "outlet", "periodic"]);
  assert.equal(kind.default, "wall");
  assert.equal(kind.description, "boundary condition of this side");
  const periodic = kind.choices.find((c) => c.value === "periodic");
  assert.equal(periodic.description, "periodic with the opposite side, which must be periodic too");
  const remedy = fieldAt("collisions", "collapse_remedy").tagged.choice;
  assert.match(remedy.choices.find((c) => c.value === "tc_model").description,
               /^TC model \(Luding and McNamara 1998\)/);
});

test("a description with '; ' and a name in it stays whole", () => {
  const whenBlocked = fieldAt("feed", "when_blocked");
  assert.equal(whenBlocked.kind, "choice");
  assert.equal(whenBlocked.choices.find((c) => c.value === "defer").description,
               "it waits and enters as soon as there is room; the backlog is reported");
  const particles = fieldAt("boundaries", "top", "particles=outlet");
  assert.equal(particles.description, "what the outlet does to particles (reflect: a screen)");
  assert.deepEqual(valuesOf(particles), ["reflect", "remove"]);
});

test("every choice of the schema has a description", () => {
  let count = 0;
  for (const field of allFields(root)) {
    if (field.kind !== "choice" && field.kind !== "choices") continue;
    for (const choice of field.choices) {
      assert.ok(choice.description.length > 0, `${choice.value} has no description`);
      count++;
    }
  }
  assert.ok(count >= 40, `only ${count} choices found`);
});

test("a set of choices (gas_fields) has its values, their descriptions and its default", () => {
  const gasFields = fieldAt("output", "gas_fields");
  assert.equal(gasFields.kind, "choices");
  assert.deepEqual(valuesOf(gasFields), ["porosity", "gas_velocity", "pressure", "momentum_source"]);
  assert.equal(gasFields.choices[0].description, "eps at cell centres (1)");
  assert.deepEqual(gasFields.default, ["porosity", "gas_velocity", "pressure"]);
  assert.equal(gasFields.maxItems, 4);
});

test("a vector names its components x and y, with the unit and range of each", () => {
  const gravity = fieldAt("gravity_m_s2");
  assert.equal(gravity.kind, "tuple");
  assert.deepEqual(gravity.components, ["x", "y"]);
  assert.equal(gravity.minItems, 2);
  assert.equal(gravity.maxItems, 2);
  assert.deepEqual(gravity.default, [0, -9.81]);
  assert.equal(gravity.item.kind, "number");
  assert.equal(unitText(gravity.item), "m/s^2");
  assert.equal(rangeText(gravity.item), "[-1000, 1000] m/s^2");
  assert.doesNotMatch(gravity.description, /\[x, y\]/);
  let vectors = 0;
  for (const field of allFields(root)) {
    if (field.kind === "tuple" && field.item.kind === "number") {
      assert.deepEqual(field.components, ["x", "y"], field.description);
      vectors++;
    }
  }
  assert.ok(vectors >= 5, `only ${vectors} vectors found`);
});

test("a list of strings is a tuple without component names", () => {
  const species = fieldAt("collisions", "pair_overrides", "species");
  assert.equal(species.kind, "tuple");
  assert.equal(species.item.kind, "string");
  assert.equal(species.components, null);
});

test("a tagged object has one branch per kind, with that kind's members and rules", () => {
  const bottom = fieldAt("boundaries", "bottom");
  assert.equal(bottom.tagged.tag, "kind");
  assert.deepEqual(bottom.members, []);
  assert.deepEqual(bottom.tagged.branches.map((b) => b.value),
                   ["wall", "velocity_inlet", "outlet", "periodic"]);
  const inlet = branchOf(bottom, "velocity_inlet");
  assert.deepEqual(inlet.members.map((m) => m.key),
                   ["inflow_velocity_m_s", "inflow_profile", "particles"]);
  assert.deepEqual(inlet.exactlyOne, [["inflow_velocity_m_s", "inflow_profile"]]);
  assert.equal(inlet.members[0].field.unit, "m/s");
  assert.equal(inlet.members[1].field.kind, "list");
  assert.equal(branchOf(bottom, "periodic").members.length, 0);
  assert.equal(branchOf(bottom, "no such kind").members, bottom.members);
});

test("defaults of objects come from their members, of tagged ones from the chosen kind", () => {
  const bottom = fieldAt("boundaries", "bottom");
  assert.deepEqual(defaultValue(bottom), { kind: "wall", tangential_velocity_m_s: 0 });
  assert.deepEqual(branchDefault(bottom, "outlet"), { kind: "outlet", particles: "remove" });
  assert.deepEqual(branchDefault(bottom, "velocity_inlet"),
                   { kind: "velocity_inlet", particles: "reflect" });
  assert.deepEqual(defaultValue(fieldAt("time")), { dt_s: 5e-5 });
  assert.deepEqual(defaultValue(fieldAt("collisions", "collapse_remedy")),
                   { kind: "tc_model", contact_duration_s: 1e-5 });
  const first = defaultValue(fieldAt("gravity_m_s2"));
  first.push(1);
  assert.deepEqual(defaultValue(fieldAt("gravity_m_s2")), [0, -9.81], "a default is a copy");
});

test("gas and feed are an object or none, and none is sent as \"none\"", () => {
  const gas = fieldAt("gas");
  assert.equal(gas.kind, "nullable");
  assert.equal(gas.noneValue, "none");
  assert.deepEqual(gas.aliases, ["none"]);
  assert.equal(gas.inner.kind, "object");
  assert.equal(gas.inner.description, gas.description, "the object takes the description of the member");
  assert.equal(defaultValue(fieldAt("feed")), null);
  assert.equal(defaultValue(gas.inner).solver.algorithm, "simple");
  assert.equal(fieldAt("feed", "side").default, "bottom");
});

test("a list of objects, a map of names to numbers and a plain string", () => {
  const species = fieldAt("species");
  assert.equal(species.kind, "list");
  assert.equal(species.maxItems, 8);
  assert.deepEqual(species.item.members.map((m) => [m.key, m.field.kind, m.required]),
                   [["name", "string", true], ["diameter_m", "number", true],
                    ["density_kg_m3", "number", true]]);
  const name = fieldAt("species", "name");
  assert.equal(name.pattern, "^[a-z][a-z0-9_]*$");
  assert.equal(name.maxLength, 40);
  const fractions = fieldAt("initial_particles", "random_beds", "number_fractions");
  assert.equal(fractions.kind, "map");
  assert.equal(fractions.keyPattern, "^[a-z][a-z0-9_]*$");
  assert.equal(rangeText(fractions.value), "[0, 1]");
});

test("a range reads as an interval, exclusive ends in parentheses, '1' as no unit", () => {
  const number = (extra) => readSchema({ type: "number", ...extra });
  assert.equal(rangeText(number({ exclusiveMinimum: 0, maximum: 1e6, "x-unit": "s" })), "(0, 1e6] s");
  assert.equal(rangeText(number({ minimum: 0.35, exclusiveMaximum: 1, "x-unit": "1" })), "[0.35, 1)");
  assert.equal(rangeText(number({ minimum: 0 })), "[0, ∞)");
  assert.equal(rangeText(number({ maximum: 123456 })), "(-∞, 123456]");
  assert.equal(rangeText(number({ minimum: 1e-7 })), "[1e-7, ∞)");
  assert.equal(rangeText(number({})), "");
  assert.equal(unitText(number({ "x-unit": "1" })), "");
});

test("what the reader has no field for is JSON text", () => {
  assert.equal(readSchema(undefined).kind, "json");
  assert.equal(readSchema({ type: "array", items: { type: "array" } }).kind, "json");
  assert.equal(readSchema({ type: "null" }).kind, "json");
});
