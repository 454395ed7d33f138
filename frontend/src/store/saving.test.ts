// Unsaved work and the autosave: New, presets and Open ask before replacing changes not saved
// to a file; an autosave that cannot be read is kept aside, reported and offered for download.
import { describe, expect, it, vi } from 'vitest';
import { example, exampleText } from '../model/testing';
import { AUTOSAVE_KEY, SAVED_KEY, UNREADABLE_PREFIX, type StorageLike } from './editor';
import { editorSetup, fakeApi, memoryStorage, fakeTimersInEachTest } from './testing';



const setup = (storage: StorageLike = memoryStorage(), api = fakeApi()) =>
  editorSetup({ storage, api, now: () => Date.UTC(2026, 11, 16, 7, 0, 0) });

fakeTimersInEachTest();

describe('unsaved work', () => {
  it('an empty or just loaded drawing replaces without asking', async () => {
    const { s, api } = setup();
    expect(s().hasUnsavedChanges()).toBe(false);
    s().newDocument();
    expect(s().replaceRequest).toBeNull();
    await s().loadPreset('paper_fig3');
    expect(api.preset).toHaveBeenCalledTimes(1);
    expect(s().hasUnsavedChanges()).toBe(false);
    s().openText(exampleText('ravigneaux'), 'rav.json');
    expect(s().replaceRequest).toBeNull();
    expect(s().history.present).toEqual(example('ravigneaux'));
  });

  it('New asks first; Keep editing keeps the drawing, Replace replaces it and Undo brings it back', () => {
    const { s } = setup();
    s().addComponent('rigid_shaft');
    expect(s().hasUnsavedChanges()).toBe(true);
    const drawn = s().history.present;
    s().newDocument();
    expect(s().replaceRequest?.what).toBe('a new, empty drawing');
    expect(s().history.present).toBe(drawn);
    s().answerReplace('cancel');
    expect(s().replaceRequest).toBeNull();
    expect(s().history.present).toBe(drawn);
    s().newDocument();
    s().answerReplace('replace');
    expect(s().history.present.components).toEqual([]);
    expect(s().hasUnsavedChanges()).toBe(false);
    s().undo();
    expect(s().history.present).toEqual(drawn);
  });

  it('a preset asks before it is fetched; Save, then replace downloads the drawing first', async () => {
    const { s, api, files } = setup();
    await s().loadPresets();
    s().addComponent('rigid_shaft');
    await s().loadPreset('paper_fig3');
    expect(api.preset).not.toHaveBeenCalled();
    expect(s().replaceRequest?.what).toBe('the preset "Paper"');
    s().answerReplace('save');
    await vi.runAllTimersAsync();
    expect(files.map((f) => f.name)).toEqual(['drivetrain.json']);
    expect(JSON.parse(await (files[0]?.text ?? ''))).toMatchObject({ components: [{ id: 'shaft1' }] });
    expect(s().history.present).toEqual(example('paper_fig3'));
    expect(s().hasUnsavedChanges()).toBe(false);
  });

  it('Open asks after the file is read; a drawing saved since does not ask', () => {
    const { s, files } = setup();
    s().addComponent('rigid_shaft');
    s().openText(exampleText('paper_fig3'), 'paper.json');
    expect(s().replaceRequest?.what).toBe('paper.json');
    s().answerReplace('cancel');
    expect(s().history.present.components.map((c) => c.id)).toEqual(['shaft1']);
    s().saveDocument();
    expect(files).toHaveLength(1);
    expect(s().hasUnsavedChanges()).toBe(false);
    s().openText(exampleText('paper_fig3'), 'paper.json');
    expect(s().replaceRequest).toBeNull();
    expect(s().history.present).toEqual(example('paper_fig3'));
    expect(s().message).toEqual({ kind: 'info', text: 'Opened paper.json.' });
  });

  it('a moved component is unsaved work; moving it back is not', () => {
    const { s } = setup();
    s().loadDocument(example('paper_fig3'));
    const at = s().nodes[0]?.position ?? { x: 0, y: 0 };
    s().onNodesChange([{ type: 'position', id: 'w1', position: { x: at.x + 40, y: at.y }, dragging: false }]);
    expect(s().hasUnsavedChanges()).toBe(true);
    s().onNodesChange([{ type: 'position', id: 'w1', position: at, dragging: false }]);
    expect(s().hasUnsavedChanges()).toBe(false);
  });

  it('a reload remembers what was saved', () => {
    const storage = memoryStorage();
    const first = setup(storage);
    first.s().addComponent('rigid_shaft');
    first.s().saveDocument();
    expect(storage.data[SAVED_KEY]).toBeDefined();
    expect(setup(storage).s().hasUnsavedChanges()).toBe(false);
    first.s().addComponent('rigid_shaft');
    expect(setup(storage).s().hasUnsavedChanges()).toBe(true);
  });
});

describe('an autosave that cannot be read', () => {
  it('is kept aside, reported with a download, and never overwritten', async () => {
    const broken = '{"schema_version": 1, "components": [';
    const storage = memoryStorage({ [AUTOSAVE_KEY]: broken });
    const { s, files } = setup(storage);
    expect(s().history.present.components).toEqual([]);
    const key = `${UNREADABLE_PREFIX}2026-12-16T07:00:00.000Z`;
    expect(storage.data[key]).toBe(broken);
    expect(s().unreadableAutosave).toMatchObject({ key, text: broken });
    expect(s().message).toMatchObject({ kind: 'error', action: 'download-unreadable-autosave' });
    expect(s().message?.text).toMatch(/could not be read: The file is not valid JSON/);
    expect(s().message?.text).toContain(key);
    s().addComponent('rigid_shaft'); // autosaves the new drawing; the copy aside stays
    expect(JSON.parse(storage.data[AUTOSAVE_KEY] ?? 'null')).toMatchObject({ components: [{ id: 'shaft1' }] });
    expect(storage.data[key]).toBe(broken);
    s().downloadUnreadableAutosave();
    expect(files.map((f) => f.name)).toEqual(['gearspace-unreadable-autosave-2026-12-16T07-00-00-000Z.json']);
    expect(await files[0]?.text).toBe(broken);
    // the next start finds the new autosave readable and the copy still aside
    const again = setup(storage);
    expect(again.s().message).toBeNull();
    expect(storage.data[key]).toBe(broken);
  });

  it('one written by a newer Gearspace is kept aside too', () => {
    const newer = JSON.stringify({ schema_version: 99, components: [] });
    const storage = memoryStorage({ [AUTOSAVE_KEY]: newer });
    const { s } = setup(storage);
    expect(s().message?.text).toMatch(/newer version of Gearspace \(schema_version 99\)/);
    expect(Object.entries(storage.data).filter(([k]) => k.startsWith(UNREADABLE_PREFIX)).map(([, v]) => v)).toEqual([newer]);
  });

  it('with storage full: autosave stays off until the user has downloaded it', () => {
    const broken = '{oops';
    const data: Record<string, string> = { [AUTOSAVE_KEY]: broken };
    let full = true;
    const storage: StorageLike = {
      getItem: (k) => data[k] ?? null,
      setItem: (k, v) => {
        if (full) throw new Error('QuotaExceededError');
        data[k] = v;
      },
    };
    const { s, files } = setup(storage);
    expect(s().unreadableAutosave?.key).toBeNull();
    expect(s().message?.text).toMatch(/autosave is off until you download it/);
    full = false;
    s().addComponent('rigid_shaft');
    expect(data[AUTOSAVE_KEY]).toBe(broken);
    s().downloadUnreadableAutosave();
    expect(files).toHaveLength(1);
    expect(s().unreadableAutosave).toBeNull();
    expect(JSON.parse(data[AUTOSAVE_KEY] ?? 'null')).toMatchObject({ components: [{ id: 'shaft1' }] });
  });
});
