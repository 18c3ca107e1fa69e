// kao edit in a real browser (issue 17): headless Chromium driven over the DevTools protocol by
// puppeteer-core. On a copy of the demo face in a temp folder: open the page, drag a landmark on
// the front photo (the marker moves, the rendered view changes), save (face.json gets the new
// pixel position and nothing else changes), drag a point outside the photo (the error shows
// beside it), undo, turn the view, flip it to zebra, pose it, and leave with unsaved changes;
// then the address without its token, with another, and a page left open while kao edit was
// started again: each the notice to open the printed address (issue 29). A screenshot of the
// page at each step goes into the output folder.
// Usage: node edit_browser_test.js KAO SOURCE_DIR NODE_DIR OUT_DIR. Exit 77 (skipped) when
// chromium or puppeteer-core is missing (tools/setup installs both).
"use strict";
const fs = require("fs");
const os = require("os");
const path = require("path");
const { spawn } = require("child_process");

const [kao, sourceDir, nodeDir, outDir] = process.argv.slice(2);
const chromium = process.env.KAO_CHROMIUM || "/usr/bin/chromium";

function skip(why) {
  console.log(`SKIPPED: ${why} (tools/setup installs it)`);
  process.exit(77);
}
if (!fs.existsSync(chromium)) skip(`no Chromium at ${chromium}`);
let puppeteer;
try {
  puppeteer = require(path.join(nodeDir, "node_modules", "puppeteer-core"));
} catch (e) {
  skip(`no puppeteer-core in ${nodeDir}`);
}

let passed = 0, failed = 0;
function check(ok, what) {
  if (ok) passed++; else failed++;
  console.log(`${ok ? "ok" : "FAILED"}: ${what}`);
  return ok;
}

// The demo face's file and photos, copied: the test never edits scenes/.
function demoCopy() {
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), "kao-edit-browser-"));
  for (const f of ["face.json", "front.png", "side.png"])
    fs.copyFileSync(path.join(sourceDir, "scenes/faces/lee", f), path.join(dir, f));
  return dir;
}

// Starts `kao edit FACE --port PORT` (0: a free one) with the expression library and resolves
// with its address (token and all) once printed.
function startEditor(face, port = 0) {
  const child = spawn(kao, ["edit", face, "--port", String(port), "--expressions", path.join(sourceDir, "scenes/expressions")],
                      { stdio: ["ignore", "pipe", "pipe"] });
  let out = "", err = "";
  child.stderr.on("data", (d) => { err += d; });
  return new Promise((resolve, reject) => {
    const timer = setTimeout(() => reject(new Error("kao edit printed no address in 60 s: " + err)), 60000);
    child.stdout.on("data", (d) => {
      out += d;
      const m = out.match(/http:\/\/127\.0\.0\.1:(\d+)\/\?token=([0-9a-f]+)/);
      if (m) { clearTimeout(timer); resolve({ child, url: m[0], port: Number(m[1]), token: m[2], stderr: () => err }); }
    });
    child.on("exit", (code) => reject(new Error(`kao edit exited ${code}: ${err}`)));
  });
}

// Waits until the page has no request out and its view shows the current build.
async function settled(page) {
  await page.waitForFunction(() => !document.body.dataset.busy, { timeout: 60000 });
  await page.waitForFunction(() => {
    const img = document.getElementById("view");
    return !document.body.dataset.busy && img.dataset.state === "ready";
  }, { timeout: 60000 });
}

// The view's pixels as a data URL, to compare one view with another.
function viewPixels(page) {
  return page.evaluate(() => {
    const img = document.getElementById("view");
    const c = document.createElement("canvas");
    c.width = img.naturalWidth;
    c.height = img.naturalHeight;
    c.getContext("2d").drawImage(img, 0, 0);
    return c.toDataURL();
  });
}

function markerAt(page, id) {
  return page.$eval(id, (g) => {
    const m = g.getAttribute("transform").match(/translate\(([-\d.e]+),([-\d.e]+)\)/);
    return [Number(m[1]), Number(m[2])];
  });
}

async function drag(page, selector, dx, dy) {
  const box = await (await page.$(selector)).boundingBox();
  const x = box.x + box.width / 2, y = box.y + box.height / 2;
  await page.mouse.move(x, y);
  await page.mouse.down();
  await page.mouse.move(x + dx, y + dy, { steps: 8 });
  await page.mouse.up();
}

// The exit code of a child process (at once if it has exited already).
function exitCode(child) {
  if (child.exitCode !== null) return Promise.resolve(child.exitCode);
  return new Promise((resolve) => child.on("exit", (c) => resolve(c)));
}

async function main() {
  fs.rmSync(outDir, { recursive: true, force: true });  // this run's screenshots only
  fs.mkdirSync(outDir, { recursive: true });
  const dir = demoCopy();
  const face = path.join(dir, "face.json");
  const original = fs.readFileSync(face, "utf8");
  let editor = await startEditor(face);
  const browser = await puppeteer.launch({ executablePath: chromium, headless: true,
                                           args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"] });
  try {
    const page = await browser.newPage();
    await page.setViewport({ width: 1500, height: 820 });
    const shot = (name) => page.screenshot({ path: path.join(outDir, name) });
    await page.goto(editor.url);
    await page.waitForSelector("#front-prn");
    await settled(page);
    await shot("1-opened.png");
    check(await page.$$eval("#svg-front .marker", (m) => m.length) === 43, "43 markers on the front photo");
    check(await page.$$eval("#svg-side .marker", (m) => m.length) === 27, "27 markers on the side photo");
    check(await page.$eval("#svg-front .outline", (p) => p.getAttribute("d").length > 100), "the outline curve over the front photo");

    // 1. Drag the nose tip on the front photo.
    const before = await markerAt(page, "#front-prn");
    const viewBefore = await viewPixels(page);
    await drag(page, "#front-prn circle", 14, 0);
    await settled(page);
    await shot("2-dragged.png");
    const after = await markerAt(page, "#front-prn");
    check(after[0] - before[0] > 10 && Math.abs(after[1] - before[1]) < 3,
          `the marker moved right: [${before}] -> [${after}]`);
    check((await viewPixels(page)) !== viewBefore, "the rendered view changed");
    check(await page.$eval("#status", (s) => s.textContent.startsWith("unsaved")), "the page shows unsaved changes");

    // 2. Save: the new pixel position in face.json and nothing else changed.
    await page.click("#save");
    await page.waitForFunction(() => document.getElementById("status").textContent.startsWith("saved"), { timeout: 60000 })
      .catch(() => {});
    await settled(page);
    await shot("3-saved.png");
    const saved = fs.readFileSync(face, "utf8");
    const want = JSON.parse(original);
    const state = await page.evaluate((token) => fetch("/api/state", { headers: { "X-Kao-Token": token } })
      .then((r) => r.json()), editor.token);
    want.photos.front.points.prn = state.photos.front.points.prn;
    check(JSON.stringify(JSON.parse(saved)) === JSON.stringify(want), "face.json holds the new prn and is otherwise unchanged");
    check(Math.abs(JSON.parse(saved).photos.front.points.prn[0] - after[0]) < 0.01, "the saved x is the marker's");
    const a = original.split("\n"), b = saved.split("\n");
    const changed = a.filter((line, i) => line !== b[i]).length;
    check(a.length === b.length && changed <= 2, `only prn's lines differ in the text (${changed} lines)`);
    check(await page.$eval("#status", (s) => s.textContent.startsWith("saved")), "the page shows it saved");

    // 3. A point dragged off the photo: the error beside it.
    const img = await (await page.$("#photo-front")).boundingBox();
    const ch = await (await page.$("#front-ch_l circle")).boundingBox();
    await drag(page, "#front-ch_l circle", img.x + img.width + 30 - ch.x, 0);
    await page.waitForSelector('.point-error[data-landmark="ch_l"]', { timeout: 60000 });
    await page.waitForFunction(() => !document.body.dataset.busy);
    await shot("4-outside.png");
    const error = await page.$eval('.point-error[data-landmark="ch_l"]', (e) => e.textContent);
    check(error.includes("ch_l") && error.includes("outside the front photo"), `the error names the point: "${error}"`);
    const errorBox = await (await page.$('.point-error[data-landmark="ch_l"]')).boundingBox();
    const marker = await (await page.$("#front-ch_l circle")).boundingBox();
    check(Math.hypot(errorBox.x - marker.x, errorBox.y - marker.y) < 60, "the error is beside the marker");
    check(await page.$eval("#view-note", (n) => n.textContent.includes("cannot be built")), "the view says the face cannot be built");

    // 4. Undo brings it back and clears the error.
    await page.click("#undo");
    await page.waitForFunction(() => !document.querySelector(".point-error"), { timeout: 60000 }).catch(() => {});
    await settled(page);
    await shot("5-undone.png");
    check(!(await page.$(".point-error")), "undo clears the error");
    check(await page.$eval("#status", (s) => s.textContent.startsWith("saved")), "after undo the page matches the file");

    // 5. The view turned to three-quarter, then as zebra stripes, then posed by an expression.
    await page.click('button[data-yaw="45"]');
    await settled(page);
    await shot("6-three-quarter.png");
    const turned = await viewPixels(page);
    check(turned !== viewBefore, "the three-quarter view differs from the front");
    await page.select("#view-kind", "zebra");
    await settled(page);
    await shot("7-zebra.png");
    const zebra = await viewPixels(page);
    check(zebra !== turned, "the zebra view differs from the textured one");
    await page.select("#view-kind", "textured");
    await page.select("#expression", "jaw_open");
    await page.$eval("#weight", (w) => { w.value = "1"; w.dispatchEvent(new Event("input")); });
    await settled(page);
    await shot("8-jaw-open.png");
    check((await viewPixels(page)) !== turned, "jaw_open at weight 1 changes the view");

    // 6. The wheel zooms the front photo about the cursor: the mouth corners come apart on screen,
    //    their markers keep their size, a double click fits the photo again.
    const centre = async (sel) => { const b = await (await page.$(sel)).boundingBox(); return [b.x + b.width / 2, b.y + b.height / 2, b.width]; };
    const [lx, ly, lw] = await centre("#front-ch_l circle"), [rx, ry] = await centre("#front-ch_r circle");
    await page.mouse.move((lx + rx) / 2, (ly + ry) / 2);
    for (let i = 0; i < 5; ++i) await page.mouse.wheel({ deltaY: -200 });
    await page.waitForFunction(() => document.querySelector(".photo-frame.zoomed"), { timeout: 10000 }).catch(() => {});
    await shot("9-zoomed.png");
    const [zlx, zly, zlw] = await centre("#front-ch_l circle"), [zrx, zry] = await centre("#front-ch_r circle");
    check(Math.hypot(zlx - zrx, zly - zry) > 3 * Math.hypot(lx - rx, ly - ry),
          `zoomed, the mouth corners are more than 3 times further apart (${Math.hypot(lx - rx, ly - ry).toFixed(1)} -> ${Math.hypot(zlx - zrx, zly - zry).toFixed(1)} px)`);
    check(Math.abs(zlw - lw) < 1.5, `a marker keeps its size on screen (${lw.toFixed(1)} -> ${zlw.toFixed(1)} px)`);
    await page.mouse.click(20, 300, { count: 2 });
    const [flx] = await centre("#front-ch_l circle");
    check(Math.abs(flx - lx) < 1, "a double click fits the photo again");

    // 7. Leaving with unsaved changes asks first.
    await drag(page, "#front-gn circle", 0, 6);
    await settled(page);
    let asked = null;
    page.on("dialog", (d) => { asked = d.type(); d.accept(); });
    await page.goto("about:blank");
    check(asked === "beforeunload", `leaving with unsaved changes asks first (${asked})`);

    // 8. The address without its token, or with another one: the notice, not the editor.
    const bare = editor.url.replace(/\?.*$/, "");
    let res = await page.goto(bare);
    await shot("10-no-token.png");
    check(res.status() === 403 && (await page.$eval(".reason", (e) => e.textContent)).includes("no session token"),
          "the address without its token is the notice to open the printed one");
    check(!(await page.$("#photos")), "without its token there is no editor");
    res = await page.goto(bare + "?token=" + "0".repeat(48));
    check(res.status() === 403 && (await page.$eval(".reason", (e) => e.textContent)).includes("not this session's"),
          "an address with another token is the notice too");

    // 9. The page left open while kao edit is started again on its port: its next request
    //    (Save) is refused, and the page turns into the notice without asking to leave.
    await page.goto(editor.url);
    await settled(page);
    editor.child.kill("SIGTERM");
    const first = await exitCode(editor.child);
    check(first === 0, `kao edit stopped on SIGTERM (exit ${first})`);
    editor = await startEditor(face, editor.port);
    asked = null;
    await page.click("#save");
    await page.waitForSelector("body.notice", { timeout: 30000 }).catch(() => {});
    await shot("11-stale-token.png");
    check(await page.$("body.notice") !== null, "a page of an earlier session turns into the notice");
    check(asked === null, `it leaves without asking (${asked})`);
  } finally {
    await browser.close();
    editor.child.kill("SIGTERM");
  }
  const code = await exitCode(editor.child);
  check(code === 0, `kao edit stopped on SIGTERM (exit ${code})`);
  fs.rmSync(dir, { recursive: true, force: true });
  console.log(`screenshots in ${outDir}`);
  console.log(`${passed} passed, ${failed} failed`);
  process.exit(failed ? 1 : 0);
}

main().catch((e) => {
  console.error(e);
  process.exit(1);
});
