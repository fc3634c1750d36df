import { render } from "preact";

import { captureTokenFromLocation, tokens } from "./api/auth";
import { App } from "./app/App";
import "./styles.css";

// The one-click login URL carries the token in the fragment; keep it and clean the address
// before anything renders or a route is read. The listener is registered before the app's
// own, so a link followed in an open tab is cleaned before the route is read too.
const capture = () => captureTokenFromLocation(tokens, window.location, window.history);
capture();
window.addEventListener("hashchange", capture);

const root = document.getElementById("app");
if (root === null) throw new Error("index.html has no #app element");
render(<App />, root);
