// What the two job forms share once a draft is parsed: submitting it, the busy flag, the
// messages of the fields (the form's own, or the one the server named when it refused), and the
// refusal itself, shown above the form's buttons.

import { useState } from "preact/hooks";

import type { ApiError } from "../../api/client";
import { fieldErrorOf } from "../../app/api-error";
import type { JobCreate } from "../../job-tracking/jobs-api";
import type { FormErrors, Parsed } from "./job-forms";

export type SubmitOutcome =
  | { readonly ok: true }
  | { readonly ok: false; readonly error: ApiError; readonly formField: string | null };

/** Submits a job; a refusal comes back with the form field the server named, if any. */
export type SubmitHandler = (body: JobCreate, label: string) => Promise<SubmitOutcome>;

/** The message a refusal puts next to a field of the form: the one the server named, if any. */
export function refusalErrors(outcome: SubmitOutcome): FormErrors {
  if (outcome.ok) return {};
  return fieldErrorOf(outcome.error, () => outcome.formField) ?? {};
}

/** A job form's submission: `submit` sends a parsed draft, or shows why it was not parsed. */
export function useJobSubmission(onSubmit: SubmitHandler) {
  const [errors, setErrors] = useState<FormErrors>({});
  const [busy, setBusy] = useState(false);
  const [failure, setFailure] = useState<ApiError | null>(null);

  const submit = async (parsed: Parsed<JobCreate>, label: () => string) => {
    setFailure(null);
    if (!parsed.ok) {
      setErrors(parsed.errors);
      return;
    }
    setErrors({});
    setBusy(true);
    const outcome = await onSubmit(parsed.value, label());
    setBusy(false);
    if (outcome.ok) return;
    setFailure(outcome.error);
    setErrors(refusalErrors(outcome));
  };

  /** Forgets the messages and the refusal (the draft went back to its defaults). */
  const clear = () => {
    setErrors({});
    setFailure(null);
  };

  return { errors, busy, failure, submit, clear };
}

/** The server's refusal of the job: a 422 says what is wrong, anything else also its kind. */
export function SubmitRefusal({ failure }: { readonly failure: ApiError | null }) {
  if (failure === null) return null;
  return (
    <p class="field-error" role="alert" data-testid="submit-error">
      {failure.status === 422 ? failure.detail : `${failure.title}: ${failure.detail}`}
    </p>
  );
}
