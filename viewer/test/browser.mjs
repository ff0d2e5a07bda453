// Drives animation pages in headless Chromium (puppeteer-core, Debian's
// /usr/bin/chromium) and checks them as a user would see them.
//
//   node viewer/test/browser.mjs [--page P.html] [--missing M.html]
//        [--meshes R.html] [--tilt E.html --tilt-min DEG --tilt-max DEG]
//        [--bodies B.html --body PANEL,ACTOR,FRAME,T,X,Y,Z]...
//        [--screenshot OUT.png [--at T]]
//
// --page: a page with at least one moving trajectory. Checks: no console
// error, no request other than file:, data:, blob:; the canvas is not
// blank; the picture at the end differs from the start (the robot moved);
// the time slider moves time. --missing: a page whose URDF names a mesh that
// does not exist: a warning is shown and the stick figure is on. --meshes: a
// robot drawn from mesh files: meshes decoded (vertices > 0) and drawn, no
// mesh warning, canvas not blank. --tilt: two panels (Path A, Path B): the
// drawn base frame `base` of panel 0 turns by at most --tilt-max degrees
// from its start, that of panel 1 by at least --tilt-min, over the run; and
// the pixels of the base body region differ more in panel 1. --bodies: a
// page with extra bodies; each --body names a frame of an actor and its
// expected world position at time T (m, within 1 mm).
// Every page: no console error and no request other than file:/data:/blob:.
// Prints one `ok`/`FAIL` line per check and `N passed, N failed`; exit 1 on
// any failure.

import puppeteer from 'puppeteer-core';
import { pathToFileURL } from 'node:url';
import path from 'node:path';

const args = process.argv.slice(2);
const opt = (name) => {
  const i = args.indexOf(name);
  return i >= 0 ? args[i + 1] : undefined;
};
const opts = (name) => args.flatMap((a, i) => (a === name ? [args[i + 1]] : []));
const browserPath = process.env.CHROMIUM || '/usr/bin/chromium';
let passed = 0;
let failed = 0;
function check(name, ok, detail = '') {
  if (ok) passed++; else failed++;
  console.log(`${ok ? 'ok  ' : 'FAIL'} ${name}${detail ? ' — ' + detail : ''}`);
}

// In the page: the WebGL canvas downsampled to `width` px wide, RGBA.
async function pixels(page, width = 160) {
  return page.evaluate((w) => {
    window.spacearm.render();
    const src = document.querySelector('canvas');
    const h = Math.max(1, Math.round((src.height / src.width) * w));
    const c = document.createElement('canvas');
    c.width = w; c.height = h;
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, w, h);
    return Array.from(g.getImageData(0, 0, w, h).data);
  }, width);
}

const background = [0x10, 0x14, 0x1c];
const nonBackground = (px) => {
  let n = 0;
  for (let i = 0; i < px.length; i += 4) {
    if (Math.abs(px[i] - background[0]) + Math.abs(px[i + 1] - background[1]) + Math.abs(px[i + 2] - background[2]) > 30) n++;
  }
  return n / (px.length / 4);
};
const difference = (a, b) => {
  let n = 0;
  for (let i = 0; i < a.length; i += 4) {
    if (Math.abs(a[i] - b[i]) + Math.abs(a[i + 1] - b[i + 1]) + Math.abs(a[i + 2] - b[i + 2]) > 40) n++;
  }
  return n / (a.length / 4);
};

async function open(browser, file) {
  const page = await browser.newPage();
  await page.setViewport({ width: 1280, height: 720 });
  const errors = [];
  const foreign = [];
  page.on('console', (m) => { if (m.type() === 'error') errors.push(m.text()); });
  page.on('pageerror', (e) => errors.push(String(e)));
  page.on('request', (r) => {
    const u = r.url();
    if (!/^(file|data|blob):/.test(u)) foreign.push(u);
  });
  await page.goto(pathToFileURL(path.resolve(file)).href, { waitUntil: 'load' });
  await page.waitForFunction(() => window.spacearm && window.spacearm.ready, { timeout: 30000 });
  if (!(await firstFrame(page))) check(`${path.basename(file)}: first frame drawn within 30 s`, false);
  return { page, errors, foreign };
}

// Waits (up to 30 s) until the WebGL canvas holds a drawn frame: some of
// its pixels are the scene's background colour. A canvas read before the
// first frame is presented comes back all transparent (every pixel "not
// background"), which on a loaded machine made the start and the end of a
// run look the same. False (a failed check in `open`) if it never does.
async function firstFrame(page) {
  for (let i = 0; i < 300; i++) {
    if (nonBackground(await pixels(page)) < 0.99) return true;
    await new Promise((r) => setTimeout(r, 100));
  }
  return false;
}

function clean(what, errors, foreign) {
  check(`${what}: no console error`, errors.length === 0, errors.join(' | '));
  check(`${what}: no network request`, foreign.length === 0, foreign.join(' '));
}

// The page named by the option `flag`, if given: `body(page)`, then the
// checks every such page gets, named `what: ...`: the canvas not blank
// (more than `minCover` of the pixels drawn; none when null), no console
// error, no network request.
async function onPage(flag, what, minCover, body) {
  const file = opt(flag);
  if (!file) return;
  const { page, errors, foreign } = await open(browser, file);
  await body(page);
  if (minCover !== null) {
    const cover = nonBackground(await pixels(page));
    check(`${what}: canvas not blank`, cover > minCover, `${(100 * cover).toFixed(1)} %`);
  }
  clean(what, errors, foreign);
  await page.close();
}

// With --screenshot OUT: the page at time --at (default `t`) saved to OUT.
async function screenshot(page, t) {
  const out = opt('--screenshot');
  if (!out) return;
  await page.evaluate((x) => window.spacearm.seek(x), Number(opt('--at') ?? t));
  await page.screenshot({ path: out });
  console.log(`wrote ${out}`);
}

const browser = await puppeteer.launch({
  executablePath: browserPath,
  headless: true,
  args: ['--no-sandbox', '--use-gl=swiftshader', '--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist'],
});
try {
  const main = opt('--page');
  if (main) {
    const { page, errors, foreign } = await open(browser, main);
    const [t0, t1] = await page.evaluate(() => window.spacearm.duration);
    await page.evaluate((t) => window.spacearm.seek(t), t0);
    const start = await pixels(page);
    const cover = nonBackground(start);
    check('canvas not blank', cover > 0.02, `${(100 * cover).toFixed(1)} % of pixels drawn`);
    await page.evaluate((t) => window.spacearm.seek(t), t1);
    const end = await pixels(page);
    const moved = difference(start, end);
    check('robot moves between start and end', moved > 0.002, `${(100 * moved).toFixed(2)} % of pixels changed`);
    // The slider: half way along its range is half way in time.
    const t = await page.evaluate(() => {
      const s = document.getElementById('sa-slider');
      s.value = 500;
      s.dispatchEvent(new Event('input'));
      return window.spacearm.time;
    });
    const mid = (t0 + t1) / 2;
    check('slider moves time', Math.abs(t - mid) <= 0.002 * (t1 - t0) + 1e-9, `t = ${t} (expected ${mid})`);
    await screenshot(page, t1);
    check('no console error', errors.length === 0, errors.join(' | '));
    check('no network request', foreign.length === 0, foreign.join(' '));
    await page.close();
  }
  await onPage('--meshes', 'meshes', 0.01, async (page) => {
    const r = await page.evaluate(() => ({
      vertices: window.spacearm.meshVertexCount,
      objects: window.spacearm.meshObjects,
      warnings: window.spacearm.warnings,
    }));
    check('meshes: vertices decoded', r.vertices > 0, `${r.vertices} vertices`);
    check('meshes: mesh objects drawn', r.objects > 0, `${r.objects} meshes`);
    const meshWarnings = r.warnings.filter((w) => /mesh|\.dae|\.stl|\.obj/i.test(w));
    check('meshes: no mesh warning', meshWarnings.length === 0, meshWarnings.join(' | '));
  });
  await onPage('--tilt', 'tilt', null, async (page) => {
    // Drawn rotation (deg) of frame `base` of each panel's robot from its
    // start, sampled along the run.
    const r = await page.evaluate(() => {
      const s = window.spacearm;
      const [t0, t1] = s.duration;
      const angle = (a, b) => {
        const d = Math.abs(a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]);
        return (2 * Math.acos(Math.min(1, d)) * 180) / Math.PI;
      };
      const out = [];
      for (let p = 0; p < s.runs.length; p++) {
        s.seek(t0);
        const q0 = s.framePose(p, 0, 'base').quaternion;
        let max = 0;
        let tmax = t0;
        for (let k = 1; k <= 200; k++) {
          const t = t0 + ((t1 - t0) * k) / 200;
          s.seek(t);
          const a = angle(q0, s.framePose(p, 0, 'base').quaternion);
          if (a > max) { max = a; tmax = t; }
        }
        out.push({ label: s.runs[p], max, tmax });
      }
      return { panels: out, t0, t1 };
    });
    const [a, b] = r.panels;
    const lo = Number(opt('--tilt-min'));
    const hi = Number(opt('--tilt-max'));
    check('tilt: two panels', r.panels.length === 2, r.panels.map((p) => p.label).join(', '));
    check(`tilt: ${a.label} base stays level (drawn)`, a.max <= hi, `max ${a.max.toFixed(4)}° (limit ${hi}°)`);
    check(`tilt: ${b.label} base tilts (drawn)`, b.max >= lo, `max ${b.max.toFixed(3)}° at t = ${b.tmax.toFixed(2)} s (at least ${lo}°)`);
    // Pixels: the region of each panel's base body at the start against the
    // time of Path B's largest tilt, with every other object hidden.
    const diff = [];
    for (let p = 0; p < 2; p++) {
      await page.evaluate((p, t) => window.spacearm.isolateBase(p, t), p, r.t0);
      const start = await pixels(page, 1280);
      await page.evaluate((p, t) => window.spacearm.isolateBase(p, t), p, b.tmax);
      const end = await pixels(page, 1280);
      diff.push(difference(start, end));
    }
    await page.evaluate(() => window.spacearm.isolateBase(null));
    check('tilt: base pixels change more in Path B', diff[1] > 2 * diff[0] && diff[1] > 0.0005,
      `changed pixels: ${(100 * diff[0]).toFixed(3)} % (A), ${(100 * diff[1]).toFixed(3)} % (B)`);
    await screenshot(page, b.tmax);
  });
  await onPage('--bodies', 'bodies', 0.01, async (page) => {
    for (const spec of opts('--body')) {
      const [p, a, frame, t, x, y, z] = spec.split(',');
      const got = await page.evaluate((p, a, frame, t) => {
        window.spacearm.seek(t);
        return window.spacearm.framePose(p, a, frame).position;
      }, Number(p), Number(a), frame, Number(t));
      const want = [Number(x), Number(y), Number(z)];
      const err = Math.hypot(got[0] - want[0], got[1] - want[1], got[2] - want[2]);
      check(`bodies: ${frame} of actor ${a} in panel ${p} at t = ${t}`, err < 1e-3,
        `at (${got.map((v) => v.toFixed(4)).join(', ')}), expected (${want.join(', ')})`);
    }
  });
  await onPage('--missing', 'missing mesh', 0.01, async (page) => {
    const r = await page.evaluate(() => ({
      warnings: window.spacearm.warnings,
      shown: Array.from(document.querySelectorAll('.sa-warning')).map((e) => e.textContent),
      sticks: window.spacearm.sticksVisible,
    }));
    check('missing mesh: warning shown', r.shown.some((w) => /not found/.test(w)), r.shown.join(' | '));
    check('missing mesh: stick figure on', r.sticks === true);
  });
} finally {
  await browser.close();
}
console.log(`${passed} passed, ${failed} failed`);
process.exit(failed ? 1 : 0);
