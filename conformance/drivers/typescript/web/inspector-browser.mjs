// Drives generated/web/index.html in Debian's headless Chromium through playwright-core (no
// browser download): pastes hex, opens and drops files, builds packets, and prints what the
// page shows as JSON on stdout. tests/test_typescript_inspector.py writes the jobs and compares
// the answers with the Python codec. Usage: node inspector-browser.mjs JOBS.json
import { readFileSync, mkdtempSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { join } from "node:path";
import { chromium } from "playwright-core";

const jobs = JSON.parse(readFileSync(process.argv[2], "utf8"));
const profile = mkdtempSync(join(tmpdir(), "xfgcu-chromium-"));
// A fresh profile each run (Playwright passes it to Chromium as --user-data-dir).
const browser = await chromium.launchPersistentContext(profile, {
  executablePath: jobs.chromium ?? "/usr/bin/chromium",
  headless: true,
  args: ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run", "--disable-background-networking",
         "--disable-component-update", "--disable-sync"],
  viewport: { width: 1500, height: 1000 },
  timeout: 60000,
});
const results = [];
try {
  const page = await browser.newPage();
  const requests = [];
  page.on("request", (r) => { if (!r.url().startsWith("file:")) requests.push(r.url()); });
  const errors = [];
  page.on("pageerror", (e) => errors.push(String(e)));
  await page.goto(jobs.page);

  const readRows = (limit) => page.evaluate((limit) => {
    const ui = window.inspectorUI;
    const out = [];
    for (let i = 0; i < Math.min(ui.state.rows.length, limit); i++) {
      ui.select(i);
      const row = ui.state.rows[i];
      const fields = {};
      for (const el of document.querySelectorAll("#tree .node[data-path]")) {
        const v = el.dataset.value;
        fields[el.dataset.path] = v === "null" ? null : el.dataset.type === "int" ? Number(v) : v;
      }
      const verdict = document.getElementById("verdict");
      out.push({ kind: row.kind, offset: row.offset, length: row.length, stream: row.stream, error: verdict ? verdict.dataset.error || null : null, fields });
    }
    return { summary: document.getElementById("summary").textContent, total: ui.state.rows.length, rows: out };
  }, limit);

  for (const job of jobs.jobs) {
    const started = Date.now();
    if (job.kind === "hex") {
      await page.fill("#hex", job.hex);
      await page.click("#inspect");
    } else if (job.kind === "file" && job.via === "input") {
      await page.setInputFiles("#file", job.path);
      await page.waitForFunction((name) => window.inspectorUI.state.streams.some((s) => s.name.startsWith(name)), job.name);
    } else if (job.kind === "file") {
      const bytes = [...readFileSync(job.path)];
      await page.evaluate(({ bytes, name }) => {
        const dt = new DataTransfer();
        dt.items.add(new File([new Uint8Array(bytes)], name));
        document.dispatchEvent(new DragEvent("drop", { dataTransfer: dt, bubbles: true, cancelable: true }));
      }, { bytes, name: job.name });
      await page.waitForFunction((name) => window.inspectorUI.state.streams.some((s) => s.name.startsWith(name)), job.name);
    } else if (job.kind === "build") {
      await page.selectOption("#b-version", String(job.version));
      await page.selectOption("#b-command", job.command);
      for (const [name, value] of Object.entries(job.values)) {
        const el = page.locator(`#b-params [data-param="${name}"]`);
        if ((await el.evaluate((e) => e.tagName)) === "SELECT") await el.selectOption(String(value));
        else await el.fill(String(value));
      }
      results.push({ name: job.name, out: await page.textContent("#b-out"), error: await page.textContent("#b-error") });
      continue;
    }
    const answer = await readRows(job.limit ?? 100000);
    answer.name = job.name;
    answer.ms = Date.now() - started;
    if (job.hover) {
      // Hover a field in the tree, then a byte in the hex view: each highlights the other.
      await page.evaluate(() => window.inspectorUI.select(window.inspectorUI.state.rows.findIndex((r) => r.kind === "packet")));
      await page.hover(`#tree .node[data-path="${job.hover}"]`);
      answer.hoverBytes = await page.$$eval("#hexview b.hi", (els) => els.map((e) => Number(e.dataset.i)));
      await page.hover(`#hexview b[data-i="${job.hoverByte}"]`);
      answer.hoverNode = await page.$$eval("#tree .node.hi", (els) => els.map((e) => e.dataset.path ?? e.querySelector(".label").textContent));
    }
    if (job.shot) await page.screenshot({ path: job.shot, fullPage: false });
    results.push(answer);
  }
  results.push({ name: "page", errors, requests });
} finally {
  await browser.close();
  rmSync(profile, { recursive: true, force: true });
}
process.stdout.write(JSON.stringify(results) + "\n");
