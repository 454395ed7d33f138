import { useLayoutEffect, useState } from 'react';

/** The height below the toolbar and message bar that the canvas and the docked results share. */
export function measureRoom(): number {
  const main = document.querySelector('.gs-main');
  const top = main ? main.getBoundingClientRect().top : 100;
  return Math.max(0, Math.round(window.innerHeight - top));
}

/** measureRoom(), again when the window or the bars above the canvas change size. */
export function useResultsRoom(): number {
  const [room, setRoom] = useState(() => measureRoom());
  useLayoutEffect(() => {
    const update = () => {
      setRoom(measureRoom());
    };
    update();
    window.addEventListener('resize', update);
    const observer = typeof ResizeObserver === 'undefined' ? undefined : new ResizeObserver(update);
    const main = document.querySelector('.gs-main');
    const toolbar = document.querySelector('.gs-toolbar');
    if (main) observer?.observe(main);
    if (toolbar) observer?.observe(toolbar);
    return () => {
      window.removeEventListener('resize', update);
      observer?.disconnect();
    };
  }, []);
  return room;
}
