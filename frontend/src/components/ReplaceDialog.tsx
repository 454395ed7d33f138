import { useEffect, useRef } from 'react';
import { useEditor } from '../store/hooks';

/** Asks before New, a preset or Open replaces a drawing with changes not saved to a file. */
export function ReplaceDialog() {
  const request = useEditor((s) => s.replaceRequest);
  const answer = useEditor((s) => s.answerReplace);
  const name = useEditor((s) => s.meta.name);
  const dialog = useRef<HTMLDialogElement>(null);

  useEffect(() => {
    const d = dialog.current;
    if (!d) return;
    if (request && !d.open) d.showModal();
    if (!request && d.open) d.close();
  }, [request]);

  return (
    <dialog
      ref={dialog}
      className="gs-dialog"
      aria-labelledby="gs-replace-title"
      aria-describedby="gs-replace-text"
      data-testid="replace-dialog"
      onCancel={(e) => {
        // Escape keeps the drawing
        e.preventDefault();
        answer('cancel');
      }}
    >
      {request ? (
        <>
          <h2 id="gs-replace-title" className="gs-dialog__title">
            Replace the drawing?
          </h2>
          <p id="gs-replace-text">
            {name ? `"${name}"` : 'The drawing'} has changes that are not saved to a file. Opening {request.what} replaces
            it; Undo brings it back while this page is open.
          </p>
          <div className="gs-dialog__buttons">
            <button type="button" className="gs-button" autoFocus onClick={() => answer('cancel')}>
              Keep editing
            </button>
            <button type="button" className="gs-button" onClick={() => answer('save')}>
              Save, then replace
            </button>
            <button type="button" className="gs-button gs-button--primary" onClick={() => answer('replace')}>
              Replace
            </button>
          </div>
        </>
      ) : null}
    </dialog>
  );
}
