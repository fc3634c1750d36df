// The analyst's API token. It is kept for the browser session only (sessionStorage: closing the
// tab forgets it) and arrives either pasted into the sign-in form or in the one-click login
// URL the server prints at first start, `http://host:port/#token=<token>`; the fragment never
// reaches the server, and the page removes it from the address bar at once.

const STORAGE_KEY = "spinlab.apiToken";

/** The token of a location hash like `#token=abc` (also `#/spin-decay&token=abc`). */
export function tokenFromHash(hash: string): string | null {
  const body = hash.replace(/^#\/?/, "");
  for (const part of body.split(/[&?]/)) {
    const [key, ...rest] = part.split("=");
    if (key === "token" && rest.length > 0) {
      const value = decodeURIComponent(rest.join("=")).trim();
      return value === "" ? null : value;
    }
  }
  return null;
}

/** The hash with any `token=` parameter removed (`#/` when nothing else is left). */
export function hashWithoutToken(hash: string): string {
  const body = hash.replace(/^#/, "");
  const kept = body.split("&").filter((part) => !/^\/?token=/.test(part));
  const rest = kept.join("&");
  return rest === "" || rest === "/" ? "#/" : `#${rest}`;
}

type Listener = (token: string | null) => void;

/** A token the server refused, and why (shown on the sign-in form). */
export interface Rejection {
  readonly title: string;
  readonly detail: string;
}

/** Holds the token, persists it in a Storage, and tells subscribers when it changes. */
export class TokenStore {
  readonly #storage: Pick<Storage, "getItem" | "setItem" | "removeItem"> | null;
  readonly #listeners = new Set<Listener>();
  #token: string | null;
  #rejection: Rejection | null = null;

  constructor(storage: Pick<Storage, "getItem" | "setItem" | "removeItem"> | null) {
    this.#storage = storage;
    this.#token = storage?.getItem(STORAGE_KEY) ?? null;
  }

  get token(): string | null {
    return this.#token;
  }

  /** Why the last token was dropped, until a new one is set. */
  get rejection(): Rejection | null {
    return this.#rejection;
  }

  set(token: string): void {
    const trimmed = token.trim();
    if (trimmed === "") {
      this.clear();
      return;
    }
    this.#token = trimmed;
    this.#rejection = null;
    this.#storage?.setItem(STORAGE_KEY, trimmed);
    this.#notify();
  }

  /** Signs out. */
  clear(): void {
    this.#rejection = null;
    this.#drop();
  }

  /** Drops a token the server answered 401 for, keeping the reason for the sign-in form. */
  reject(rejection: Rejection): void {
    this.#rejection = rejection;
    this.#drop();
  }

  #drop(): void {
    const had = this.#token !== null;
    this.#token = null;
    this.#storage?.removeItem(STORAGE_KEY);
    if (had) this.#notify();
  }

  subscribe(listener: Listener): () => void {
    this.#listeners.add(listener);
    return () => this.#listeners.delete(listener);
  }

  #notify(): void {
    for (const listener of this.#listeners) listener(this.#token);
  }
}

function sessionStorageOrNull(): Storage | null {
  try {
    return typeof sessionStorage === "undefined" ? null : sessionStorage;
  } catch {
    // Storage can be disabled by browser policy; the token then lives until the page closes.
    return null;
  }
}

/** The dashboard's token store. */
export const tokens = new TokenStore(sessionStorageOrNull());

/**
 * Takes a token from the login URL's fragment into `store` and rewrites the address without
 * it (no history entry). Returns whether a token was found.
 */
export function captureTokenFromLocation(
  store: TokenStore,
  location: Pick<Location, "hash" | "pathname" | "search">,
  history: Pick<History, "replaceState">,
): boolean {
  const token = tokenFromHash(location.hash);
  if (token === null) return false;
  store.set(token);
  history.replaceState(
    null,
    "",
    `${location.pathname}${location.search}${hashWithoutToken(location.hash)}`,
  );
  return true;
}
