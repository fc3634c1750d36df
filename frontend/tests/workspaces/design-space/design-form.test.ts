import { describe, expect, it } from "vitest";

import {
  type CandidateRow,
  cellsPerChunk,
  designMapJobParams,
  draftsFromPreset,
  errorKey,
  newRow,
  parseDesignMapRequest,
  requestOfJobInputs,
} from "../../../src/workspaces/design-space/design-form";
import { preset } from "./fixtures";

function drafts() {
  return draftsFromPreset(preset());
}

describe("draftsFromPreset", () => {
  it("fills the forms with the paper's example", () => {
    const { system, map, candidates } = drafts();
    expect(system.values.a1).toBe("2.5");
    expect(system.values.sigma0_rad_s).toBe("20");
    expect(system.transverseMode).toBe("transverse_rate_rad_s");
    expect(system.transverse).toBe("1.1");
    expect(system.transverseSign).toBe(1);
    expect(map).toMatchObject({ deltaAHi: "1", deltaCHi: "0.3", nA: "64", nC: "64" });
    expect(candidates.map((row) => [row.label, row.deltaA, row.deltaC])).toEqual([
      ["B", "0.2", "0.06"],
      ["E", "0.7", "0.04"],
    ]);
    expect(new Set(candidates.map((row) => row.id)).size).toBe(2);
  });
});

describe("parseDesignMapRequest", () => {
  it("builds the request body of the preset", () => {
    const { system, map, candidates } = drafts();
    const parsed = parseDesignMapRequest(system, map, candidates);
    if (!parsed.ok) throw new Error(JSON.stringify(parsed.errors));
    const { request } = parsed;
    expect(request.base).toMatchObject({ a1: 2.5, c1: 0.9, transverse_rate_rad_s: 1.1, g0: null });
    expect(request.delta_a_range).toEqual([0, 1]);
    expect(request.n_a * request.n_c).toBe(4096);
    expect(request.candidates).toEqual([
      { label: "B", delta_a: 0.2, delta_c: 0.06 },
      { label: "E", delta_a: 0.7, delta_c: 0.04 },
    ]);
  });

  it("sends the sign of the transverse rate the analyst chose, the preset's by default", () => {
    const { system, map } = drafts();
    const byDefault = parseDesignMapRequest(system, map, []);
    expect(byDefault.ok && byDefault.request.base?.transverse_rate_sign).toBe(1);
    const other = parseDesignMapRequest({ ...system, transverseSign: -1 }, map, []);
    expect(other.ok && other.request.base).toMatchObject({
      transverse_rate_rad_s: 1.1,
      transverse_rate_sign: -1,
      g0: null,
    });
    // G(0) carries its own sign: the rate's sign is not sent with it.
    const byG = parseDesignMapRequest(
      { ...system, transverseMode: "g0", transverse: "0.3", transverseSign: -1 },
      map,
      [],
    );
    expect(byG.ok && byG.request.base).toMatchObject({ g0: 0.3, transverse_rate_sign: 1 });
  });

  it("sends the centre of mass of (2.12) only when it is switched on, checking its masses", () => {
    const { system, map } = drafts();
    expect(system.centreOfMass.enabled).toBe(false);
    const off = parseDesignMapRequest(system, map, []);
    expect(off.ok && off.request.base?.centre_of_mass).toBeNull();
    const on = parseDesignMapRequest(
      {
        ...system,
        centreOfMass: { enabled: true, massInitial: "60", massFinal: "40", rhoFinal: "0,15" },
      },
      map,
      [],
    );
    expect(on.ok && on.request.base?.centre_of_mass).toEqual({
      mass_initial_kg: 60,
      mass_final_kg: 40,
      rho_c_final_m: 0.15,
    });
    const bad = parseDesignMapRequest(
      {
        ...system,
        centreOfMass: { enabled: true, massInitial: "0", massFinal: "x", rhoFinal: "0" },
      },
      map,
      [],
    );
    expect(bad.ok).toBe(false);
    if (bad.ok) return;
    expect(Object.keys(bad.errors).sort()).toEqual([
      "base.centre_of_mass.mass_final_kg",
      "base.centre_of_mass.mass_initial_kg",
    ]);
  });

  it("fills the sign from a preset that has the other one", () => {
    const other = preset();
    const { system } = draftsFromPreset({
      ...other,
      inputs: { ...other.inputs, transverse_rate_sign: -1 },
    });
    expect(system.transverseSign).toBe(-1);
  });

  it("sends G(0) instead of the transverse rate when so chosen", () => {
    const { system, map } = drafts();
    const parsed = parseDesignMapRequest(
      { ...system, transverseMode: "g0", transverse: "-0.3" },
      map,
      [],
    );
    expect(parsed.ok && parsed.request.base).toMatchObject({
      g0: -0.3,
      transverse_rate_rad_s: null,
    });
  });

  it("names every field that is not a number of the right kind", () => {
    const { system, map, candidates } = drafts();
    const rows: CandidateRow[] = [
      ...candidates,
      { id: 99, label: "B", deltaA: "x", deltaC: "0.1" },
    ];
    const parsed = parseDesignMapRequest(
      { ...system, values: { ...system.values, a1: "-1", burn_time_s: "" }, transverse: "-2" },
      { ...map, deltaALo: "1", deltaAHi: "0", nA: "2.5", nC: "100" },
      rows,
    );
    expect(parsed.ok).toBe(false);
    if (parsed.ok) return;
    expect(Object.keys(parsed.errors).sort()).toEqual(
      [
        "base.a1",
        "base.burn_time_s",
        "base.transverse_rate_rad_s",
        "candidates[2].delta_a",
        "candidates[2].label",
        "delta_a_range",
        "n_a",
      ].sort(),
    );
  });

  it("leaves more than 64 × 64 cells to the server, which offers them as a job", () => {
    const { system, map } = drafts();
    const parsed = parseDesignMapRequest(system, { ...map, nA: "80", nC: "80" }, []);
    expect(parsed.ok && parsed.request.n_a * parsed.request.n_c).toBe(6400);
  });

  it("refuses more cells than a job computes, naming the larger dimension", () => {
    const { system, map } = drafts();
    const parsed = parseDesignMapRequest(system, { ...map, nA: "10", nC: "200000" }, []);
    expect(!parsed.ok && parsed.errors["n_c"]).toMatch(/1048576/);
  });
});

describe("designMapJobParams", () => {
  it("drops the curves and chunks the grid in about 40 steps of 256 to 4096 cells", () => {
    const { system, map } = drafts();
    const parsed = parseDesignMapRequest(system, { ...map, nA: "80", nC: "80" }, []);
    if (!parsed.ok) throw new Error("the paper example must parse");
    const params = designMapJobParams(parsed.request);
    expect(params).not.toHaveProperty("curve_labels");
    expect(params).not.toHaveProperty("curve_samples");
    expect(params.cells_per_chunk).toBe(256);
    expect(requestOfJobInputs(params)).toEqual(parsed.request);
  });

  it.each([
    [100, 256],
    [40 * 1000, 1000],
    [1 << 20, 4096],
  ])("%i cells: %i per chunk", (cells, expected) => {
    expect(cellsPerChunk(cells)).toBe(expected);
  });
});

describe("errorKey", () => {
  it.each([
    ["base.a1", "base.a1"],
    ["delta_a_range[1]", "delta_a_range"],
    ["delta_c_range", "delta_c_range"],
    ["candidates[3].delta_c", "candidates[3].delta_c"],
    ["base.g0", "base.transverse_rate_rad_s"],
    ["base.transverse_rate_rad_s", "base.transverse_rate_rad_s"],
  ])("places %j under %j", (field, key) => {
    expect(errorKey(field, "transverse_rate_rad_s")).toBe(key);
  });

  it("has no place for a missing field", () => {
    expect(errorKey(null, "g0")).toBeNull();
    expect(errorKey("", "g0")).toBeNull();
  });
});

describe("newRow", () => {
  it("takes a label not yet used", () => {
    const { candidates } = drafts();
    const taken = [...candidates, { id: 50, label: "P3", deltaA: "0.1", deltaC: "0.01" }];
    expect(newRow(taken).label).toBe("P4");
  });
});
