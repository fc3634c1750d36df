// The workspace's forms as the analyst typed them (strings), their conversion into the body of
// POST /coaxial/design-map, and the placing of every error — the form's own and the server's —
// under the input it concerns. Errors are keyed by the request's field path ("base.a1",
// "delta_a_range", "n_a", "candidates[2].delta_c"), the path the server's problem+json names.

import type {
  Candidate,
  CoaxialInputs,
  DesignMapJobParams,
  DesignMapRequest,
  Metric,
  Preset,
} from "./coaxial-api";
import { MAX_CANDIDATES, MAX_LABEL_LENGTH, parseDecimal } from "./candidates-csv";

/** Inputs of the coaxial system, by request field name (SI units, see SYSTEM_FIELDS). */
export const SYSTEM_FIELDS = [
  { key: "a1", label: "A₁, body 1 at t = 0", unit: "kg·m²", positive: true },
  { key: "c1", label: "C₁, body 1 at t = 0", unit: "kg·m²", positive: true },
  { key: "a2", label: "A₂, body 2", unit: "kg·m²", positive: true },
  { key: "c2", label: "C₂, body 2", unit: "kg·m²", positive: true },
  { key: "burn_time_s", label: "Burn time T", unit: "s", positive: true },
  { key: "sigma0_rad_s", label: "σ₀, spin of body 1", unit: "rad/s", positive: false },
  { key: "r0_rad_s", label: "r₀, axial rate of body 2", unit: "rad/s", positive: false },
  { key: "gamma0_rad", label: "γ₀", unit: "rad", positive: false },
  { key: "psi0_rad", label: "ψ₀", unit: "rad", positive: false },
  { key: "s0_rad", label: "s₀, initial phase", unit: "rad", positive: false },
  { key: "m_delta_n_m", label: "Internal torque M_δ", unit: "N·m", positive: false },
] as const;

export type SystemField = (typeof SYSTEM_FIELDS)[number]["key"];

/** How the initial transverse motion is given: as a rate (the paper's reading) or as G(0). */
export type TransverseMode = "transverse_rate_rad_s" | "g0";

/** Direction of a transverse rate w: (p₂, q₂)(0) = ±w·(sin s₀, cos s₀); G(0) has its own sign. */
export type TransverseSign = 1 | -1;

/** Mass and centre-of-mass offset of (2.12), linear over the burn; off: (2.15). */
export interface CentreOfMassDraft {
  readonly enabled: boolean;
  readonly massInitial: string;
  readonly massFinal: string;
  readonly rhoFinal: string;
}

export interface SystemDraft {
  readonly values: Readonly<Record<SystemField, string>>;
  readonly transverseMode: TransverseMode;
  readonly transverse: string;
  readonly transverseSign: TransverseSign;
  readonly centreOfMass: CentreOfMassDraft;
}

/** The offset's fields, by request field name under `base.centre_of_mass`. */
export const CENTRE_OF_MASS_FIELDS = [
  { key: "mass_initial_kg", draft: "massInitial", label: "m₀, mass at ignition", unit: "kg" },
  { key: "mass_final_kg", draft: "massFinal", label: "m_f, mass at burn-out", unit: "kg" },
  { key: "rho_c_final_m", draft: "rhoFinal", label: "ρ_C(T), offset at burn-out", unit: "m" },
] as const;

export interface MapDraft {
  readonly deltaALo: string;
  readonly deltaAHi: string;
  readonly deltaCLo: string;
  readonly deltaCHi: string;
  readonly nA: string;
  readonly nC: string;
  readonly metric: Metric;
}

/** One editable row of the candidate table; `id` keeps the row's identity while editing. */
export interface CandidateRow {
  readonly id: number;
  readonly label: string;
  readonly deltaA: string;
  readonly deltaC: string;
}

export type FieldErrors = Readonly<Record<string, string>>;

/** Samples of every θ(t) curve over the burn. */
export const CURVE_SAMPLES = 501;

/** Cells of one synchronous map; the server refuses larger ones (`max_sync_cells`): jobs. */
export const MAX_SYNC_CELLS = 64 * 64;
/** Cells of one design-map job (2^20). */
export const MAX_JOB_CELLS = 1 << 20;

export const METRICS: readonly { readonly value: Metric; readonly label: string }[] = [
  { value: "mean_theta2", label: "⟨θ²⟩, θ² averaged over the burn (rad²)" },
  { value: "final_theta", label: "θ(T), at the end of the burn (rad)" },
  { value: "max_theta", label: "max θ over the burn (rad)" },
];

function text(value: number | null | undefined): string {
  return typeof value === "number" && Number.isFinite(value) ? String(value) : "";
}

/** The forms filled with the paper's example. */
export function draftsFromPreset(preset: Preset): {
  system: SystemDraft;
  map: MapDraft;
  candidates: CandidateRow[];
} {
  const inputs = preset.inputs;
  const values = Object.fromEntries(
    SYSTEM_FIELDS.map(({ key }) => [key, text(inputs[key])]),
  ) as Record<SystemField, string>;
  const byRate = inputs.g0 === null || inputs.g0 === undefined;
  return {
    system: {
      values,
      transverseMode: byRate ? "transverse_rate_rad_s" : "g0",
      transverse: byRate ? text(inputs.transverse_rate_rad_s) : text(inputs.g0),
      transverseSign: inputs.transverse_rate_sign === -1 ? -1 : 1,
      centreOfMass: {
        enabled: inputs.centre_of_mass !== null && inputs.centre_of_mass !== undefined,
        // Illustrative values for a motor of the example's size (the paper gives none).
        massInitial: text(inputs.centre_of_mass?.mass_initial_kg ?? 60),
        massFinal: text(inputs.centre_of_mass?.mass_final_kg ?? 40),
        rhoFinal: text(inputs.centre_of_mass?.rho_c_final_m ?? 0),
      },
    },
    map: {
      deltaALo: text(preset.delta_a_range[0]),
      deltaAHi: text(preset.delta_a_range[1]),
      deltaCLo: text(preset.delta_c_range[0]),
      deltaCHi: text(preset.delta_c_range[1]),
      nA: String(preset.n_a),
      nC: String(preset.n_c),
      metric: preset.metric,
    },
    candidates: rowsFromCandidates(preset.candidates),
  };
}

let nextRowId = 1;

/** Table rows for candidates (each with a fresh row id). */
export function rowsFromCandidates(candidates: readonly Candidate[]): CandidateRow[] {
  return candidates.map((c) => ({
    id: nextRowId++,
    label: c.label,
    deltaA: String(c.delta_a),
    deltaC: String(c.delta_c),
  }));
}

/** An empty row with a label not yet used in `rows`. */
export function newRow(rows: readonly CandidateRow[]): CandidateRow {
  const used = new Set(rows.map((row) => row.label));
  let n = rows.length + 1;
  while (used.has(`P${n}`)) n += 1;
  return { id: nextRowId++, label: `P${n}`, deltaA: "", deltaC: "" };
}

export type ParsedRequest =
  | { readonly ok: true; readonly request: DesignMapRequest }
  | { readonly ok: false; readonly errors: FieldErrors };

/**
 * The design-map body for the forms, or a message for every input that is not a number of the
 * right kind. Physical limits (final inertias, ranges against A₁ and C₁) are the server's to
 * check: its answer names the field, and {@link errorKey} places it.
 */
export function parseDesignMapRequest(
  system: SystemDraft,
  map: MapDraft,
  rows: readonly CandidateRow[],
): ParsedRequest {
  const errors: Record<string, string> = {};
  const number = (key: string, raw: string, what: string, positive = false): number => {
    const value = parseDecimal(raw);
    if (value === null) errors[key] ??= `${what} must be a number`;
    else if (positive && value <= 0) errors[key] ??= `${what} must be greater than 0`;
    return value ?? Number.NaN;
  };
  const count = (key: string, raw: string, what: string): number => {
    const value = parseDecimal(raw);
    if (value === null || !Number.isInteger(value) || value < 2) {
      errors[key] = `${what} must be a whole number ≥ 2`;
      return Number.NaN;
    }
    return value;
  };

  const value = (key: SystemField): number => {
    const field = SYSTEM_FIELDS.find((f) => f.key === key);
    return number(`base.${key}`, system.values[key], field?.label ?? key, field?.positive);
  };
  const transverseKey = `base.${system.transverseMode}`;
  const transverse = number(
    transverseKey,
    system.transverse,
    system.transverseMode === "g0" ? "G(0)" : "The transverse rate",
  );
  if (system.transverseMode === "transverse_rate_rad_s" && transverse < 0) {
    errors[transverseKey] = "The transverse rate must not be negative";
  }
  const byRate = system.transverseMode === "transverse_rate_rad_s";
  const com = system.centreOfMass;
  const centreOfMass = com.enabled
    ? {
        mass_initial_kg: number(
          "base.centre_of_mass.mass_initial_kg",
          com.massInitial,
          "The initial mass",
          true,
        ),
        mass_final_kg: number(
          "base.centre_of_mass.mass_final_kg",
          com.massFinal,
          "The final mass",
          true,
        ),
        rho_c_final_m: number("base.centre_of_mass.rho_c_final_m", com.rhoFinal, "ρ_C(T)"),
      }
    : null;
  const base: CoaxialInputs = {
    a1: value("a1"),
    a2: value("a2"),
    c1: value("c1"),
    c2: value("c2"),
    // The map sets the design point of every cell itself.
    delta_a: 0,
    delta_c: 0,
    burn_time_s: value("burn_time_s"),
    sigma0_rad_s: value("sigma0_rad_s"),
    r0_rad_s: value("r0_rad_s"),
    gamma0_rad: value("gamma0_rad"),
    psi0_rad: value("psi0_rad"),
    transverse_rate_rad_s: byRate ? transverse : null,
    transverse_rate_sign: byRate ? system.transverseSign : 1,
    g0: byRate ? null : transverse,
    s0_rad: value("s0_rad"),
    phi0_rad: 0,
    delta0_rad: 0,
    m_delta_n_m: value("m_delta_n_m"),
    centre_of_mass: centreOfMass,
  };

  const range = (key: string, lo: string, hi: string, what: string): [number, number] => {
    const a = number(key, lo, `${what} from`);
    const b = number(key, hi, `${what} to`);
    if (Number.isFinite(a) && Number.isFinite(b) && !(a < b)) {
      errors[key] = `${what}: the lower end must be below the upper end`;
    }
    return [a, b];
  };
  const deltaARange = range("delta_a_range", map.deltaALo, map.deltaAHi, "Δ_A");
  const deltaCRange = range("delta_c_range", map.deltaCLo, map.deltaCHi, "Δ_C");
  const nA = count("n_a", map.nA, "Cells along Δ_A");
  const nC = count("n_c", map.nC, "Cells along Δ_C");
  // Above MAX_SYNC_CELLS the server refuses the synchronous map and the map runs as a job.
  if (Number.isFinite(nA) && Number.isFinite(nC) && nA * nC > MAX_JOB_CELLS) {
    errors[nA >= nC ? "n_a" : "n_c"] =
      `${nA} × ${nC} = ${nA * nC} cells: at most ${MAX_JOB_CELLS} (1024 × 1024), even as a job`;
  }

  if (rows.length > MAX_CANDIDATES) {
    errors["candidates"] = `At most ${MAX_CANDIDATES} candidates`;
  }
  const seen = new Set<string>();
  const candidates: Candidate[] = rows.map((row, i) => {
    const label = row.label.trim();
    const at = `candidates[${i}]`;
    if (label === "") errors[`${at}.label`] = "Give the point a label";
    else if (label.length > MAX_LABEL_LENGTH) {
      errors[`${at}.label`] = `At most ${MAX_LABEL_LENGTH} characters`;
    } else if (seen.has(label)) errors[`${at}.label`] = "This label is used twice";
    seen.add(label);
    return {
      label,
      delta_a: number(`${at}.delta_a`, row.deltaA, "Δ_A"),
      delta_c: number(`${at}.delta_c`, row.deltaC, "Δ_C"),
    };
  });

  if (Object.keys(errors).length > 0) return { ok: false, errors };
  return {
    ok: true,
    request: {
      base,
      delta_a_range: deltaARange,
      delta_c_range: deltaCRange,
      n_a: nA,
      n_c: nC,
      metric: map.metric,
      candidates,
      curve_labels: [],
      curve_samples: CURVE_SAMPLES,
    },
  };
}

/**
 * The key under which a server `field` is shown: list indices of the ranges fold into the
 * range (`delta_a_range[1]` → `delta_a_range`), either way of giving the transverse motion
 * names the one input that holds it.
 */
export function errorKey(field: string | null, mode: TransverseMode): string | null {
  if (field === null || field === "") return null;
  let key = field.replace(/^body\./, "").replace(/^(delta_[ac]_range)\[\d+\]$/, "$1");
  if (key === "base.transverse_rate_rad_s" || key === "base.g0") key = `base.${mode}`;
  return key;
}

/**
 * Cells per chunk of a design-map job: about 40 progress steps, each between 256 and 4096 cells
 * (smaller chunks pay more per-chunk overhead, larger ones report progress too rarely).
 */
export function cellsPerChunk(cells: number): number {
  return Math.min(4096, Math.max(256, Math.ceil(cells / 40)));
}

/** The `params` of a design-map job for the synchronous body `request` (its curves left out). */
export function designMapJobParams(request: DesignMapRequest): DesignMapJobParams {
  const { curve_labels: _labels, curve_samples: _samples, ...params } = request;
  return { ...params, cells_per_chunk: cellsPerChunk(request.n_a * request.n_c) };
}

/** The synchronous body of the map a design-map job computed, from its `inputs`. */
export function requestOfJobInputs(inputs: DesignMapJobParams): DesignMapRequest {
  const { cells_per_chunk: _chunk, ...params } = inputs;
  return { ...params, curve_labels: [], curve_samples: CURVE_SAMPLES };
}

/**
 * The preset with the parameters of `request` (a stored map's inputs) in place of its own, to
 * fill the forms with what the map was computed for.
 */
export function presetOfRequest(request: DesignMapRequest, preset: Preset): Preset {
  return {
    ...preset,
    inputs: request.base ?? preset.inputs,
    delta_a_range: request.delta_a_range,
    delta_c_range: request.delta_c_range,
    n_a: request.n_a,
    n_c: request.n_c,
    metric: request.metric,
    candidates: request.candidates ?? preset.candidates,
  };
}
