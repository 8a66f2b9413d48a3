// End-to-end test of the review UI (`ov9d annotate serve`) in headless Chromium.
//
//   node tests/browser/review_test.mjs OV9D_BINARY ARTIFACTS_DIR
//   (or OV9D_BIN=… OV9D_ARTIFACTS=… node tests/browser/review_test.mjs)
//
// Proposes the example objects' symmetries into a temp folder, serves them on a free port and
// drives Debian's /usr/bin/chromium with playwright-core (which never downloads a browser: see
// package.json; `PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci` at the repo root installs it):
// accept by key, edit an axis's order by the form and save by key, a stale save from a page that
// loaded an older revision (409), the index's progress, and screenshots of an object page and of
// the index into ARTIFACTS_DIR. Every wait is on a condition with a time limit, never a sleep.
// Exit 0 when all passed; otherwise 1, with what failed on stderr (and failure.png).

import { spawn } from "node:child_process";
import { existsSync, mkdirSync, mkdtempSync, readFileSync, rmSync } from "node:fs";
import { tmpdir } from "node:os";
import { dirname, join, resolve } from "node:path";
import { fileURLToPath } from "node:url";

const REPO = resolve(dirname(fileURLToPath(import.meta.url)), "..", "..");
const CHROMIUM = process.env.OV9D_CHROMIUM || "/usr/bin/chromium";
const WAIT_MS = 60_000;       // one condition: at most ~8 renders of ~0.6 s each, idle
const DEADLINE_MS = 240_000;  // the whole test (~30 s idle); below ctest's TIMEOUT 300, so cleanup runs
const started = Date.now();
const state = { server: {}, tmp: null };  // what cleanup must undo, also on the deadline

const bin = resolve(process.argv[2] || process.env.OV9D_BIN || join(REPO, "build", "ov9d"));
const artifacts = resolve(process.argv[3] || process.env.OV9D_ARTIFACTS || join(REPO, "build", "artifacts"));

class Failure extends Error {}
function fail(message) {
  throw new Failure(message);
}
function check(condition, message) {
  if (!condition) fail(message);
}
function log(message) {
  console.log(`[${((Date.now() - started) / 1000).toFixed(1)} s] ${message}`);
}

// ---- the server ------------------------------------------------------------------------------

function run(args) {
  return new Promise((resolvePromise, reject) => {
    const child = spawn(bin, args, { stdio: ["ignore", "pipe", "pipe"] });
    let out = "";
    child.stdout.on("data", (d) => (out += d));
    child.stderr.on("data", (d) => (out += d));
    child.on("error", (e) => reject(new Failure(`cannot run ${bin}: ${e.message}`)));
    child.on("exit", (code, signal) =>
      code === 0 ? resolvePromise(out)
                 : reject(new Failure(`${bin} ${args.join(" ")} exited with ${code ?? signal}:\n${out}`)));
  });
}

// Starts `ov9d annotate serve … --port 0` and resolves with its origin once it prints
// "serving http://127.0.0.1:PORT/". With setpriv (util-linux) the server also gets SIGTERM if
// this process dies without cleaning up (say, killed by ctest's timeout).
function startServer(annotations, server) {
  const args = ["annotate", "serve", join(REPO, "examples", "objects"),
                "--annotations", annotations, "--port", "0"];
  const setpriv = "/usr/bin/setpriv";
  const [cmd, argv] = existsSync(setpriv) ? [setpriv, ["--pdeathsig", "TERM", bin, ...args]] : [bin, args];
  return new Promise((resolvePromise, reject) => {
    const child = spawn(cmd, argv, { stdio: ["ignore", "pipe", "pipe"] });
    server.child = child;
    server.log = "";
    let stdout = "";
    const timer = setTimeout(() => reject(new Failure(
      `the server printed no "serving http://…" line within ${WAIT_MS / 1000} s:\n${server.log}`)), WAIT_MS);
    child.stdout.on("data", (d) => {
      stdout += d;
      server.log += d;
      const m = stdout.match(/serving (http:\/\/127\.0\.0\.1:(\d+))\/ \(Ctrl-C stops\)/);
      if (m && Number(m[2]) > 0) {
        clearTimeout(timer);
        resolvePromise(m[1]);
      }
    });
    child.stderr.on("data", (d) => (server.log += d));
    child.on("error", (e) => {
      clearTimeout(timer);
      reject(new Failure(`cannot run ${bin}: ${e.message}`));
    });
    child.on("exit", (code, signal) => {
      server.exited = { code, signal };
      clearTimeout(timer);
      reject(new Failure(`the server exited (${code ?? signal}) before serving:\n${server.log}`));
    });
  });
}

async function stopServer(server) {
  const child = server.child;
  if (!child || server.exited || child.exitCode !== null) return;
  const exited = new Promise((r) => child.once("exit", r));
  child.kill("SIGTERM");
  const timer = setTimeout(() => child.kill("SIGKILL"), 5000);
  await exited;
  clearTimeout(timer);
}

// ---- the pages -------------------------------------------------------------------------------

function readAnnotation(dir, name) {
  const path = join(dir, name + ".json");
  try {
    return JSON.parse(readFileSync(path, "utf8"));
  } catch (e) {
    fail(`cannot read ${path}: ${e.message}`);
  }
}

// What a page shows, for failure messages.
async function pageState(page) {
  try {
    return await page.evaluate(() => {
      const text = (id) => (document.getElementById(id) || {}).textContent;
      const views = document.getElementById("views");
      return JSON.stringify({
        url: location.pathname, name: text("name"), status: text("status"), message: text("message"),
        summary: text("summary"),
        views: views ? { src: views.getAttribute("src"), complete: views.complete, naturalWidth: views.naturalWidth } : undefined,
      });
    });
  } catch (e) {
    return `(page state unreadable: ${e.message})`;
  }
}

async function waitFor(page, what, fn, arg) {
  try {
    await page.waitForFunction(fn, arg, { timeout: WAIT_MS });
  } catch (e) {
    fail(`timed out after ${WAIT_MS / 1000} s waiting for ${what}; the page shows ${await pageState(page)}`);
  }
}

// Collects what a page did wrong: script errors, console errors, responses ≥ 400 but for the
// ones the test expects.
function watch(page, label, problems, expected) {
  page.on("pageerror", (e) => problems.push(`${label}: script error: ${e.message}`));
  page.on("console", (m) => {
    // A 409 is expected where the test says so (the response check below judges it); the pages
    // have no favicon, and a 404 for it is no fault of theirs.
    if (m.type() === "error" && !/status of 409/.test(m.text()) && !/\/favicon\.ico$/.test(m.location().url))
      problems.push(`${label}: console error: ${m.text()} (${m.location().url})`);
  });
  page.on("response", (r) => {
    if (r.status() >= 400 && !expected.some((x) => x.status === r.status() && r.url().endsWith(x.path)))
      problems.push(`${label}: ${r.request().method()} ${new URL(r.url()).pathname} → ${r.status()}`);
  });
}

async function openObject(page, origin, name, status) {
  const response = await page.goto(`${origin}/object/${name}`);
  check(response && response.ok(), `GET /object/${name} answered ${response && response.status()}`);
  await waitFor(page, `${name}'s page to show status "${status}" and its views image`,
                ([s]) => document.getElementById("status").textContent === s &&
                         document.getElementById("views").complete &&
                         document.getElementById("views").naturalWidth > 0,
                [status]);
}

async function waitForMessage(page, what, pattern) {
  await waitFor(page, `#message to say ${what}`,
                ([source]) => new RegExp(source).test(document.getElementById("message").textContent),
                [pattern.source]);
  return page.textContent("#message");
}

// Rotation angles (degrees, in [0, 360)) about +z of flattened row-major 4×4 matrices, or a
// failure if one is not a rotation about z.
function anglesAboutZ(matrices, name) {
  return matrices.map((m, k) => {
    check(Array.isArray(m) && m.length === 16, `${name}: symmetries_discrete[${k}] is not 16 numbers: ${JSON.stringify(m)}`);
    const near = (a, b) => Math.abs(a - b) < 1e-6;
    check(near(m[2], 0) && near(m[6], 0) && near(m[8], 0) && near(m[9], 0) && near(m[10], 1) &&
          near(m[11], 0) && near(m[12], 0) && near(m[13], 0) && near(m[14], 0) && near(m[15], 1),
          `${name}: symmetries_discrete[${k}] is not a rotation about z: ${JSON.stringify(m)}`);
    check(near(m[0], m[5]) && near(m[1], -m[4]) && near(m[0] * m[0] + m[4] * m[4], 1),
          `${name}: symmetries_discrete[${k}] is not a rotation: ${JSON.stringify(m)}`);
    return Math.round(((Math.atan2(m[4], m[0]) * 180) / Math.PI + 360) % 360);
  }).sort((a, b) => a - b);
}

// ---- the test --------------------------------------------------------------------------------

async function main() {
  check(existsSync(bin), `no ov9d binary at ${bin} (pass it as the first argument)`);
  check(existsSync(CHROMIUM), `no Chromium at ${CHROMIUM}: apt-get install chromium (make deps does)`);
  let chromium;
  try {
    ({ chromium } = await import("playwright-core"));
  } catch (e) {
    fail(`cannot import playwright-core (${e.message}): run \`PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1 npm ci\` in ${REPO}`);
  }
  mkdirSync(artifacts, { recursive: true });
  for (const f of ["review.png", "index.png", "failure.png"]) rmSync(join(artifacts, f), { force: true });
  const tmp = (state.tmp = mkdtempSync(join(tmpdir(), "ov9d-browser-")));
  const annotations = join(tmp, "annotations");
  const server = state.server;
  let browser = null, pageA = null;
  const problems = [];
  try {
    await run(["annotate", "propose", join(REPO, "examples", "objects"), "--out", annotations]);
    for (const name of ["bottle_001", "can_001", "duck_001", "teapot_001"]) {
      const a = readAnnotation(annotations, name);
      check(a.status === "proposed" && a.revision === 0,
            `ov9d annotate propose wrote ${name} as ${a.status} revision ${a.revision}, not proposed revision 0`);
    }
    log("proposed 4 objects");
    const origin = await startServer(annotations, server);
    log(`serving ${origin}`);

    browser = await chromium.launch({
      executablePath: CHROMIUM, headless: true,
      // As root Chromium needs --no-sandbox; the rest keep it off the (closed) network.
      args: ["--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
             "--disable-background-networking", "--disable-component-update", "--disable-sync"],
    });
    log(`Chromium ${browser.version()}`);
    // Two reviewers, each in their own context (own localStorage, so own reviewer name).
    const newReviewer = async (who) => {
      const context = await browser.newContext({ viewport: { width: 1100, height: 800 } });
      await context.addInitScript((w) => localStorage.setItem("ov9d-reviewer", w), who);
      return context.newPage();
    };
    pageA = await newReviewer("reviewer-a");
    const pageB = await newReviewer("reviewer-b");
    watch(pageA, "page A", problems, []);
    watch(pageB, "page B", problems, [{ status: 409, path: "/api/objects/can_001" }]);

    // Page B loads can_001 first: it keeps revision 0 for the stale save below.
    await openObject(pageB, origin, "can_001", "proposed");
    // 1. Page A opens can_001.
    await openObject(pageA, origin, "can_001", "proposed");
    log("1. can_001 shows proposed with its views");

    // 2. 'a' accepts.
    await pageA.keyboard.press("a");
    let message = await waitForMessage(pageA, "Saved", /^Saved/);
    check(/accepted \(revision 1\)/.test(message), `after 'a' the page says "${message}", not "Saved: accepted (revision 1)."`);
    let can = readAnnotation(annotations, "can_001");
    check(can.status === "accepted" && can.revision === 1,
          `after 'a' can_001.json on disk is ${can.status} revision ${can.revision}, not accepted revision 1`);
    check(can.status_by === "reviewer-a", `can_001.json's status_by is "${can.status_by}", not "reviewer-a"`);
    check((await pageA.textContent("#status")) === "accepted", "after 'a' #status does not show accepted");
    log(`2. 'a': "${message}"; can_001.json accepted, revision 1`);

    // 3. 'n' goes to the next object of the set, duck_001; 'e' edits: the first axis 4-fold about
    // z; 's' saves.
    await Promise.all([pageA.waitForURL("**/object/duck_001", { timeout: WAIT_MS, waitUntil: "commit" }), pageA.keyboard.press("n")])
      .catch(async () => fail(`'n' on can_001 did not go to /object/duck_001; the page shows ${await pageState(pageA)}`));
    await waitFor(pageA, "duck_001's page to show status \"proposed\" and its views image",
                  () => document.getElementById("name").textContent === "duck_001" &&
                        document.getElementById("status").textContent === "proposed" &&
                        document.getElementById("views").complete && document.getElementById("views").naturalWidth > 0);
    await pageA.keyboard.press("e");
    await waitFor(pageA, "'e' to open the edit form with an axis row",
                  () => !document.getElementById("edit-form").hidden && document.querySelector("#edit-form .axis-row"));
    const row = pageA.locator("#edit-form .axis-row").first();
    await row.locator("select.order").selectOption("4");
    await row.locator("input.axis-x").fill("0");
    await row.locator("input.axis-y").fill("0");
    await row.locator("input.axis-z").fill("1");
    await row.locator("input.flip").setChecked(false);
    await pageA.locator("#approximate").setChecked(false);
    // 's' in an input is typing; leave the inputs first, as a reviewer would by clicking the page.
    await pageA.click("h1#name");
    check(await pageA.evaluate(() => document.activeElement === document.body),
          "clicking the heading did not take the focus out of the form's inputs");
    await pageA.keyboard.press("s");
    message = await waitForMessage(pageA, "Saved", /^Saved/);
    check(/edited \(revision 1\)/.test(message), `after 's' the page says "${message}", not "Saved: edited (revision 1)."`);
    const duck = readAnnotation(annotations, "duck_001");
    check(duck.status === "edited" && duck.revision === 1,
          `after the edit duck_001.json on disk is ${duck.status} revision ${duck.revision}, not edited revision 1`);
    check(duck.class === "discrete", `after the edit duck_001.json's class is "${duck.class}", not "discrete"`);
    check(Array.isArray(duck.symmetries_discrete) && duck.symmetries_discrete.length === 3,
          `a 4-fold axis gives 3 discrete symmetries; duck_001.json has ${JSON.stringify(duck.symmetries_discrete)}`);
    const angles = anglesAboutZ(duck.symmetries_discrete, "duck_001.json");
    check(JSON.stringify(angles) === "[90,180,270]", `duck_001.json's symmetries turn by ${angles}°, not 90°, 180°, 270° about z`);
    check(!duck.symmetries_continuous || duck.symmetries_continuous.length === 0,
          `duck_001.json has continuous symmetries after a 4-fold edit: ${JSON.stringify(duck.symmetries_continuous)}`);
    check(await pageA.evaluate(() => document.getElementById("edit-form").hidden), "the edit form is still open after 's' saved");
    log(`3. 'n' → duck_001, 'e', order 4 about z, 's': "${message}"; duck_001.json edited, revision 1, 90/180/270° about z`);

    // 4. Page B still has revision 0 of can_001: 'r' must be refused (409) and said so.
    const [put] = await Promise.all([
      pageB.waitForResponse((r) => r.request().method() === "PUT" && r.url().endsWith("/api/objects/can_001"), { timeout: WAIT_MS }),
      pageB.keyboard.press("r"),
    ]).catch(async () => fail(`'r' on the stale page made no PUT; it shows ${await pageState(pageB)}`));
    check(put.status() === 409, `the stale save answered ${put.status()}, not 409`);
    message = await waitForMessage(pageB, "Not saved", /^Not saved/);
    check(message.includes("revision 1"), `the stale page says "${message}", without "revision 1"`);
    check((await pageB.getAttribute("#message", "class")) === "error", "the stale page's message is not shown as an error");
    can = readAnnotation(annotations, "can_001");
    check(can.status === "accepted" && can.revision === 1,
          `after the refused save can_001.json is ${can.status} revision ${can.revision}, not still accepted revision 1`);
    log(`4. stale 'r': 409, "${message}"; can_001.json still accepted, revision 1`);

    // 5. Screenshots: the edited object, reloaded (the page keeps the checks it loaded with
    // after a save), with its new views and its three checks, then the index.
    await pageA.reload();
    await waitFor(pageA, "duck_001's reloaded page: views of revision 1 and 3 checks, their images loaded",
                  () => {
                    const views = document.getElementById("views");
                    const imgs = [...document.querySelectorAll("#checks figure img")];
                    return document.getElementById("status").textContent === "edited" &&
                           views.complete && views.naturalWidth > 0 && views.getAttribute("src").endsWith("?r=1") &&
                           document.querySelectorAll("#checks figure").length === 3 && imgs.length === 6 &&
                           imgs.every((i) => i.complete && i.naturalWidth > 0);
                  });
    const captions = await pageA.$$eval("#checks figcaption", (cs) => cs.map((c) => c.textContent));
    check(captions.every((c, k) => c.startsWith(`${k + 1}. `) && /about/.test(c)),
          `duck_001's checks are captioned ${JSON.stringify(captions)}`);
    await pageA.screenshot({ path: join(artifacts, "review.png"), fullPage: true });
    await pageA.goto(`${origin}/`);
    await waitFor(pageA, "the index's summary and its 4 rows",
                  () => /reviewed/.test(document.getElementById("summary").textContent) &&
                        document.querySelectorAll("#objects tbody tr").length === 4);
    const summary = await pageA.textContent("#summary");
    check(summary.includes("2 of 4 reviewed"), `the index says "${summary}", not "2 of 4 reviewed"`);
    const rows = await pageA.$$eval("#objects tbody tr", (trs) => trs.map((tr) => [...tr.cells].map((c) => c.textContent)));
    const statusOf = Object.fromEntries(rows.map((r) => [r[0], r[2]]));
    check(JSON.stringify(statusOf) === JSON.stringify({ bottle_001: "proposed", can_001: "accepted", duck_001: "edited", teapot_001: "proposed" }),
          `the index lists ${JSON.stringify(statusOf)}`);
    const bar = await pageA.evaluate(() => document.getElementById("progress-bar").style.width);
    check(bar === "50%", `the progress bar is ${bar} wide, not 50%`);
    await pageA.screenshot({ path: join(artifacts, "index.png"), fullPage: true });
    log(`5. duck_001 reloaded: checks ${JSON.stringify(captions)}; index: "${summary}"; screenshots ${join(artifacts, "review.png")}, ${join(artifacts, "index.png")}`);

    check(problems.length === 0, `the pages went wrong along the way:\n  ${problems.join("\n  ")}`);
  } catch (e) {
    if (pageA) await pageA.screenshot({ path: join(artifacts, "failure.png"), fullPage: true }).catch(() => {});
    if (problems.length && !(e instanceof Failure && e.message.includes("went wrong")))
      e.message += `\nalso seen on the pages:\n  ${problems.join("\n  ")}`;
    if (server.log) e.message += `\nthe server's output:\n${server.log}`;
    throw e;
  } finally {
    if (browser) await browser.close().catch(() => {});
    await stopServer(server);
    rmSync(tmp, { recursive: true, force: true });
  }
}

const deadline = setTimeout(() => {
  console.error(`browser.review: FAILED: not done within ${DEADLINE_MS / 1000} s`);
  if (state.server.child && !state.server.exited) state.server.child.kill("SIGKILL");
  if (state.tmp) rmSync(state.tmp, { recursive: true, force: true });
  process.exit(1);  // Chromium goes with its pipe to this process
}, DEADLINE_MS);

main().then(
  () => {
    clearTimeout(deadline);
    console.log(`browser.review: passed in ${((Date.now() - started) / 1000).toFixed(1)} s`);
  },
  (e) => {
    clearTimeout(deadline);
    console.error(`browser.review: FAILED: ${e instanceof Failure ? e.message : e.stack || e}`);
    process.exitCode = 1;
  });
