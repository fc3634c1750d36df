import { useState } from "preact/hooks";

import type { JobCreate } from "../../job-tracking/jobs-api";
import { asApiError } from "../../app/api-error";
import { formFieldOf } from "./job-forms";
import type { SubmitHandler } from "./job-submission";
import { MonteCarloForm } from "./MonteCarloForm";
import { RefitForm } from "./RefitForm";
import { Segmented } from "../../components/Segmented";

type FormKind = "monte-carlo" | "refit";

interface SubmitPanelProps {
  readonly submit: (body: JobCreate, label: string) => Promise<unknown>;
}

/** The new-job card: a Monte Carlo study or a refit of stored datasets. */
export function SubmitPanel({ submit }: SubmitPanelProps) {
  const [kind, setKind] = useState<FormKind>("monte-carlo");
  const [name, setName] = useState("");
  const handler: SubmitHandler = async (body, label) => {
    const given = name.trim();
    try {
      // The analyst's name, else the form's description of the job: stored with the job.
      await submit({ ...body, name: given !== "" ? given : label }, given !== "" ? given : label);
      setName("");
      return { ok: true };
    } catch (cause) {
      const error = asApiError(cause, "The job could not be submitted");
      return { ok: false, error, formField: formFieldOf(error.field) };
    }
  };
  return (
    <section class="card" aria-labelledby="new-job-heading">
      <h2 id="new-job-heading">New job</h2>
      <Segmented<FormKind>
        label="Kind of job"
        value={kind}
        segments={[
          { value: "monte-carlo", label: "Monte Carlo", testId: "new-job-monte-carlo" },
          { value: "refit", label: "Refit datasets", testId: "new-job-refit" },
        ]}
        onChange={setKind}
      />
      <div class="field">
        <label for="job-name">Name (optional)</label>
        <input
          id="job-name"
          type="text"
          maxLength={100}
          autoComplete="off"
          value={name}
          placeholder="e.g. Salyut-7, κ₁ ± 5 %"
          data-testid="job-name-input"
          onInput={(event) => setName(event.currentTarget.value)}
        />
        <p class="hint">Stored with the job: every browser's job list and the report show it.</p>
      </div>
      {kind === "monte-carlo" ? (
        <MonteCarloForm onSubmit={handler} />
      ) : (
        <RefitForm onSubmit={handler} />
      )}
    </section>
  );
}
