// Browser test of the viewer served by `pcmdm serve`, in headless Chromium driven by
// playwright-core: open the page, add two prompts, see the animation advance and the canvas drawn,
// download the BVH, and take a screenshot.
//   node viewer_test.mjs URL OUT_DIR ["text:seconds" ...]   (default: "walk forward:1" "turn left:0.8")
// SHOT_AT=0.4 pauses at 40% of the timeline for the screenshot (default: wherever it is playing).
// Exit 0 = pass, 1 = fail (the reason on stderr). Needs /usr/bin/chromium (or $CHROMIUM) and
// web/node_modules/playwright-core (web/build.sh installs it).
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath, pathToFileURL } from 'node:url';

const here = path.dirname(fileURLToPath(import.meta.url));
const playwright = path.join(here, '..', '..', 'web', 'node_modules', 'playwright-core', 'index.mjs');
const { chromium } = await import(pathToFileURL(playwright).href);

const [url, outDir, ...promptArgs] = process.argv.slice(2);
if (!url || !outDir) {
  console.error('usage: node viewer_test.mjs URL OUT_DIR ["text:seconds" ...]');
  process.exit(2);
}
const prompts = (promptArgs.length ? promptArgs : ['walk forward:1', 'turn left:0.8']).map((a) => {
  const i = a.lastIndexOf(':');
  return { text: a.slice(0, i), seconds: Number(a.slice(i + 1)) };
});
fs.mkdirSync(outDir, { recursive: true });

function check(condition, message) {
  if (!condition) throw new Error(message);
}

const profile = fs.mkdtempSync(path.join(os.tmpdir(), 'pcmdm-chromium-'));
const context = await chromium.launchPersistentContext(profile, {
  executablePath: process.env.CHROMIUM || '/usr/bin/chromium',
  headless: true,
  acceptDownloads: true,
  viewport: { width: 1280, height: 720 },
  args: ['--headless', '--no-sandbox', '--disable-gpu', '--disable-quic', '--no-first-run',
    '--disable-background-networking', '--disable-component-update', '--disable-sync',
    '--enable-unsafe-swiftshader'],
});
const errors = [];
let failed = false;
try {
  const page = context.pages()[0] || (await context.newPage());
  page.on('pageerror', (e) => errors.push(`page error: ${e.message}`));
  page.on('console', (m) => { if (m.type() === 'error') errors.push(`console: ${m.text()}`); });
  page.on('response', (r) => { if (r.status() >= 400) errors.push(`HTTP ${r.status()} for ${r.url()}`); });
  page.setDefaultTimeout(60000);
  await page.goto(url);
  await page.waitForSelector('body[data-ready="true"]');

  const addPrompt = async (text, seconds, count) => {
    await page.fill('#prompt-text', text);
    await page.fill('#prompt-seconds', String(seconds));
    await page.click('#add-button');
    await page.waitForFunction((n) => document.querySelectorAll('#segment-list li').length === n, count);
    const error = await page.textContent('#error');
    check(!error, `adding "${text}" failed: ${error}`);
  };
  const model = await (await fetch(new URL('/api/model', url))).json();
  for (let i = 0; i < prompts.length; ++i) await addPrompt(prompts[i].text, prompts[i].seconds, i + 1);
  const frames = prompts.reduce((n, p) => n + Math.round(p.seconds * model.fps), 0);
  const timeline = await page.$$eval('#segments div', (ds) => ds.map((d) => [d.textContent, d.style.background]));
  check(timeline.length === prompts.length && timeline.every((t, i) => t[0] === prompts[i].text),
    `timeline shows ${JSON.stringify(timeline)}`);
  check(new Set(timeline.map((t) => t[1])).size === Math.min(prompts.length, 8), 'segments share a colour');
  const counter = await page.textContent('#frame-counter');
  check(counter.includes(`/ ${frames} `), `frame counter says "${counter}", expected ${frames} frames`);

  // The animation advances: the frame counter moves by itself.
  const frameNow = () => page.$eval('#frame-counter', (e) => Number(e.dataset.frame));
  const seen = new Set([await frameNow()]);
  for (let i = 0; i < 20 && seen.size < 3; ++i) {
    await page.waitForTimeout(150);
    seen.add(await frameNow());
  }
  check(seen.size >= 3, `the frame counter did not move: ${[...seen]}`);

  // The canvas is not blank: the skeleton is drawn in its segment's (saturated) colour, while the
  // background, floor and grid are grey.
  const pixels = await page.evaluate(() => {
    const src = document.getElementById('scene');
    const c = document.createElement('canvas');
    c.width = 320;
    c.height = Math.round((320 * src.height) / src.width);
    const g = c.getContext('2d');
    g.drawImage(src, 0, 0, c.width, c.height);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    let coloured = 0, lit = 0;
    for (let i = 0; i < d.length; i += 4) {
      const hi = Math.max(d[i], d[i + 1], d[i + 2]), lo = Math.min(d[i], d[i + 1], d[i + 2]);
      if (hi - lo > 60) ++coloured;
      if (hi > 0x30) ++lit;
    }
    return { coloured, lit, total: d.length / 4 };
  });
  check(pixels.coloured > 0.002 * pixels.total, `no skeleton in the 3D view: ${JSON.stringify(pixels)}`);
  check(pixels.lit > 0.01 * pixels.total, `the 3D view looks blank: ${JSON.stringify(pixels)}`);

  // Scrubbing: a click at the timeline's middle lands on the middle frame.
  await page.click('#play-button');
  const box = await (await page.$('#timeline')).boundingBox();
  await page.mouse.click(box.x + box.width * 0.5, box.y + box.height / 2);
  const mid = await frameNow();
  const half = Math.floor(frames / 2);
  check(Math.abs(mid - half) <= 1, `scrubbing to the middle gave frame ${mid}, expected about ${half}`);
  await page.click('#play-button');

  // Download the BVH of the whole stream.
  const [download] = await Promise.all([page.waitForEvent('download'), page.click('#download-bvh')]);
  const bvhPath = path.join(outDir, 'viewer_download.bvh');
  await download.saveAs(bvhPath);
  const bvh = fs.readFileSync(bvhPath, 'utf8');
  check(bvh.startsWith('HIERARCHY') && new RegExp(`Frames:\\s*${frames}\\b`).test(bvh), `the downloaded BVH is wrong: ${bvh.slice(0, 80)}`);

  // Joints as JSON.
  const [json] = await Promise.all([page.waitForEvent('download'), page.click('#download-json')]);
  const jointsPath = path.join(outDir, 'viewer_download.json');
  await json.saveAs(jointsPath);
  const joints = JSON.parse(fs.readFileSync(jointsPath, 'utf8'));
  check(joints.n_frames === frames && joints.joints.length === frames && joints.joints[0].length === joints.n_joints,
    'the downloaded joints JSON is wrong');

  // Download the glTF, drop it back onto the page: three.js's GLTFLoader and AnimationMixer play it,
  // and every joint lands where the server's joints put it.
  const [glbDownload] = await Promise.all([page.waitForEvent('download'), page.click('#download-glb')]);
  const glbPath = path.join(outDir, 'viewer_download.glb');
  await glbDownload.saveAs(glbPath);
  const glb = fs.readFileSync(glbPath);
  check(glb.subarray(0, 4).toString('latin1') === 'glTF', 'the downloaded .glb is not a glTF binary');
  const dropped = await page.evaluateHandle((bytes) => {
    const dt = new DataTransfer();
    dt.items.add(new File([new Uint8Array(bytes)], 'viewer_download.glb'));
    return dt;
  }, [...glb]);
  await page.dispatchEvent('body', 'drop', { dataTransfer: dropped });
  await page.waitForFunction(() => window.pcmdmViewer.description().startsWith('viewing viewer_download.glb'), null,
    { timeout: 10000 });
  const played = await page.evaluate(() => window.pcmdmViewer.frames());
  check(played === frames, `the dropped .glb plays ${played} frames, expected ${frames}`);
  let worst = 0;
  for (const f of [0, Math.floor(frames / 2), frames - 1]) {
    for (let j = 0; j < joints.n_joints; ++j) {
      const p = await page.evaluate(([f, j]) => window.pcmdmViewer.position(f, j), [f, j]);
      for (let c = 0; c < 3; ++c) worst = Math.max(worst, Math.abs(p[c] - joints.joints[f][j][c]));
    }
  }
  check(worst < 2e-3, `the .glb's joints are up to ${worst} m from the server's`);

  if (process.env.SHOT_AT) {  // pause at this fraction of the timeline for the screenshot (docs)
    await page.click('#play-button');
    await page.mouse.click(box.x + box.width * Number(process.env.SHOT_AT), box.y + box.height / 2);
  }
  await page.waitForTimeout(300);
  await page.screenshot({ path: path.join(outDir, 'viewer.png') });
  check(errors.length === 0, `the page reported errors:\n${errors.join('\n')}`);
  console.log(`viewer test passed: ${prompts.length} segments, frames seen ${[...seen].join(',')}, ${pixels.coloured} skeleton pixels; ` +
    `screenshot ${path.join(outDir, 'viewer.png')}`);
} catch (e) {
  failed = true;
  console.error(`viewer test failed: ${e.message}`);
  try {
    const page = context.pages()[0];
    if (page) await page.screenshot({ path: path.join(outDir, 'viewer_failure.png') });
  } catch (_) { /* the page may be gone */ }
} finally {
  await context.close();
  fs.rmSync(profile, { recursive: true, force: true });
}
process.exit(failed ? 1 : 0);
