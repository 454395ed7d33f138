#!/usr/bin/env node
// Generates src/model/topology.generated.ts (the document's types) and
// src/model/components.generated.ts (the component table) from ../shared-schema/topology.schema.json.
//
//   node scripts/gen-types.mjs          write the files  (npm run gen:types)
//   node scripts/gen-types.mjs --check  exit 1 if a committed file differs (npm run check:types)
//
// The component table (componentTable below) is what the editor knows of each component type:
// ports and the shaft kind each takes, parameters with kind, unit, default and display name,
// display names, palette groups, the limits of ids, symbols and numbers, and the fields that
// do not change the model. It is read from the schema's standard keywords and its x-gearspace-*
// annotations by the same rules as the engine's tools/gen_component_table.py (which writes
// backend/gearspace/core/component_table.py); tests/test_component_table.py checks that both
// generated tables are the same.
//
// Why a wrapper schema: the shared schema dispatches a component on its "type" with
// `allOf: [{if: {type: const X}, then: {$ref: #/$defs/X}}, ...]`, which json-schema-to-typescript
// ignores (it would give `Component = {type: ...; [k: string]: unknown}`). So this script
// copies the schema, replaces `$defs.component` by `oneOf` of the per-type `$defs` (read from
// the if/then list, so a new component type is picked up automatically), drops the other
// if/then blocks (planetary_gear's "teeth_sun required when ports.sun is connected", which a
// type cannot express and the engine checks) and names the root type TopologyDocument.
// Nothing else changes: the generated types are exactly the schema's per-type $defs.
import { readFileSync, writeFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { compile } from 'json-schema-to-typescript';

const here = dirname(fileURLToPath(import.meta.url));
const schemaPath = resolve(here, '../../shared-schema/topology.schema.json');
const outPath = resolve(here, '../src/model/topology.generated.ts');
const tablePath = resolve(here, '../src/model/components.generated.ts');
const PREFIX = 'x-gearspace-';

export function wrapperSchema(schema) {
  const copy = structuredClone(schema);
  delete copy.$id;
  delete copy.$schema;
  copy.title = 'TopologyDocument';
  const defs = copy.$defs;
  const dispatch = defs.component.allOf ?? [];
  const refs = dispatch.map((branch) => {
    const ref = branch?.then?.$ref;
    if (typeof ref !== 'string') throw new Error('component dispatch branch without then.$ref');
    return { $ref: ref };
  });
  if (refs.length === 0) throw new Error('no component types found in $defs.component.allOf');
  defs.component = { description: defs.component.description, oneOf: refs };
  for (const [name, def] of Object.entries(defs)) {
    if (name !== 'component' && def && typeof def === 'object' && Array.isArray(def.allOf)) {
      if (def.allOf.every((b) => b && typeof b === 'object' && 'if' in b)) delete def.allOf;
    }
  }
  return copy;
}

// ---- the component table (the same rules as tools/gen_component_table.py) ----------

/** A subschema with its local $ref (one level) merged in: the node's own keywords win. */
function resolveRef(schema, node) {
  const ref = node.$ref;
  if (typeof ref !== 'string') return node;
  if (!ref.startsWith('#/$defs/')) throw new Error(`unexpected $ref ${ref}`);
  const rest = Object.fromEntries(Object.entries(node).filter(([k]) => k !== '$ref'));
  return { ...schema.$defs[ref.slice('#/$defs/'.length)], ...rest };
}

function typesOf(node) {
  const t = node.type ?? [];
  return typeof t === 'string' ? [t] : [...t];
}

/** parameter -> port, from `if ports.<port> is connected then required: [<parameter>]`. */
function requiredWithPort(definition) {
  const out = {};
  for (const branch of definition.allOf ?? []) {
    const ports = branch?.if?.properties?.ports ?? {};
    for (const port of ports.required ?? []) {
      for (const name of branch?.then?.required ?? []) out[name] = port;
    }
  }
  return out;
}

function portEntry(schema, name, node, required) {
  const resolved = resolveRef(schema, node);
  const many = typesOf(resolved).includes('array');
  const entry = many ? resolveRef(schema, resolved.items) : resolved;
  return {
    name,
    label: node[`${PREFIX}label`] ?? name.replaceAll('_', ' '),
    target: node[`${PREFIX}target`],
    side: node[`${PREFIX}side`],
    short: node[`${PREFIX}short`],
    required,
    nullable: typesOf(entry).includes('null'),
    many,
  };
}

function parameterKind(schema, node) {
  let resolved = resolveRef(schema, node);
  if (typesOf(resolved).includes('array')) resolved = resolveRef(schema, resolved.items);
  const kind = resolved[`${PREFIX}parameter-kind`];
  return typeof kind === 'string' ? kind : null;
}

function componentEntry(schema, type) {
  const definition = schema.$defs[type];
  const properties = definition.properties;
  const required = new Set(definition.required ?? []);
  const withPort = requiredWithPort(definition);
  let ports = [];
  if ('ports' in properties) {
    const portsNode = resolveRef(schema, properties.ports);
    const portsRequired = new Set(portsNode.required ?? []);
    ports = Object.entries(portsNode.properties).map(([n, p]) => portEntry(schema, n, p, portsRequired.has(n)));
  }
  const parameters = [];
  const fieldDefaults = {};
  const neutral = [];
  for (const [name, node] of Object.entries(properties)) {
    if (resolveRef(schema, node)[`${PREFIX}model-neutral`]) neutral.push(name);
    const kind = parameterKind(schema, node);
    if (kind === null) {
      if (`${PREFIX}default` in node) fieldDefaults[name] = node[`${PREFIX}default`];
      continue;
    }
    parameters.push({
      name,
      display_name: node[`${PREFIX}name`],
      kind,
      unit: node[`${PREFIX}unit`],
      default: node[`${PREFIX}default`],
      symbol_hint: node[`${PREFIX}symbol-hint`],
      required: required.has(name),
      many: typesOf(resolveRef(schema, node)).includes('array'),
      required_with_port: withPort[name] ?? null,
    });
  }
  return {
    type,
    name: definition[`${PREFIX}name`],
    group: definition[`${PREFIX}group`],
    summary: definition[`${PREFIX}summary`],
    id_prefix: definition[`${PREFIX}id-prefix`],
    state: Boolean(definition[`${PREFIX}state`] ?? false),
    fields: Object.keys(properties),
    model_neutral: neutral,
    ports,
    parameters,
    field_defaults: fieldDefaults,
  };
}

export function componentTable(schema) {
  const defs = schema.$defs;
  const top = schema.properties;
  const maximum = defs.nonnegative_number.maximum;
  if (defs.positive_number.maximum !== maximum) {
    throw new Error('nonnegative_number and positive_number must share their maximum');
  }
  const components = {};
  for (const type of defs.component_type.enum) components[type] = componentEntry(schema, type);
  const componentNeutral = [...new Set(Object.values(components).flatMap((c) => c.model_neutral))].sort();
  return {
    limits: {
      id_pattern: defs.id.pattern,
      id_max_length: defs.id.maxLength,
      symbol_pattern: defs.symbol.pattern,
      symbol_max_length: defs.symbol.maxLength,
      label_max_length: defs.label.maxLength,
      name_max_length: top.name.maxLength,
      description_max_length: top.description.maxLength,
      parameter_max: maximum,
      teeth_min: defs.teeth_number.minimum,
      teeth_max: defs.teeth_number.maximum,
    },
    document_fields: Object.keys(top),
    model_neutral: {
      document: Object.entries(top)
        .filter(([, v]) => v[`${PREFIX}model-neutral`])
        .map(([k]) => k),
      component: componentNeutral,
    },
    components,
  };
}

const tableBanner = `/**
 * GENERATED by scripts/gen-types.mjs from ../shared-schema/topology.schema.json: do not edit.
 * Regenerate with \`npm run gen:types\`; \`npm run check:types\` fails when this file is stale.
 * The component table: what each entry means is in frontend/README.md and docs/engine.md ("The component table").
 */`;

export function renderTable(table) {
  return `${tableBanner}\nexport const COMPONENT_TABLE = ${JSON.stringify(table, null, 2)} as const;\n`;
}

const banner = `/* eslint-disable */
/**
 * GENERATED by scripts/gen-types.mjs from ../shared-schema/topology.schema.json: do not edit.
 * Regenerate with \`npm run gen:types\`; \`npm run check:types\` fails when this file is stale.
 */`;

async function generate() {
  const schema = JSON.parse(readFileSync(schemaPath, 'utf8'));
  return compile(wrapperSchema(schema), 'TopologyDocument', {
    bannerComment: banner,
    unreachableDefinitions: true,
    strictIndexSignatures: true,
    format: true,
    style: { singleQuote: true, printWidth: 110, semi: true, trailingComma: 'all' },
  });
}

function check(path, text, name) {
  let current = '';
  try {
    current = readFileSync(path, 'utf8');
  } catch {
    current = '';
  }
  if (current !== text) {
    console.error(
      `${name} is out of date with shared-schema/topology.schema.json.\n` +
        'Run `npm run gen:types` and commit the result.',
    );
    return false;
  }
  console.log(`${name} is up to date.`);
  return true;
}

// Run as a script (not when imported, e.g. by a test).
if (process.argv[1] && resolve(process.argv[1]) === fileURLToPath(import.meta.url)) {
  const text = await generate();
  const table = renderTable(componentTable(JSON.parse(readFileSync(schemaPath, 'utf8'))));
  const outputs = [
    [outPath, text, 'src/model/topology.generated.ts'],
    [tablePath, table, 'src/model/components.generated.ts'],
  ];
  if (process.argv.includes('--check')) {
    const fresh = outputs.map(([path, content, name]) => check(path, content, name));
    if (!fresh.every(Boolean)) process.exit(1);
  } else {
    for (const [path, content, name] of outputs) {
      writeFileSync(path, content);
      console.log(`wrote ${name}`);
    }
  }
}
