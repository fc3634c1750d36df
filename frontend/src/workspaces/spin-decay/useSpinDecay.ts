// State and actions of the Spin decay workspace: the stored datasets, the selected one, its
// shown fit with the server's figures, the fit-options form, and the chart view state shared
// by the decay and residuals charts (hidden intervals, linked x range).

import { useCallback, useEffect, useRef, useState } from "preact/hooks";

import { ApiError } from "../../api/client";
import type { DatasetSummary, UploadOptions } from "../../api/datasets-api";
import { replaceHash, spinDecayHash, spinDecayRoute } from "../../app/routing";
import { type Figure, type XRange, parseFigure } from "../../charts/figure";
import {
  DEFAULT_DRAFT,
  type FieldErrors,
  type FitOptionsDraft,
  draftFieldOf,
  draftFromOptions,
  parseFitOptions,
} from "./fit-options";
import { type ExcludedPoint, exclusionsOf, toggledExclusion } from "./outliers";
import { type Fit, spinDecayApi } from "./spin-decay-api";
import { asApiError, fieldErrorOf } from "../../app/api-error";

export interface FitFigures {
  readonly decay: Figure;
  readonly residuals: Figure;
  /** The log on absolute dates; only for a log whose intervals have dates. */
  readonly calendar: Figure | null;
}

export interface ShownFit {
  readonly fit: Fit;
  readonly figures: FitFigures | null;
  readonly figuresError: string | null;
}

export interface UploadFailure {
  readonly fileName: string;
  readonly error: ApiError;
}

export type Busy = "upload" | "example" | "fit" | "delete" | "load" | null;

type Loadable = "loading" | "ready" | "failed";

function parseFigures(raw: Readonly<Record<string, unknown>>): FitFigures {
  return {
    decay: parseFigure(raw["decay"], "figures.decay"),
    residuals: parseFigure(raw["residuals"], "figures.residuals"),
    calendar:
      raw["calendar"] === undefined ? null : parseFigure(raw["calendar"], "figures.calendar"),
  };
}

function latest(fits: readonly Fit[]): Fit | undefined {
  return [...fits].sort((a, b) => a.created_at.localeCompare(b.created_at)).at(-1);
}

export function useSpinDecay() {
  const [datasets, setDatasets] = useState<readonly DatasetSummary[]>([]);
  const [datasetsState, setDatasetsState] = useState<Loadable>("loading");
  const [datasetsError, setDatasetsError] = useState<ApiError | null>(null);
  const [selectedId, setSelectedId] = useState<string | null>(null);
  const [fits, setFits] = useState<readonly Fit[]>([]);
  const [shown, setShown] = useState<ShownFit | null>(null);
  const [resultsError, setResultsError] = useState<ApiError | null>(null);
  const [uploadFailures, setUploadFailures] = useState<readonly UploadFailure[]>([]);
  const [busy, setBusy] = useState<Busy>(null);
  const [draft, setDraft] = useState<FitOptionsDraft>(DEFAULT_DRAFT);
  const [fieldErrors, setFieldErrors] = useState<FieldErrors>({});
  const [hiddenGroups, setHiddenGroups] = useState<ReadonlySet<string>>(new Set());
  const [xRange, setXRange] = useState<XRange | null>(null);
  const [highlighted, setHighlighted] = useState<string | null>(null);

  // Answers that arrive after the analyst selected another dataset are dropped.
  const selection = useRef(0);
  const draftRef = useRef(draft);
  draftRef.current = draft;

  const refreshDatasets = useCallback(async (): Promise<readonly DatasetSummary[]> => {
    try {
      const list = await spinDecayApi.listDatasets();
      setDatasets(list.items);
      setDatasetsState("ready");
      setDatasetsError(null);
      return list.items;
    } catch (error) {
      setDatasetsState("failed");
      setDatasetsError(asApiError(error));
      return [];
    }
  }, []);

  const show = useCallback(async (fit: Fit, token: number) => {
    setHiddenGroups(new Set());
    setXRange(null);
    setHighlighted(null);
    setShown({ fit, figures: null, figuresError: null });
    try {
      const set = await spinDecayApi.getFitFigures(fit.dataset_id, fit.id);
      if (token !== selection.current) return;
      setShown({ fit, figures: parseFigures(set.figures), figuresError: null });
    } catch (error) {
      if (token !== selection.current) return;
      const message = error instanceof ApiError ? error.message : asApiError(error).detail;
      setShown({ fit, figures: null, figuresError: message });
    }
  }, []);

  const fitWith = useCallback(
    async (datasetId: string, token: number, formDraft: FitOptionsDraft): Promise<void> => {
      const parsed = parseFitOptions(formDraft);
      if (!parsed.ok) {
        setFieldErrors(parsed.errors);
        return;
      }
      setFieldErrors({});
      setResultsError(null);
      setBusy("fit");
      try {
        const fit = await spinDecayApi.createFit(datasetId, parsed.options);
        if (token !== selection.current) return;
        setFits((previous) => [...previous, fit]);
        await show(fit, token);
      } catch (error) {
        if (token !== selection.current) return;
        const apiError = asApiError(error);
        const named = fieldErrorOf(apiError, draftFieldOf);
        if (named !== null) setFieldErrors(named);
        setResultsError(apiError);
      } finally {
        if (token === selection.current) setBusy(null);
      }
    },
    [show],
  );

  const select = useCallback(
    async (
      datasetId: string,
      options: { readonly refit?: boolean; readonly fit?: string | null } = {},
    ): Promise<void> => {
      const token = ++selection.current;
      setSelectedId(datasetId);
      setShown(null);
      setFits([]);
      setResultsError(null);
      setBusy("load");
      try {
        const stored = options.refit ? [] : (await spinDecayApi.listFits(datasetId)).items;
        if (token !== selection.current) return;
        setFits(stored);
        // A link names the fit to show; without one (or if it is gone) the latest is shown.
        const last = stored.find((candidate) => candidate.id === options.fit) ?? latest(stored);
        if (last !== undefined) {
          setDraft(draftFromOptions(last.options));
          setFieldErrors({});
          await show(last, token);
        } else {
          await fitWith(datasetId, token, draftRef.current);
        }
      } catch (error) {
        if (token === selection.current) setResultsError(asApiError(error));
      } finally {
        if (token === selection.current) setBusy(null);
      }
    },
    [fitWith, show],
  );

  const runFit = useCallback(async () => {
    if (selectedId === null) return;
    await fitWith(selectedId, selection.current, draftRef.current);
  }, [fitWith, selectedId]);

  /**
   * Refits the shown fit's options with `point` excluded (or included again, if it was out):
   * the answer is a new stored fit beside the shown one, which stays as it was.
   */
  const toggleExcluded = useCallback(
    async (point: ExcludedPoint | "all") => {
      if (selectedId === null || shown === null || busy !== null) return;
      const base = draftFromOptions(shown.fit.options);
      const excluded =
        point === "all" ? [] : toggledExclusion(exclusionsOf(shown.fit.options), point);
      const next = { ...base, excluded };
      setDraft(next);
      await fitWith(selectedId, selection.current, next);
    },
    [busy, fitWith, selectedId, shown],
  );

  const showStoredFit = useCallback(
    async (fitId: string) => {
      const fit = fits.find((candidate) => candidate.id === fitId);
      if (fit === undefined) return;
      setDraft(draftFromOptions(fit.options));
      setFieldErrors({});
      await show(fit, selection.current);
    },
    [fits, show],
  );

  const upload = useCallback(
    async (files: readonly File[], options: UploadOptions) => {
      if (files.length === 0) return;
      setBusy("upload");
      setUploadFailures([]);
      const failures: UploadFailure[] = [];
      let lastStored: string | null = null;
      for (const file of files) {
        try {
          // The dataset name field applies to a single file; several files keep their names.
          const perFile = files.length === 1 ? options : { ...options, name: undefined };
          const dataset = await spinDecayApi.uploadDataset(file, file.name, perFile);
          lastStored = dataset.id;
        } catch (error) {
          failures.push({ fileName: file.name, error: asApiError(error) });
        }
      }
      setUploadFailures(failures);
      setBusy(null);
      await refreshDatasets();
      if (lastStored !== null) await select(lastStored, { refit: true });
    },
    [refreshDatasets, select],
  );

  const loadExample = useCallback(async () => {
    setBusy("example");
    setUploadFailures([]);
    try {
      const dataset = await spinDecayApi.createExampleDataset();
      setBusy(null);
      await refreshDatasets();
      await select(dataset.id, { refit: true });
    } catch (error) {
      setBusy(null);
      setUploadFailures([{ fileName: "Salyut-7 example", error: asApiError(error) }]);
    }
  }, [refreshDatasets, select]);

  const remove = useCallback(
    async (datasetId: string) => {
      setBusy("delete");
      try {
        await spinDecayApi.deleteDataset(datasetId);
        if (datasetId === selectedId) {
          selection.current += 1;
          replaceHash(spinDecayHash(null));
          setSelectedId(null);
          setShown(null);
          setFits([]);
          setResultsError(null);
        }
        setDatasetsError(null);
      } catch (error) {
        setDatasetsError(asApiError(error));
      } finally {
        setBusy(null);
        await refreshDatasets();
      }
    },
    [refreshDatasets, selectedId],
  );

  const toggleGroup = useCallback((group: string) => {
    setHiddenGroups((previous) => {
      const next = new Set(previous);
      if (!next.delete(group)) next.add(group);
      return next;
    });
  }, []);

  /** Shows only `group`, or every group again when it already is the only one shown. */
  const isolateGroup = useCallback(
    (group: string) => {
      const groups = shown?.fit.intervals.map((interval) => interval.label) ?? [];
      setHiddenGroups((previous) => {
        const alone = groups.every((label) => (label === group) !== previous.has(label));
        return alone ? new Set() : new Set(groups.filter((label) => label !== group));
      });
    },
    [shown],
  );

  const updateDraft = useCallback((patch: Partial<FitOptionsDraft>) => {
    setDraft((previous) => ({ ...previous, ...patch }));
  }, []);

  const resetDraft = useCallback(() => {
    setDraft(DEFAULT_DRAFT);
    setFieldErrors({});
  }, []);

  useEffect(() => {
    // A link to `#/spin-decay/<dataset>/<fit>` (or the older `#/spin-decay?dataset=ID`) opens
    // with that dataset and fit shown; a link pasted later into the address bar too.
    const open = () => {
      const route = spinDecayRoute(window.location.hash);
      if (route.dataset !== null) void select(route.dataset, { fit: route.fit });
    };
    void refreshDatasets().then(open);
    window.addEventListener("hashchange", open);
    return () => window.removeEventListener("hashchange", open);
  }, [refreshDatasets, select]);

  // The address says what is on screen, so that a reload or a copied link shows it again.
  useEffect(() => {
    if (shown !== null) replaceHash(spinDecayHash(shown.fit.dataset_id, shown.fit.id));
    else if (selectedId === null && spinDecayRoute(window.location.hash).dataset === null)
      replaceHash(spinDecayHash(null));
  }, [shown, selectedId]);

  const selectedDataset = datasets.find((dataset) => dataset.id === selectedId) ?? null;

  return {
    datasets,
    datasetsState,
    datasetsError,
    selectedId,
    selectedDataset,
    fits,
    shown,
    resultsError,
    uploadFailures,
    busy,
    draft,
    fieldErrors,
    hiddenGroups,
    xRange,
    highlighted,
    select,
    runFit,
    showStoredFit,
    toggleExcluded,
    upload,
    loadExample,
    remove,
    toggleGroup,
    isolateGroup,
    setXRange,
    setHighlighted,
    updateDraft,
    resetDraft,
    dismissUploadFailure: (index: number) =>
      setUploadFailures((previous) => previous.filter((_, i) => i !== index)),
    refreshDatasets,
  };
}

export type SpinDecayState = ReturnType<typeof useSpinDecay>;
