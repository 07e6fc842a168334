// A form for editing a riser case, generated from the case's JSON Schema (GET /api/v1/schema)
// and filled from a resolved case (every default present, as GET /api/v1/presets/{name}).
//
// The form judges nothing but "is this text a number": ranges, lengths and cross-field rules
// are the server's, and its 422 errors come back into the form with showErrors(). So numbers
// are free text, lists may be emptied or overfilled, and a bad value is sent as it is.
//
// Every value lives in an element with data-pointer = its RFC 6901 pointer in the case; leaves
// have class "field", objects and arrays class "group". The DOM is the one place pointers are
// kept: removing a list item rewrites the pointers after it, and the controllers read them back
// when they report errors.

// A member value() leaves out (unset optional members).
const MISSING = Symbol("missing");

// Top-level sections open at first; the others start closed to keep the form short.
const OPEN_SECTIONS = new Set(["domain", "boundaries", "gas", "species", "time"]);

// Lists longer than this are kept as they are: thousands of sub-forms would stall the page.
const MAX_EDITABLE_ITEMS = 200;

// Strings that may be longer than this get a textarea.
const LONG_TEXT = 200;

// ---- the form ----------------------------------------------------------------------------

// Empties `container` and fills it with a form for `caseValue` as `schema` describes it.
export function buildCaseForm(container, schema, caseValue) {
  const root = h("div", { class: "case-form" });
  const top = renderObjectBody(root, schema, caseValue, root, 0);
  container.replaceChildren(root);

  // Editing a field that shows an error takes the error away: it no longer describes the text.
  // Only "input" (selects and checkboxes fire it too): "change" also comes on blur, after the
  // errors of a submission made with Enter are shown, and would wipe them unread.
  root.addEventListener("input", (event) => {
    const field = event.target.closest?.(".field.invalid");
    if (field && root.contains(field)) clearOne(field);
  });

  function clearErrors() {
    for (const element of root.querySelectorAll(".invalid")) clearOne(element);
  }

  function showErrors(errors = []) {
    clearErrors();
    const byPointer = new Map();
    for (const element of root.querySelectorAll("[data-pointer]")) {
      if (!byPointer.has(element.dataset.pointer)) byPointer.set(element.dataset.pointer, element);
    }
    const unplaced = [];
    const shown = [];
    for (const error of errors) {
      const target = closestElement(byPointer, error?.pointer);
      if (!target) {
        unplaced.push(error);
        continue;
      }
      const box = target.querySelector(":scope > .field-error");
      box.append(h("div", { text: String(error.detail ?? "invalid") }));
      target.classList.add("invalid");
      for (let d = target.closest("details"); d; d = d.parentElement?.closest("details")) {
        d.open = true;
      }
      shown.push(target);
    }
    // The topmost error is the one to read first, whatever order the server listed them in.
    const first = shown.reduce((a, b) =>
      (a && !(a.compareDocumentPosition(b) & Node.DOCUMENT_POSITION_PRECEDING) ? a : b), null);
    first?.scrollIntoView({ block: "center" });
    return unplaced;
  }

  function value() {
    const errors = [];
    return { case: top.read(errors), errors };
  }

  return { value, showErrors, clearErrors };
}

// The element whose pointer is the longest prefix of `pointer` by whole segments; null when
// only the root would match (the root has no element: its errors go to the caller).
function closestElement(byPointer, pointer) {
  if (typeof pointer !== "string" || !pointer.startsWith("/")) return null;
  const segments = pointer.split("/").slice(1);
  for (let n = segments.length; n > 0; n--) {
    const element = byPointer.get("/" + segments.slice(0, n).join("/"));
    if (element) return element;
  }
  return null;
}

function clearOne(element) {
  element.classList.remove("invalid");
  element.querySelector(":scope > .field-error")?.replaceChildren();
}

// ---- merge patch and pointers ------------------------------------------------------------

// The RFC 7396 merge patch that turns `base` into `target`. A member missing from target
// becomes null (remove it); arrays and other values are replaced whole when they differ.
// A merge patch cannot set a member to null (null means "remove"): the form sends "none"
// where the schema allows it for exactly that reason.
export function mergePatch(base, target) {
  if (!isPlainObject(base) || !isPlainObject(target)) return structuredClone(target);
  const patch = {};
  for (const key of Object.keys(base)) {
    if (!(key in target)) patch[key] = null;
  }
  for (const [key, value] of Object.entries(target)) {
    if (!(key in base)) {
      patch[key] = structuredClone(value);
    } else if (isPlainObject(base[key]) && isPlainObject(value)) {
      const inner = mergePatch(base[key], value);
      if (Object.keys(inner).length > 0) patch[key] = inner;
    } else if (!deepEqual(base[key], value)) {
      patch[key] = structuredClone(value);
    }
  }
  return patch;
}

// `pointer` relative to `prefix` ("/overrides", "/overrides/time/end_s" -> "/time/end_s"),
// or null when it is not under it. The 422 of a preset submission points into /overrides.
export function pointerUnder(prefix, pointer) {
  if (typeof pointer !== "string") return null;
  if (pointer === prefix) return "";
  if (pointer.startsWith(prefix + "/")) return pointer.slice(prefix.length);
  return null;
}

const escapeSegment = (key) => String(key).replace(/~/g, "~0").replace(/\//g, "~1");
const childPointer = (pointer, key) => `${pointer ?? ""}/${escapeSegment(key)}`;

// ---- values ------------------------------------------------------------------------------

function isPlainObject(x) {
  return x !== null && typeof x === "object" && !Array.isArray(x);
}

function deepEqual(a, b) {
  if (a === b) return true;
  if (Array.isArray(a)) {
    return Array.isArray(b) && a.length === b.length && a.every((x, i) => deepEqual(x, b[i]));
  }
  if (isPlainObject(a) && isPlainObject(b)) {
    const keys = Object.keys(a);
    return keys.length === Object.keys(b).length &&
      keys.every((k) => k in b && deepEqual(a[k], b[k]));
  }
  return false;
}

const clone = (x) => (x === undefined ? undefined : structuredClone(x));

// Decimal text as JSON allows it plus a leading "+" or "."; nothing JS would also take
// ("0x10", "Infinity", " "), and nothing too large for a double.
const NUMBER_TEXT = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
function parseNumber(text) {
  if (!NUMBER_TEXT.test(text)) return null;
  const x = Number(text);
  return Number.isFinite(x) ? x : null;
}

// What an input shows for a value: numbers as JS prints them (round-trips exactly).
function displayText(value) {
  if (value === undefined || value === null) return "";
  if (typeof value === "string") return value;
  if (typeof value === "number") return String(value);
  return JSON.stringify(value);
}

// ---- schema ------------------------------------------------------------------------------

function typeOf(schema) {
  const type = schema?.type;
  if (Array.isArray(type)) return type.find((t) => t !== "null");
  if (type) return type;
  if (schema?.properties || isPlainObject(schema?.additionalProperties)) return "object";
  if (schema?.items) return "array";
  return undefined;
}

// `anyOf: [X, {type: null}, {const: "none"}]`: X or nothing. The const is an alias of null
// that survives a merge patch, so it is what the form sends for "none".
function nullableParts(schema) {
  const branches = schema?.anyOf ?? (taggedParts(schema) ? null : schema?.oneOf);
  if (!Array.isArray(branches) || !branches.some((b) => b.type === "null")) return null;
  const real = branches.filter((b) => b.type !== "null" && !("const" in b));
  if (real.length !== 1) return null;
  const aliases = branches.filter((b) => "const" in b).map((b) => b.const);
  const inner = { ...real[0], description: real[0].description ?? schema.description };
  return { inner, aliases, noneValue: aliases.length ? aliases[0] : null };
}

// `oneOf` branches told apart by a member that is a `const` in each (boundaries' "kind").
function taggedParts(schema) {
  const branches = schema?.oneOf;
  if (!Array.isArray(branches) || !branches.length || !branches.every((b) => b.properties)) {
    return null;
  }
  const tag = Object.keys(branches[0].properties).find((key) =>
    branches.every((b) => b.properties[key] && "const" in b.properties[key]));
  if (!tag) return null;
  return { tag, branches: branches.map((b) => ({ value: b.properties[tag].const, schema: b })) };
}

// Members of an object with the given branch: the object's own first, then the branch's.
function branchMembers(schema, branch) {
  const props = new Map(Object.entries(schema.properties ?? {}));
  for (const [key, s] of Object.entries(branch?.properties ?? {})) {
    if (!props.has(key)) props.set(key, s);
    // The tag's own schema (enum, description, default) beats the branch's bare const.
    else if (!("const" in s)) props.set(key, { ...props.get(key), ...s });
  }
  const required = new Set([...(schema.required ?? []), ...(branch?.required ?? [])]);
  return { props: [...props], required, allOf: [...(schema.allOf ?? []), ...(branch?.allOf ?? [])] };
}

function defaultFor(schema) {
  if (!isPlainObject(schema)) return undefined;
  if ("default" in schema) return clone(schema.default);
  const tagged = taggedParts(schema);
  if (tagged) {
    const tagSchema = schema.properties?.[tagged.tag];
    const tagValue = tagSchema && "default" in tagSchema ? tagSchema.default : tagged.branches[0].value;
    return branchDefaults(schema, tagged, tagValue);
  }
  if (schema.properties) {
    const out = {};
    for (const [key, s] of Object.entries(schema.properties)) {
      const d = defaultFor(s);
      if (d !== undefined) out[key] = d;
    }
    return Object.keys(out).length ? out : undefined;
  }
  return undefined;
}

function branchDefaults(schema, tagged, tagValue) {
  const branch = tagged.branches.find((b) => deepEqual(b.value, tagValue));
  const out = { [tagged.tag]: tagValue };
  for (const [key, s] of branchMembers(schema, branch?.schema).props) {
    if (key === tagged.tag) continue;
    const d = defaultFor(s);
    if (d !== undefined) out[key] = d;
  }
  return out;
}

// Number in the shorter of plain and exponent notation: 1e6 rather than 1000000, 0.35 as is.
function formatLimit(x) {
  if (typeof x !== "number") return String(x);
  const plain = String(x);
  const exponent = x.toExponential().replace("e+", "e");
  return plain.length >= 6 && exponent.length < plain.length ? exponent : plain;
}

// "(0, 1e6] s": the allowed interval of a number, with its unit; "" without limits.
function rangeText(schema) {
  const low = "exclusiveMinimum" in schema ? `(${formatLimit(schema.exclusiveMinimum)}`
    : "minimum" in schema ? `[${formatLimit(schema.minimum)}` : null;
  const high = "exclusiveMaximum" in schema ? `${formatLimit(schema.exclusiveMaximum)})`
    : "maximum" in schema ? `${formatLimit(schema.maximum)}]` : null;
  if (!low && !high) return "";
  const unit = displayUnit(schema);
  return `${low ?? "(-∞"}, ${high ?? "∞)"}` + (unit ? ` ${unit}` : "");
}

// "1" is the SI unit of a ratio; printed after every coefficient it only adds noise.
const displayUnit = (schema) => (schema["x-unit"] && schema["x-unit"] !== "1" ? schema["x-unit"] : "");

// Descriptions of enums read "what it is; a: what a means; b: what b means".
function enumNotes(description, values) {
  const notes = new Map();
  let head = description ?? "";
  const names = values.filter((v) => typeof v === "string").map(escapeRegExp);
  if (description && names.length) {
    const alternatives = names.join("|");
    const pattern = new RegExp(`(?:^|;\\s*)(${alternatives}): (.*?)(?=;\\s*(?:${alternatives}): |$)`, "gs");
    let first = -1;
    for (const match of description.matchAll(pattern)) {
      if (first < 0) first = match.index;
      notes.set(match[1], match[2]);
    }
    if (first >= 0) head = description.slice(0, first);
  }
  return { head: head.trim(), notes };
}

const escapeRegExp = (s) => s.replace(/[.*+?^${}()|[\]\\]/g, "\\$&");

// The short part of a description, for the hint column: up to the first "; ".
const firstClause = (description) => (description ?? "").split(/;\s/)[0].trim();

// "as [x, y]" in a vector's description names its components.
function axisNames(description, count) {
  const match = /as \[([^\]]+)\]/.exec(description ?? "");
  const names = match ? match[1].split(",").map((s) => s.trim()) : [];
  return names.length === count ? names : null;
}

// ---- elements ----------------------------------------------------------------------------

let lastId = 0;
const newId = () => `case-form-${++lastId}`;

function h(tag, attributes = {}, ...children) {
  const element = document.createElement(tag);
  for (const [name, value] of Object.entries(attributes)) {
    if (value === undefined || value === null || value === false) continue;
    if (name === "class") element.className = value;
    else if (name === "text") element.textContent = value;
    else if (name.startsWith("on")) element.addEventListener(name.slice(2), value);
    else element.setAttribute(name, value === true ? "" : String(value));
  }
  element.append(...children.filter((c) => c !== null && c !== undefined && c !== false));
  return element;
}

const errorBox = () => h("div", { class: "field-error", role: "alert" });

function button(text, title, onclick) {
  return h("button", { type: "button", class: `form-button ${text}`, text, title, onclick });
}

// A collapsible group: <details data-pointer> with the name and description in the summary.
function groupShell(pointer, options, schema) {
  const element = h("details", { class: "group", "data-pointer": pointer });
  element.open = options.depth > 1 || OPEN_SECTIONS.has(options.label);
  const description = schema.description ?? "";
  element.append(
    h("summary", { title: description || undefined },
      h("span", { class: "name", text: options.label }),
      description ? h("span", { class: "hint", text: description }) : null),
    errorBox());
  const body = h("div", { class: "members" });
  element.append(body);
  return { element, body };
}

// A leaf row: label | control | unit | hint, and the error below the control. Compact leaves
// (vector components) are just the control and its error.
function leafShell(pointer, options, schema, control, hint) {
  const wrapper = h("div", { class: options.compact ? "field compact" : "field", "data-pointer": pointer });
  // The label column shrinks by one indent per level, so inputs line up at every depth.
  if (!options.compact) wrapper.style.setProperty("--cf-level", String(options.depth - 1));
  if (!options.compact) {
    wrapper.append(h("label", {
      for: control.id || undefined, text: options.label,
      title: [options.label, schema.description].filter(Boolean).join(": "),
    }));
  }
  wrapper.append(control);
  if (!options.compact) {
    const unit = displayUnit(schema);
    wrapper.append(h("span", { class: "unit", text: unit }), h("span", { class: "hint", text: hint ?? "" }));
  }
  wrapper.append(errorBox());
  return wrapper;
}

// ---- rendering ---------------------------------------------------------------------------
//
// Each render function returns a controller { element, read(errors) }: read() gives the edited
// value (or MISSING to leave the member out) and adds {pointer, detail} for text that is not a
// number. Options: label, required (the member is in its object's "required"), depth (1 for the
// top-level sections), compact (a vector component).

function renderNode(schema, value, pointer, options) {
  schema = isPlainObject(schema) ? schema : {};
  const nullable = nullableParts(schema);
  if (nullable) return renderNullable(schema, nullable, value, pointer, options);
  const type = typeOf(schema);
  const absent = value === undefined;
  if (taggedParts(schema) || (type === "object" && schema.properties)) {
    return absent || isPlainObject(value) ? renderObjectGroup(schema, value, pointer, options)
      : renderRaw(schema, value, pointer, options);
  }
  if (type === "object" && isPlainObject(schema.additionalProperties)) {
    return absent || isPlainObject(value) ? renderMap(schema, value, pointer, options)
      : renderRaw(schema, value, pointer, options);
  }
  if (type === "array") {
    if (!absent && !Array.isArray(value)) return renderRaw(schema, value, pointer, options);
    const items = isPlainObject(schema.items) ? schema.items : {};
    if (Array.isArray(items.enum)) return renderEnumSet(schema, value, pointer, options);
    const itemType = typeOf(items);
    if (itemType === "object" || taggedParts(items)) return renderList(schema, value, pointer, options);
    if (["number", "integer", "string", "boolean"].includes(itemType)) {
      return renderTuple(schema, value, pointer, options);
    }
    return renderRaw(schema, value, pointer, options);
  }
  if (Array.isArray(schema.enum)) return renderEnum(schema, value, pointer, options);
  if ("const" in schema) return renderConst(schema, value, pointer, options);
  if (type === "boolean") return renderBoolean(schema, value, pointer, options);
  if (type === "number" || type === "integer") return renderNumber(schema, value, pointer, options);
  if (type === "string") return renderString(schema, value, pointer, options);
  return renderRaw(schema, value, pointer, options);
}

// An empty input leaves its member out when there is nothing to keep: the member was absent
// and is optional, or it is optional without a default (clearing feed.end_s unsets it).
// Otherwise the empty text is an error and the value stays as it was.
function emptyLeavesOut(schema, value, options) {
  if (options.required) return false;
  return value === undefined || !("default" in schema);
}

function renderNumber(schema, value, pointer, options) {
  const integer = typeOf(schema) === "integer";
  const range = rangeText(schema);
  const id = newId();
  const optional = !options.required && !("default" in schema);
  const title = [
    options.compact ? `${options.parentLabel ?? ""} ${options.label}`.trim() : "",
    schema.description,
    range && `allowed: ${range}${integer ? ", an integer" : ""}`,
    optional && !options.compact ? "optional: leave empty to unset" : "",
  ].filter(Boolean).join("\n");
  const input = h("input", {
    type: "text", inputmode: "decimal", id, name: pointer, value: displayText(value),
    autocomplete: "off", spellcheck: "false", title,
    placeholder: options.compact ? options.label : optional ? "unset" : undefined,
    "aria-label": options.compact ? `${options.parentLabel ?? ""} ${options.label}`.trim() : undefined,
  });
  const element = leafShell(pointer, options, schema, input, range ? (integer ? `int ${range}` : range) : "");
  return {
    element,
    blank: () => input.value.trim() === "",
    read(errors) {
      const text = input.value.trim();
      if (text === "" && emptyLeavesOut(schema, value, options)) return MISSING;
      const x = parseNumber(text);
      if (x !== null) return x; // an integer field sends 2.5 too: the server says why not
      errors.push({ pointer: element.dataset.pointer, detail: "not a number" });
      return value === undefined ? MISSING : clone(value);
    },
  };
}

function renderString(schema, value, pointer, options) {
  const id = newId();
  const long = (schema.maxLength ?? 0) > LONG_TEXT;
  const limits = [
    schema.maxLength !== undefined ? `at most ${schema.maxLength} characters` : "",
    schema.pattern ? `matching ${schema.pattern}` : "",
  ].filter(Boolean).join(", ");
  const title = [schema.description, limits].filter(Boolean).join("\n");
  const attributes = {
    id, name: pointer, title, spellcheck: "false", autocomplete: "off",
    placeholder: options.compact ? options.label : undefined,
    "aria-label": options.compact ? `${options.parentLabel ?? ""} ${options.label}`.trim() : undefined,
  };
  const input = long ? h("textarea", { ...attributes, rows: 2 }) : h("input", { ...attributes, type: "text" });
  input.value = typeof value === "string" ? value : displayText(value);
  const element = leafShell(pointer, options, schema, input, firstClause(schema.description));
  if (long) element.classList.add("wide");
  return {
    element,
    blank: () => input.value === "",
    read() {
      if (input.value === "" && value !== "" && emptyLeavesOut(schema, value, options)) return MISSING;
      // A non-string the case held is kept while its text is untouched.
      if (typeof value !== "string" && value !== undefined && input.value === displayText(value)) {
        return clone(value);
      }
      return input.value;
    },
  };
}

// A <select> of the allowed values. A value outside them stays selectable, so an invalid case
// is shown (and sent) as it is.
function renderEnum(schema, value, pointer, options) {
  const id = newId();
  const { head, notes } = enumNotes(schema.description, schema.enum);
  const choices = [...schema.enum];
  if (value !== undefined && !choices.some((c) => deepEqual(c, value))) choices.push(value);
  const select = h("select", { id, name: pointer, title: schema.description });
  if (value === undefined) select.append(h("option", { value: "", text: "—" }));
  choices.forEach((choice, i) => {
    const known = i < schema.enum.length;
    select.append(h("option", {
      value: String(i), text: displayText(choice) + (known ? "" : " (not allowed)"),
      title: notes.get(choice),
    }));
  });
  const index = choices.findIndex((c) => deepEqual(c, value));
  select.value = index >= 0 ? String(index) : "";
  const current = () => (select.value === "" ? MISSING : clone(choices[Number(select.value)]));
  select.addEventListener("change", () => options.onChange?.(current()));
  const element = leafShell(pointer, options, schema, select, head || firstClause(schema.description));
  return {
    element,
    read: () => current(),
  };
}

function renderBoolean(schema, value, pointer, options) {
  const id = newId();
  const input = h("input", { type: "checkbox", id, name: pointer, title: schema.description });
  input.checked = value === true;
  const initial = input.checked;
  const element = leafShell(pointer, options, schema, input, firstClause(schema.description));
  return {
    element,
    // Untouched, a missing or non-boolean value stays what it was.
    read: () => (input.checked === initial && typeof value !== "boolean"
      ? (value === undefined ? MISSING : clone(value)) : input.checked),
  };
}

function renderConst(schema, value, pointer, options) {
  const id = newId();
  const input = h("input", {
    type: "text", id, name: pointer, readonly: true, value: displayText(value ?? schema.const),
    title: schema.description,
  });
  const element = leafShell(pointer, options, schema, input, firstClause(schema.description));
  return {
    element,
    read: () => (value !== undefined ? clone(value) : options.required ? clone(schema.const) : MISSING),
  };
}

// Anything the form has no widget for: its JSON, editable as text.
function renderRaw(schema, value, pointer, options) {
  const id = newId();
  const initialText = value === undefined ? "" : JSON.stringify(value);
  const input = h("textarea", {
    id, name: pointer, rows: 1, spellcheck: "false", title: `${schema.description ?? ""}\n(JSON)`.trim(),
  });
  input.value = initialText;
  const element = leafShell(pointer, options, schema, input, "JSON");
  element.classList.add("wide");
  return {
    element,
    read(errors) {
      const text = input.value.trim();
      if (text === initialText) return value === undefined ? MISSING : clone(value);
      if (text === "" && !options.required) return MISSING;
      try {
        return JSON.parse(text);
      } catch {
        errors.push({ pointer: element.dataset.pointer, detail: "not valid JSON" });
        return value === undefined ? MISSING : clone(value);
      }
    },
  };
}

// A checkbox per allowed value (output.gas_fields). The checked values keep the order they had
// in the case; newly checked ones follow in the schema's order.
function renderEnumSet(schema, value, pointer, options) {
  const items = schema.items;
  const { head, notes } = enumNotes(items.description, items.enum);
  const current = Array.isArray(value) ? value : [];
  const choices = [...items.enum];
  for (const v of current) if (!choices.some((c) => deepEqual(c, v))) choices.push(v);
  const boxes = choices.map((choice) => {
    const box = h("input", { type: "checkbox", name: pointer, value: displayText(choice) });
    box.checked = current.some((v) => deepEqual(v, choice));
    return box;
  });
  const control = h("div", { class: "checks", title: schema.description },
    ...choices.map((choice, i) => h("label", { title: notes.get(choice) }, boxes[i], " " + displayText(choice))));
  const element = leafShell(pointer, options, schema, control, firstClause(schema.description) || head);
  return {
    element,
    read() {
      const checked = choices.filter((_, i) => boxes[i].checked);
      if (value === undefined && !checked.length && !options.required) return MISSING;
      const kept = [];
      for (const v of current) {
        if (checked.some((c) => deepEqual(c, v)) && !kept.some((k) => deepEqual(k, v))) kept.push(v);
      }
      const added = checked.filter((c) => !kept.some((k) => deepEqual(k, c)));
      return clone([...kept, ...added]);
    },
  };
}

// A short array of numbers or strings (gravity_m_s2, a pair of species names): one small input
// per element on one line; + and − when the length is not fixed.
function renderTuple(schema, value, pointer, options) {
  const items = schema.items ?? {};
  const fixed = schema.minItems !== undefined && schema.minItems === schema.maxItems;
  const initial = Array.isArray(value) ? value : [];
  const count = Array.isArray(value) ? value.length : schema.minItems ?? 0;
  const axes = axisNames(schema.description, Math.max(count, schema.minItems ?? 0));
  const element = h("div", { class: "group tuple", "data-pointer": pointer });
  element.style.setProperty("--cf-level", String(options.depth - 1));
  const elements = h("div", { class: "elements" });
  const controls = [];
  const add = (v) => {
    const i = controls.length;
    const control = renderNode(items, v, childPointer(element.dataset.pointer, i), {
      label: axes?.[i] ?? String(i), parentLabel: options.label, required: true, compact: true,
      depth: options.depth,
    });
    controls.push(control);
    elements.append(control.element);
  };
  for (let i = 0; i < count; i++) add(initial[i]);
  if (!fixed) {
    elements.append(h("span", { class: "tuple-buttons" },
      button("+", "add an element", () => {
        const last = controls.at(-1)?.read([]);
        add(last === MISSING ? undefined : last);
        elements.append(elements.querySelector(":scope > .tuple-buttons"));
      }),
      button("−", "remove the last element", () => controls.pop()?.element.remove())));
  }
  const lengths = fixed ? `${schema.minItems} elements`
    : [schema.minItems && `at least ${schema.minItems}`, schema.maxItems && `at most ${schema.maxItems}`]
      .filter(Boolean).join(", ");
  const range = rangeText(items);
  element.append(
    h("span", {
      class: "label", text: options.label,
      title: [[options.label, schema.description].filter(Boolean).join(": "), lengths].filter(Boolean).join("\n"),
    }),
    elements,
    h("span", { class: "unit", text: displayUnit(items) }),
    h("span", { class: "hint", text: range }),
    errorBox());
  return {
    element,
    read(errors) {
      if (value === undefined && !options.required && controls.every((c) => c.blank?.())) return MISSING;
      return controls.map((c) => {
        const v = c.read(errors);
        return v === MISSING ? null : v;
      });
    },
  };
}

// An object in a <details>: members in schema order, then any the schema does not know.
function renderObjectGroup(schema, value, pointer, options) {
  const { element, body } = groupShell(pointer, options, schema);
  const members = renderObjectBody(body, schema, value, element, options.depth);
  return {
    element,
    read(errors) {
      const out = members.read(errors);
      return value === undefined && !options.required && !Object.keys(out).length ? MISSING : out;
    },
  };
}

// The members of an object, appended to `host`; `pointerElement` carries the object's pointer
// (the root has none: its members are "/name"). Handles tagged objects (oneOf by "kind").
function renderObjectBody(host, schema, value, pointerElement, depth) {
  const object = isPlainObject(value) ? value : {};
  const here = () => pointerElement.dataset.pointer ?? "";
  const tagged = taggedParts(schema);
  if (!tagged) {
    const { props, required, allOf } = branchMembers(schema, null);
    const known = new Set(props.map(([key]) => key));
    appendRuleNotes(host, allOf);
    const members = renderMembers(host, props, required, object, here(), depth);
    const extras = pick(object, (key) => !known.has(key));
    appendExtrasNote(host, extras);
    return { read: (errors) => ({ ...members.read(errors), ...clone(extras) }) };
  }

  // The tag's <select> stays; the rest is drawn again from the chosen branch when it changes.
  const { tag, branches } = tagged;
  const tagSchema = { ...(schema.properties?.[tag] ?? {}) };
  if (!Array.isArray(tagSchema.enum)) tagSchema.enum = branches.map((b) => b.value);
  const allKnown = new Set([tag, ...Object.keys(schema.properties ?? {}),
    ...branches.flatMap((b) => Object.keys(b.schema.properties ?? {}))]);
  const branchHost = h("div", { class: "branch" });
  let members = null;
  let extras = {};
  const draw = (tagValue, values) => {
    const branch = branches.find((b) => deepEqual(b.value, tagValue));
    const { props, required, allOf } = branchMembers(schema, branch?.schema);
    branchHost.replaceChildren();
    appendRuleNotes(branchHost, allOf);
    members = renderMembers(branchHost, props.filter(([key]) => key !== tag), required, values, here(), depth);
    appendExtrasNote(branchHost, extras);
    return props;
  };
  const tagControl = renderEnum(tagSchema, object[tag], childPointer(here(), tag), {
    label: tag, required: true, depth: depth + 1,
    onChange: (tagValue) => {
      // A new kind starts from its branch's defaults; only members no branch knows are kept.
      extras = pick(extras, (key) => !allKnown.has(key));
      draw(tagValue, tagValue === MISSING ? {} : branchDefaults(schema, tagged, tagValue));
    },
  });
  host.append(tagControl.element, branchHost);
  const branch = branches.find((b) => deepEqual(b.value, object[tag]));
  const firstKeys = new Set(branchMembers(schema, branch?.schema).props.map(([key]) => key));
  extras = pick(object, (key) => !firstKeys.has(key));
  draw(object[tag], object);
  return {
    read(errors) {
      const out = {};
      const tagValue = tagControl.read(errors);
      if (tagValue !== MISSING) out[tag] = tagValue;
      return { ...out, ...members.read(errors), ...clone(extras) };
    },
  };
}

function renderMembers(host, props, required, object, pointer, depth) {
  const controls = [];
  for (const [key, schema] of props) {
    // "$schema" is for editors of case files; a form has no use for it unless the case has one.
    if (key.startsWith("$") && !(key in object)) continue;
    const control = renderNode(schema, object[key], childPointer(pointer, key), {
      label: key, required: required.has(key), depth: depth + 1,
    });
    host.append(control.element);
    controls.push([key, control]);
  }
  return {
    read(errors) {
      const out = {};
      for (const [key, control] of controls) {
        const v = control.read(errors);
        if (v !== MISSING) out[key] = v;
      }
      return out;
    },
  };
}

// A rule no widget shows: allOf: [{oneOf: [{required: [a]}, {required: [b]}]}].
function appendRuleNotes(host, allOf) {
  for (const rule of allOf ?? []) {
    const names = (rule.oneOf ?? []).map((b) => b.required ?? []);
    if (names.length > 1 && names.every((n) => n.length === 1)) {
      host.append(h("p", { class: "note", text: `give exactly one of: ${names.flat().join(", ")}` }));
    }
  }
}

// Members the schema does not know: kept in value() as they are, and named here.
function appendExtrasNote(host, extras) {
  const keys = Object.keys(extras);
  if (keys.length) {
    host.append(h("p", {
      class: "note extras", text: `kept as they are (not in the schema): ${keys.join(", ")}`,
      title: JSON.stringify(extras, null, 1),
    }));
  }
}

function pick(object, keep) {
  return Object.fromEntries(Object.entries(object).filter(([key]) => keep(key)));
}

// gas and feed: an object, or none. "none" keeps the object's fields (hidden) so switching
// back restores them; switching on from none starts from the schema's defaults.
function renderNullable(schema, { inner, aliases, noneValue }, value, pointer, options) {
  const initiallyNone = value === undefined || value === null || aliases.some((a) => deepEqual(a, value));
  if (!(taggedParts(inner) || typeOf(inner) === "object")) return renderRaw(schema, value, pointer, options);
  if (!initiallyNone && !isPlainObject(value)) return renderRaw(schema, value, pointer, options);
  const { element, body } = groupShell(pointer, options, schema);
  const id = newId();
  const select = h("select", { id, name: pointer, title: schema.description },
    h("option", { value: "on", text: "specified" }), h("option", { value: "none", text: "none" }));
  select.value = initiallyNone ? "none" : "on";
  const innerHost = h("div", { class: "branch" });
  body.append(h("div", { class: "choice", style: `--cf-level: ${options.depth}` },
    h("label", { for: id, text: options.label }), select), innerHost);
  let members = null;
  const ensureMembers = () => {
    members ??= renderObjectBody(innerHost, inner, initiallyNone ? defaultFor(inner) : value, element,
      options.depth);
  };
  const sync = () => {
    if (select.value === "on") ensureMembers();
    innerHost.hidden = select.value !== "on";
  };
  select.addEventListener("change", sync);
  sync();
  return {
    element,
    read(errors) {
      if (select.value === "on") return members.read(errors);
      if (initiallyNone) return value === undefined ? MISSING : clone(value);
      return clone(noneValue);
    },
  };
}

// Free keys with values of one schema (number_fractions: {"sand": 1}): an input per key; a
// key is added by name, and removed by clearing its value.
function renderMap(schema, value, pointer, options) {
  const { element, body } = groupShell(pointer, options, schema);
  const entries = new Map();
  const list = h("div", { class: "map-entries" });
  const add = (key, v) => {
    const control = renderNode(schema.additionalProperties, v, childPointer(element.dataset.pointer, key), {
      label: key, required: false, depth: options.depth + 1,
    });
    entries.set(key, control);
    list.append(control.element);
  };
  for (const [key, v] of Object.entries(value ?? {})) add(key, v);
  const keyInput = h("input", {
    type: "text", class: "map-key", placeholder: "new key", spellcheck: "false", autocomplete: "off",
    "aria-label": `new key of ${options.label}`,
    title: schema.propertyNames?.pattern ? `a key matching ${schema.propertyNames.pattern}` : undefined,
  });
  const addKey = () => {
    const key = keyInput.value.trim();
    if (!key || entries.has(key)) return keyInput.focus();
    add(key, undefined);
    keyInput.value = "";
    list.lastElementChild.querySelector("input")?.focus();
  };
  keyInput.addEventListener("keydown", (event) => {
    if (event.key === "Enter") {
      event.preventDefault();
      addKey();
    }
  });
  body.append(list, h("div", { class: "map-add", title: "clear a value to remove its key" },
    keyInput, button("add", "add this key", addKey)));
  return {
    element,
    read(errors) {
      const out = {};
      for (const [key, control] of entries) {
        const v = control.read(errors);
        if (v !== MISSING) out[key] = v;
      }
      return value === undefined && !options.required && !Object.keys(out).length ? MISSING : out;
    },
  };
}

// An array of objects (species, random beds, pair overrides): a fieldset per item, numbered
// from 0, each with "remove"; "add" appends a copy of the last item, or the item's defaults.
function renderList(schema, value, pointer, options) {
  const items = isPlainObject(schema.items) ? schema.items : {};
  const { element, body } = groupShell(pointer, options, schema);
  const initial = Array.isArray(value) ? value : [];
  if (initial.length > MAX_EDITABLE_ITEMS) {
    body.append(h("p", { class: "note", text: `${initial.length} items, kept as they are (too many to edit here)` }));
    return { element, read: () => clone(value) };
  }
  const list = h("div", { class: "items" });
  const empty = h("p", { class: "note empty", text: "none" });
  const entries = [];
  const itemPointer = (i) => childPointer(element.dataset.pointer, i);

  const add = (v) => {
    const index = entries.length;
    const fieldset = h("fieldset", { class: "group item", "data-pointer": itemPointer(index) });
    const number = h("span", { class: "index", text: String(index) });
    const entry = { fieldset, number, control: null };
    fieldset.append(
      h("legend", {}, number, button("remove", "remove this item", () => remove(entry))),
      errorBox());
    entry.control = renderObjectBody(fieldset, items, v, fieldset, options.depth + 1);
    entries.push(entry);
    list.append(fieldset);
    empty.hidden = entries.length > 0;
  };

  // The items after a removed one move down: rewrite their pointers (and names) in place, so
  // their text, even unparsable text, stays as the user left it.
  const remove = (entry) => {
    const at = entries.indexOf(entry);
    entries.splice(at, 1);
    entry.fieldset.remove();
    for (let i = at; i < entries.length; i++) {
      const { fieldset, number } = entries[i];
      const from = fieldset.dataset.pointer;
      const to = itemPointer(i);
      for (const node of [fieldset, ...fieldset.querySelectorAll("[data-pointer], [name]")]) {
        for (const attribute of ["data-pointer", "name"]) {
          const p = node.getAttribute(attribute);
          if (p !== null && (p === from || p.startsWith(from + "/"))) {
            node.setAttribute(attribute, to + p.slice(from.length));
          }
        }
      }
      number.textContent = String(i);
    }
    empty.hidden = entries.length > 0;
  };

  for (const item of initial) add(item);
  empty.hidden = entries.length > 0;
  body.append(list, empty, h("div", { class: "list-buttons" },
    button("add", "append a copy of the last item (the defaults when there is none)", () => {
      const last = entries.at(-1)?.control.read([]);
      add(last !== undefined ? last : defaultFor(items) ?? {});
    })));
  return {
    element,
    read(errors) {
      if (value === undefined && !options.required && !entries.length) return MISSING;
      return entries.map((entry) => entry.control.read(errors));
    },
  };
}
