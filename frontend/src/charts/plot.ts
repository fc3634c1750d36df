// Draws server-built plotly figures and reports the analyst's interactions. The figure JSON is
// passed through unchanged except for view state: which legend groups are hidden, the linked
// x range, and a UI revision that keeps zoom and pan across redraws of the same figure.

import type { Config, Datum, Layout, PlotlyHTMLElement } from "plotly.js-dist-min";

import {
  type Figure,
  type FigureTrace,
  type XRange,
  traceGroup,
  withHiddenGroups,
  withUiRevision,
  withXRange,
  xRangeFromRelayout,
} from "./figure";
import { fullTitle, type MeasureText, withFittedTitle } from "./title-fit";

type Plotly = typeof import("plotly.js-dist-min").default;
/**
 * `Plotly.Plots` as plotly.js implements it: its declarations say `resize` returns nothing, but
 * it returns a promise, rejected when the chart is not displayed.
 */
interface Plots {
  resize(root: HTMLElement): Promise<unknown>;
}

let plotlyModule: Promise<Plotly> | null = null;

/** plotly.js is large; it is fetched once, the first time a chart is drawn. */
function loadPlotly(): Promise<Plotly> {
  plotlyModule ??= import("plotly.js-dist-min").then((module) => module.default);
  return plotlyModule;
}

let measureContext: CanvasRenderingContext2D | null | undefined;

/** The width of `text` in the chart's font, measured on a canvas (0 without one). */
function measureIn(layout: Readonly<Record<string, unknown>>): MeasureText {
  const font = layout["font"];
  const family =
    typeof font === "object" && font !== null && "family" in font && typeof font.family === "string"
      ? font.family
      : "sans-serif";
  return (text, fontPx) => {
    measureContext ??= document.createElement("canvas").getContext("2d");
    if (measureContext === null) return 0;
    measureContext.font = `${fontPx}px ${family}`;
    return measureContext.measureText(text).width;
  };
}

/** View state applied on top of the server's figure. */
export interface PlotView {
  /** Identity of the figure shown; a new value resets zoom and pan. */
  readonly revision: string;
  readonly hiddenGroups: ReadonlySet<string>;
  /** Linked x range, or null for the figure's own. */
  readonly xRange: XRange | null;
  /** File name (without extension) for the mode bar's PNG download. */
  readonly imageName: string;
}

/** A clicked data point. */
export interface PlotPoint {
  readonly group: string | null;
  readonly traceName: string | null;
  /** The clicked trace's `meta` (Spinlab figures say there what a trace shows), if any. */
  readonly meta: Readonly<Record<string, unknown>> | null;
  readonly x: Datum;
  readonly y: Datum;
  readonly pointIndex: number;
}

export interface PlotEvents {
  readonly onPointClick?: (point: PlotPoint) => void;
  /** Given: a legend click toggles through this callback instead of plotly's own toggle. */
  readonly onLegendClick?: (group: string) => void;
  readonly onLegendDoubleClick?: (group: string) => void;
  /** The analyst zoomed, panned or reset the x axis. */
  readonly onXRangeChange?: (range: XRange) => void;
}

function isTrace(value: unknown): value is FigureTrace {
  return typeof value === "object" && value !== null && !Array.isArray(value);
}

function groupOfCurve(data: readonly unknown[], curveNumber: number): string | null {
  const trace = data[curveNumber];
  return isTrace(trace) ? traceGroup(trace) : null;
}

/**
 * A click on the legend entry of curve `curveNumber`: given to `handler` as the curve's group,
 * answering false so that plotly does not toggle the curve itself; true (plotly's own toggle)
 * for a curve of no group or a chart without the handler.
 */
export function legendClick(
  data: readonly unknown[],
  curveNumber: number,
  handler: ((group: string) => void) | undefined,
): boolean {
  const group = groupOfCurve(data, curveNumber);
  if (group === null || handler === undefined) return true;
  handler(group);
  return false;
}

/**
 * The server's config of the figure (shared with reports), with the PNG file name of this view.
 * The fallback keeps the cloud and chart-studio buttons and the logo away from a figure that
 * came without a config.
 */
export function plotConfig(
  serverConfig: Readonly<Record<string, unknown>> | undefined,
  imageName: string,
): Partial<Config> {
  const config: Record<string, unknown> = {
    displaylogo: false,
    showSendToCloud: false,
    showEditInChartStudio: false,
    showLink: false,
    showTips: false,
    ...serverConfig,
    responsive: true,
    toImageButtonOptions: { format: "png", filename: imageName, scale: 2 },
  };
  // An open record: plotly's config declarations do not list every key (showEditInChartStudio).
  return config;
}

/** One chart bound to a DOM element; draws are serialized so the latest view always wins. */
export class Chart {
  readonly #root: HTMLElement;
  #events: PlotEvents = {};
  #graph: PlotlyHTMLElement | null = null;
  #queue: Promise<void> = Promise.resolve();
  #resizeObserver: ResizeObserver | null = null;
  #destroyed = false;
  /** The layout last drawn before its title was fitted to the chart's width. */
  #layout: Readonly<Record<string, unknown>> = {};

  constructor(root: HTMLElement) {
    this.#root = root;
  }

  /** Replaces the interaction callbacks (they may change on every render of the view). */
  setEvents(events: PlotEvents): void {
    this.#events = events;
  }

  /** Draws `figure` with `view`; resolves once plotly has rendered it. */
  draw(figure: Figure, view: PlotView): Promise<void> {
    this.#queue = this.#queue.then(() => this.#draw(figure, view));
    return this.#queue;
  }

  async #draw(figure: Figure, view: PlotView): Promise<void> {
    const plotly = await loadPlotly();
    if (this.#destroyed) return;
    const data = withHiddenGroups(figure.data, view.hiddenGroups);
    const layout = withXRange(withUiRevision(figure.layout, view.revision), view.xRange);
    this.#layout = layout;
    const fitted = withFittedTitle(layout, this.#root.clientWidth, measureIn(layout));
    // The server's figure JSON comes from plotly's own Python figure classes, so it has the
    // shape plotly.js expects; its attributes are only typed as open records on our side.
    const graph = await plotly.react(
      this.#root,
      data,
      fitted as Partial<Layout>,
      plotConfig(figure.config, view.imageName),
    );
    this.#titleHover(graph);
    // destroy() may have run while plotly drew: TypeScript keeps its narrowing across the await.
    // eslint-disable-next-line @typescript-eslint/no-unnecessary-condition -- changed by destroy()
    if (this.#graph === null && !this.#destroyed) {
      this.#graph = graph;
      this.#listen(graph, plotly);
    }
  }

  /** The full title as the hover text of the title, which may be shortened to fit. */
  #titleHover(graph: PlotlyHTMLElement): void {
    const full = fullTitle(this.#layout);
    const group = graph.querySelector(".g-gtitle");
    if (full === null || group === null) return;
    group.setAttribute("data-full-title", full);
    (group as SVGGElement).style.pointerEvents = "all";
    let hover = group.querySelector(":scope > title");
    if (hover === null) {
      hover = document.createElementNS("http://www.w3.org/2000/svg", "title");
      group.prepend(hover);
    }
    hover.textContent = full;
  }

  /** After a resize, the title fitted to the new width (a no-op while it is unchanged). */
  async #refitTitle(graph: PlotlyHTMLElement, plotly: Plotly): Promise<void> {
    const fitted = withFittedTitle(this.#layout, this.#root.clientWidth, measureIn(this.#layout));
    const shown = (graph as unknown as { layout?: { title?: unknown } }).layout?.title;
    if (JSON.stringify(fitted["title"]) === JSON.stringify(shown)) return;
    await plotly.relayout(graph, { title: fitted["title"] } as Partial<Layout>);
    this.#titleHover(graph);
  }

  #listen(graph: PlotlyHTMLElement, plotly: Plotly): void {
    graph.on("plotly_click", (event) => {
      const point = event.points[0];
      if (point === undefined) return;
      const trace: unknown = point.data;
      const meta: unknown = isTrace(trace) ? trace["meta"] : null;
      this.#events.onPointClick?.({
        group: isTrace(trace) ? traceGroup(trace) : null,
        traceName: isTrace(trace) && typeof trace["name"] === "string" ? trace["name"] : null,
        meta: isTrace(meta) ? meta : null,
        x: point.x,
        y: point.y,
        pointIndex: point.pointIndex,
      });
    });
    graph.on("plotly_legendclick", (event) =>
      legendClick(event.data, event.curveNumber, this.#events.onLegendClick),
    );
    graph.on("plotly_legenddoubleclick", (event) =>
      legendClick(event.data, event.curveNumber, this.#events.onLegendDoubleClick),
    );
    graph.on("plotly_relayout", (event) => {
      const range = xRangeFromRelayout(event);
      if (range !== null) this.#events.onXRangeChange?.(range);
    });
    if (typeof ResizeObserver !== "undefined") {
      this.#resizeObserver = new ResizeObserver(() => {
        // Resizes join the draw queue, so none runs on a chart that destroy() has purged in
        // the meantime (plotly's relayout then fails on the missing layout: "reading
        // '_guiEditing'"). A chart taken out of the page (its workspace closed) is not
        // resized: plotly rejects that with "Resize must be passed a displayed plot div".
        this.#queue = this.#queue.then(async () => {
          if (!this.#live(graph)) return;
          try {
            await (plotly.Plots as Plots).resize(graph);
            if (this.#live(graph)) await this.#refitTitle(graph, plotly);
          } catch {
            // A chart hidden while the resize waited its turn (display: none) is refused; it
            // is resized again when it shows. The queue stays usable for the next draw.
          }
        });
      });
      this.#resizeObserver.observe(this.#root);
    }
  }

  /** Whether `graph` is still drawn on the page (not destroyed, purged or detached). */
  #live(graph: PlotlyHTMLElement): boolean {
    const drawn = (graph as unknown as { _fullLayout?: unknown })._fullLayout !== undefined;
    return !this.#destroyed && graph.isConnected && drawn;
  }

  /**
   * Saves the chart as it is shown (zoom, hidden groups) as a PNG file at `scale` times its
   * on-screen resolution, for print.
   */
  async downloadImage(fileName: string, scale = 2): Promise<void> {
    await this.#queue;
    if (this.#graph === null) throw new Error("the chart has not been drawn yet");
    const plotly = await loadPlotly();
    const url = await plotly.toImage(this.#graph, {
      format: "png",
      width: null,
      height: null,
      scale,
    });
    const link = document.createElement("a");
    link.href = url;
    link.download = fileName.endsWith(".png") ? fileName : `${fileName}.png`;
    link.rel = "noopener";
    document.body.append(link);
    link.click();
    link.remove();
  }

  /** Releases plotly's listeners and DOM; the chart cannot be drawn again. */
  destroy(): void {
    this.#destroyed = true;
    this.#resizeObserver?.disconnect();
    const root = this.#root;
    void this.#queue.then(async () => {
      (await loadPlotly()).purge(root);
    });
  }
}
