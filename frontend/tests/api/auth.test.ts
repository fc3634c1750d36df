import { describe, expect, it } from "vitest";

import {
  TokenStore,
  captureTokenFromLocation,
  hashWithoutToken,
  tokenFromHash,
} from "../../src/api/auth";

class MemoryStorage {
  readonly items = new Map<string, string>();
  getItem(key: string): string | null {
    return this.items.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    this.items.set(key, value);
  }
  removeItem(key: string): void {
    this.items.delete(key);
  }
}

describe("login URL fragment", () => {
  it.each([
    ["#token=abc-DEF_123", "abc-DEF_123"],
    ["#/spin-decay&token=abc", "abc"],
    ["#token=a%2Bb", "a+b"],
    ["#token=", null],
    ["#/spin-decay", null],
    ["", null],
  ])("reads the token of %j as %j", (hash, token) => {
    expect(tokenFromHash(hash)).toBe(token);
  });

  it.each([
    ["#token=abc", "#/"],
    ["#/spin-decay&token=abc", "#/spin-decay"],
    ["#/spin-decay", "#/spin-decay"],
  ])("rewrites %j as %j", (hash, rewritten) => {
    expect(hashWithoutToken(hash)).toBe(rewritten);
  });

  it("stores the token and removes it from the address without a history entry", () => {
    const store = new TokenStore(new MemoryStorage());
    const replaced: string[] = [];
    const found = captureTokenFromLocation(
      store,
      { hash: "#token=s3cret", pathname: "/", search: "" },
      { replaceState: (_data, _unused, url) => replaced.push(String(url)) },
    );
    expect(found).toBe(true);
    expect(store.token).toBe("s3cret");
    expect(replaced).toEqual(["/#/"]);
  });

  it("leaves the address alone without a token", () => {
    const store = new TokenStore(new MemoryStorage());
    const replaced: string[] = [];
    const found = captureTokenFromLocation(
      store,
      { hash: "#/spin-decay", pathname: "/", search: "" },
      { replaceState: (_data, _unused, url) => replaced.push(String(url)) },
    );
    expect(found).toBe(false);
    expect(replaced).toEqual([]);
    expect(store.token).toBeNull();
  });
});

describe("TokenStore", () => {
  it("keeps the token in its storage across instances (one browser session)", () => {
    const storage = new MemoryStorage();
    new TokenStore(storage).set("  tok  ");
    expect(new TokenStore(storage).token).toBe("tok");
  });

  it("tells subscribers about sign-in, rejection and sign-out", () => {
    const storage = new MemoryStorage();
    const store = new TokenStore(storage);
    const seen: (string | null)[] = [];
    const unsubscribe = store.subscribe((token) => seen.push(token));

    store.set("tok");
    store.reject({ title: "Authentication required", detail: "revoked" });
    expect(store.rejection?.detail).toBe("revoked");
    expect(storage.items.size).toBe(0);
    store.set("new");
    expect(store.rejection).toBeNull();
    store.clear();
    unsubscribe();
    store.set("unseen");

    expect(seen).toEqual(["tok", null, "new", null]);
  });
});
