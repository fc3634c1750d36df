// State and actions of the Design space workspace: the forms (filled with the paper's example),
// the computed map with its server figure, the points whose θ(t) curves are shown, and the
// curves with theirs. A click on a candidate marker or a map cell adds a point; the curves are
// fetched again whenever the set of points changes, for the parameters the map was computed
// with.

import { useCallback, useEffect, useMemo, useRef, useState } from "preact/hooks";

import { analysesApi } from "../../api/analyses-api";
import { ApiError } from "../../api/client";
import {
  type DesignSpaceRoute,
  designSpaceHash,
  designSpaceRoute,
  replaceHash,
} from "../../app/routing";
import { type Figure, parseFigure } from "../../charts/figure";
import type { PlotPoint } from "../../charts/plot";
import { formatSignificant } from "../../format/numbers";
import { submitTrackedJob } from "../../job-tracking/submit";
import { trackedJobs } from "../../job-tracking/tracked-jobs";
import { useTrackedJobs } from "../../job-tracking/useJob";
import { parseCandidatesCsv } from "./candidates-csv";
import {
  type CurvePoint,
  type CurvesResult,
  type DesignMapRequest,
  type DesignMapResult,
  type Preset,
  coaxialApi,
} from "./coaxial-api";
import {
  CURVE_SAMPLES,
  type CandidateRow,
  type FieldErrors,
  type MapDraft,
  MAX_SYNC_CELLS,
  type SystemDraft,
  designMapJobParams,
  draftsFromPreset,
  errorKey,
  newRow,
  parseDesignMapRequest,
  presetOfRequest,
  rowsFromCandidates,
} from "./design-form";
import { asApiError, fieldErrorOf } from "../../app/api-error";

/** θ(t) curves shown at once (besides the constant-inertia reference). */
export const MAX_CURVES = 8;

export interface ShownMap {
  readonly request: DesignMapRequest;
  readonly result: DesignMapResult;
  readonly figure: Figure;
  /** Identity of this computation, for chart revisions. */
  readonly revision: string;
  /** The address of the map: a stored analysis, or the job that made it (null: not stored). */
  readonly address: DesignSpaceRoute | null;
}

export interface ShownCurves {
  readonly result: CurvesResult;
  readonly figure: Figure;
  /** The per-period envelope of θ(t) of the same curves, when the server sent it. */
  readonly envelope: Figure | null;
}

type Loadable<T> =
  | { readonly state: "idle" }
  | { readonly state: "loading" }
  | { readonly state: "ready"; readonly value: T }
  | { readonly state: "failed"; readonly error: ApiError };

/** The map's state: computing, refused as too large for one answer (offered as a job), failed. */
export type MapStatus =
  | Loadable<null>
  | {
      readonly state: "refused";
      readonly error: ApiError;
      readonly request: DesignMapRequest;
      readonly submitting: boolean;
    };

/** The registry id of the workspace, as the origin of the jobs it submits. */
export const JOB_ORIGIN = "design-space";

function isAbort(error: unknown): boolean {
  return error instanceof DOMException && error.name === "AbortError";
}

/** The label of a point picked from a map cell. */
export function cellLabel(deltaA: number, deltaC: number): string {
  return `cell Δ_A ${formatSignificant(deltaA, 3)}, Δ_C ${formatSignificant(deltaC, 3)}`;
}

/** `points` with `point` added (the oldest dropped past MAX_CURVES), or removed if present. */
export function togglePoint(points: readonly CurvePoint[], point: CurvePoint): CurvePoint[] {
  if (points.some((p) => p.label === point.label)) {
    return points.filter((p) => p.label !== point.label);
  }
  return [...points, point].slice(-MAX_CURVES);
}

/** The point a click on the map figure picks: a candidate marker or a heatmap cell. */
export function pointOfClick(click: PlotPoint, result: DesignMapResult): CurvePoint | null {
  const role = click.meta?.["role"];
  if (role === "candidate") {
    const label = click.meta?.["label"];
    const candidate = result.candidates.find((c) => c.label === label);
    if (candidate === undefined) return null;
    return {
      label: candidate.label,
      delta_a: candidate.delta_a,
      delta_c: candidate.delta_c,
      rank: candidate.rank,
    };
  }
  if (role === "map" && typeof click.x === "number" && typeof click.y === "number") {
    // The heatmap's x is Δ_C and its y Δ_A.
    return { label: cellLabel(click.y, click.x), delta_a: click.y, delta_c: click.x, rank: null };
  }
  return null;
}

/**
 * The workspace's state. With `canStore` (an analyst) a map is computed as a stored analysis,
 * so that the address names it (`#/design-space/<analysis>`); a job's map is addressed by the
 * job (`#/design-space/job/<job>`).
 */
export function useDesignSpace(canStore: boolean) {
  const storing = useRef(canStore);
  storing.current = canStore;
  // The job the address names, shown as the workspace's own map job is.
  const [routeJobId, setRouteJobId] = useState<string | null>(null);
  const jobRequest = useRef<DesignMapRequest | null>(null);
  const [preset, setPreset] = useState<Loadable<Preset>>({ state: "loading" });
  const [system, setSystem] = useState<SystemDraft | null>(null);
  const [mapDraft, setMapDraft] = useState<MapDraft | null>(null);
  const [rows, setRows] = useState<readonly CandidateRow[]>([]);
  const [errors, setErrors] = useState<FieldErrors>({});
  const [importErrors, setImportErrors] = useState<readonly string[]>([]);
  const [map, setMap] = useState<ShownMap | null>(null);
  const [mapStatus, setMapStatus] = useState<MapStatus>({ state: "idle" });
  // The newest map job this browser submitted from here, found again after a reload.
  const mapJobs = useTrackedJobs(JOB_ORIGIN);
  const mapJobId = mapJobs[0]?.id ?? null;
  const [points, setPoints] = useState<readonly CurvePoint[]>([]);
  const [curves, setCurves] = useState<Loadable<ShownCurves>>({ state: "idle" });
  const computation = useRef(0);

  /** Shows `shown` as the current map, with no θ(t) points chosen on it yet. */
  const showMap = useCallback((shown: ShownMap) => {
    setMap(shown);
    setPoints([]);
    setMapStatus({ state: "idle" });
  }, []);

  const applyPreset = useCallback((value: Preset) => {
    const drafts = draftsFromPreset(value);
    setSystem(drafts.system);
    setMapDraft(drafts.map);
    setRows(drafts.candidates);
    setErrors({});
    setImportErrors([]);
  }, []);

  /** Shows the stored map `id`, with the forms filled with its parameters. */
  const openAnalysis = useCallback(
    async (id: string, base: Preset, signal: AbortSignal) => {
      const token = ++computation.current;
      setMapStatus({ state: "loading" });
      try {
        const stored = await analysesApi.get(id, signal);
        if (token !== computation.current) return;
        if (stored.kind !== "design-map") {
          throw new ApiError({
            status: 0,
            title: "Not a design map",
            detail: `Analysis ${id} is a ${stored.kind}; it is not shown in Design space.`,
          });
        }
        const request = stored.inputs as unknown as DesignMapRequest;
        applyPreset(presetOfRequest(request, base));
        const figure = parseFigure(stored.figures?.["map"], "figures.map");
        const result = stored.result as unknown as DesignMapResult;
        showMap({
          request,
          result,
          figure,
          revision: `analysis-${id}`,
          address: { view: "analysis", analysis: id },
        });
      } catch (error) {
        if (!isAbort(error) && token === computation.current)
          setMapStatus({ state: "failed", error: asApiError(error) });
      }
    },
    [applyPreset, showMap],
  );

  useEffect(() => {
    const controller = new AbortController();
    const route = designSpaceRoute(window.location.hash);
    if (route.view === "job") setRouteJobId(route.job);
    coaxialApi.getPreset(controller.signal).then(
      (value) => {
        setPreset({ state: "ready", value });
        applyPreset(jobRequest.current ? presetOfRequest(jobRequest.current, value) : value);
        if (route.view === "analysis") void openAnalysis(route.analysis, value, controller.signal);
      },
      (error: unknown) => {
        if (!isAbort(error)) setPreset({ state: "failed", error: asApiError(error) });
      },
    );
    return () => controller.abort();
  }, [applyPreset, openAnalysis]);

  // The address says which stored map is on screen; a map not stored has none.
  useEffect(() => {
    if (map?.address) replaceHash(designSpaceHash(map.address));
    else if (map !== null) replaceHash(designSpaceHash({ view: "form" }));
  }, [map]);

  const resetToPreset = useCallback(() => {
    if (preset.state === "ready") applyPreset(preset.value);
  }, [preset, applyPreset]);

  const computeMap = useCallback(async () => {
    if (system === null || mapDraft === null) return;
    const parsed = parseDesignMapRequest(system, mapDraft, rows);
    if (!parsed.ok) {
      setErrors(parsed.errors);
      return;
    }
    setErrors({});
    const token = ++computation.current;
    const { request } = parsed;
    if (request.n_a * request.n_c > MAX_SYNC_CELLS) {
      // The server answers larger maps only as jobs: submit one at once (its first chunk is
      // small, so progress and a time left show within seconds) instead of being refused.
      setMapStatus({ state: "loading" });
      try {
        await submitTrackedJob(
          { kind: "design-map", params: designMapJobParams(request) },
          { origin: JOB_ORIGIN, label: `Design map ${request.n_a} × ${request.n_c}` },
        );
        if (token === computation.current) setMapStatus({ state: "idle" });
      } catch (error) {
        if (token === computation.current)
          setMapStatus({ state: "failed", error: asApiError(error) });
      }
      return;
    }
    setMapStatus({ state: "loading" });
    try {
      let result: DesignMapResult;
      let figures: Readonly<Record<string, unknown>> | null | undefined;
      let address: DesignSpaceRoute | null = null;
      if (storing.current) {
        const name = `Design map ${request.n_a} × ${request.n_c}`;
        const stored = await analysesApi.create("design-map", name, request);
        result = stored.result as unknown as DesignMapResult;
        figures = stored.figures;
        address = { view: "analysis", analysis: stored.id };
      } else {
        result = await coaxialApi.computeDesignMap(parsed.request);
        figures = result.figures;
      }
      if (token !== computation.current) return;
      const figure = parseFigure(figures?.["map"], "figures.map");
      showMap({ request: parsed.request, result, figure, revision: `map-${token}`, address });
    } catch (error) {
      if (token !== computation.current) return;
      const apiError = asApiError(error);
      if (apiError.limit === "max_sync_cells") {
        setMapStatus({
          state: "refused",
          error: apiError,
          request: parsed.request,
          submitting: false,
        });
        return;
      }
      const named = fieldErrorOf(apiError, (field) => errorKey(field, system.transverseMode));
      if (named !== null) setErrors(named);
      setMapStatus({ state: "failed", error: apiError });
    }
  }, [system, mapDraft, rows, showMap]);

  /** Submit the refused map as a design-map job; its progress and result show from mapJobId. */
  const runAsJob = useCallback(async () => {
    if (mapStatus.state !== "refused" || mapStatus.submitting) return;
    const { request } = mapStatus;
    setMapStatus({ ...mapStatus, submitting: true });
    try {
      await submitTrackedJob(
        { kind: "design-map", params: designMapJobParams(request) },
        { origin: JOB_ORIGIN, label: `Design map ${request.n_a} × ${request.n_c}` },
      );
      setMapStatus({ state: "idle" });
    } catch (error) {
      setMapStatus({ state: "failed", error: asApiError(error) });
    }
  }, [mapStatus]);

  /** Show the map a job computed, drawn with the figure the server built for it. */
  const showJobMap = useCallback(
    (jobId: string, request: DesignMapRequest, result: DesignMapResult, figure: Figure) => {
      ++computation.current;
      // The forms show what the job computed, as they do for a stored map (or will, once the
      // preset they are filled from has arrived).
      jobRequest.current = request;
      if (preset.state === "ready") applyPreset(presetOfRequest(request, preset.value));
      showMap({
        request,
        result,
        figure,
        revision: `job-${jobId}`,
        address: { view: "job", job: jobId },
      });
    },
    [preset, applyPreset, showMap],
  );

  const dismissMapJob = useCallback(() => {
    if (routeJobId !== null) {
      setRouteJobId(null);
      return;
    }
    if (mapJobId !== null) trackedJobs.forget(mapJobId);
  }, [mapJobId, routeJobId]);

  // The curves follow the set of points, for the parameters of the map on screen.
  useEffect(() => {
    if (map === null || points.length === 0) {
      setCurves({ state: "idle" });
      return undefined;
    }
    const controller = new AbortController();
    setCurves((previous) => (previous.state === "ready" ? previous : { state: "loading" }));
    coaxialApi
      .computeCurves(
        {
          base: map.request.base,
          candidates: [...points],
          n_samples: CURVE_SAMPLES,
          include_reference: true,
        },
        controller.signal,
      )
      .then(
        (result) => {
          const figure = parseFigure(result.figures?.["theta"], "figures.theta");
          const sent = result.figures?.["theta_envelope"];
          const envelope = sent === undefined ? null : parseFigure(sent, "figures.theta_envelope");
          setCurves({ state: "ready", value: { result, figure, envelope } });
        },
        (error: unknown) => {
          if (!isAbort(error)) setCurves({ state: "failed", error: asApiError(error) });
        },
      );
    return () => controller.abort();
  }, [map, points]);

  const togglePointOf = useCallback((point: CurvePoint) => {
    setPoints((previous) => togglePoint(previous, point));
  }, []);

  const onMapClick = useCallback(
    (click: PlotPoint) => {
      if (map === null) return;
      const point = pointOfClick(click, map.result);
      if (point !== null) togglePointOf(point);
    },
    [map, togglePointOf],
  );

  const toggleCandidate = useCallback(
    (label: string) => {
      const candidate = map?.result.candidates.find((c) => c.label === label);
      if (candidate === undefined) return;
      togglePointOf({
        label: candidate.label,
        delta_a: candidate.delta_a,
        delta_c: candidate.delta_c,
        rank: candidate.rank,
      });
    },
    [map, togglePointOf],
  );

  const removePoint = useCallback((label: string) => {
    setPoints((previous) => previous.filter((p) => p.label !== label));
  }, []);

  const updateRow = useCallback((id: number, patch: Partial<Omit<CandidateRow, "id">>) => {
    setRows((previous) => previous.map((row) => (row.id === id ? { ...row, ...patch } : row)));
  }, []);

  const addRow = useCallback(() => setRows((previous) => [...previous, newRow(previous)]), []);

  const removeRow = useCallback((id: number) => {
    setRows((previous) => previous.filter((row) => row.id !== id));
  }, []);

  /** Read a candidates CSV into the list: in place of the rows, or after them. */
  const importCandidates = useCallback(async (file: File, mode: ImportMode) => {
    const parsed = parseCandidatesCsv(await file.text());
    if (!parsed.ok) {
      setImportErrors(parsed.errors.map((e) => `${file.name}: ${e}`));
      return;
    }
    setImportErrors([]);
    const imported = rowsFromCandidates(parsed.candidates);
    setRows((previous) => (mode === "append" ? [...previous, ...imported] : imported));
  }, []);

  // The map and its ranking were computed for the candidates of its request: once the list
  // differs (an import, an edit, a row added or removed), they are out of date until recomputed.
  const candidatesChanged = useMemo(() => {
    if (map === null || system === null || mapDraft === null) return false;
    const parsed = parseDesignMapRequest(system, mapDraft, rows);
    if (!parsed.ok) return true;
    return JSON.stringify(parsed.request.candidates) !== JSON.stringify(map.request.candidates);
  }, [map, system, mapDraft, rows]);

  const updateSystem = useCallback((patch: Partial<SystemDraft>) => {
    setSystem((previous) => (previous === null ? previous : { ...previous, ...patch }));
  }, []);

  const updateMapDraft = useCallback((patch: Partial<MapDraft>) => {
    setMapDraft((previous) => (previous === null ? previous : { ...previous, ...patch }));
  }, []);

  /** The body of the shown map's report: its request, with the chosen candidates' curves. */
  const reportRequest = useCallback((): DesignMapRequest | null => {
    if (map === null) return null;
    const labels = new Set(map.result.candidates.map((c) => c.label));
    const chosen = points.filter((p) => labels.has(p.label)).map((p) => p.label);
    return { ...map.request, curve_labels: chosen };
  }, [map, points]);

  return {
    preset,
    system,
    mapDraft,
    rows,
    errors,
    importErrors,
    map,
    mapStatus,
    points,
    curves,
    computeMap,
    // The job the address names comes first: it is what the link was sent to show.
    mapJobId: routeJobId ?? mapJobId,
    runAsJob,
    showJobMap,
    dismissMapJob,
    resetToPreset,
    onMapClick,
    toggleCandidate,
    removePoint,
    clearPoints: () => setPoints([]),
    updateSystem,
    updateMapDraft,
    updateRow,
    addRow,
    removeRow,
    importCandidates,
    candidatesChanged,
    dismissImportErrors: () => setImportErrors([]),
    reportRequest,
  };
}

export type DesignSpaceState = ReturnType<typeof useDesignSpace>;

/** How an imported candidates CSV joins the list. */
export type ImportMode = "replace" | "append";
