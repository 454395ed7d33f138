// Documents of older schema versions brought forward, one version at a time. Pure.
//
// The same chain as the engine's (backend/gearspace/core/migrate.py), the way tldraw versions
// its store: MIGRATIONS[n] takes a document of schema_version n to n + 1. Both sides are tested
// on shared-schema/migrations.json, so a file reads the same in the editor and in the service.
// Version 1 is the first format, so the chain is empty today; a format change adds its step
// here and in the engine, and a case to the shared file. A newer version is refused.

export const SCHEMA_VERSION = 1;
export const FIRST_SCHEMA_VERSION = 1;

export type RawDocument = Record<string, unknown>;
/** From version n to n + 1: gets a copy it may change, returns the document. */
export type Migration = (doc: RawDocument) => RawDocument;

export const MIGRATIONS: Readonly<Record<number, Migration>> = {};

export type MigrateResult =
  | { ok: true; doc: RawDocument; /** the version the document had */ from: number }
  | { ok: false; code: 'missing_field' | 'unsupported_schema_version'; message: string };

export interface MigrateOptions {
  migrations?: Readonly<Record<number, Migration>>;
  current?: number;
  first?: number;
}

/** `doc` at the current schema_version (the same object when it is current), or why not. */
export function migrate(doc: RawDocument, options: MigrateOptions = {}): MigrateResult {
  const migrations = options.migrations ?? MIGRATIONS;
  const current = options.current ?? SCHEMA_VERSION;
  const first = options.first ?? FIRST_SCHEMA_VERSION;
  const version = doc.schema_version;
  if (version === undefined) {
    return {
      ok: false,
      code: 'missing_field',
      message: `This is not a Gearspace topology: "schema_version" is missing (this editor reads version ${String(current)}).`,
    };
  }
  if (typeof version !== 'number' || !Number.isInteger(version)) {
    return {
      ok: false,
      code: 'unsupported_schema_version',
      message: `"schema_version" ${JSON.stringify(version)} is not a version number: this editor reads version ${String(current)}.`,
    };
  }
  if (version > current) {
    return {
      ok: false,
      code: 'unsupported_schema_version',
      message: `The document was written by a newer version of Gearspace (schema_version ${String(version)}); this editor reads version ${String(current)} and older. Update Gearspace to open it.`,
    };
  }
  if (version < first) {
    return {
      ok: false,
      code: 'unsupported_schema_version',
      message: `"schema_version" ${String(version)} does not exist: the first version is ${String(first)}, this editor reads version ${String(current)}.`,
    };
  }
  if (version === current) return { ok: true, doc, from: version };
  let out = structuredClone(doc);
  for (let step = version; step < current; step += 1) {
    const up = migrations[step];
    if (!up) throw new Error(`No migration from schema_version ${String(step)}`);
    out = up(out);
    out.schema_version = step + 1;
  }
  return { ok: true, doc: out, from: version };
}
