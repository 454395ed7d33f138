import { useEditor } from '../store/hooks';

export function MessageBar() {
  const message = useEditor((s) => s.message);
  const showMessage = useEditor((s) => s.showMessage);
  const downloadUnreadable = useEditor((s) => s.downloadUnreadableAutosave);
  if (!message) return null;
  return (
    <div
      className={`gs-message gs-message--${message.kind}`}
      role={message.kind === 'error' ? 'alert' : 'status'}
      data-testid="message"
    >
      <span>{message.text}</span>
      {message.action === 'download-unreadable-autosave' ? (
        <button type="button" className="gs-button gs-button--small" onClick={downloadUnreadable}>
          Download it
        </button>
      ) : null}
      <button
        type="button"
        className="gs-button gs-button--small"
        onClick={() => {
          showMessage(null);
        }}
      >
        Dismiss
      </button>
    </div>
  );
}
