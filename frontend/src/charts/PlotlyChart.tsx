import { useEffect, useRef, useState } from "preact/hooks";

import type { Figure } from "./figure";
import { Chart, type PlotEvents, type PlotView } from "./plot";

interface PlotlyChartProps {
  readonly figure: Figure;
  readonly view: PlotView;
  readonly events?: PlotEvents;
  readonly testId: string;
  /** Accessible name of the chart region. */
  readonly label: string;
  /** Receives the chart while it is mounted (for image export); null after unmount. */
  readonly chartRef?: { current: Chart | null };
}

type DrawState = "drawing" | "drawn" | "failed";

/** A server-built figure drawn by plotly; `data-state` tells tests and styles when it is drawn. */
export function PlotlyChart(props: PlotlyChartProps) {
  const { figure, view, events = {}, testId, label, chartRef } = props;
  const root = useRef<HTMLDivElement>(null);
  const chart = useRef<Chart | null>(null);
  const [state, setState] = useState<DrawState>("drawing");
  const [failure, setFailure] = useState<string>("");

  useEffect(() => {
    const element = root.current;
    if (element === null) return undefined;
    const instance = new Chart(element);
    chart.current = instance;
    if (chartRef) chartRef.current = instance;
    return () => {
      instance.destroy();
      chart.current = null;
      if (chartRef) chartRef.current = null;
    };
    // The ref object is the caller's and lives as long as the chart.
  }, []);

  chart.current?.setEvents(events);

  const { revision, hiddenGroups, xRange, imageName } = view;
  useEffect(() => {
    const instance = chart.current;
    if (instance === null) return;
    let current = true;
    setState("drawing");
    instance.setEvents(events);
    instance.draw(figure, { revision, hiddenGroups, xRange, imageName }).then(
      () => {
        if (current) setState("drawn");
      },
      (error: unknown) => {
        if (!current) return;
        setFailure(error instanceof Error ? error.message : String(error));
        setState("failed");
      },
    );
    return () => {
      current = false;
    };
    // `events` is refreshed on every render above; it does not call for a redraw.
  }, [figure, revision, hiddenGroups, xRange, imageName]);

  return (
    <div class="chart" role="figure" aria-label={label}>
      <div ref={root} class="chart-canvas" data-testid={testId} data-state={state} />
      {state === "failed" && (
        <p class="chart-failure" role="alert">
          The chart could not be drawn: {failure}
        </p>
      )}
    </div>
  );
}
