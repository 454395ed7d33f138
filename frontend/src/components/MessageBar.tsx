import { exportEntry } from '../model/exports';
import { useEditor } from '../store/hooks';
import { RequestStatus } from './request/RequestStatus';

export function MessageBar() {
  const message = useEditor((s) => s.message);
  const showMessage = useEditor((s) => s.showMessage);
  const downloadUnreadable = useEditor((s) => s.downloadUnreadableAutosave);
  const exportRequest = useEditor((s) => s.exportRequest);
  const cancelExport = useEditor((s) => s.cancelExport);
  // an export in progress is the bar's news until it ends (its end says how it went, here)
  if (exportRequest.status === 'running' && exportRequest.format) {
    return (
      <div className="gs-message gs-message--info" data-testid="message">
        <RequestStatus
          text={`Exporting the ${exportEntry(exportRequest.format).label}…`}
          since={exportRequest.startedAt}
          onCancel={cancelExport}
          cancelLabel="Cancel export"
          inline
          testId="export-running"
        />
      </div>
    );
  }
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
