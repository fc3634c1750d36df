// Names for the API's request and response bodies are derived from the generated schema by
// path and status code, so they follow the public routes rather than the backend's class
// names. The helpers here do the deriving; each API module names the bodies of its routes.

import type { paths } from "./schema";

type Method = "get" | "post" | "delete";

type Operation<P extends keyof paths, M extends Method> = NonNullable<paths[P][M]>;

type JsonContent<R> = R extends { content: { "application/json": infer Body } } ? Body : never;

/** The JSON body that route `P` answers to method `M` with status `S`. */
export type ResponseBody<
  P extends keyof paths,
  M extends Method,
  S extends keyof Operation<P, M>["responses"],
> = JsonContent<Operation<P, M>["responses"][S]>;

/** The JSON body that route `P` takes with method `M`. */
export type RequestBody<P extends keyof paths, M extends Method> =
  Operation<P, M> extends { requestBody?: infer B } ? JsonContent<NonNullable<B>> : never;
