import { readFileSync } from 'node:fs';
import { dirname, resolve } from 'node:path';
import { fileURLToPath } from 'node:url';
import { describe, expect, it } from 'vitest';
import { parseDocument } from './document';
import { MIGRATIONS, migrate, SCHEMA_VERSION, type Migration, type RawDocument } from './migrate';
import { example, exampleNames } from './testing';

interface SharedCase {
  name: string;
  document: RawDocument;
  migrated?: RawDocument;
  error?: string;
}
const shared = JSON.parse(
  readFileSync(resolve(dirname(fileURLToPath(import.meta.url)), '../../../shared-schema/migrations.json'), 'utf8'),
) as { current_version: number; cases: SharedCase[] };

describe('migrate: the cases the engine is tested on too', () => {
  it('is for the same version as the engine', () => {
    expect(shared.current_version).toBe(SCHEMA_VERSION);
    expect(Object.keys(MIGRATIONS).map(Number).sort()).toEqual(
      Array.from({ length: SCHEMA_VERSION - 1 }, (_, i) => i + 1),
    );
  });

  for (const c of shared.cases) {
    it(c.name, () => {
      const before = structuredClone(c.document);
      const result = migrate(c.document);
      if (c.error !== undefined) {
        expect(result).toMatchObject({ ok: false, code: c.error });
        const parsed = parseDocument(c.document);
        expect(parsed.ok).toBe(false);
      } else {
        expect(result.ok).toBe(true);
        if (result.ok) expect(result.doc).toEqual(c.migrated);
        expect(parseDocument(c.document).ok).toBe(true);
      }
      expect(c.document).toEqual(before);
    });
  }

  it('tells the user to update for a newer document', () => {
    const parsed = parseDocument({ schema_version: SCHEMA_VERSION + 1, components: [] });
    expect(parsed).toMatchObject({ ok: false, message: expect.stringContaining('newer version of Gearspace') as unknown });
  });

  for (const name of exampleNames()) {
    it(`leaves the shipped ${name}.json as it is`, () => {
      const doc = example(name) as unknown as RawDocument;
      const result = migrate(doc);
      expect(result).toEqual({ ok: true, doc, from: SCHEMA_VERSION });
      expect(result.ok && result.doc).toBe(doc);
    });
  }
});

describe('the chain (steps made up for the test: version 1 is the first format)', () => {
  const renameInertia: Migration = (doc) => {
    for (const c of doc.components as Record<string, unknown>[]) {
      if ('J' in c) {
        c.inertia = c.J;
        delete c.J;
      }
    }
    return doc;
  };
  const addName: Migration = (doc) => ({ name: 'migrated', ...doc });
  const chain = { 1: renameInertia, 2: addName };

  it('runs the steps in order from the document version, on a copy', () => {
    const old = { schema_version: 1, components: [{ id: 's', type: 'rigid_shaft', J: 2, damping: 0 }] };
    const kept = structuredClone(old);
    const result = migrate(old, { migrations: chain, current: 3 });
    expect(result).toEqual({
      ok: true,
      from: 1,
      doc: { name: 'migrated', schema_version: 3, components: [{ id: 's', type: 'rigid_shaft', damping: 0, inertia: 2 }] },
    });
    expect(old).toEqual(kept);
    expect(migrate({ schema_version: 2, components: [], name: 'x' }, { migrations: chain, current: 3 })).toEqual({
      ok: true,
      from: 2,
      doc: { schema_version: 3, components: [], name: 'x' },
    });
  });
});
