import type { VNode } from "preact";
import { describe, expect, it, vi } from "vitest";

import { downloadText } from "../../src/browser/download";
import { DownloadButton } from "../../src/components/DownloadButton";

vi.mock("../../src/browser/download", () => ({ downloadText: vi.fn() }));

type Props = Record<string, unknown>;

describe("DownloadButton", () => {
  it("builds the file's text on the click, not before, and offers it under its name", () => {
    const text = vi.fn(() => "t_days,omega1_deg_s\n");
    const button = DownloadButton({
      label: "Export CSV",
      fileName: "salyut-7.csv",
      mimeType: "text/csv",
      text,
      testId: "export-csv",
    }) as VNode<Props>;
    expect(text).not.toHaveBeenCalled();
    (button.props["onClick"] as () => void)();
    expect(downloadText).toHaveBeenCalledWith("salyut-7.csv", "text/csv", "t_days,omega1_deg_s\n");
  });
});
