import { useEffect, useState } from 'react';

/** How often the elapsed time is redrawn (ms): often enough that the seconds never lag by one. */
const TICK_MS = 250;

/** Whole seconds from `since` to `now` (both Date.now() ms), never negative: "3 s". */
export function elapsedText(since: number, now: number): string {
  return `${String(Math.max(0, Math.floor((now - since) / 1000)))} s`;
}

/**
 * The time a request has been running, counting up while shown. It is read from `since` (the
 * store's `startedAt` of the request) on every render and nothing of it is kept, so a second run
 * shown by the same element starts from zero again.
 */
export function Elapsed({ since }: { since: number | undefined }) {
  const [now, setNow] = useState(() => Date.now());
  useEffect(() => {
    const timer = setInterval(() => {
      setNow(Date.now());
    }, TICK_MS);
    return () => {
      clearInterval(timer);
    };
  }, []);
  if (since === undefined) return null;
  // a new start may be later than the last tick: it reads 0 s until the next one
  return <>{elapsedText(since, now)}</>;
}
