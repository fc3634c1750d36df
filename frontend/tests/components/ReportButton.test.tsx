import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import { ReportButton } from "../../src/components/ReportButton";

type Props = Record<string, unknown>;

// The button has no hooks, so its element can be read from a plain call, without a DOM.
function render(props: Partial<Parameters<typeof ReportButton>[0]> = {}): VNode<Props> {
  return ReportButton({
    busy: false,
    testId: "download-report",
    onClick: () => undefined,
    ...props,
  });
}

describe("ReportButton", () => {
  it("offers the report while idle", () => {
    const button = render();
    expect(button.props.children).toBe("Download report");
    expect(button.props["disabled"]).toBe(false);
    expect(button.props["data-testid"]).toBe("download-report");
  });

  it("says the report is being prepared, and is disabled, while busy", () => {
    const button = render({ busy: true, label: "Report with this plan" });
    expect(button.props.children).toBe("Preparing report…");
    expect(button.props["disabled"]).toBe(true);
  });

  it("is disabled for another reason while idle, keeping its label", () => {
    const button = render({ disabled: true, label: "Report (HTML)" });
    expect(button.props.children).toBe("Report (HTML)");
    expect(button.props["disabled"]).toBe(true);
  });
});
