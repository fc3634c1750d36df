import { describe, expect, it } from "vitest";

import {
  CSV_COLUMNS,
  exportBaseName,
  fitToCsv,
  fitToJson,
} from "../../../src/workspaces/spin-decay/fit-export";
import { fit, intervalFit } from "../../fixtures";

function parseCsv(text: string): string[][] {
  // Enough of RFC 4180 for the assertions: quoted fields with doubled quotes and commas.
  const rows: string[][] = [];
  for (const line of text.split("\r\n").filter(Boolean)) {
    const cells: string[] = [];
    let cell = "";
    let quoted = false;
    for (let i = 0; i < line.length; i += 1) {
      const char = line.charAt(i);
      if (quoted) {
        if (char === '"' && line[i + 1] === '"') {
          cell += '"';
          i += 1;
        } else if (char === '"') quoted = false;
        else cell += char;
      } else if (char === '"') quoted = true;
      else if (char === ",") {
        cells.push(cell);
        cell = "";
      } else cell += char;
    }
    cells.push(cell);
    rows.push(cells);
  }
  return rows;
}

describe("fitToCsv", () => {
  it("writes a header and one row per measurement of every interval", () => {
    const twoIntervals = fit({
      intervals: [
        intervalFit(),
        intervalFit({
          label: "orbit 7, pass 2",
          t_days: [0, 2],
          omega1_deg_s: [0.44, 0.34],
          fitted_deg_s: [0.444, 0.326],
          residuals_deg_s: [-0.004, 0.014],
          outside_domain: [false, true],
          tau_ci95_days: [7.1, null],
          respin_date: null,
          t0: null,
        }),
      ],
    });
    const rows = parseCsv(fitToCsv(twoIntervals));

    expect(rows[0]).toEqual([...CSV_COLUMNS]);
    expect(rows).toHaveLength(1 + 3 + 2);
    const column = (name: (typeof CSV_COLUMNS)[number]) => CSV_COLUMNS.indexOf(name);
    const last = rows[5] ?? [];
    expect(last[column("interval")]).toBe("orbit 7, pass 2");
    expect(last[column("t_days")]).toBe("2");
    expect(last[column("omega1_deg_s")]).toBe("0.34");
    expect(last[column("residual_deg_s")]).toBe("0.014");
    expect(last[column("outside_domain")]).toBe("true");
    expect(last[column("tau_ci95_lo_days")]).toBe("7.1");
    expect(last[column("tau_ci95_hi_days")]).toBe("");
    expect(last[column("t0")]).toBe("");
    expect(rows[1]?.[column("respin_date")]).toBe("1986-10-08T07:12:00");
  });

  it("ends every line with CRLF and writes numbers at 15 significant digits", () => {
    const text = fitToCsv(
      fit({
        intervals: [
          intervalFit({
            t_days: [1 / 3],
            omega1_deg_s: [0.22599999999999998],
            fitted_deg_s: [0.1],
            residuals_deg_s: [0],
            outside_domain: [false],
          }),
        ],
      }),
    );
    expect(text.endsWith("\r\n")).toBe(true);
    const cells = text.split("\r\n")[1]?.split(",");
    expect(cells?.[2]).toBe("0.333333333333333");
    expect(cells?.[3]).toBe("0.226");
  });

  it.each(["=cmd|' /C calc'!A0", "@SUM(1+1)", "+1", "-1", "\tx", "\rx"])(
    "writes the interval label %j as text a spreadsheet does not run",
    (label) => {
      const text = fitToCsv(fit({ intervals: [intervalFit({ label })] }));
      const cell = parseCsv(text)[1]?.[0] ?? "";
      expect(cell).toBe(`'${label}`);
      // The numbers of the same row, negative residuals included, stay numbers.
      const residuals = parseCsv(text).map((row) => row[CSV_COLUMNS.indexOf("residual_deg_s")]);
      expect(residuals.slice(1).some((r) => r?.startsWith("-") && !r.startsWith("'"))).toBe(true);
    },
  );
});

describe("the fit statistics in the exports", () => {
  const stats = intervalFit({
    n_fitted: 2,
    excluded: [false, false, true],
    omega0_tau_correlation: -0.8125,
    covariance_deg_s_days: [
      [1.6e-5, -0.001],
      [-0.001, 0.0961],
    ],
    aic: -41.25,
    bic: -43.06,
    wald_method: "student-t",
    tau_wald_ci95_days: [5.1, 6.74],
    omega0_wald_ci95_deg_s: [0.41, 0.426],
    runs_test_p_value: 0.667,
    runs_test_n_runs: 2,
    durbin_watson: 1.92,
    leverage: [0.9, 1.1, 2.5],
    standardized_residuals: [0.5, -0.7, -3.2],
  });

  it("writes every statistic of the interval and the leverage of each point", () => {
    const rows = parseCsv(fitToCsv(fit({ intervals: [stats] })));
    const cell = (row: number, name: (typeof CSV_COLUMNS)[number]) =>
      rows[row]?.[CSV_COLUMNS.indexOf(name)];
    expect(rows).toHaveLength(4);
    expect(rows.every((row) => row.length === CSV_COLUMNS.length)).toBe(true);
    expect([1, 2, 3].map((r) => cell(r, "excluded"))).toEqual(["false", "false", "true"]);
    expect([1, 2, 3].map((r) => cell(r, "leverage"))).toEqual(["0.9", "1.1", "2.5"]);
    expect(cell(3, "standardized_residual")).toBe("-3.2");
    expect(cell(1, "n_fitted")).toBe("2");
    expect(cell(1, "omega0_tau_correlation")).toBe("-0.8125");
    expect(cell(1, "cov_omega0_omega0_deg2_s2")).toBe("0.000016");
    expect(cell(1, "cov_omega0_tau_deg_s_days")).toBe("-0.001");
    expect(cell(1, "cov_tau_tau_days2")).toBe("0.0961");
    expect([cell(1, "aic"), cell(1, "bic")]).toEqual(["-41.25", "-43.06"]);
    expect(cell(2, "wald_method")).toBe("student-t");
    expect([cell(1, "tau_wald_ci95_lo_days"), cell(1, "tau_wald_ci95_hi_days")]).toEqual([
      "5.1",
      "6.74",
    ]);
    expect([cell(1, "tau_ci95_lo_days"), cell(1, "tau_ci95_hi_days")]).toEqual(["5.3", "6.6"]);
    expect(cell(1, "omega0_wald_ci95_hi_deg_s")).toBe("0.426");
    expect([cell(1, "runs_test_p_value"), cell(1, "runs_test_n_runs")]).toEqual(["0.667", "2"]);
    expect(cell(1, "durbin_watson")).toBe("1.92");
  });

  it("leaves them empty for a fit stored before the statistics", () => {
    const rows = parseCsv(fitToCsv(fit()));
    for (const name of [
      "excluded",
      "leverage",
      "aic",
      "durbin_watson",
      "cov_tau_tau_days2",
    ] as const) {
      expect(rows[1]?.[CSV_COLUMNS.indexOf(name)]).toBe("");
    }
  });

  it("keeps them in the JSON export", () => {
    const parsed = JSON.parse(fitToJson(fit({ intervals: [stats] }))) as {
      intervals: Record<string, unknown>[];
    };
    expect(parsed.intervals[0]).toMatchObject({
      omega0_tau_correlation: -0.8125,
      tau_wald_ci95_days: [5.1, 6.74],
      runs_test_p_value: 0.667,
      durbin_watson: 1.92,
      leverage: [0.9, 1.1, 2.5],
    });
  });
});

describe("fitToJson", () => {
  it("is the fit's body without the figures", () => {
    const withFigures = fit({ figures: { decay: { data: [] } } });
    const parsed: unknown = JSON.parse(fitToJson(withFigures));
    expect(parsed).toEqual(fit());
    expect(parsed).not.toHaveProperty("figures");
  });
});

describe("exportBaseName", () => {
  it("makes a safe file name from the dataset name and the fit id", () => {
    expect(exportBaseName("Salyut-7 / Kosmos-1686 (1986)", fit())).toBe(
      "Salyut-7-Kosmos-1686-1986-fit-0f6c2d1e9a8b",
    );
    expect(exportBaseName("///", fit())).toBe("dataset-fit-0f6c2d1e9a8b");
  });
});
