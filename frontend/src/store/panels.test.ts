// The store's panels view: restored from and saved to localStorage, toggles, results view.
import { describe, expect, it } from 'vitest';
import { DEFAULT_VIEW, VIEW_KEY } from '../model/view';
import { createEditorStore, type StorageLike } from './editor';
import { fakeApi, memoryStorage } from './testing';



describe('panels', () => {
  it('start from the defaults, toggle, and are saved', () => {
    const storage = memoryStorage();
    const store = createEditorStore({ api: fakeApi(), storage });
    const s = () => store.getState();
    expect(s().panels).toEqual(DEFAULT_VIEW);
    s().togglePanel('palette');
    expect(s().panels.palette).toBe(false);
    s().togglePanel('side');
    s().togglePanel('side');
    expect(s().panels.side).toBe(true);
    s().setResultsView('full');
    s().setPanels({ resultsHeight: 250, sideWidth: 320, paletteWidth: 240 });
    expect(s().panels).toEqual({
      palette: false,
      side: true,
      results: 'full',
      resultsHeight: 250,
      sideWidth: 320,
      paletteWidth: 240,
    });
    expect(JSON.parse(storage.data[VIEW_KEY] ?? 'null')).toEqual(s().panels);
  });

  it('are restored (the full view docked), broken text gives the defaults', () => {
    const saved = { palette: false, side: false, results: 'full', resultsHeight: 200, sideWidth: null, paletteWidth: 300 };
    const store = createEditorStore({ api: fakeApi(), storage: memoryStorage({ [VIEW_KEY]: JSON.stringify(saved) }) });
    expect(store.getState().panels).toEqual({ ...saved, results: 'docked' });
    const broken = createEditorStore({ api: fakeApi(), storage: memoryStorage({ [VIEW_KEY]: '{oops' }) });
    expect(broken.getState().panels).toEqual(DEFAULT_VIEW);
  });

  it('work without storage, and when storage refuses', () => {
    const none = createEditorStore({ api: fakeApi() });
    none.getState().togglePanel('side');
    expect(none.getState().panels.side).toBe(false);
    const refusing: StorageLike = {
      getItem: () => {
        throw new Error('denied');
      },
      setItem: () => {
        throw new Error('full');
      },
    };
    const store = createEditorStore({ api: fakeApi(), storage: refusing });
    expect(store.getState().panels).toEqual(DEFAULT_VIEW);
    store.getState().setResultsView('collapsed');
    expect(store.getState().panels.results).toBe('collapsed');
  });
});
