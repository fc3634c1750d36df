// Any rejection as the ApiError the views show. The client's failures already are one (a
// problem+json answer, or status 0 for a network failure); anything else that threw on the way
// (a bug, a browser API) becomes one with status 0, under `title`.

import { ApiError } from "../api/client";
import { detailForField } from "../api/field-labels";

export function asApiError(error: unknown, title = "Unexpected error"): ApiError {
  if (error instanceof ApiError) return error;
  return new ApiError({
    status: 0,
    title,
    detail: error instanceof Error ? error.message : String(error),
  });
}

/**
 * The message of a refusal next to the form field it names: `fieldOf` maps the server's field
 * (`body.lambda`, `params.n_samples`) to the form's; null where the form has no such field.
 */
export function fieldErrorOf(
  error: ApiError,
  fieldOf: (field: string | null) => string | null,
): Readonly<Record<string, string>> | null {
  const field = fieldOf(error.field);
  if (field === null) return null;
  const message = detailForField(error.detail, error.field) || error.title;
  return { [field]: message };
}
