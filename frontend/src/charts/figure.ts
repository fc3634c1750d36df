// Plain-data operations on server-built plotly figures. The dashboard never builds traces; it
// only reads the figure (legend groups, colours) and sets interaction state on copies of it
// (which groups are visible, the UI revision that keeps zoom across redraws).

/** One trace as the server sent it: plotly attributes by name. */
export type FigureTrace = Readonly<Record<string, unknown>>;

/**
 * A plotly figure as JSON: `{data, layout}`, and the plotly `config` the server gives every
 * chart (no cloud or chart-studio buttons, no logo), the same as in reports.
 */
export interface Figure {
  readonly data: readonly FigureTrace[];
  readonly layout: Readonly<Record<string, unknown>>;
  readonly config?: Readonly<Record<string, unknown>>;
}

/** A coordinate on a plotly axis: a number, or a date string on a date axis. */
export type AxisValue = number | string;

/** An x-axis range in data coordinates, or `"auto"` for plotly's autorange. */
export type XRange = readonly [AxisValue, AxisValue] | "auto";

function isRecord(value: unknown): value is Record<string, unknown> {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

/**
 * Checks that a JSON value has the shape of a plotly figure (`data` an array of objects,
 * `layout` an object) and returns it typed; throws a TypeError naming what is wrong.
 */
export function parseFigure(value: unknown, name = "figure"): Figure {
  if (!isRecord(value)) throw new TypeError(`${name}: expected an object with data and layout`);
  const data = value["data"];
  const layout = value["layout"] ?? {};
  if (!Array.isArray(data)) throw new TypeError(`${name}.data: expected an array of traces`);
  data.forEach((trace: unknown, index) => {
    if (!isRecord(trace)) throw new TypeError(`${name}.data[${index}]: expected a trace object`);
  });
  if (!isRecord(layout)) throw new TypeError(`${name}.layout: expected an object`);
  const config = value["config"];
  if (config === undefined) return { data: data as FigureTrace[], layout };
  if (!isRecord(config)) throw new TypeError(`${name}.config: expected an object`);
  return { data: data as FigureTrace[], layout, config };
}

/** The legend group of a trace (the interval label on Spinlab figures), if any. */
export function traceGroup(trace: FigureTrace): string | null {
  const group = trace["legendgroup"];
  return typeof group === "string" && group !== "" ? group : null;
}

function colourOf(trace: FigureTrace): string | null {
  for (const key of ["marker", "line"]) {
    const part = trace[key];
    if (isRecord(part) && typeof part["color"] === "string") return part["color"];
  }
  return null;
}

/** The first explicit colour of each legend group (marker or line colour). */
export function groupColours(figure: Figure): Map<string, string> {
  const colours = new Map<string, string>();
  for (const trace of figure.data) {
    const group = traceGroup(trace);
    if (group === null || colours.has(group)) continue;
    const colour = colourOf(trace);
    if (colour !== null) colours.set(group, colour);
  }
  return colours;
}

/**
 * Copies of the traces with the hidden groups set to `visible: "legendonly"` (still listed in
 * the legend, so they can be shown again). Traces outside any group keep their visibility.
 */
export function withHiddenGroups(
  traces: readonly FigureTrace[],
  hidden: ReadonlySet<string>,
): FigureTrace[] {
  return traces.map((trace) => {
    const group = traceGroup(trace);
    if (group === null) return { ...trace };
    if (hidden.has(group)) return { ...trace, visible: "legendonly" };
    return { ...trace, visible: trace["visible"] === false ? false : true };
  });
}

/** A layout copy with a `uirevision`, so that redraws keep the analyst's zoom. */
export function withUiRevision(
  layout: Readonly<Record<string, unknown>>,
  revision: string,
): Record<string, unknown> {
  return { ...layout, uirevision: layout["uirevision"] ?? revision };
}

function axisValue(value: unknown): AxisValue | null {
  if (typeof value === "number") return Number.isFinite(value) ? value : null;
  if (typeof value === "string" && value.trim() !== "") return value;
  return null;
}

/**
 * The x range a `plotly_relayout` event set, or null when the event did not touch the x axis
 * (a y-only zoom, a legend change).
 */
export function xRangeFromRelayout(event: object): XRange | null {
  // Relayout events are keyed by attribute paths ("xaxis.range[0]"), read as plain members.
  const member = (key: string): unknown => (event as Readonly<Record<string, unknown>>)[key];
  if (member("xaxis.autorange") === true) return "auto";
  const lo = axisValue(member("xaxis.range[0]"));
  const hi = axisValue(member("xaxis.range[1]"));
  if (lo !== null && hi !== null) return [lo, hi];
  const range = member("xaxis.range");
  if (Array.isArray(range) && range.length === 2) {
    const a = axisValue(range[0]);
    const b = axisValue(range[1]);
    if (a !== null && b !== null) return [a, b];
  }
  return null;
}

/**
 * A layout copy whose x axis shows `range` (linked zoom between charts); the server's other
 * x-axis attributes are kept. With a null range the layout is returned as it was sent.
 */
export function withXRange(
  layout: Readonly<Record<string, unknown>>,
  range: XRange | null,
): Record<string, unknown> {
  if (range === null) return { ...layout };
  const axis = isRecord(layout["xaxis"]) ? layout["xaxis"] : {};
  const xaxis: Record<string, unknown> =
    range === "auto"
      ? {
          ...Object.fromEntries(Object.entries(axis).filter(([key]) => key !== "range")),
          autorange: true,
        }
      : { ...axis, autorange: false, range: [range[0], range[1]] };
  return { ...layout, xaxis };
}
