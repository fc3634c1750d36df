import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import { Segmented } from "../../src/components/Segmented";

type Props = Record<string, unknown> & { children?: unknown };

describe("Segmented", () => {
  it("marks the chosen segment and reports a click on another as its value", () => {
    const chosen: boolean[] = [];
    const tabs = Segmented<boolean>({
      label: "How θ(t) is drawn",
      value: false,
      segments: [
        { value: false, label: "Each curve", testId: "curves-view-curves" },
        { value: true, label: "Per-period envelope", testId: "curves-view-envelope" },
      ],
      onChange: (value) => chosen.push(value),
    }) as VNode<Props>;
    expect(tabs.props["role"]).toBe("tablist");
    const buttons = [tabs.props.children].flat() as VNode<Props>[];
    expect(buttons.map((b) => [b.props["aria-selected"], b.props["class"]])).toEqual([
      [true, "segment active"],
      [false, "segment"],
    ]);
    (buttons[1]?.props["onClick"] as () => void)();
    expect(chosen).toEqual([true]);
  });
});
