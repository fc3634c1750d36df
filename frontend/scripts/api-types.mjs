// Generates src/api/schema.d.ts from the backend's OpenAPI schema (frontend/openapi.json).
//
//   node scripts/api-types.mjs write   regenerate the committed file
//   node scripts/api-types.mjs check   exit 1 when the committed file differs from a fresh
//                                      generation (the API changed and the types are stale)
//
// Both modes run the same generator with the same options, so `check` after `write` always
// passes; the comparison is byte for byte.

import { readFile, writeFile } from "node:fs/promises";
import { fileURLToPath, pathToFileURL } from "node:url";
import process from "node:process";
import openapiTS, { astToString } from "openapi-typescript";

const root = fileURLToPath(new URL("..", import.meta.url));
const schemaPath = `${root}openapi.json`;
const typesPath = `${root}src/api/schema.d.ts`;

const BANNER = `/**
 * Types of the Spinlab HTTP API, generated from frontend/openapi.json by openapi-typescript.
 * Do not edit: run \`npm run gen:api\` after the backend schema changes.
 */

`;

/** @returns {Promise<string>} */
async function generate() {
  try {
    await readFile(schemaPath, "utf8");
  } catch {
    throw new Error(
      `${schemaPath} not found: the backend writes it (python -m spinlab.api.openapi_export)`,
    );
  }
  const ast = await openapiTS(pathToFileURL(schemaPath), { alphabetize: true });
  return BANNER + astToString(ast);
}

/** @param {string} mode */
async function main(mode) {
  const fresh = await generate();
  if (mode === "write") {
    await writeFile(typesPath, fresh, "utf8");
    console.log(`wrote ${typesPath}`);
    return 0;
  }
  if (mode === "check") {
    /** @type {string} */
    let committed;
    try {
      committed = await readFile(typesPath, "utf8");
    } catch {
      committed = "";
    }
    if (committed !== fresh) {
      console.error(
        "src/api/schema.d.ts is stale: it differs from the types generated from openapi.json. " +
          "Run `npm run gen:api` and commit the result.",
      );
      return 1;
    }
    console.log("src/api/schema.d.ts is up to date with openapi.json");
    return 0;
  }
  console.error("usage: node scripts/api-types.mjs write|check");
  return 2;
}

main(process.argv[2] ?? "").then(
  (code) => process.exit(code),
  /** @param {unknown} error */
  (error) => {
    console.error(error instanceof Error ? error.message : error);
    process.exit(2);
  },
);
