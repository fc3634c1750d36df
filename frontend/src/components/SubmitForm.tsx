// A form the views check themselves, and its submit button. The forms parse what was typed and
// show their own messages, so the browser's validation is off; a submit calls the form's action
// instead of loading a page.

import type { ComponentChildren } from "preact";

import { useWriteAccess } from "../app/identity";

interface SubmitFormProps {
  readonly testId?: string;
  readonly class?: string;
  readonly onSubmit: () => void;
  readonly children: ComponentChildren;
}

/** A `<form>` whose submit (a click on its submit button, Enter in a field) calls `onSubmit`. */
export function SubmitForm({ testId, class: className, onSubmit, children }: SubmitFormProps) {
  return (
    <form
      class={className}
      data-testid={testId}
      noValidate
      onSubmit={(event) => {
        event.preventDefault();
        onSubmit();
      }}
    >
      {children}
    </form>
  );
}

interface SubmitButtonProps {
  /** What the button says while idle. */
  readonly label: string;
  /** The form's action is running: the button says `busyLabel` and is disabled. */
  readonly busy: boolean;
  readonly busyLabel: string;
  /** Disabled for another reason too (a missing input, another action running). */
  readonly disabled?: boolean;
  readonly testId: string;
}

/**
 * The primary submit button of a form whose action changes data: disabled, with the tooltip that
 * says why, for a token that may only read.
 */
export function SubmitButton({
  label,
  busy,
  busyLabel,
  disabled = false,
  testId,
}: SubmitButtonProps) {
  const write = useWriteAccess();
  return (
    <button
      type="submit"
      class="button primary"
      disabled={busy || disabled || !write.allowed}
      title={write.title}
      data-testid={testId}
    >
      {busy ? busyLabel : label}
    </button>
  );
}
