import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import { SubmitForm } from "../../src/components/SubmitForm";

type Props = Record<string, unknown>;

describe("SubmitForm", () => {
  it("turns the browser's submit into the form's action, without its validation", () => {
    let submitted = 0;
    let prevented = 0;
    const form = SubmitForm({
      testId: "map-form",
      onSubmit: () => (submitted += 1),
      children: null,
    }) as VNode<Props>;
    expect(form.type).toBe("form");
    expect(form.props["noValidate"]).toBe(true);
    expect(form.props["data-testid"]).toBe("map-form");
    const onSubmit = form.props["onSubmit"] as (event: { preventDefault: () => void }) => void;
    onSubmit({ preventDefault: () => (prevented += 1) });
    expect(prevented).toBe(1);
    expect(submitted).toBe(1);
  });
});
