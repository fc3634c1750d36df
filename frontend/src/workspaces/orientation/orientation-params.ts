// The parameter panel of the Orientation regime workspace: what the analyst typed (strings), the
// paper's preset, and the request bodies of the orientation routes. Only the form is checked
// here (numbers, simple ranges); the physics — a unit damper axis, the existence of the conical
// precession, the synchronous limit — is the server's, whose 422 names the field to mark.

import type {
  ApplicabilityRequest,
  DecayLawRequest,
  Damper,
  Preset,
  SimulationRequest,
} from "./orientation-api";
import { parseDecimal } from "../../format/decimal-input";

export type DamperType = "flywheel" | "fluid";
export type Law = "exact-average" | "closed-form";
/** The fluid damper in the full equations (its whole tensor R) or in an averaged law. */
export type FluidModel = "full" | "averaged";

/** The six entries of the cavity tensor R/A, in the order of the request. */
export const TENSOR_FIELDS = ["r11", "r22", "r33", "r12", "r13", "r23"] as const;
export type TensorField = (typeof TENSOR_FIELDS)[number];

export interface ParamsDraft {
  readonly lambda: string;
  readonly omega0: string;
  readonly damperType: DamperType;
  readonly jOverA: string;
  readonly kappa1: string;
  readonly kappa2: string;
  readonly axis1: string;
  readonly axis2: string;
  readonly axis3: string;
  readonly r22r33: string;
  readonly fluidModel: FluidModel;
  readonly r11: string;
  readonly r22: string;
  readonly r33: string;
  readonly r12: string;
  readonly r13: string;
  readonly r23: string;
  /** M_c/A of a constant moment about Ox₁, deg/s per day (empty or 0: none). */
  readonly momentConstant: string;
  /** k/A of the dissipative moment −kω₁, 1/day (empty or 0: none). */
  readonly momentLinear: string;
  readonly omegaInitial: string;
  readonly duration: string;
  /** The averaged law drawn for the fluid damper when it is not simulated. */
  readonly law: Law;
  readonly rtol: string;
  readonly nPoints: string;
}

export type ParamField = Exclude<keyof ParamsDraft, "damperType" | "law" | "fluidModel">;

/** Form messages by field; `axis` covers the three components of the damper axis, `tensor`
 * the six entries of R/A, `moment` the external moment as a whole. */
export type ParamErrors = Partial<
  Record<ParamField | "axis" | "tensor" | "moment" | "damperType", string>
>;

/** The paper's cavity as a tensor: R₂₂ = R₃₃ = half the preset's (R₂₂ + R₃₃)/A, the rest 0. */
function presetTensor(r22r33: number) {
  const half = text(Number((r22r33 / 2).toPrecision(6)));
  return { r11: "0", r22: half, r33: half, r12: "0", r13: "0", r23: "0" };
}

function text(value: number): string {
  return String(value);
}

/** The paper's values (§4) before the server's preset has arrived. */
export const FALLBACK_DRAFT: ParamsDraft = {
  lambda: "0.056",
  omega0: "0.067",
  damperType: "flywheel",
  jOverA: "0.043",
  kappa1: "0.02",
  kappa2: "0",
  axis1: "0",
  axis2: "1",
  axis3: "0",
  r22r33: "2.0211",
  fluidModel: "full",
  ...presetTensor(2.0211),
  momentConstant: "0",
  momentLinear: "0",
  omegaInitial: "0.45",
  duration: "10",
  law: "exact-average",
  rtol: "1e-10",
  nPoints: "2001",
};

/** The form filled with the server's preset (`GET /api/v1/orientation/preset`). */
export function draftFromPreset(preset: Preset): ParamsDraft {
  const [n1, n2, n3] = preset.damper.axis;
  const r22r33 = preset.fluid_damper.r22_plus_r33_over_a ?? 0;
  return {
    lambda: text(preset.lambda),
    omega0: text(preset.omega0_deg_s),
    damperType: "flywheel",
    jOverA: text(preset.damper.j_over_a),
    kappa1: text(preset.damper.kappa1_per_s),
    kappa2: text(preset.damper.kappa2_per_s2),
    axis1: text(n1 ?? 0),
    axis2: text(n2 ?? 0),
    axis3: text(n3 ?? 0),
    r22r33: text(Number(r22r33.toPrecision(6))),
    fluidModel: "full",
    ...presetTensor(r22r33),
    momentConstant: "0",
    momentLinear: "0",
    omegaInitial: text(preset.omega_initial_deg_s),
    duration: text(preset.duration_days),
    law: "exact-average",
    rtol: text(preset.rtol),
    nPoints: text(preset.n_points),
  };
}

/** The request field of each form field, to place the server's `field` errors. */
type FormField = ParamField | "axis" | "tensor" | "moment" | "damperType";

const REQUEST_FIELD: Readonly<Record<string, FormField>> = {
  lambda: "lambda",
  omega0_deg_s: "omega0",
  "damper.j_over_a": "jOverA",
  "damper.kappa1_per_s": "kappa1",
  "damper.kappa2_per_s2": "kappa2",
  "damper.axis": "axis",
  "damper.r22_plus_r33_over_a": "r22r33",
  "damper.r_over_a_s": "tensor",
  external_moment: "moment",
  "external_moment.constant_deg_s_per_day": "momentConstant",
  "external_moment.linear_per_day": "momentLinear",
  "damper.type": "damperType",
  damper: "damperType",
  omega_initial_deg_s: "omegaInitial",
  duration_days: "duration",
  rtol: "rtol",
  n_points: "nPoints",
};

/**
 * The form field a server `field` member refers to, if any. Validation errors inside the damper
 * name its type as well (`damper.flywheel.kappa1_per_s`); that tag is not a field of the form.
 */
export function paramFieldOf(requestField: string | null): FormField | null {
  if (requestField === null) return null;
  const name = requestField
    .replace(/^body\./, "")
    .replace(/^damper\.(flywheel|fluid)\./, "damper.")
    .replace(/\[\d+\]$/, "");
  return REQUEST_FIELD[name] ?? null;
}

interface Range {
  readonly min?: number;
  readonly minExclusive?: boolean;
  readonly max?: number;
  readonly maxExclusive?: boolean;
  readonly integer?: boolean;
}

class Collector {
  readonly errors: ParamErrors = {};

  number(field: ParamField, raw: string, what: string, range: Range = {}): number {
    const value = parseDecimal(raw);
    const fail = (message: string): number => {
      this.errors[field] ??= message;
      return Number.NaN;
    };
    if (value === null) return fail(`${what} must be a number`);
    if (range.integer && !Number.isInteger(value)) return fail(`${what} must be a whole number`);
    const { min, max } = range;
    if (min !== undefined && (range.minExclusive ? value <= min : value < min)) {
      return fail(`${what} must be ${range.minExclusive ? "greater than" : "at least"} ${min}`);
    }
    if (max !== undefined && (range.maxExclusive ? value >= max : value > max)) {
      return fail(`${what} must be ${range.maxExclusive ? "less than" : "at most"} ${max}`);
    }
    return value;
  }

  get ok(): boolean {
    return Object.keys(this.errors).length === 0;
  }
}

export type Parsed<T> =
  { readonly ok: true; readonly request: T } | { readonly ok: false; readonly errors: ParamErrors };

function satellite(c: Collector, draft: ParamsDraft) {
  return {
    lambda: c.number("lambda", draft.lambda, "λ", {
      min: 0,
      minExclusive: true,
      max: 1,
      maxExclusive: true,
    }),
    omega0_deg_s: c.number("omega0", draft.omega0, "ω₀", { min: 0, minExclusive: true }),
  };
}

/** Whether the form runs the full equations (the flywheel, or the fluid cavity's tensor). */
export function simulates(draft: ParamsDraft): boolean {
  return draft.damperType === "flywheel" || draft.fluidModel === "full";
}

function damper(c: Collector, draft: ParamsDraft): Damper {
  if (draft.damperType === "fluid") {
    if (draft.fluidModel === "full") {
      const entries = TENSOR_FIELDS.map((field, i) =>
        c.number(field, draft[field], `R/A entry ${i + 1}`),
      );
      return { type: "fluid", r_over_a_s: entries };
    }
    return {
      type: "fluid",
      r22_plus_r33_over_a: c.number("r22r33", draft.r22r33, "(R₂₂ + R₃₃)/A", { min: 0 }),
    };
  }
  return {
    type: "flywheel",
    j_over_a: c.number("jOverA", draft.jOverA, "J/A", { min: 0, max: 1, maxExclusive: true }),
    kappa1_per_s: c.number("kappa1", draft.kappa1, "κ₁", { min: 0 }),
    kappa2_per_s2: c.number("kappa2", draft.kappa2, "κ₂", { min: 0 }),
    axis: [
      c.number("axis1", draft.axis1, "n₁"),
      c.number("axis2", draft.axis2, "n₂"),
      c.number("axis3", draft.axis3, "n₃"),
    ],
  };
}

/** The external moment of the form, or nothing when both parts are empty or 0. */
function externalMoment(c: Collector, draft: ParamsDraft) {
  const blank = (raw: string) => raw.trim() === "" || parseDecimal(raw) === 0;
  if (blank(draft.momentConstant) && blank(draft.momentLinear)) return {};
  const constant = draft.momentConstant.trim() === "" ? "0" : draft.momentConstant;
  const linear = draft.momentLinear.trim() === "" ? "0" : draft.momentLinear;
  return {
    external_moment: {
      constant_deg_s_per_day: c.number("momentConstant", constant, "M_c/A"),
      linear_per_day: c.number("momentLinear", linear, "k/A", { min: 0 }),
    },
  };
}

function run(c: Collector, draft: ParamsDraft) {
  return {
    ...satellite(c, draft),
    damper: damper(c, draft),
    ...externalMoment(c, draft),
    omega_initial_deg_s: c.number("omegaInitial", draft.omegaInitial, "Ω(0)"),
    duration_days: c.number("duration", draft.duration, "Duration", {
      min: 0,
      minExclusive: true,
    }),
    n_points: c.number("nPoints", draft.nPoints, "Points", { min: 2, integer: true }),
  };
}

/** The body of `POST /orientation/simulate` (either damper), or the message of every field. */
export function simulationRequest(draft: ParamsDraft): Parsed<SimulationRequest> {
  const c = new Collector();
  const body = run(c, draft);
  const rtol = c.number("rtol", draft.rtol, "rtol", { min: 0, minExclusive: true, max: 1e-3 });
  if (!c.ok) return { ok: false, errors: c.errors };
  return {
    ok: true,
    request: { ...body, rtol, gamma0_deg: 0, epsilon_b_over_c: 0 },
  };
}

/** The body of `POST /orientation/decay-law`, or the message of every field. */
export function decayLawRequest(draft: ParamsDraft): Parsed<DecayLawRequest> {
  const c = new Collector();
  const body = run(c, draft);
  if (!c.ok) return { ok: false, errors: c.errors };
  return { ok: true, request: { ...body, law: draft.law } };
}

/** The body of `POST /orientation/applicability` (β₀(Ω) before any run). */
export function applicabilityRequest(draft: ParamsDraft): Parsed<ApplicabilityRequest> {
  const c = new Collector();
  const body = satellite(c, draft);
  if (!c.ok) return { ok: false, errors: c.errors };
  return { ok: true, request: { ...body, cos2_min: 0.99, l_max: 8 } };
}

/**
 * The form that gives `request` (a stored analysis's inputs), on top of `base` for the fields
 * the request does not hold (the other damper's constants, rtol of a decay law).
 */
export function draftFromRequest(
  request: SimulationRequest | DecayLawRequest,
  base: ParamsDraft,
): ParamsDraft {
  const common = {
    ...base,
    lambda: text(request.lambda),
    omega0: text(request.omega0_deg_s),
    omegaInitial: text(request.omega_initial_deg_s),
    duration: text(request.duration_days),
    nPoints: text(request.n_points),
    law: "law" in request ? request.law : base.law,
    rtol: "rtol" in request ? text(request.rtol) : base.rtol,
  };
  const moment = "external_moment" in request ? request.external_moment : undefined;
  return {
    ...common,
    momentConstant: moment ? text(moment.constant_deg_s_per_day) : base.momentConstant,
    momentLinear: moment ? text(moment.linear_per_day) : base.momentLinear,
    ...damperDraft(request.damper),
  };
}

/** The damper fields of the form that give `damper`. */
export function damperDraft(damper: Damper): Partial<ParamsDraft> {
  if (damper.type === "fluid") {
    const entries = damper.r_over_a_s;
    if (entries) {
      // A request with the tensor ran the full equations; its trace is the averaged law's.
      const [r11, r22, r33, r12, r13, r23] = entries.map((entry) => text(entry));
      return {
        damperType: "fluid",
        fluidModel: "full",
        r22r33: text((entries[1] ?? 0) + (entries[2] ?? 0)),
        r11: r11 ?? "0",
        r22: r22 ?? "0",
        r33: r33 ?? "0",
        r12: r12 ?? "0",
        r13: r13 ?? "0",
        r23: r23 ?? "0",
      };
    }
    return {
      damperType: "fluid",
      fluidModel: "averaged",
      r22r33: text(damper.r22_plus_r33_over_a ?? 0),
    };
  }
  const [n1, n2, n3] = damper.axis;
  return {
    damperType: "flywheel",
    jOverA: text(damper.j_over_a),
    kappa1: text(damper.kappa1_per_s),
    kappa2: text(damper.kappa2_per_s2),
    axis1: text(n1 ?? 0),
    axis2: text(n2 ?? 0),
    axis3: text(n3 ?? 0),
  };
}
