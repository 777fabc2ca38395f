// ESLint for the generated TypeScript package and the hand-written driver and tests
// (mk/typescript.mk copies this file to build/typescript/, next to the installed tools).
import eslint from "@eslint/js";
import tseslint from "typescript-eslint";

export default tseslint.config(
  eslint.configs.recommended,
  ...tseslint.configs.strictTypeChecked,
  {
    languageOptions: { parserOptions: { projectService: true, tsconfigRootDir: import.meta.dirname } },
    rules: {
      // Spec names (roll_control, reserved_31_36) are the property names: they are the PACKET shape.
      "@typescript-eslint/naming-convention": "off",
    },
  },
  // The inspector page's classic scripts (generated/web, copied to build/typescript/web).
  { files: ["web/**/*.js"], ...tseslint.configs.disableTypeChecked },
  {
    files: ["web/**/*.js"],
    languageOptions: {
      sourceType: "script",
      globals: { window: "readonly", document: "readonly", requestAnimationFrame: "readonly", Option: "readonly", File: "readonly" },
    },
    rules: { "no-unused-vars": ["error", { varsIgnorePattern: "^Inspector$" }], "@typescript-eslint/no-unused-vars": "off" },
  },
  { files: ["web/ui.js"], languageOptions: { globals: { Inspector: "readonly" } } },
  { ignores: ["**/dist/**", "xfgcu/**/*.js", "driver/**/*.js", "**/*.mjs", "node_modules/**", "pack/**"] },
);
