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
  { ignores: ["**/dist/**", "**/*.js", "**/*.mjs"] },
);
