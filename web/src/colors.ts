// Colours: robots (distinct hues), regions (soft fills with a darker outline).

const ROBOTS = ["#2563eb", "#dc2626", "#16a34a", "#9333ea", "#ea580c", "#0891b2", "#db2777", "#65a30d", "#4f46e5", "#ca8a04"];

export function robotColor(i: number): string {
  if (i < ROBOTS.length) return ROBOTS[i];
  const hue = (i * 137.508) % 360;
  return `hsl(${hue.toFixed(1)} 70% 45%)`;
}

const REGIONS = ["#f59e0b", "#10b981", "#3b82f6", "#ec4899", "#8b5cf6", "#14b8a6", "#f97316", "#84cc16", "#06b6d4", "#e11d48"];

export function regionColor(i: number): string {
  if (i < REGIONS.length) return REGIONS[i];
  return `hsl(${((i * 97) % 360).toFixed(0)} 65% 50%)`;
}
