import type { ComponentType } from "preact";
import { useEffect, useState } from "preact/hooks";

import { type Rejection, type TokenStore, tokens } from "../api/auth";
import { IdentityContext, useIdentity, VIEWER_TOOLTIP } from "./identity";
import { WORKSPACES } from "../workspaces/registry";
import type { WorkspaceDefinition } from "../workspaces/workspace";
import { hashFor, workspaceForHash } from "./routing";
import { SignIn } from "./SignIn";

interface Session {
  readonly token: string | null;
  readonly rejection: Rejection | null;
}

function useSession(store: TokenStore): Session {
  const read = (): Session => ({ token: store.token, rejection: store.rejection });
  const [session, setSession] = useState<Session>(read);
  useEffect(() => store.subscribe(() => setSession(read())), [store]);
  return session;
}

function useActiveWorkspace(): WorkspaceDefinition | undefined {
  const [hash, setHash] = useState(() => window.location.hash);
  useEffect(() => {
    const onChange = () => setHash(window.location.hash);
    window.addEventListener("hashchange", onChange);
    return () => window.removeEventListener("hashchange", onChange);
  }, []);
  return workspaceForHash(hash, WORKSPACES);
}

type Loaded =
  | { readonly state: "loading"; readonly id: string }
  | { readonly state: "ready"; readonly id: string; readonly component: ComponentType }
  | { readonly state: "failed"; readonly id: string; readonly message: string };

function WorkspaceView({ workspace }: { readonly workspace: WorkspaceDefinition }) {
  const [loaded, setLoaded] = useState<Loaded>({ state: "loading", id: workspace.id });
  useEffect(() => {
    let current = true;
    setLoaded({ state: "loading", id: workspace.id });
    workspace.load().then(
      (module) => {
        if (current) setLoaded({ state: "ready", id: workspace.id, component: module.default });
      },
      (error: unknown) => {
        const message = error instanceof Error ? error.message : String(error);
        if (current) setLoaded({ state: "failed", id: workspace.id, message });
      },
    );
    return () => {
      current = false;
    };
  }, [workspace]);

  if (loaded.id !== workspace.id || loaded.state === "loading") {
    return <p class="workspace-status">Loading {workspace.title}…</p>;
  }
  if (loaded.state === "failed") {
    return (
      <p class="workspace-status problem" role="alert">
        {workspace.title} could not be loaded: {loaded.message}. Reload the page to retry.
      </p>
    );
  }
  const Workspace = loaded.component;
  return <Workspace />;
}

/**
 * Whether the collapsed navigation's workspace list is open: it closes when a workspace is
 * chosen, on Escape and on a click elsewhere. Wide windows show the list as tabs (CSS) and
 * ignore the state.
 */
function useMenu(active: WorkspaceDefinition | undefined) {
  const [open, setOpen] = useState(false);
  useEffect(() => setOpen(false), [active]);
  useEffect(() => {
    if (!open) return;
    const onKey = (event: KeyboardEvent) => {
      if (event.key === "Escape") setOpen(false);
    };
    const onClick = (event: MouseEvent) => {
      const target = event.target;
      if (target instanceof Element && target.closest(".app-header") === null) setOpen(false);
    };
    window.addEventListener("keydown", onKey);
    window.addEventListener("click", onClick);
    return () => {
      window.removeEventListener("keydown", onKey);
      window.removeEventListener("click", onClick);
    };
  }, [open]);
  return { open, toggle: () => setOpen((was) => !was), close: () => setOpen(false) };
}

export function App() {
  const active = useActiveWorkspace();
  const session = useSession(tokens);
  const signedIn = session.token !== null;
  const identity = useIdentity(session.token);
  const menu = useMenu(active);
  useEffect(() => {
    document.title = active ? `${active.title} · Spinlab` : "Spinlab";
  }, [active]);

  return (
    <div class="app">
      <header class="app-header">
        <a class="brand" href={active ? hashFor(active) : "#/"}>
          Spinlab
        </a>
        {/* Shown instead of the tabs on narrow windows (phones, small laptops): the tabs of
            four workspaces and the header's links did not fit in one row. */}
        <button
          type="button"
          class="workspace-menu-button"
          data-testid="workspace-menu-button"
          aria-expanded={menu.open}
          aria-controls="workspace-switcher"
          aria-label={`Workspaces (now ${active?.title ?? "none"})`}
          onClick={menu.toggle}
        >
          <span class="menu-icon" aria-hidden="true">
            ☰
          </span>
          <span class="menu-current">{active?.title ?? "Workspaces"}</span>
        </button>
        <nav
          id="workspace-switcher"
          class={menu.open ? "workspace-switcher open" : "workspace-switcher"}
          aria-label="Workspaces"
          data-testid="workspace-switcher"
        >
          {WORKSPACES.map((workspace) => (
            <a
              key={workspace.id}
              href={hashFor(workspace)}
              title={workspace.summary}
              class={workspace === active ? "workspace-tab active" : "workspace-tab"}
              aria-current={workspace === active ? "page" : undefined}
              data-testid={`workspace-tab-${workspace.id}`}
              onClick={menu.close}
            >
              {workspace.title}
            </a>
          ))}
          {signedIn && identity !== null && (
            <span class="menu-identity" data-testid="menu-identity">
              Signed in as {identity.name} ({identity.role})
            </span>
          )}
        </nav>
        <a class="header-link" href="/docs" target="_blank" rel="noopener">
          API docs
        </a>
        {signedIn && identity !== null && (
          <span
            class="header-identity"
            data-testid="header-identity"
            data-role={identity.role}
            title={identity.role === "viewer" ? VIEWER_TOOLTIP : `Signed in as ${identity.name}`}
          >
            {identity.name} <span class="header-role">{identity.role}</span>
          </span>
        )}
        {signedIn && (
          <button
            type="button"
            class="header-button"
            data-testid="sign-out"
            onClick={() => tokens.clear()}
          >
            Sign out
          </button>
        )}
      </header>
      <main class="app-main">
        {!signedIn ? (
          <SignIn store={tokens} rejection={session.rejection} />
        ) : active ? (
          <IdentityContext.Provider value={identity}>
            <WorkspaceView key={session.token} workspace={active} />
          </IdentityContext.Provider>
        ) : (
          <p>No workspace is registered.</p>
        )}
      </main>
    </div>
  );
}
