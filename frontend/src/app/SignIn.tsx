import { useState } from "preact/hooks";

import { ApiError } from "../api/client";
import { DatasetsApi } from "../api/datasets-api";
import type { Rejection, TokenStore } from "../api/auth";
import { ProblemMessage } from "../components/ProblemMessage";
import { SubmitForm } from "../components/SubmitForm";

interface SignInProps {
  readonly store: TokenStore;
  readonly rejection: Rejection | null;
}

/** Asks for an API token and checks it with one read before keeping it. */
export function SignIn({ store, rejection }: SignInProps) {
  const [value, setValue] = useState("");
  const [checking, setChecking] = useState(false);
  const [error, setError] = useState<ApiError | null>(
    rejection ? new ApiError({ status: 401, ...rejection }) : null,
  );

  const submit = async () => {
    const candidate = value.trim();
    if (candidate === "") return;
    setChecking(true);
    setError(null);
    try {
      await new DatasetsApi({ token: () => candidate }).listDatasets();
      store.set(candidate);
    } catch (failure) {
      setError(
        failure instanceof ApiError
          ? failure
          : new ApiError({ status: 0, title: "Sign-in failed", detail: String(failure) }),
      );
      setChecking(false);
    }
  };

  return (
    <div class="sign-in">
      <section class="card sign-in-card" aria-labelledby="sign-in-heading">
        <h1 id="sign-in-heading">Sign in to Spinlab</h1>
        <p class="muted">
          Paste your API token. On first start the server prints a login link that signs you in
          directly; an administrator creates further tokens with{" "}
          <code>spinlab token create --role analyst --name NAME</code>.
        </p>
        <SubmitForm testId="sign-in-form" onSubmit={() => void submit()}>
          <div class="field">
            <label for="api-token">API token</label>
            <input
              id="api-token"
              type="password"
              autoComplete="off"
              spellcheck={false}
              value={value}
              data-testid="sign-in-token"
              onInput={(event) => setValue(event.currentTarget.value)}
            />
          </div>
          <div class="form-actions">
            <button
              type="submit"
              class="button primary"
              disabled={checking || value.trim() === ""}
              data-testid="sign-in-submit"
            >
              {checking ? "Checking…" : "Sign in"}
            </button>
          </div>
        </SubmitForm>
        {error && <ProblemMessage error={error} testId="sign-in-error" />}
        <p class="muted small">
          The token is kept for this browser tab only and is forgotten when the tab closes.
        </p>
      </section>
    </div>
  );
}
