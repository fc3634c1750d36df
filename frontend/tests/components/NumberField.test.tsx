import type { VNode } from "preact";
import { describe, expect, it } from "vitest";

import { NumberField, type NumberFieldProps } from "../../src/components/NumberField";

// The field has no hooks, so its element tree can be read from a plain call, without a DOM.
type Props = Record<string, unknown> & { children?: unknown };

function render(overrides: Partial<NumberFieldProps> = {}): VNode<Props> {
  const props: NumberFieldProps = {
    id: "fit-sigma",
    label: "Measurement σ",
    value: "0.01",
    error: undefined,
    onInput: () => undefined,
    ...overrides,
  };
  return NumberField(props);
}

function isNode(child: unknown): child is VNode<Props> {
  return typeof child === "object" && child !== null && "type" in child && "props" in child;
}

/** Every element below `node`, depth first. */
function elements(node: VNode<Props>): VNode<Props>[] {
  const children = [node.props.children].flat(Infinity).filter(isNode);
  return children.flatMap((child) => [child, ...elements(child)]);
}

function find(node: VNode<Props>, type: string): VNode<Props> | undefined {
  return elements(node).find((child) => child.type === type);
}

/** The text a reader sees inside `node`. */
function text(node: VNode<Props>): string {
  return [node.props.children]
    .flat(Infinity)
    .map((child) => {
      if (typeof child === "string" || typeof child === "number") return String(child);
      if (isNode(child)) return text(child);
      return "";
    })
    .join("");
}

describe("NumberField", () => {
  it("labels the input it names, with the unit in a muted span", () => {
    const field = render({ unit: "deg/s" });
    const label = find(field, "label");
    expect(label?.props["for"]).toBe("fit-sigma");
    expect(label && text(label)).toBe("Measurement σ deg/s");
    expect(label && find(label, "span")?.props["class"]).toBe("unit");
    expect(find(field, "input")?.props["id"]).toBe("fit-sigma");
  });

  it("draws no unit span for a dimensionless value or a label that carries its unit", () => {
    for (const unit of ["", undefined]) {
      const label = find(render({ label: "λ = A/C", unit }), "label");
      expect(label && find(label, "span")).toBeUndefined();
      expect(label && text(label).trim()).toBe("λ = A/C");
    }
  });

  it("marks an invalid value and points the input at the message, in place of the hint", () => {
    const field = render({ error: "Enter a number", hint: "Per point", errorTestId: "err" });
    const input = find(field, "input");
    expect(input?.props["aria-invalid"]).toBe(true);
    expect(input?.props["aria-describedby"]).toBe("fit-sigma-error");
    const message = find(field, "p");
    expect(message?.props).toMatchObject({
      class: "field-error",
      id: "fit-sigma-error",
      "data-testid": "err",
    });
    expect(message && text(message)).toBe("Enter a number");
    expect(elements(field).filter((node) => node.type === "p")).toHaveLength(1);
  });

  it("shows the hint while the value is valid", () => {
    const field = render({ hint: "Per point" });
    const input = find(field, "input");
    expect(input?.props["aria-invalid"]).toBe(false);
    expect(input?.props["aria-describedby"]).toBeUndefined();
    expect(find(field, "p")?.props).toMatchObject({ class: "hint", children: "Per point" });
  });

  it("passes the name, test id, placeholder and disabled state to the input", () => {
    const input = find(
      render({ name: "sigma", testId: "fit-option-sigma", placeholder: "default", disabled: true }),
      "input",
    );
    expect(input?.props).toMatchObject({
      name: "sigma",
      type: "text",
      inputMode: "decimal",
      "data-testid": "fit-option-sigma",
      placeholder: "default",
      disabled: true,
    });
  });

  it("hands the typed text to onInput as typed", () => {
    const typed: string[] = [];
    const input = find(render({ onInput: (value) => typed.push(value) }), "input");
    const onInput = input?.props["onInput"] as (event: {
      currentTarget: { value: string };
    }) => void;
    onInput({ currentTarget: { value: "1e-3" } });
    expect(typed).toEqual(["1e-3"]);
  });
});
