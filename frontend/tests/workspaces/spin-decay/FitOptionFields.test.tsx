import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import {
  DEFAULT_DRAFT,
  type FitOptionsDraft,
} from "../../../src/workspaces/spin-decay/fit-options";
import { FitOptionFields } from "../../../src/workspaces/spin-decay/FitOptionFields";
import type { NumberFieldProps } from "../../../src/components/NumberField";

type Props = Record<string, unknown> & { children?: unknown };

// The fields have no hooks, so their element tree can be read from a plain call, without a DOM.
function fields(draft: FitOptionsDraft, patches: Partial<FitOptionsDraft>[] = []) {
  const tree = FitOptionFields({
    draft,
    errors: { lambda: "Must be between 0 and 1" },
    idPrefix: "refit",
    testIdPrefix: "refit",
    hints: { threshold: "Empty: the domain's lower bound" },
    onChange: (patch) => patches.push(patch),
  }) as VNode<Props>;
  const children = [tree.props.children].flat(Infinity) as VNode<Props>[];
  const numbers = children
    .filter((child) => typeof child.type === "function")
    .map((child) => child.props as unknown as NumberFieldProps);
  return { numbers };
}

describe("FitOptionFields", () => {
  it("names every input after its prefix and its draft field", () => {
    const { numbers } = fields(DEFAULT_DRAFT);
    expect(numbers.map((f) => [f.id, f.testId, f.name])).toEqual([
      ["refit-sigma", "refit-sigma", "sigma"],
      ["refit-lambda", "refit-lambda", "lambda"],
      ["refit-omega0", "refit-omega0", "omega0"],
      ["refit-threshold", "refit-threshold", "threshold"],
    ]);
  });

  it("asks for σ only for a weighted fit", () => {
    expect(fields(DEFAULT_DRAFT).numbers[0]?.disabled).toBe(true);
    expect(fields({ ...DEFAULT_DRAFT, weighted: true }).numbers[0]?.disabled).toBe(false);
    expect(
      fields(DEFAULT_DRAFT)
        .numbers.slice(1)
        .every((f) => f.disabled === false),
    ).toBe(true);
  });

  it("shows each field's value, error and hint, and reports a change as a patch of its field", () => {
    const patches: Partial<FitOptionsDraft>[] = [];
    const { numbers } = fields(DEFAULT_DRAFT, patches);
    expect(numbers.map((f) => f.value)).toEqual(["0.005", "0.056", "0.067", ""]);
    expect(numbers[1]?.error).toBe("Must be between 0 and 1");
    expect(numbers[3]?.hint).toBe("Empty: the domain's lower bound");
    numbers[2]?.onInput("0.07");
    expect(patches).toEqual([{ omega0: "0.07" }]);
  });
});
