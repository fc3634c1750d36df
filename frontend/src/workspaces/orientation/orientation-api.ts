// The orientation routes (`/api/v1/orientation/...`), typed from the generated schema. Errors
// are the ApiError of the shared client, built from the server's problem+json answer, and a
// 401 signs the session out exactly as the shared client does.

import { ApiClient, type ApiClientOptions, SESSION } from "../../api/client";
import type { paths } from "../../api/schema";

type Post<P extends keyof paths> = NonNullable<paths[P]["post"]>;
type Body<P extends keyof paths> =
  Post<P> extends { requestBody: { content: { "application/json": infer B } } } ? B : never;
type Answer<P extends keyof paths> =
  Post<P> extends { responses: { 200: { content: { "application/json": infer R } } } } ? R : never;

export type Preset = NonNullable<
  paths["/api/v1/orientation/preset"]["get"]
>["responses"][200]["content"]["application/json"];
export type ApplicabilityRequest = Body<"/api/v1/orientation/applicability">;
export type Applicability = Answer<"/api/v1/orientation/applicability">;
export type DecayLawRequest = Body<"/api/v1/orientation/decay-law">;
export type DecayLaw = Answer<"/api/v1/orientation/decay-law">;
export type SimulationRequest = Body<"/api/v1/orientation/simulate">;
export type Simulation = Answer<"/api/v1/orientation/simulate">;
export type IdentifyRequest = Body<"/api/v1/orientation/identify">;
export type Identification = Answer<"/api/v1/orientation/identify">;
export type RequiredMomentsRequest = Body<"/api/v1/orientation/required-moments">;
export type RequiredMoments = Answer<"/api/v1/orientation/required-moments">;
export type Damper = SimulationRequest["damper"];

export type OrientationApiOptions = Pick<ApiClientOptions, "fetch" | "token" | "onUnauthorized">;

/** The orientation routes, bound to a fetch implementation (the browser's, or a test double). */
export class OrientationApi {
  readonly #client: ApiClient;

  constructor(options: OrientationApiOptions = {}) {
    this.#client = new ApiClient(options);
  }

  #json<T>(method: "GET" | "POST", path: string, body?: unknown): Promise<T> {
    return this.#client.request<T>(method, `/orientation${path}`, body);
  }

  preset(): Promise<Preset> {
    return this.#json("GET", "/preset");
  }

  applicability(request: ApplicabilityRequest): Promise<Applicability> {
    return this.#json("POST", "/applicability?figures=true", request);
  }

  decayLaw(request: DecayLawRequest): Promise<DecayLaw> {
    return this.#json("POST", "/decay-law?figures=true", request);
  }

  simulate(request: SimulationRequest): Promise<Simulation> {
    return this.#json("POST", "/simulate?figures=true", request);
  }

  /** The damper parameter that reproduces a fitted τ (from a stored fit, or given). */
  identify(request: IdentifyRequest): Promise<Identification> {
    return this.#json("POST", "/identify", request);
  }

  /** How large an external moment would have to be, alone, to give an observed τ (§4). */
  requiredMoments(request: RequiredMomentsRequest): Promise<RequiredMoments> {
    return this.#json("POST", "/required-moments?figures=true", request);
  }

  /** The self-contained HTML report of the result of `request`, as text (to save as a file). */
  report(
    kind: "simulate" | "decay-law" | "required-moments",
    request: SimulationRequest | DecayLawRequest | RequiredMomentsRequest,
  ): Promise<string> {
    return this.#client.requestText("POST", `/orientation/${kind}/report.html`, request);
  }
}

/** The routes as the dashboard calls them: same origin, the session's token. */
export const orientationApi = new OrientationApi(SESSION);
