// ESLint flat config: typescript-eslint's strict and stylistic rule sets, with type information
// from the two TypeScript projects (the app and its tests; the Node-side build scripts).
import { defineConfig } from "eslint/config";
import tseslint from "typescript-eslint";

export default defineConfig(
  { ignores: ["dist/", "src/api/schema.d.ts"] },
  tseslint.configs.strictTypeChecked,
  tseslint.configs.stylisticTypeChecked,
  {
    languageOptions: {
      parserOptions: {
        project: ["./tsconfig.json", "./tsconfig.node.json"],
        tsconfigRootDir: import.meta.dirname,
      },
    },
    linterOptions: { reportUnusedDisableDirectives: "error" },
    rules: {
      // `const { figures: _figures, ...rest } = fit` is how a key is left out of a copy.
      "@typescript-eslint/no-unused-vars": ["error", { ignoreRestSiblings: true }],
      // `onClick={() => setOpen(false)}` is how Preact handlers and effects are written; a
      // void call in an arrow's shorthand body is not a confusion, elsewhere it still is.
      "@typescript-eslint/no-confusing-void-expression": ["error", { ignoreArrowShorthand: true }],
      // Counts, indices and line numbers go into messages as plain integers; measured values
      // are formatted on purpose (format/numbers.ts), so `${n}` on a number is not a mistake.
      "@typescript-eslint/restrict-template-expressions": [
        "error",
        {
          allowNumber: true,
          allowAny: false,
          allowBoolean: false,
          allowNever: false,
          allowNullish: false,
          allowRegExp: false,
        },
      ],
    },
  },
);
