// Any rejection as the ApiError the views show. The client's failures already are one (a
// problem+json answer, or status 0 for a network failure); anything else that threw on the way
// (a bug, a browser API) becomes one with status 0, under `title`.

import { ApiError } from "../api/client";

export function asApiError(error: unknown, title = "Unexpected error"): ApiError {
  if (error instanceof ApiError) return error;
  return new ApiError({
    status: 0,
    title,
    detail: error instanceof Error ? error.message : String(error),
  });
}
