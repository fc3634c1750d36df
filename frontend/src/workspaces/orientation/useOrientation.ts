// State and actions of the Orientation regime workspace: the parameter form (filled from the
// server's preset), β₀(Ω) of the current λ and ω₀, the shown result — a full simulation for the
// flywheel damper, an averaged law for the fluid one — with the server's figures, the linked x
// range of the time charts, and the exports.

import { useCallback, useEffect, useRef, useState } from "preact/hooks";

import { ApiError } from "../../api/client";
import { datasetsApi } from "../../api/datasets-api";
import { type AnalysisKind, analysesApi } from "../../api/analyses-api";
import { orientationHash, orientationRoute, replaceHash, spinDecayHash } from "../../app/routing";
import { downloadText } from "../../browser/download";
import { type Figure, type XRange, parseFigure } from "../../charts/figure";
import {
  type DecayLaw,
  type DecayLawRequest,
  type Damper,
  type Simulation,
  type SimulationRequest,
  orientationApi,
} from "./orientation-api";
import {
  FALLBACK_DRAFT,
  type ParamErrors,
  type Parsed,
  type ParamsDraft,
  applicabilityRequest,
  damperDraft,
  decayLawRequest,
  draftFromPreset,
  draftFromRequest,
  paramFieldOf,
  simulates,
  simulationRequest,
} from "./orientation-params";
import {
  decayLawToCsv,
  exportBaseName,
  runName,
  simulatedLog,
  simulationToCsv,
} from "./series-export";
import { asApiError, fieldErrorOf } from "../../app/api-error";

export interface SimulationFigures {
  readonly omega: Figure;
  readonly orientationError: Figure;
  readonly residuals: Figure;
  readonly beta0: Figure;
  /** The full equations beside (2.8) across the resonances (null: the run stays above them). */
  readonly acrossResonance: Figure | null;
}

export type Shown = (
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
    }
) & {
  /** The stored analysis this is (null: computed for a viewer, who cannot store). */
  readonly analysisId: string | null;
};

type FigureMap = Readonly<Record<string, unknown>> | null | undefined;

function simulationShown(
  request: SimulationRequest,
  result: Simulation,
  raw: FigureMap,
  analysisId: string | null,
): Shown {
  const f = figureSet(raw, ["omega", "orientation_error", "residuals", "beta0"]);
  // Only a run that starts below the largest resonance, or reaches it, has this one.
  const across = result.across_resonance
    ? figureSet(raw, ["across_resonance"]).across_resonance
    : null;
  const figures: SimulationFigures = {
    omega: f.omega,
    orientationError: f.orientation_error,
    residuals: f.residuals,
    beta0: f.beta0,
    acrossResonance: across,
  };
  return { kind: "simulation", request, result, figures, analysisId };
}

function decayLawShown(
  request: DecayLawRequest,
  result: DecayLaw,
  raw: FigureMap,
  analysisId: string | null,
): Shown {
  const figures = figureSet(raw, ["decay", "beta0"]);
  return { kind: "decay-law", request, result, figures, analysisId };
}

/** One kind of result of the form: its request, the route computing it, what is shown of it. */
interface Computation<Q, R> {
  /** The stored analysis's kind, when an analyst computes it. */
  readonly kind: AnalysisKind;
  readonly parse: (draft: ParamsDraft) => Parsed<Q>;
  /** The synchronous route, for a viewer (who cannot store). */
  readonly compute: (request: Q) => Promise<R>;
  readonly shown: (request: Q, result: R, raw: FigureMap, analysisId: string | null) => Shown;
}

const SIMULATION: Computation<SimulationRequest, Simulation> = {
  kind: "orientation-simulation",
  parse: simulationRequest,
  compute: (request) => orientationApi.simulate(request),
  shown: simulationShown,
};

const DECAY_LAW: Computation<DecayLawRequest, DecayLaw> = {
  kind: "decay-law",
  parse: decayLawRequest,
  compute: (request) => orientationApi.decayLaw(request),
  shown: decayLawShown,
};

export type Busy = "preset" | "run" | "report" | "send" | null;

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

/**
 * The workspace's state. With `canStore` (an analyst) every result is computed as a stored
 * analysis, so that the address names it (`#/orientation/<analysis>`) and can be shared.
 */
export function useOrientation(canStore: boolean) {
  const storing = useRef(canStore);
  storing.current = canStore;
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
    const named = fieldErrorOf(apiError, paramFieldOf);
    if (named !== null) setFieldErrors(named);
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
    async <
      Q extends SimulationRequest | DecayLawRequest,
      R extends { readonly figures?: FigureMap },
    >(
      computation: Computation<Q, R>,
      formDraft: ParamsDraft,
    ) => {
      const token = ++generation.current;
      const parsed = computation.parse(formDraft);
      if (!parsed.ok) {
        setFieldErrors(parsed.errors);
        return;
      }
      const request = parsed.request;
      await show(token, async () => {
        if (!storing.current) {
          const result = await computation.compute(request);
          return computation.shown(request, result, result.figures, null);
        }
        const stored = await analysesApi.create(computation.kind, runName(request), request);
        return computation.shown(request, stored.result as R, stored.figures, stored.id);
      });
    },
    [show],
  );

  // The analysis on screen, for the hashchange listener.
  const shownId = useRef<string | null>(null);

  /** Shows the stored analysis `id`, its inputs in the form. */
  const open = useCallback(
    async (id: string) => {
      const token = ++generation.current;
      // The stored inputs are what the analyst last chose: a preset arriving later keeps them.
      edited.current = true;
      await show(token, async () => {
        const stored = await analysesApi.get(id);
        if (stored.kind === "orientation-simulation") {
          const request = stored.inputs as unknown as SimulationRequest;
          setDraft(draftFromRequest(request, latestDraft.current));
          return simulationShown(request, stored.result as Simulation, stored.figures, stored.id);
        }
        if (stored.kind === "decay-law") {
          const request = stored.inputs as unknown as DecayLawRequest;
          setDraft(draftFromRequest(request, latestDraft.current));
          return decayLawShown(request, stored.result as DecayLaw, stored.figures, stored.id);
        }
        throw new ApiError({
          status: 0,
          title: "Not an orientation result",
          detail: `Analysis ${id} is a ${stored.kind}; it is shown in Design space.`,
        });
      });
    },
    [setDraft, show],
  );

  useEffect(() => {
    const route = orientationRoute(window.location.hash);
    const token = generation.current;
    if (route.view === "analysis") void open(route.analysis);
    orientationApi.preset().then(
      async (preset) => {
        const filled = draftFromPreset(preset);
        if (!edited.current) setDraft(filled);
        setPresetDraft(filled);
        setPresetNotes(preset.notes);
        setBusy((previous) => (previous === "preset" ? null : previous));
        // The domain of the form, unless a result (which draws its own) came meanwhile.
        if (token === generation.current) await drawDomain(latestDraft.current, token);
      },
      (raw: unknown) => {
        setBusy((previous) => (previous === "preset" ? null : previous));
        if (token !== generation.current) return;
        fail(raw);
        void drawDomain(FALLBACK_DRAFT, token);
      },
    );
    // A link pasted into the address bar of the open workspace shows its analysis too.
    const onHash = () => {
      const next = orientationRoute(window.location.hash);
      if (next.view === "analysis" && next.analysis !== shownId.current) void open(next.analysis);
    };
    window.addEventListener("hashchange", onHash);
    return () => window.removeEventListener("hashchange", onHash);
  }, [drawDomain, fail, open, setDraft]);

  // The address names the stored result on screen (a viewer's results have no address).
  useEffect(() => {
    shownId.current = shown?.analysisId ?? null;
    if (shown === null) return;
    const route = orientationRoute(window.location.hash);
    if (shown.analysisId !== null)
      replaceHash(orientationHash({ view: "analysis", analysis: shown.analysisId }));
    else if (route.view === "analysis") replaceHash(orientationHash({ view: "form" }));
  }, [shown]);

  /** Puts `damper` (and the satellite it was identified for) into the form, to simulate. */
  const fillDamper = useCallback(
    (
      damper: Damper,
      satellite: {
        readonly lambda: number;
        readonly omega0_deg_s: number;
        readonly omega_initial_deg_s: number;
        readonly duration_days: number;
      },
    ) => {
      edited.current = true;
      setFieldErrors({});
      setDraft({
        ...latestDraft.current,
        ...damperDraft(damper),
        lambda: String(satellite.lambda),
        omega0: String(satellite.omega0_deg_s),
        omegaInitial: String(satellite.omega_initial_deg_s),
        duration: String(satellite.duration_days),
      });
    },
    [setDraft],
  );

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
      const fileName = `${exportBaseName(shown.request)}.json`;
      const dataset = await datasetsApi.uploadDataset(file, fileName, {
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
    run: () => {
      const formDraft = latestDraft.current;
      void (simulates(formDraft) ? run(SIMULATION, formDraft) : run(DECAY_LAW, formDraft));
    },
    fillDamper,
    exportCsv,
    downloadReport: () => void downloadReport(),
    sendToSpinDecay: () => void sendToSpinDecay(),
    dismissError: () => setError(null),
    dismissActionError: () => setActionError(null),
  };
}

export type OrientationState = ReturnType<typeof useOrientation>;
