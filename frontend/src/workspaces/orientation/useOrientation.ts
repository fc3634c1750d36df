// State and actions of the Orientation regime workspace: the parameter form (filled from the
// server's preset), β₀(Ω) of the current λ and ω₀, the shown result — a full simulation for the
// flywheel damper, an averaged law for the fluid one — with the server's figures, the linked x
// range of the time charts, and the exports.

import { useCallback, useEffect, useRef, useState } from "preact/hooks";

import { ApiError, api } from "../../api/client";
import { spinDecayHash } from "../../app/routing";
import { downloadText } from "../../browser/download";
import { type Figure, type XRange, parseFigure } from "../../charts/figure";
import {
  type DecayLaw,
  type DecayLawRequest,
  type Simulation,
  type SimulationRequest,
  orientationApi,
} from "./orientation-api";
import {
  FALLBACK_DRAFT,
  type ParamErrors,
  type ParamsDraft,
  applicabilityRequest,
  decayLawRequest,
  draftFromPreset,
  paramFieldOf,
  simulationRequest,
} from "./orientation-params";
import {
  decayLawToCsv,
  exportBaseName,
  runName,
  simulatedLog,
  simulationToCsv,
} from "./series-export";
import { detailForField } from "../../api/field-labels";

export interface SimulationFigures {
  readonly omega: Figure;
  readonly orientationError: Figure;
  readonly residuals: Figure;
  readonly beta0: Figure;
}

export type Shown =
  | {
      readonly kind: "simulation";
      readonly request: SimulationRequest;
      readonly result: Simulation;
      readonly figures: SimulationFigures;
    }
  | {
      readonly kind: "decay-law";
      readonly request: DecayLawRequest;
      readonly result: DecayLaw;
      readonly figures: { readonly decay: Figure; readonly beta0: Figure };
    };

export type Busy = "preset" | "run" | "report" | "send" | null;

function asApiError(error: unknown): ApiError {
  if (error instanceof ApiError) return error;
  const detail = error instanceof Error ? error.message : String(error);
  return new ApiError({ status: 0, title: "Unexpected error", detail });
}

/** The named figures of an answer, each checked to have the shape of a plotly figure. */
function figureSet<K extends string>(
  raw: Readonly<Record<string, unknown>> | null | undefined,
  names: readonly K[],
): Record<K, Figure> {
  if (!raw) throw new TypeError("the answer carries no figures");
  const out = {} as Record<K, Figure>;
  for (const name of names) out[name] = parseFigure(raw[name], `figures.${name}`);
  return out;
}

export function useOrientation() {
  const [draft, setDraftState] = useState<ParamsDraft>(FALLBACK_DRAFT);
  // The latest draft, also before the next render: a click on Run that lands between an
  // input event and the re-render it schedules must submit what was typed, not the last
  // rendered value.
  const latestDraft = useRef<ParamsDraft>(FALLBACK_DRAFT);
  // Set once the analyst edits the form: a preset that arrives later must not overwrite it.
  const edited = useRef(false);
  const setDraft = useCallback((next: ParamsDraft) => {
    latestDraft.current = next;
    setDraftState(next);
  }, []);
  const [presetDraft, setPresetDraft] = useState<ParamsDraft>(FALLBACK_DRAFT);
  const [presetNotes, setPresetNotes] = useState<string | null>(null);
  const [fieldErrors, setFieldErrors] = useState<ParamErrors>({});
  const [error, setError] = useState<ApiError | null>(null);
  const [actionError, setActionError] = useState<ApiError | null>(null);
  const [busy, setBusy] = useState<Busy>("preset");
  const [shown, setShown] = useState<Shown | null>(null);
  const [beta0, setBeta0] = useState<Figure | null>(null);
  // What the applicability answer says about the domain (that it is empty), before any run.
  const [domainWarnings, setDomainWarnings] = useState<readonly string[]>([]);
  const [xRange, setXRange] = useState<XRange | null>(null);
  // Answers to an earlier run are dropped once a newer one has started.
  const generation = useRef(0);

  const fail = useCallback((raw: unknown) => {
    const apiError = asApiError(raw);
    const field = paramFieldOf(apiError.field);
    if (field !== null)
      setFieldErrors({
        [field]: detailForField(apiError.detail, apiError.field) || apiError.title,
      });
    setError(apiError);
  }, []);

  const drawDomain = useCallback(
    async (formDraft: ParamsDraft, token: number) => {
      const parsed = applicabilityRequest(formDraft);
      if (!parsed.ok) return;
      try {
        const answer = await orientationApi.applicability(parsed.request);
        if (token !== generation.current) return;
        setBeta0(figureSet(answer.figures, ["beta0"]).beta0);
        setDomainWarnings(answer.warnings);
      } catch (raw) {
        if (token === generation.current) fail(raw);
      }
    },
    [fail],
  );

  const show = useCallback(
    async (token: number, compute: () => Promise<Shown>) => {
      setFieldErrors({});
      setError(null);
      setActionError(null);
      setBusy("run");
      try {
        const next = await compute();
        if (token !== generation.current) return;
        setShown(next);
        setBeta0(next.figures.beta0);
        setDomainWarnings(next.result.applicability.warnings);
        setXRange(null);
      } catch (raw) {
        if (token === generation.current) fail(raw);
      } finally {
        if (token === generation.current) setBusy(null);
      }
    },
    [fail],
  );

  const run = useCallback(
    async (formDraft: ParamsDraft) => {
      const token = ++generation.current;
      if (formDraft.damperType === "flywheel") {
        const parsed = simulationRequest(formDraft);
        if (!parsed.ok) {
          setFieldErrors(parsed.errors);
          return;
        }
        const request = parsed.request;
        await show(token, async () => {
          const result = await orientationApi.simulate(request);
          const f = figureSet(result.figures, ["omega", "orientation_error", "residuals", "beta0"]);
          const figures: SimulationFigures = {
            omega: f.omega,
            orientationError: f.orientation_error,
            residuals: f.residuals,
            beta0: f.beta0,
          };
          return { kind: "simulation", request, result, figures };
        });
      } else {
        const parsed = decayLawRequest(formDraft);
        if (!parsed.ok) {
          setFieldErrors(parsed.errors);
          return;
        }
        const request = parsed.request;
        await show(token, async () => {
          const result = await orientationApi.decayLaw(request);
          const figures = figureSet(result.figures, ["decay", "beta0"]);
          return { kind: "decay-law", request, result, figures };
        });
      }
    },
    [show],
  );

  useEffect(() => {
    const token = ++generation.current;
    orientationApi.preset().then(
      async (preset) => {
        if (token !== generation.current) return;
        const filled = draftFromPreset(preset);
        if (!edited.current) setDraft(filled);
        setPresetDraft(filled);
        setPresetNotes(preset.notes);
        setBusy(null);
        await drawDomain(edited.current ? latestDraft.current : filled, token);
      },
      (raw: unknown) => {
        if (token !== generation.current) return;
        setBusy(null);
        fail(raw);
        void drawDomain(FALLBACK_DRAFT, token);
      },
    );
  }, [drawDomain, fail, setDraft]);

  const updateDraft = useCallback(
    (patch: Partial<ParamsDraft>) => {
      edited.current = true;
      setDraft({ ...latestDraft.current, ...patch });
    },
    [setDraft],
  );

  const resetToPreset = useCallback(() => {
    setDraft(presetDraft);
    setFieldErrors({});
    setError(null);
  }, [presetDraft, setDraft]);

  const exportCsv = useCallback(() => {
    if (shown === null) return;
    const csv =
      shown.kind === "simulation" ? simulationToCsv(shown.result) : decayLawToCsv(shown.result);
    downloadText(`${exportBaseName(shown.request)}.csv`, "text/csv", csv);
  }, [shown]);

  const downloadReport = useCallback(async () => {
    if (shown === null) return;
    setBusy("report");
    setActionError(null);
    try {
      const kind = shown.kind === "simulation" ? "simulate" : "decay-law";
      const html = await orientationApi.report(kind, shown.request);
      downloadText(`${exportBaseName(shown.request)}-report.html`, "text/html", html);
    } catch (raw) {
      setActionError(asApiError(raw));
    } finally {
      setBusy(null);
    }
  }, [shown]);

  /** Stores the simulated ω₁ as a dataset and opens it in the Spin decay workspace. */
  const sendToSpinDecay = useCallback(async () => {
    if (shown?.kind !== "simulation") return;
    setBusy("send");
    setActionError(null);
    try {
      const log = simulatedLog(shown.result, shown.request);
      const file = new Blob([log], { type: "application/json" });
      const dataset = await api.uploadDataset(file, `${exportBaseName(shown.request)}.json`, {
        name: runName(shown.request),
      });
      window.location.hash = spinDecayHash(dataset.id);
    } catch (raw) {
      setActionError(asApiError(raw));
      setBusy(null);
    }
  }, [shown]);

  return {
    draft,
    presetNotes,
    fieldErrors,
    error,
    actionError,
    busy,
    shown,
    beta0,
    domainWarnings,
    xRange,
    setXRange,
    updateDraft,
    resetToPreset,
    run: () => void run(latestDraft.current),
    exportCsv,
    downloadReport: () => void downloadReport(),
    sendToSpinDecay: () => void sendToSpinDecay(),
    dismissError: () => setError(null),
    dismissActionError: () => setActionError(null),
  };
}

export type OrientationState = ReturnType<typeof useOrientation>;
