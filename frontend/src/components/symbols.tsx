// Schematic symbols in the style of drivetrain stick diagrams, shared by the palette and the
// canvas nodes. Each symbol is drawn in a box of NODE_SIZE[type].
import { NODE_SIZE } from '../model/geometry';
import type { ComponentType } from '../model/types';

export { NODE_SIZE };

const INK = '#1e293b';
const SHAFT = '#334155';
const CONNECTOR = '#1d4ed8';
const INPUT = '#c2410c';
const SENSOR = '#15803d';

/** Outline of a spur gear wheel with `teeth` teeth. */
function gearPath(cx: number, cy: number, r: number, teeth: number, depth: number): string {
  const points: string[] = [];
  const steps = teeth * 4;
  for (let i = 0; i < steps; i += 1) {
    const a = (i / steps) * Math.PI * 2;
    const outer = i % 4 === 1 || i % 4 === 2;
    const rr = outer ? r + depth : r;
    points.push(`${(cx + rr * Math.cos(a)).toFixed(2)},${(cy + rr * Math.sin(a)).toFixed(2)}`);
  }
  return `M${points.join('L')}Z`;
}

function RigidShaft() {
  return (
    <>
      <rect x="2" y="15" width="80" height="6" rx="2" fill={SHAFT} />
      <rect x="35" y="2" width="14" height="32" rx="3" fill="#94a3b8" stroke={INK} strokeWidth="1.5" />
    </>
  );
}

function FlexibleShaft() {
  const pts = ['2,16', '16,16', '21,6', '29,26', '37,6', '45,26', '53,6', '61,26', '66,16', '82,16'];
  return (
    <>
      <polyline points={pts.join(' ')} fill="none" stroke={SHAFT} strokeWidth="2.5" strokeLinejoin="round" />
      <rect x="0" y="11" width="4" height="10" fill={SHAFT} />
      <rect x="80" y="11" width="4" height="10" fill={SHAFT} />
    </>
  );
}

function Ground() {
  const hatches = [0, 1, 2, 3, 4, 5].map((i) => (
    <line key={i} x1={10 + i * 6.5} y1="17" x2={4 + i * 6.5} y2="28" stroke={INK} strokeWidth="1.5" />
  ));
  return (
    <>
      <line x1="24" y1="0" x2="24" y2="15" stroke={INK} strokeWidth="2.5" />
      <line x1="4" y1="16" x2="44" y2="16" stroke={INK} strokeWidth="3" />
      {hatches}
    </>
  );
}

// computed once: a drawing of a long chain has hundreds of gears
const PINION = gearPath(16, 25, 11, 9, 3);
const WHEEL = gearPath(45.5, 25, 16, 13, 3);

function SpurGear() {
  return (
    <>
      <path d={PINION} fill="#dbeafe" stroke={CONNECTOR} strokeWidth="1.5" />
      <circle cx="16" cy="25" r="3" fill={CONNECTOR} />
      <path d={WHEEL} fill="#dbeafe" stroke={CONNECTOR} strokeWidth="1.5" />
      <circle cx="45.5" cy="25" r="3.5" fill={CONNECTOR} />
    </>
  );
}

function Planetary() {
  const c = 38;
  const planets = [-90, 30, 150].map((deg) => {
    const a = (deg * Math.PI) / 180;
    return { x: c + 21 * Math.cos(a), y: c + 21 * Math.sin(a) };
  });
  const ticks = Array.from({ length: 24 }, (_, i) => {
    const a = (i / 24) * Math.PI * 2;
    return (
      <line
        key={i}
        x1={c + 31 * Math.cos(a)}
        y1={c + 31 * Math.sin(a)}
        x2={c + 33.5 * Math.cos(a)}
        y2={c + 33.5 * Math.sin(a)}
        stroke={CONNECTOR}
        strokeWidth="1.2"
      />
    );
  });
  return (
    <>
      <circle cx={c} cy={c} r="35" fill="#eff6ff" stroke={CONNECTOR} strokeWidth="2.5" />
      {ticks}
      {planets.map((p, i) => (
        <line key={`arm${i}`} x1={c} y1={c} x2={p.x} y2={p.y} stroke="#64748b" strokeWidth="2" />
      ))}
      {planets.map((p, i) => (
        <circle key={`p${i}`} cx={p.x} cy={p.y} r="9" fill="#fff" stroke={CONNECTOR} strokeWidth="1.5" />
      ))}
      <circle cx={c} cy={c} r="10" fill="#bfdbfe" stroke={CONNECTOR} strokeWidth="1.5" />
      <circle cx={c} cy={c} r="2.5" fill={CONNECTOR} />
    </>
  );
}

function Clutch({ engaged }: { engaged: boolean }) {
  const gap = engaged ? 1 : 7;
  const left = 22 - gap / 2 - 5;
  const right = 22 + gap / 2;
  return (
    <>
      <line x1="0" y1="27" x2={left} y2="27" stroke={SHAFT} strokeWidth="3" />
      <line x1={right + 5} y1="27" x2="44" y2="27" stroke={SHAFT} strokeWidth="3" />
      <rect x={left} y="3" width="5" height="48" rx="1" fill={CONNECTOR} />
      <rect x={right} y="3" width="5" height="48" rx="1" fill={CONNECTOR} />
    </>
  );
}

function TorqueInput() {
  // A moment arrow: three quarters of a circle with an arrowhead.
  return (
    <>
      <path d="M 33 9 A 14 14 0 1 0 37 25" fill="none" stroke={INPUT} strokeWidth="3" strokeLinecap="round" />
      <polygon points="39,17 42,30 31,26" fill={INPUT} />
      <text x="22" y="26" textAnchor="middle" fontSize="13" fontWeight="700" fill={INPUT}>
        T
      </text>
    </>
  );
}

function Sensor({ text }: { text: string }) {
  return (
    <>
      <circle cx="19" cy="19" r="16.5" fill="#f0fdf4" stroke={SENSOR} strokeWidth="2.5" />
      {[-150, -120, -90, -60, -30].map((deg) => {
        const a = (deg * Math.PI) / 180;
        return (
          <line
            key={deg}
            x1={19 + 12.5 * Math.cos(a)}
            y1={19 + 12.5 * Math.sin(a)}
            x2={19 + 16 * Math.cos(a)}
            y2={19 + 16 * Math.sin(a)}
            stroke={SENSOR}
            strokeWidth="1.5"
          />
        );
      })}
      <text x="19" y="26" textAnchor="middle" fontSize={text.length > 1 ? 12 : 15} fontWeight="700" fill={SENSOR}>
        {text}
      </text>
    </>
  );
}

export function SymbolBody({ type, engaged = true }: { type: ComponentType; engaged?: boolean }) {
  switch (type) {
    case 'rigid_shaft':
      return <RigidShaft />;
    case 'flexible_shaft':
      return <FlexibleShaft />;
    case 'ground':
      return <Ground />;
    case 'spur_gear':
      return <SpurGear />;
    case 'planetary_gear':
      return <Planetary />;
    case 'clutch':
      return <Clutch engaged={engaged} />;
    case 'torque_input':
      return <TorqueInput />;
    case 'speed_sensor':
      return <Sensor text="n" />;
    case 'torsion_sensor':
      return <Sensor text="Δφ" />;
  }
}

/** The symbol of a component type as an SVG, scaled to `scale`. */
export function ComponentSymbol({
  type,
  engaged,
  scale = 1,
  className,
}: {
  type: ComponentType;
  engaged?: boolean;
  scale?: number;
  className?: string;
}) {
  const { width, height } = NODE_SIZE[type];
  return (
    <svg
      className={className}
      width={width * scale}
      height={height * scale}
      viewBox={`0 0 ${width} ${height}`}
      aria-hidden="true"
      focusable="false"
    >
      <SymbolBody type={type} engaged={engaged ?? true} />
    </svg>
  );
}
