// How the API's field names read on the page. A problem names the field it is about
// (`duration_days`, `params.base.a1`); the analyst reads the label of the form field instead
// ("Duration (days)"), and a message shown next to its field does not repeat the name.

/** Labels of the request fields the dashboard sends, by the last part of the field path. */
export const FIELD_LABELS: Readonly<Record<string, string>> = {
  lambda: "λ = A/C",
  lam: "λ = A/C",
  omega0_deg_s: "Orbital rate ω₀ (deg/s)",
  omega_initial_deg_s: "Initial spin rate Ω(0) (deg/s)",
  duration_days: "Duration (days)",
  n_points: "Output points",
  rtol: "Relative tolerance",
  j_over_a: "ε = J/A",
  kappa1_per_s: "κ₁ (1/s)",
  kappa2_per_s2: "κ₂ (1/s²)",
  axis: "Flywheel axis n",
  r22_plus_r33_over_a: "(R₂₂ + R₃₃)/A (s)",
  r_over_a_s: "Cavity tensor R/A (s)",
  constant_deg_s_per_day: "Constant moment M_c/A (deg/s per day)",
  linear_per_day: "Dissipative moment k/A (1/day)",
  external_moment: "External moment",
  a1: "A₁ (kg·m²)",
  a2: "A₂ (kg·m²)",
  c1: "C₁ (kg·m²)",
  c2: "C₂ (kg·m²)",
  delta_a: "Δ_A (kg·m²)",
  delta_c: "Δ_C (kg·m²)",
  delta_a_range: "Δ_A range (kg·m²)",
  delta_c_range: "Δ_C range (kg·m²)",
  n_a: "Cells along Δ_A",
  n_c: "Cells along Δ_C",
  burn_time_s: "Burn time T (s)",
  sigma0_rad_s: "σ₀ (rad/s)",
  r0_rad_s: "r₀ (rad/s)",
  gamma0_rad: "γ(0) (rad)",
  psi0_rad: "ψ(0) (rad)",
  transverse_rate_rad_s: "Transverse rate (rad/s)",
  s0_rad: "s₀ (rad)",
  sigma_deg_s: "Measurement σ (deg/s)",
  threshold_deg_s: "Re-spin threshold (deg/s)",
  n_samples: "Samples",
  seed: "Seed",
  dispersions: "Dispersions",
  scale: "Scale",
  dataset_ids: "Datasets",
  name: "Name",
};

const INDEX = /\[\d+\]$/;

/** The label of an API field path (`inputs.duration_days` → "Duration (days)"), or the path. */
export function fieldLabel(field: string): string {
  const last = field.split(".").pop()?.replace(INDEX, "") ?? field;
  return FIELD_LABELS[last] ?? field;
}

function prefixOf(detail: string, field: string): number {
  // The server writes "<field>: <reason>"; the field may be given with or without its prefix
  // ("inputs.", "params.").
  const colon = detail.indexOf(": ");
  if (colon <= 0) return -1;
  const head = detail.slice(0, colon);
  return head === field || field.endsWith(`.${head}`) || head.endsWith(`.${field}`) ? colon : -1;
}

/** A problem's detail shown next to its own field: without the field name in front. */
export function detailForField(detail: string, field: string | null): string {
  if (field === null) return detail;
  const colon = prefixOf(detail, field);
  if (colon < 0) return detail;
  const rest = detail.slice(colon + 2);
  // Latin letters only: an upper-case ω₁ would be Ω₁, another quantity.
  return /^[a-z]/.test(rest) ? rest.charAt(0).toUpperCase() + rest.slice(1) : rest;
}

/** A problem's detail shown on its own: the field's label in front instead of its name. */
export function detailWithLabel(detail: string, field: string | null): string {
  if (field === null) return detail;
  const colon = prefixOf(detail, field);
  if (colon < 0) return detail;
  return `${fieldLabel(field)}: ${detail.slice(colon + 2)}`;
}
