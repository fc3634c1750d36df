import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import { SelectField } from "../../src/components/SelectField";

type Props = Record<string, unknown> & { children?: unknown };
type Law = "exact-average" | "closed-form";

// The field has no hooks, so its element tree can be read from a plain call, without a DOM.
function render(extra: { error?: string | undefined } = {}, chosen: Law[] = []) {
  const field = SelectField<Law>({
    id: "orientation-law",
    label: "Averaged law",
    value: "exact-average",
    options: [
      { value: "exact-average", label: "Exact average (2.8)" },
      { value: "closed-form", label: "Exponential (3.1)", disabled: true },
    ],
    onChange: (law) => chosen.push(law),
    ...extra,
  }) as VNode<Props>;
  const children = [field.props.children].flat(Infinity) as (VNode<Props> | false | null)[];
  const select = children.find((c) => c && c.type === "select") as VNode<Props>;
  const error = children.find((c) => c && c.type === "p");
  return { select, error };
}

function changeTo(select: VNode<Props>, value: string) {
  const onChange = select.props["onChange"] as (event: {
    currentTarget: { value: string };
  }) => void;
  onChange({ currentTarget: { value } });
}

describe("SelectField", () => {
  it("reports a choice among its options, and nothing else", () => {
    const chosen: Law[] = [];
    const { select } = render({}, chosen);
    changeTo(select, "closed-form");
    changeTo(select, "not-an-option");
    expect(chosen).toEqual(["closed-form"]);
  });

  it("shows an option it cannot choose as disabled", () => {
    const { select } = render();
    const options = [select.props.children].flat() as VNode<Props>[];
    expect(options.map((o) => o.props["disabled"])).toEqual([undefined, true]);
  });

  it("is marked invalid, with the message below, only where the form can say it is wrong", () => {
    expect(render().select.props["aria-invalid"]).toBeUndefined();
    expect(render({ error: undefined }).select.props["aria-invalid"]).toBe(false);
    const invalid = render({ error: "Choose a damper" });
    expect(invalid.select.props["aria-invalid"]).toBe(true);
    expect(invalid.error).toBeTruthy();
  });
});
